// JSON of a world state (core/world_state.hpp), both ways: what `ssltool possession --state` and
// `--input` read, and what `ssltool log export` writes. SI units, field frame F.
//
//   {"t": 12.5,                                   optional, s (0 when absent)
//    "ours": "blue" | "yellow",                   optional here; possession requires it
//    "ball": {"pos": [x, y], "vel": [vx, vy]},    absent or null: no ball; vel optional ([0, 0])
//    "robots": [{"team": "blue" | "yellow", "id": 0..15, "pos": [x, y], "vel": [vx, vy],
//                "orientation": rad, "angular_velocity": rad/s (optional, 0),
//                "goalie": bool (optional, false)}, ...],
//    "referee": {"stage": "...", "command": "...",                   optional
//                "yellow_goalkeeper": id, "blue_goalkeeper": id}}     (−1: unknown)
//
// Keys not listed are ignored (a newer writer may add some). Refused: a value of the wrong type, a
// non-finite number, a robot without a team or id, an id outside 0..15, two robots with the same
// team and id. Orientations are wrapped to (−π, π].
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "ssltool/core/json_number.hpp"
#include "ssltool/core/world_state.hpp"

namespace ssl {

/// Reads one world state. `label` prefixes every message ("--state s.json: ", "--input f: line 3: ").
/// @throws InputError naming the key with its index, the value and the rule, e.g.
///         `--state s.json: robots[2].team: expected "blue" or "yellow", got "red"`.
WorldState worldStateFromJson(const nlohmann::json& object, std::string_view label);

/// Reads world states from JSON text, as worldStateFromJson reads them (the same rules and
/// messages), parsed by simdjson: what the JSON Lines batches read with, one parser a thread, its
/// buffers reused from one state to the next. Text that simdjson does not take is parsed by
/// nlohmann, for its messages ("not valid JSON: ...") and for what only it can hold.
class WorldStateParser {
 public:
  WorldStateParser();
  ~WorldStateParser();
  WorldStateParser(WorldStateParser&&) noexcept;
  WorldStateParser& operator=(WorldStateParser&&) noexcept;

  /// One world state from `text`. @throws InputError as worldStateFromJson, and "{label}not valid
  /// JSON: ..." or "{label}not a finite number: ..." (1e999) when `text` is not JSON.
  WorldState parse(std::string_view text, std::string_view label);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One world state from `text`, with a parser of its own (WorldStateParser::parse).
/// @throws InputError, also for invalid JSON.
WorldState parseWorldState(std::string_view text, std::string_view label);

/// The state in the schema above (every key written: angular_velocity and goalie too, "ball": null
/// when there is none, "ours" and "referee" only when set), so that worldStateFromJson reads it back
/// equal.
nlohmann::json toJson(const WorldState& state);

/// Appends the state to `out` as one compact line of JSON, without the '\n': toJson(state).dump()'s
/// keys in its order (sorted), written by hand, an order of magnitude faster (`log export`, issue #15
/// point 6). Numbers per core/json_number.hpp: rounded (positions to 0.1 mm, velocities to 1 mm/s,
/// angles to 1 mrad, angular velocities to 1 mrad/s, t to 1 µs) or in full, where the text differs
/// from dump()'s only in how a number is spelled ("2" for 2.0), never in its value. Strings are
/// escaped as dump() escapes them (bytes that are not ASCII pass as they are).
void appendWorldStateJson(std::string& out, const WorldState& state, NumberPrecision precision);

/// "blue" / "yellow" → TeamColor; nothing for anything else.
std::optional<TeamColor> teamFromString(std::string_view text);

}  // namespace ssl
