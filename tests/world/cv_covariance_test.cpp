// Tests of the shared constant-velocity covariance (lib/world/cv_covariance.hpp): the prediction by
// hand, the update's variance reduction, and the late-measurement update against the exact
// retrodiction it stands for when there is no process noise.
#include "ssltool/world/cv_covariance.hpp"

#include <catch2/catch.hpp>

#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

}  // namespace

// P0 = diag(1e-4, 1), dt = 0.1 s, q = 1:
//   pp = 1e-4 + 0.1²·1 + 1·0.1³/3 = 0.0104333…,  pv = 0.1·1 + 1·0.1²/2 = 0.105,  vv = 1 + 1·0.1 = 1.1
TEST_CASE("the covariance prediction matches the hand computation", "[world][cv]") {
  CvCovariance c = CvCovariance::initial(1e-4, 1.0);
  c.predict(0.1, 1.0);
  CHECK(c.pp == approx(1e-4 + 0.01 + 0.001 / 3, 1e-15));
  CHECK(c.pv == approx(0.105, 1e-15));
  CHECK(c.vv == approx(1.1, 1e-15));
}

// An in-order update: s = pp + r, k = (pp, pv)/s, and pp' = pp·r/(pp + r) (the harmonic combination).
TEST_CASE("an in-order update combines prediction and measurement", "[world][cv]") {
  CvCovariance c{4e-4, 1e-3, 0.5};
  const CvGain g = c.gain(0.0, 1e-4, 1.0);
  CHECK(g.s == approx(5e-4, 1e-18));
  CHECK(g.k_pos == approx(0.8, 1e-12));
  CHECK(g.k_vel == approx(2.0, 1e-12));
  c.apply(g);
  CHECK(c.pp == approx(4e-4 * 1e-4 / 5e-4, 1e-15));
  CHECK(c.pv == approx(1e-3 - 5e-4 * 0.8 * 2.0, 1e-15));
  CHECK(c.vv == approx(0.5 - 5e-4 * 4.0, 1e-15));
}

// Without process noise, a measurement taken τ before the state's time must update the state as
// retrodicting it to t + τ, updating there and predicting back would: both are exact Kalman updates
// of the same linear system.
TEST_CASE("a late measurement updates the present state like an exact retrodiction", "[world][cv]") {
  const double tau = -0.02, r = 4e-6;
  const CvCovariance p{3e-5, 2e-4, 0.04};
  const double x = 1.0, v = 2.0, z = 0.962;  // the state extrapolates back to 0.96; the measurement says 0.962
  // Late update through H = [1, τ] (q = 0).
  CvCovariance late = p;
  const CvGain g = late.gain(tau, r, 0.0);
  const double innovation = z - (x + v * tau);
  const double x_late = x + g.k_pos * innovation, v_late = v + g.k_vel * innovation;
  late.apply(g);
  // Retrodiction: F(τ) = [1, τ; 0, 1] applied to the state and covariance, a plain update, then F(−τ).
  CvCovariance back{p.pp + 2 * tau * p.pv + tau * tau * p.vv, p.pv + tau * p.vv, p.vv};
  double xb = x + v * tau, vb = v;
  const CvGain gb = back.gain(0.0, r, 0.0);
  xb += gb.k_pos * (z - xb);
  vb += gb.k_vel * (z - (x + v * tau));
  back.apply(gb);
  back.predict(-tau, 0.0);
  xb += vb * -tau;
  CHECK(x_late == approx(xb, 1e-12));
  CHECK(v_late == approx(vb, 1e-12));
  CHECK(late.pp == approx(back.pp, 1e-15));
  CHECK(late.pv == approx(back.pv, 1e-15));
  CHECK(late.vv == approx(back.vv, 1e-15));
}


// applyInnovation: a residual above kCvPosResolution is the Kalman update p += k_pos·e,
// v += k_vel·e; one within it is the measurement met, p += e; a velocity within kCvVelResolution is
// rest, 0 (cv_covariance.hpp, the top).
TEST_CASE("applyInnovation updates by the gain, meets a residual within the resolution, rests a tiny velocity",
          "[world][cv]") {
  const CvGain g{0.25, 2.0, 1e-5, 0.0};
  double p = 1.0, v = 0.5;
  applyInnovation(g, 0.01, p, v);
  CHECK(p == approx(1.0025, 1e-15));
  CHECK(v == approx(0.52, 1e-15));
  p = 3e-13;
  v = 1e-6;
  applyInnovation(g, -3e-13, p, v);  // z = 0 met exactly
  CHECK(p == 0.0);
  CHECK(v == approx(1e-6 - 6e-13, 1e-24));
  p = 0.0;
  v = 0.0;
  applyInnovation(g, 2 * kCvPosResolution, p, v);  // just above: the gain again
  CHECK(p == approx(0.25 * 2 * kCvPosResolution, 1e-27));
  CHECK(v == approx(2.0 * 2 * kCvPosResolution, 1e-27));
  v = 1.5e-12;
  applyInnovation(g, -3e-13, p, v);  // 1.5e-12 − 6e-13 = 9e-13 m/s ≤ kCvVelResolution: at rest
  CHECK(v == 0.0);
}

}  // namespace ssl
