// The figure of a match (run-ai --plot, issue #19 point 8): the field from above with the ball's and
// every robot's path over the match (sim/sim_figure.hpp), and on top the match's kicks from the
// report (match/match.hpp): each pass and shot as the ball's path from the kick for
// kKickTrace_s (a goal's to the goal line), or up to the next kick, passes dashed in the kicker's team colour, shots solid
// red, a goal's shot ending in a cross labelled "goal". Clearances are left out.
// SI units, field frame F; the truth states are the simulation's (sim/simulation.hpp: SimTruth).
#pragma once

#include <string>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/match/match.hpp"
#include "ssltool/plot/figure.hpp"

namespace ssl {

/// A kick's trace runs this long after the kick at most [s]; a goal's shot's to the goal line, within
/// this [s]; a trace ends where the ball jumps this far between two states (a placement) [m].
inline constexpr double kKickTrace_s = 1.0;
inline constexpr double kGoalTraceLimit_s = 10.0;
inline constexpr double kTraceJump_m = 0.5;
/// Shots' colour (red).
inline constexpr unsigned kShotColour = 0xd62728;

/// @pre `truth` not empty, in time order.
FieldFigure matchFigure(const FieldGeometry& field, const std::vector<WorldState>& truth, const MatchReport& report);

/// Renders matchFigure to `path` (.png or .svg), atomically. @throws as writeFieldFigure.
void writeMatchFigure(const FieldGeometry& field, const std::vector<WorldState>& truth, const MatchReport& report,
                      const std::string& path);

}  // namespace ssl
