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
}  // namespace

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
  if (!xy) throw InputError(fmt::format("{}: expected two numbers, got '{}'", option, text));
  return {(*xy)[0], (*xy)[1]};
}

void addPrecisionOption(CLI::App& app, NumberPrecision& precision) {
  app.add_option_function<std::string>(
         "--precision",
         [&precision](const std::string& value) {
           precision = value == "full" ? NumberPrecision::kFull : NumberPrecision::kRounded;
         },
         "Numbers written: rounded (0.1 mm, 1 mrad, 1 mm/s, 1 us) or full (every digit) [rounded]")
      ->check(CLI::IsMember({"rounded", "full"}));
}

}  // namespace ssl::cli
