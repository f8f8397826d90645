// The parameters of ball possession (predict/possession.hpp): when the two teams' best times tie
// [s], and when a robot holds the ball at its dribbler [m, rad, m/s].
//
// The possession section of the parameters (core/param_section.hpp): the keys of PossessionParams
// with their units, rules and docs (possession_params.cpp), and its defaults,
// data/params/possession.json, compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// Ball possession (predict/possession.hpp): when the two teams' best times count as a tie, and
/// when a robot holds the ball at its dribbler, which is at the robot's front, field.robot_radius
/// from its centre.
struct PossessionParams {
  double margin = 0;               ///< contested when the best times differ by less [s], ≥ 0
  double hold_distance = 0;        ///< at the dribbler: ball surface at most this far beyond the front [m], ≥ 0
  double hold_angle = 0;           ///< and within this angle of the heading, seen from the centre [rad], > 0
  double hold_relative_speed = 0;  ///< and no faster than this relative to the robot [m/s], > 0
};

/// The possession section: the keys and the defaults of PossessionParams.
const ParamSection<PossessionParams>& possessionParamsSection();

}  // namespace ssl
