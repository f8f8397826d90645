#include "ssltool/core/param_section.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/param_loader.hpp"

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
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message carries the line and column of the problem.
    throw InputError(fmt::format("{}: not valid JSON: {}", label, shownJsonError(e.what())));
  } catch (const json::exception& e) {
    // out_of_range.406: a number too large for a double (1e999), which would be infinite.
    throw InputError(fmt::format("{}: not a finite number: {}", label, shownJsonError(e.what())));
  }
}

json readParamFile(const std::string& path, std::string_view label) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{}: cannot read the file", label));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(fmt::format("{}: cannot read the file", label));
  }
  return parseParamJson(text.str(), label);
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

void checkParamNumber(double number, std::string_view label, std::string_view key, ParamRule rule) {
  if (!satisfiesRule(rule, number)) {
    failParam(label, key, fmt::format("expected {}, got {}", ruleText(rule), showParamNumber(number)));
  }
}

void checkParamList(const std::vector<double>& list, std::string_view label, std::string_view key, ParamRule rule) {
  if (list.empty()) failParam(label, key, fmt::format("expected {}, got []", ruleText(rule)));
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!satisfiesRule(rule, list[i])) {
      failParam(label, fmt::format("{}[{}]", key, i),
                fmt::format("expected a positive number, got {}", showParamNumber(list[i])));
    }
  }
}

void checkSectionObject(const json& object, std::string_view label, std::string_view section) {
  if (!object.is_object()) {
    failParam(label, section, fmt::format("expected an object, got {}", shownValue(object.dump())));
  }
}

}  // namespace detail
}  // namespace ssl
