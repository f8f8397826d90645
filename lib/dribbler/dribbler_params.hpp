// The parameters of the 2-DOF dribbler contact model (dribbler/contact_model.hpp): the paper's
// Table 1, SI units.
//
// The dribbler section of the parameters (core/param_section.hpp): the keys of DribblerParams with
// their units, rules and docs (dribbler_params.cpp), and its defaults, data/params/dribbler.json,
// compiled in.
#pragma once

#include <vector>

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The paper's 2-DOF dribbler contact model, eqs. (1)-(2), Table 1.
struct DribblerParams {
  double m = 0;               ///< ball mass [kg], > 0
  std::vector<double> M;      ///< dribbler masses to simulate [kg], each > 0, at least one
  double k1 = 0;              ///< ball–bar contact stiffness [N/m], > 0
  double k2 = 0;              ///< dribbler suspension stiffness [N/m], > 0
  double c1 = 0;              ///< ball–bar contact damping [N·s/m], ≥ 0
  double c2 = 0;              ///< dribbler suspension damping [N·s/m], ≥ 0
  double v0 = 0;              ///< ball speed at first contact [m/s], ≥ 0
  double f = 0;               ///< force pushing the ball into the bar [N], ≥ 0
  double dt = 0;              ///< integration step [s], > 0
};

/// The dribbler section: the keys and the defaults of DribblerParams.
const ParamSection<DribblerParams>& dribblerParamsSection();

}  // namespace ssl
