// JSON of a possession verdict (predict/possession.hpp), as `ssltool possession --json` and each line
// of its --output write it: one compact object, keys in alphabetical order, numbers rounded to
// core/json_number.hpp's quanta (times 1 µs, points 0.1 mm) or in full. SI units, field frame F.
//
//   holders       [{"id", "team"}]: robots with the ball at their dribbler (at most one per team)
//   margin        possession.margin [s]
//   opponent      (when given) the opponent profile's name
//   our_best, their_best   {"id", "method": pursuit | intercept, "point": [x, y] [m],
//                 "reaction_delay" [s], "team", "time" [s, from the state, reaction delay included]},
//                 or null
//   possession    none | ours | theirs | contested | ours-controlled | theirs-controlled
//   robots        with all_robots: every non-goalie robot, in the state's order: {"id", "intercept":
//                 {"point", "time"}, "method", "pursuit": {"point", "time"}, "team", "time"}
//   t             the state's time [s]
#pragma once

#include <string>
#include <string_view>

#include "ssltool/core/json_number.hpp"
#include "ssltool/predict/possession.hpp"

namespace ssl {

/// What appendPossessionJson writes besides the verdict.
struct PossessionJsonOptions {
  bool all_robots = false;         ///< the robots list
  std::string_view opponent;       ///< the "opponent" key, when not empty
  NumberPrecision precision = NumberPrecision::kRounded;
};

/// Appends `result` for the state at time `t` [s] to `out`.
void appendPossessionJson(std::string& out, const PossessionResult& result, double t,
                          const PossessionJsonOptions& options = {});

}  // namespace ssl
