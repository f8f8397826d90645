// The paper's 2-DOF dribbler contact model (eqs. (1)-(2), "Dribbler Modification"), its integration
// with the contact switch located inside the step, and the metrics of one run.
//
// Ball (mass m, position x1) and dribbler bar (mass M, position x2), one dimension, SI units. In
// contact (x1 − x2 ≥ 0): m·ẍ1 = f − k1(x1 − x2) − c1(ẋ1 − ẋ2), M·ẍ2 = −k2·x2 − c2·ẋ2 + k1(x1 − x2)
// + c1(ẋ1 − ẋ2). Separated (x1 − x2 < 0): m·ẍ1 = f, M·ẍ2 = −k2·x2 − c2·ẋ2. At t = 0: x1 = x2 = 0,
// ẋ1 = v0, ẋ2 = 0. Not modelled: rolling, spin, friction with the bar, the ball's second direction.
#pragma once

#include <string_view>
#include <vector>

namespace ssl {

/// One configuration of the model [kg, N/m, N·s/m, m/s, N].
struct DribblerModel {
  double m = 0.046;      ///< ball mass, > 0
  double M = 0.05;       ///< dribbler mass, > 0
  double k1 = 4000;      ///< ball–bar contact stiffness, > 0
  double k2 = 100;       ///< suspension stiffness, > 0
  double c1 = 5;         ///< contact damping, ≥ 0
  double c2 = 20;        ///< suspension damping, ≥ 0
  double v0 = 2;         ///< ball speed at first contact
  double f = 0.13524;    ///< force pushing the ball into the bar, ≥ 0
};

struct DribblerState {
  double t = 0;   ///< [s]
  double x1 = 0;  ///< ball [m]
  double v1 = 0;  ///< [m/s]
  double x2 = 0;  ///< bar [m]
  double v2 = 0;  ///< [m/s]
  bool contact = true;
};

enum class DribblerMethod {
  kRk4,      ///< fixed-step classical Runge–Kutta, the contact switch located inside the step
  kAdaptive  ///< embedded Dormand–Prince 5(4) with step control, same event location
};

struct DribblerRunOptions {
  double t_end = 2.0;     ///< [s], > 0, at most a day
  double dt = 1e-4;       ///< fixed step (RK4) or largest step (adaptive) [s], > 0
  DribblerMethod method = DribblerMethod::kRk4;
  double tolerance = 1e-10;  ///< adaptive: per-step error bound on positions [m] and speeds [m/s], in [1e-15, 1]
  bool record = false;       ///< keep every state (for CSV and plots)
};

/// Per-run metrics (point 3 of the dribbler issue).
struct DribblerMetrics {
  double max_gap = 0;      ///< largest x2 − x1 while separated [m]
  int bounces = 0;         ///< contact → separation transitions
  double x1_peak = 0;      ///< largest x1 [m]
  double x1_steady = 0;    ///< f/k2 + f/k1 [m]
  double settle_time = 0;  ///< last time with |x1 − x1_steady| > kSettleBand_m [s]; 0 if never
  long steps = 0;          ///< integration steps taken
};

/// The band of settle_time [m].
inline constexpr double kSettleBand_m = 5e-5;

struct DribblerRun {
  DribblerMetrics metrics;
  std::vector<DribblerState> states;  ///< with options.record: t = 0, every step end and every switch
};

/// Integrates one run from the paper's initial state. @pre model and options validated.
/// @throws InputError when an adaptive run takes more than kMaxSimulationSteps steps, a recording
///         one more than kMaxRecordedSamples samples (core/bounds.hpp), or a metric is not finite
///         (so that no run reports one).
DribblerRun simulateDribbler(const DribblerModel& model, const DribblerRunOptions& options);

/// The accelerations (ẍ1, ẍ2) in the given contact mode [m/s²].
void dribblerAccelerations(const DribblerModel& model, const DribblerState& s, bool contact, double& a1, double& a2);

/// The largest |eigenvalue| of the model's linear system in either mode [1/s]: 1 over its fastest
/// time scale (the contact's oscillation or damping, with the defaults 408 1/s at M = 0.05 kg).
double dribblerFastestRate(const DribblerModel& model);

/// Refuses non-positive masses, stiffnesses, step, end time or tolerance, negative damping or force,
/// any of them outside its bounds (core/bounds.hpp: masses 1e-4..100 kg, stiffnesses 0.01..1e7 N/m,
/// damping <= 1e5 N*s/m, |v0| <= 20 m/s, f <= 1000 N, t_end <= a day), more than
/// kMaxSimulationSteps steps (t_end / dt), and, for RK4, a step longer than the model's fastest time
/// scale 1/dribblerFastestRate (RK4 diverges beyond it).
/// @throws InputError "<label>k1: expected a positive number, got -3" (label e.g. "--").
void validateDribbler(const DribblerModel& model, const DribblerRunOptions& options, std::string_view label);

/// The rigid-bar-on-a-pivot dribbler (the paper's Fig. 3, joint position) reduced to the 1-DOF
/// model. Small angles: the contact point moves x2 = L·θ, and I·θ̈ = −kθ·θ − cθ·θ̇ + L·F gives
/// M = I/L², k2 = kθ/L², c2 = cθ/L², with I = m_bar·ℓ²/12 + m_bar·d² about the pivot.
struct PivotBar {
  double bar_mass = 0;          ///< m_bar [kg], > 0
  double bar_length = 0;        ///< ℓ [m], > 0 (a slender bar)
  double pivot_offset = 0;      ///< d: pivot to the bar's centre of mass [m], ≥ 0
  double contact_distance = 0;  ///< L: pivot to the ball contact point [m], > 0
  double k_theta = 0;           ///< mount stiffness [N·m/rad], > 0
  double c_theta = 0;           ///< mount damping [N·m·s/rad], ≥ 0
};

struct PivotEquivalent {
  double inertia = 0;  ///< I about the pivot [kg·m²]
  double M = 0;        ///< [kg]
  double k2 = 0;       ///< [N/m]
  double c2 = 0;       ///< [N·s/m]
};

/// @throws InputError naming `label` and the key on a non-positive (or negative) value.
PivotEquivalent pivotEquivalent(const PivotBar& bar, std::string_view label);

}  // namespace ssl
