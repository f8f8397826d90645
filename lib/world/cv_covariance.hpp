// The covariance of one axis of a constant-velocity Kalman filter, state (position, velocity).
//
// The tracker's filters see the same noise on x and y (isotropic measurement noise, isotropic white
// acceleration), so both axes share one 2×2 covariance and one gain; a robot's orientation has a
// second one. Units follow the axis: m and m/s for positions, rad and rad/s for orientations.
// The process noise is white acceleration of spectral density q [m²/s³ or rad²/s³]:
//   Q(dt) = q·[dt³/3, dt²/2; dt²/2, dt]          (Bar-Shalom, Estimation with Applications, §6.2.2)
//
// A measurement z of the position taken τ ≤ 0 before the state's time (a late camera frame) is
// applied to the present state through H = [1, τ], the position the state extrapolates back to
// (the out-of-sequence update without the process noise between, whose variance q·|τ|³/3 is added
// to the measurement's instead). Not handled: correlations between axes, measurements of velocity.
//
// The state update (applyInnovation) reads a residual within kCvPosResolution as a measurement met
// exactly (the position takes it), and a velocity within kCvVelResolution as zero. Without this, a
// detection repeated exactly (a simulator without noise: grSim's resting ball at x = 0) draws the
// estimate towards it by a constant factor each frame, a geometric sequence that never reaches it:
// after a few thousand frames the position and velocity read 1e-283 instead of 0.
#pragma once

#include <cmath>

#include "ssltool/core/error.hpp"

namespace ssl {

/// The gain of one position measurement: state += (k_pos, k_vel)·innovation.
struct CvGain {
  double k_pos = 0;  ///< position gain [−]
  double k_vel = 0;  ///< velocity gain [1/s]
  double s = 0;      ///< innovation variance [m² or rad²]
  double tau = 0;    ///< the measurement's time offset from the state, ≤ 0 [s]
};

/// The smallest residual a filter tells from a measurement met exactly [m or rad]: a picometre, so
/// far below any camera's noise (millimetres, milliradians) that a noisy detection never falls
/// within it, and far above the rounding of a double on the field (1e-15 m at 10 m).
inline constexpr double kCvPosResolution = 1e-12;
/// The smallest velocity a filter tells from rest [m/s or rad/s]: a picometre a second.
inline constexpr double kCvVelResolution = 1e-12;

/// Applies the `innovation` z − (p + v·τ) of one axis to its position `p` and velocity `v` with the
/// gain `g`: p += k_pos·innovation (p += innovation, z met, when |innovation| ≤ kCvPosResolution),
/// v += k_vel·innovation, then v = 0 when |v| ≤ kCvVelResolution (see the top).
inline void applyInnovation(const CvGain& g, double innovation, double& p, double& v) {
  p += std::abs(innovation) <= kCvPosResolution ? innovation : g.k_pos * innovation;
  v += g.k_vel * innovation;
  if (std::abs(v) <= kCvVelResolution) v = 0;
}

struct CvCovariance {
  double pp = 0;  ///< position variance [m²]
  double pv = 0;  ///< position–velocity covariance [m²/s]
  double vv = 0;  ///< velocity variance [m²/s²]

  /// Uncorrelated position and velocity. @pre both variances ≥ 0.
  static CvCovariance initial(double pos_var, double vel_var) {
    SSL_DEMAND(pos_var >= 0 && vel_var >= 0);
    return CvCovariance{pos_var, 0, vel_var};
  }

  /// P ← F P Fᵀ + Q(dt), F = [1, dt; 0, 1]. @pre dt ≥ 0, q ≥ 0.
  void predict(double dt, double q) {
    const double dt2 = dt * dt;
    pp += 2 * dt * pv + dt2 * vv + q * dt2 * dt / 3;
    pv += dt * vv + q * dt2 / 2;
    vv += q * dt;
  }

  /// The gain for a position measurement of variance `r` taken `tau` ≤ 0 before the state's time,
  /// with the process noise `q` over |tau| added to the measurement's variance.
  CvGain gain(double tau, double r, double q) const {
    const double r_eff = r + q * std::abs(tau * tau * tau) / 3;
    const double hp_pos = pp + tau * pv;  // (P Hᵀ) position
    const double hp_vel = pv + tau * vv;  // (P Hᵀ) velocity
    const double s = hp_pos + tau * hp_vel + r_eff;
    return CvGain{hp_pos / s, hp_vel / s, s, tau};
  }

  /// P ← P − K S Kᵀ (the covariance after the update with `g`).
  void apply(const CvGain& g) {
    pp -= g.s * g.k_pos * g.k_pos;
    pv -= g.s * g.k_pos * g.k_vel;
    vv -= g.s * g.k_vel * g.k_vel;
  }
};

}  // namespace ssl
