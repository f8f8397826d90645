#include "ssltool/core/param_section.hpp"

#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/param_loader.hpp"
#include "ssltool/core/text_file.hpp"

namespace ssl {

using nlohmann::json;

std::string_view ruleText(ParamRule rule) {
  switch (rule) {
    case ParamRule::kPositive: return "a positive number";
    case ParamRule::kNegative: return "a negative number";
    case ParamRule::kNonNegative: return "a number >= 0";
    case ParamRule::kUnitInterval: return "a number in [0, 1]";
    case ParamRule::kFinite: return "a finite number";
    case ParamRule::kPositiveList: return "a non-empty list of positive numbers";
  }
  return "";
}

bool satisfiesRule(ParamRule rule, double value) {
  if (!std::isfinite(value)) return false;
  switch (rule) {
    case ParamRule::kPositive: return value > 0;
    case ParamRule::kNegative: return value < 0;
    case ParamRule::kNonNegative: return value >= 0;
    case ParamRule::kUnitInterval: return value >= 0 && value <= 1;
    case ParamRule::kFinite: return true;
    case ParamRule::kPositiveList: return value > 0;
  }
  return false;
}

void failParam(std::string_view label, std::string_view key, std::string_view message) {
  throw InputError(fmt::format("{}: {}: {}", label, key, message));
}

std::string showParamNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

json parseParamJson(std::string_view text, std::string_view label) {
  return parseJsonText(text, fmt::format("{}: ", label));
}

json readParamFile(const std::string& path, std::string_view label) {
  const std::string prefix = fmt::format("{}: ", label);
  return parseJsonText(readTextFile(path, prefix), prefix);
}

std::string joinWithOr(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

namespace detail {

double readParamNumber(const json& value, std::string_view label, std::string_view key, ParamRule rule) {
  if (!value.is_number()) {
    failParam(label, key, fmt::format("expected {}, got {}", ruleText(rule), shownValue(value.dump())));
  }
  return value.get<double>();
}

void checkParamNumber(double number, std::string_view label, std::string_view key, ParamRule rule, const Range& range,
                      std::string_view unit) {
  if (!satisfiesRule(rule, number)) {
    failParam(label, key, fmt::format("expected {}, got {}", ruleText(rule), showParamNumber(number)));
  }
  if (!range.contains(number)) failParam(label, key, rangeMessage(number, range, unit));
}

void checkParamList(const std::vector<double>& list, std::string_view label, std::string_view key, ParamRule rule,
                    const Range& range, std::string_view unit) {
  if (list.empty()) failParam(label, key, fmt::format("expected {}, got []", ruleText(rule)));
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!satisfiesRule(rule, list[i])) {
      failParam(label, fmt::format("{}[{}]", key, i),
                fmt::format("expected a positive number, got {}", showParamNumber(list[i])));
    }
    if (!range.contains(list[i])) failParam(label, fmt::format("{}[{}]", key, i), rangeMessage(list[i], range, unit));
  }
}

void checkSectionObject(const json& object, std::string_view label, std::string_view section) {
  if (!object.is_object()) {
    failParam(label, section, fmt::format("expected an object, got {}", shownValue(object.dump())));
  }
}

}  // namespace detail
}  // namespace ssl
