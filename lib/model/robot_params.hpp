// The robot motion's limits (model/robot_motion_1d.hpp, robot_motion_2d.hpp): one speed and one
// acceleration bound, in m/s and m/s², for speeding up and braking alike; rotation is not modelled.
//
// The robot section of the parameters (core/param_section.hpp): the keys of RobotParams with their
// units, rules and docs (robot_params.cpp), and its defaults, data/params/robot.json, compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// Robot translation limits: one acceleration bound for speeding up and braking.
struct RobotParams {
  double v_max = 0;  ///< [m/s], > 0
  double a_max = 0;  ///< [m/s²], > 0
};

/// The robot section: the keys and the defaults of RobotParams.
const ParamSection<RobotParams>& robotParamsSection();

}  // namespace ssl
