#include "cli/options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl::cli {
namespace {

bool parseFinite(std::string_view text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string withUnit(std::string text, std::string_view unit) {
  if (!unit.empty() && !text.empty()) text += fmt::format(" {}", unit);
  return text;
}

// The interval [lo, hi] with open ends as said, both ends written.
std::string intervalText(double lo, double hi, bool lo_open, bool hi_open) {
  return fmt::format("{}{}, {}{}", lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
}

// "<value> is out of range: must be <range>".
std::string outOfRange(std::string_view text, std::string_view range) {
  return fmt::format("{} is out of range: must be {}", shownValue(text), range);
}

}  // namespace

std::string NumberRange::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string text;
  if (has_lo && has_hi) {
    text = "in " + intervalText(lo, hi, lo_open, hi_open);
  } else if (has_lo) {
    text = fmt::format("{} {}", lo_open ? ">" : ">=", lo);
  } else if (has_hi) {
    text = fmt::format("{} {}", hi_open ? "<" : "<=", hi);
  }
  return withUnit(std::move(text), unit);
}

namespace detail {

std::string checkNumber(std::string& text, const NumberType& type, const NumberRange& range) {
  if (text.empty()) return "empty value";
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);  // "+1" as the C library reads it
  const char* begin = digits.data();
  const char* end = digits.data() + digits.size();
  double value = 0;
  if (type.integer) {
    // Whole numbers in plain decimal; read as a signed or an unsigned 64-bit number, then held to the type.
    const bool negative = digits.front() == '-';
    std::int64_t s = 0;
    std::uint64_t u = 0;
    const auto [ptr, ec] = negative ? std::from_chars(begin, end, s) : std::from_chars(begin, end, u);
    const bool whole = ptr == end && (ec == std::errc() || ec == std::errc::result_out_of_range) &&
                       std::all_of(begin + (negative ? 1 : 0), end, [](char c) { return c >= '0' && c <= '9'; }) &&
                       end - begin > (negative ? 1 : 0);
    if (!whole) return fmt::format("expected a whole number, got {}", quotedValue(text));
    const bool in_type = ec == std::errc() && (negative ? s >= type.min : u <= type.max);
    if (!in_type) {
      // Beyond what the type holds, on the side the value broke: the declared range when it bounds
      // that side, else the type's limit.
      const bool bounded = negative ? std::isfinite(range.lo) : std::isfinite(range.hi);
      const std::string limit = negative ? fmt::format(">= {}", type.min) : fmt::format("<= {}", type.max);
      return outOfRange(text, bounded ? range.text() : withUnit(limit, range.unit));
    }
    value = negative ? static_cast<double>(s) : static_cast<double>(u);
    text = negative ? fmt::format("{}", s) : fmt::format("{}", u);
  } else {
    if (!parseFinite(digits, value)) return fmt::format("expected a finite number, got {}", quotedValue(text));
    text = fmt::format("{}", value);  // the shortest text that reads back as the same double
  }
  const bool below = range.lo_open ? !(value > range.lo) : !(value >= range.lo);
  const bool above = range.hi_open ? !(value < range.hi) : !(value <= range.hi);
  if (below || above) return outOfRange(text, range.text());
  return "";
}

}  // namespace detail

CLI::Option* addThreadsOption(CLI::App& app, int& threads, const std::string& help) {
  return app.add_option("--threads", threads, help)
      ->transform(numberIn<int>({0, kMaxThreads}))
      ->capture_default_str();
}

CLI::Validator oneOf(std::initializer_list<std::string_view> choices) {
  std::vector<std::string> names(choices.begin(), choices.end());
  std::string expected;
  for (std::size_t i = 0; i < names.size(); ++i) {
    expected += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
    expected += names[i];
  }
  std::string description = "{";
  for (std::size_t i = 0; i < names.size(); ++i) description += (i == 0 ? "" : ",") + names[i];
  description += "}";
  return CLI::Validator(
      [names, expected](std::string& text) -> std::string {
        if (text.empty()) return "empty value";
        if (std::find(names.begin(), names.end(), text) != names.end()) return "";
        return fmt::format("expected {}, got {}", expected, quotedValue(text));
      },
      description, "choice");
}

void refuseEmptyValues(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size_max() == 0) continue;  // a flag: no value
    const std::string type = option->get_type_name();
    if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0 || type.rfind("FLOAT", 0) == 0) {
      bool checked = false;
      try {
        checked = option->get_validator("number") != nullptr;
      } catch (const CLI::OptionNotFound&) {
        checked = false;
      }
      SSL_DEMAND(checked);  // every number option states its range (numberIn)
    }
    // Inserted before the option's other checks, so that an empty value is named as such.
    option->transform(CLI::Validator(
        [](std::string& text) { return text.empty() ? std::string("empty value") : std::string(); }, "", "non-empty"));
  }
  for (CLI::App* sub : app.get_subcommands({})) refuseEmptyValues(*sub);
}

std::optional<std::vector<double>> parseNumbers(std::string_view text, char separator, std::size_t count) {
  std::vector<double> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    std::string_view part = text.substr(start, end - start);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    double value = 0;
    if (!parseFinite(part, value)) return std::nullopt;
    out.push_back(value);
    if (end == text.size()) break;
    start = end + 1;
  }
  if (count > 0 && out.size() != count) return std::nullopt;
  return out;
}

Vec2 parseVec2(std::string_view option, const std::string& text) {
  const auto xy = parseNumbers(text, ',', 2);
  if (!xy) throw InputError(fmt::format("{}: expected two numbers, got {}", option, quotedValue(text)));
  return {(*xy)[0], (*xy)[1]};
}

void addPrecisionOption(CLI::App& app, NumberPrecision& precision) {
  app.add_option_function<std::string>(
         "--precision",
         [&precision](const std::string& value) {
           precision = value == "full" ? NumberPrecision::kFull : NumberPrecision::kRounded;
         },
         "Numbers written: rounded (0.1 mm, 1 mrad, 1 mm/s, 1 us) or full (every digit) [rounded]")
      ->check(oneOf({"rounded", "full"}));
}

}  // namespace ssl::cli
