// JSON of a possession verdict (predict/possession.hpp), as `ssltool possession --json` and each line
// of its --output write it. SI units, field frame F.
//
//   possession    none | ours | theirs | contested | ours-controlled | theirs-controlled
//   t             the state's time [s]
//   our_best, their_best   {"team", "id", "time" [s, from the state, reaction delay included],
//                 "method": pursuit | intercept, "point": [x, y] [m], "reaction_delay" [s]}, or null
//   holders       [{"team", "id"}]: robots with the ball at their dribbler (at most one per team)
//   margin        possession.margin [s]
//   robots        with --all-robots: every non-goalie robot, in the state's order: {"team", "id",
//                 "pursuit": {"time", "point"}, "intercept": {"time", "point"}, "time", "method"}
#pragma once

#include <nlohmann/json.hpp>

#include "ssltool/predict/possession.hpp"

namespace ssl {

/// `t`: the state's time; `all_robots`: add the robots list.
nlohmann::json toJson(const PossessionResult& result, double t, bool all_robots = false);

}  // namespace ssl
