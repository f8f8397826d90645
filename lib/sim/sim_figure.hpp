// The figure of a simulation run: the field seen from above (plot/figure.hpp's field view) with the
// ball's and each robot's path over the run, the robots where they end, the ball where it ends.
// SI units, field frame F. A path is the truth at each capture given (sim/simulation.hpp: SimTruth);
// what the referee teleports shows as a jump of the ball's path.
#pragma once

#include <string>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/plot/figure.hpp"

namespace ssl {

/// The paths: `states` in time order (each a truth: ball and robots).
/// @pre states not empty.
FieldFigure simPathsFigure(const FieldGeometry& field, const std::vector<WorldState>& states, std::string title);

/// Renders simPathsFigure to `path` (.png or .svg), atomically. @throws as writeFieldFigure.
void writeSimPathsFigure(const FieldGeometry& field, const std::vector<WorldState>& states, std::string title,
                         const std::string& path);

}  // namespace ssl
