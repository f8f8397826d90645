// Tests of the ball's Kalman filter (lib/world/ball_filter.hpp): an outlier held back and forgotten,
// a kick confirmed by two detections, the slide-then-roll prediction against the model, and the
// gate's growth. Noise-free detections, so expected values come from the model itself.
#include "ssltool/world/ball_filter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "ssltool/model/ball_model.hpp"
#include "ssltool/params/params.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

const Params& defaults() {
  static const Params p = Params::defaults();
  return p;
}

constexpr double kFrame = 1.0 / 75.0;  // [s]

}  // namespace

TEST_CASE("a single detection off the prediction is held back and then forgotten", "[world][ball]") {
  const TrackerParams& tp = defaults().tracker;
  const BallParams& model = defaults().ball;
  BallFilter f(tp, 0.0, Vec2(1.0, 1.0));
  for (int k = 1; k <= 10; ++k) CHECK(f.update(tp, model, k * kFrame, Vec2(1.0, 1.0)) == BallFilter::Outcome::kUpdated);
  const BallState before = f.stateAt(model, 11 * kFrame);
  // 5 cm off: NIS ≈ 0.05²/(2 × 0.003²) ≈ 140 > ball_kick_nis = 25.
  CHECK(f.update(tp, model, 11 * kFrame, Vec2(1.05, 1.0)) == BallFilter::Outcome::kKickSuspected);
  CHECK(f.kickPending());
  CHECK(f.stateAt(model, 11 * kFrame).pos == before.pos);  // untouched
  CHECK(f.update(tp, model, 12 * kFrame, Vec2(1.0, 1.0)) == BallFilter::Outcome::kUpdated);
  CHECK_FALSE(f.kickPending());
  CHECK((f.stateAt(model, 12 * kFrame).pos - Vec2(1.0, 1.0)).norm() <= 1e-4);
}

TEST_CASE("a kick is confirmed by two detections and the filter slides then rolls per the model", "[world][ball]") {
  const TrackerParams& tp = defaults().tracker;
  const BallParams& model = defaults().ball;
  const Vec2 p0(0.0, 0.0), v0(3.0, 0.0);
  const double t_kick = 30.5 * kFrame;  // between two frames, after 0.4 s at rest
  auto truthAt = [&](double t) { return t <= t_kick ? p0 : predictBallPosition(model, p0, v0, t - t_kick); };
  BallFilter f(tp, 0.0, p0);
  int k = 1;
  for (; k <= 30; ++k) f.update(tp, model, k * kFrame, p0);
  CHECK_FALSE(f.sliding());  // a new track rolls (or rests)
  // The first detection after the kick is 2 cm on (3 m/s × 6.7 ms): off the prediction, held back;
  // the second confirms the kick.
  CHECK(f.update(tp, model, k * kFrame, truthAt(k * kFrame)) == BallFilter::Outcome::kKickSuspected);
  ++k;
  CHECK(f.update(tp, model, k * kFrame, truthAt(k * kFrame)) == BallFilter::Outcome::kKickReset);
  CHECK(f.sliding());
  for (++k; k * kFrame < t_kick + 0.3; ++k) {
    CHECK(f.update(tp, model, k * kFrame, truthAt(k * kFrame)) == BallFilter::Outcome::kUpdated);
  }
  double t = (k - 1) * kFrame;
  CHECK(f.sliding());  // 3 m/s slides for (1 − 0.64)·3 m/s / 3 m/s² = 0.36 s
  // Exact detections and the model the filter predicts with: only the restart's transient is left.
  CHECK((f.stateAt(model, t).vel - predictBallVelocity(model, v0, t - t_kick)).norm() <= 1e-3);
  // Rolling once the speed has fallen to k_switch × 3 = 1.92 m/s.
  for (; k * kFrame < t_kick + 1.0; ++k) f.update(tp, model, k * kFrame, truthAt(k * kFrame));
  t = (k - 1) * kFrame;
  CHECK_FALSE(f.sliding());
  const Vec2 v_true = predictBallVelocity(model, v0, t - t_kick);
  CHECK((f.stateAt(model, t).vel - v_true).norm() <= 1e-5);
  // Predicted 1 s ahead while rolling: the model's position.
  CHECK((f.stateAt(model, t + 1.0).pos - truthAt(t + 1.0)).norm() <= 1e-5);
  // Far ahead it rests at the model's stop point; a speed error δv would move it by v·δv/|acc_roll|
  // = 1.75 m/s / 0.26 m/s² × δv ≈ 7 s × δv.
  CHECK((f.stateAt(model, t + 20.0).pos - ballStopPoint(model, p0, v0)).norm() <= 1e-4);
  CHECK(f.stateAt(model, t + 20.0).vel.norm() == 0.0);
}

TEST_CASE("the ball gate grows with the time unseen up to its maximum", "[world][ball]") {
  const TrackerParams& tp = defaults().tracker;  // gate 0.1 m + 8 m/s × dt, at most 0.5 m
  const BallFilter f(tp, 1.0, Vec2::Zero());
  CHECK(f.gateRadius(tp, 1.0) == approx(0.1, 1e-12));
  CHECK(f.gateRadius(tp, 1.02) == approx(0.1 + 8 * 0.02, 1e-12));
  CHECK(f.gateRadius(tp, 2.0) == approx(0.5, 1e-12));
}


// grSim's resting ball: every camera reports x = 0 exactly, frame after frame. Each update draws the
// estimate towards it by the factor 1 − k_pos, a geometric sequence that read 8.75e-283 after 15 s;
// a residual within kCvPosResolution is the measurement met (cv_covariance.hpp), so it reads 0.
TEST_CASE("a ball resting at an exactly repeated detection reads that detection and zero velocity", "[world][ball]") {
  const TrackerParams& tp = defaults().tracker;
  const BallParams& model = defaults().ball;
  const Vec2 rest(0.0, 0.8307165527343751);  // the grSim recording's resting ball [m]
  BallFilter f(tp, 0.0, Vec2(1e-3, 0.83));   // 1 mm off in x: the residual to decay
  for (int k = 1; k <= 15 * 75; ++k) f.update(tp, model, k * kFrame, rest);
  const BallState s = f.stateAt(model, 15.0);
  CHECK(s.pos.x() == 0.0);  // not 1e-283
  CHECK(s.pos.y() == rest.y());
  CHECK(s.vel.x() == 0.0);
  CHECK(s.vel.y() == 0.0);
  CHECK_FALSE(std::signbit(s.vel.x()));  // a ball at rest moves at (0, 0), not (−0, −0)
  CHECK_FALSE(std::signbit(s.vel.y()));
}

}  // namespace ssl
