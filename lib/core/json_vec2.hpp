// A 2D vector in JSON: [x, y], an array of two finite numbers (metres or m/s in the field frame F,
// as the schema that holds it says). The one reader and writer of that pair for every JSON schema of
// the library (predict's scenarios and possession results, core's world states); whether a key must
// be there is the caller's.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_number.hpp"
#include "ssltool/core/json_view.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

/// `value` (a view of core/json_view.hpp) as a Vec2. `label` (e.g. "line 3: ") and `key` (e.g.
/// "robots[0].pos") name it in errors.
/// @throws InputError "{label}{key}: expected [x, y], two numbers, got {value}" when `value` is not
///         an array of two numbers, "{label}{key}: expected a finite number, got {number}" when one is
///         not finite (JSON text cannot hold one; a json built in code can).
template <class View>
Vec2 readVec2(const View& value, std::string_view label, const JsonKey& key) {
  std::array<std::optional<View>, 2> xy;
  bool numbers = value.isArray() && value.size() == 2;
  if (numbers) {
    std::size_t i = 0;
    value.forEach([&](const View& number) {
      numbers = numbers && number.isNumber();
      xy[i++].emplace(number);
    });
  }
  if (!numbers) {
    throw InputError(fmt::format("{}{}: expected [x, y], two numbers, got {}", label, key.text(), shownValue(value.dump())));
  }
  for (const std::optional<View>& number : xy) {
    if (!std::isfinite(number->number())) {
      throw InputError(fmt::format("{}{}: expected a finite number, got {}", label, key.text(), shownValue(number->dump())));
    }
  }
  return {xy[0]->number(), xy[1]->number()};
}

/// readVec2 of a nlohmann::json.
inline Vec2 vec2FromJson(const nlohmann::json& value, std::string_view label, std::string_view key) {
  return readVec2(NlohmannView(value), label, key);
}

/// `v` as [x, y].
inline nlohmann::json vec2ToJson(const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

/// Appends `v` as [x,y] (compact) to `out`, each number as appendJsonNumber writes it.
inline void appendJsonVec2(std::string& out, const Vec2& v, int decimals, NumberPrecision precision) {
  out += '[';
  appendJsonNumber(out, v.x(), decimals, precision);
  out += ',';
  appendJsonNumber(out, v.y(), decimals, precision);
  out += ']';
}

}  // namespace ssl
