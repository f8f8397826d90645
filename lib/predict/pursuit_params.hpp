// The parameters of the paper's Algorithm 1 (predict/pursuit.hpp): its search step and acceptance
// threshold [s] and the detour cost of eq. (4) [s, m].
//
// The pursuit section of the parameters (core/param_section.hpp): the keys of PursuitParams with
// their units, rules and docs (pursuit_params.cpp), and its defaults, data/params/pursuit.json,
// compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The paper's Algorithm 1 and its detour cost ω1·e^(−r/ω2)·(1 − cos θ).
struct PursuitParams {
  double dt = 0;       ///< search step Δt [s], > 0
  double t_thres = 0;  ///< acceptance threshold |T_k − kΔt| [s], > 0
  double w1 = 0;       ///< detour cost weight ω1 [s], ≥ 0
  double w2 = 0;       ///< detour cost length scale ω2 [m], > 0
};

/// The pursuit section: the keys and the defaults of PursuitParams.
const ParamSection<PursuitParams>& pursuitParamsSection();

}  // namespace ssl
