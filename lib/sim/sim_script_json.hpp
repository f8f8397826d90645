// The simulator's scripts in JSON (`ssltool sim --place`, `--commands`): where everything starts, and
// what the robots are told when. SI units (m, m/s, rad, rad/s, s), field frame F; a robot's local
// frame R has x forward and y to its left (sim/physics.hpp).
//
// Placement, one JSON object (--place FILE.json):
//   {"ball": {"pos": [x, y], "vel": [vx, vy]},                 optional (the centre, at rest); vel optional
//    "robots": [{"team": "blue" | "yellow", "id": 0..15, "pos": [x, y], "orientation": rad}, ...]}
// Commands, JSON Lines (--commands FILE.jsonl), one command a line (blank lines skipped):
//   {"t": s, "team": "blue" | "yellow", "id": 0..15,
//    "vel_local": [forward, left, angular] | "vel_global": [vx, vy, angular],   exactly one
//    "kick": {"speed": m/s, "chip": bool (optional, false)},                  optional: armed until it fires
//    "dribbler": bool}                                                        optional, false
// A command holds until the next one for that robot; times non-decreasing. Unknown keys, wrong
// types, non-finite numbers, an id outside 0..15, two robots with one team and id are refused with an
// InputError naming the file, the line (commands) and the key. What only the physics can check
// (overlaps, the walls) it checks when the simulation starts (sim/simulation.hpp), naming the file too.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ssltool/sim/simulation.hpp"

namespace ssl {

/// A placement from JSON text; `label` prefixes every message ("--place f.json: ").
/// @throws InputError as above.
SimPlacement placementFromJson(std::string_view text, std::string_view label);
/// Reads `path` (core/text_file.hpp's bounded reader). @throws InputError naming the file.
SimPlacement readPlacementFile(const std::string& path);

/// Commands from JSON Lines text; `label` prefixes every message, then "line N: ".
/// @throws InputError as above.
std::vector<TimedCommand> commandsFromJsonLines(std::string_view text, std::string_view label);
/// Reads `path`. @throws InputError naming the file.
std::vector<TimedCommand> readCommandsFile(const std::string& path);

}  // namespace ssl
