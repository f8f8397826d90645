// The ball model's parameters (model/ball_model.hpp): the two-phase straight ball, slide then roll,
// in m/s² and the field frame; chips are not modelled here.
//
// The ball section of the parameters (core/param_section.hpp): the keys of BallParams with their
// units, rules and docs (ball_params.cpp), and its defaults, data/params/ball.json, compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The two-phase straight ball model (ssl-facts.md §2): slide, then roll.
struct BallParams {
  double acc_slide = 0;  ///< deceleration while sliding [m/s²], < 0
  double acc_roll = 0;   ///< deceleration while rolling [m/s²], < 0
  double k_switch = 0;   ///< sliding ends at k_switch × initial speed, in [0, 1]
};

/// The ball section: the keys and the defaults of BallParams.
const ParamSection<BallParams>& ballParamsSection();

}  // namespace ssl
