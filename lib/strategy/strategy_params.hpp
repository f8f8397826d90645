// The ssltool team AI's tunables (strategy/ssltool_ai.hpp): the rules' margins (STOP speed, ball
// distance, kick speed), the hysteresis of each layer (attack/defence, roles, skills) and the motion's
// gains and clearances. SI units (m, s, m/s, rad).
//
// The strategy section of the parameters (core/param_section.hpp): the keys of StrategyParams with
// their units, rules and docs (strategy_params.cpp), and its defaults, data/params/strategy.json,
// compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

struct StrategyParams {
  double stop_speed = 0;            ///< our speed limit in STOP [m/s], > 0 (the rules' 1.5 less a margin)
  double stop_ball_clearance = 0;   ///< our hull's distance from the ball in STOP and at their restarts [m], > 0
  double max_kick_speed = 0;        ///< fastest kick [m/s], > 0 (the rules' 6.5 less a margin)
  double pass_kick_speed = 0;       ///< a pass's kick speed per metre of pass [1/s], > 0
  double min_pass_kick_speed = 0;   ///< slowest pass [m/s], > 0
  double possession_margin = 0;     ///< attack/defence switch when the other side is later by this [s], ≥ 0
  double role_keep_margin = 0;      ///< matchRoles' keep_margin [s], ≥ 0
  double shot_open = 0;             ///< a shot line this clear of opponents is open [m], > 0
  double pass_open = 0;             ///< a pass line this clear of opponents is feasible [m], > 0
  double skill_hysteresis = 0;      ///< a skill keeps its branch while within this of its condition [m], ≥ 0
  double defense_margin = 0;        ///< non-goalies keep this far outside our defence area [m], ≥ 0
  double robot_clearance = 0;       ///< the motion keeps centres this far apart [m], > 0
  double position_gain = 0;         ///< the velocity towards a target per metre [1/s], > 0
  double heading_gain = 0;          ///< the turn rate per radian off the heading [1/s], > 0
  double max_omega = 0;             ///< [rad/s], > 0
  double behind_ball = 0;           ///< the attacker's approach spot behind the ball [m], > 0
  double push_speed = 0;            ///< the attacker's speed through the ball [m/s], > 0
};

/// The strategy section: the keys and the defaults of StrategyParams.
const ParamSection<StrategyParams>& strategyParamsSection();

}  // namespace ssl
