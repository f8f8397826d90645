// Tests of the camera model (lib/sim/camera_model.hpp): noise statistics, frame timing, fault
// rates, the views and their overlaps, reordering, determinism and validation. Statistical checks
// allow 4 standard deviations of their estimator (stated at each), with fixed seeds.
#include "ssltool/sim/camera_model.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

const FieldGeometry& fieldA() {
  static const FieldGeometry f = Params::defaults().field;
  return f;
}

// A static scene: the ball at `ball`, blue robot 3 at `robot` facing 1 rad.
WorldState staticTruth(const Vec2& ball, const Vec2& robot) {
  WorldState w;
  w.ball = BallState{ball, Vec2::Zero()};
  RobotState r;
  r.team = TeamColor::kBlue;
  r.id = 3;
  r.pos = robot;
  r.orientation = 1.0;
  w.robots.push_back(r);
  return w;
}

CameraModelConfig oneCamera(std::uint64_t seed) {
  CameraModelConfig c;
  c.cameras = cameraGrid(fieldA(), 1, 1, 0.0, 75.0);
  c.seed = seed;
  return c;
}

struct Moments {
  double mean = 0, stddev = 0;
  long n = 0;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  m.n = static_cast<long>(x.size());
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(m.n);
  for (double v : x) m.stddev += (v - m.mean) * (v - m.mean);
  m.stddev = std::sqrt(m.stddev / static_cast<double>(m.n - 1));
  return m;
}

}  // namespace

TEST_CASE("detections scatter around the truth with the configured noise", "[sim][camera]") {
  CameraModelConfig config = oneCamera(1);
  config.position_noise = 0.002;
  config.orientation_noise = 0.02;
  config.false_balls = 0;
  const WorldState truth = staticTruth(Vec2(1.0, -0.5), Vec2(-2.0, 1.5));
  const std::vector<ReceivedFrame> frames = recordFrames(
      config, [&](double) { return truth; }, 40.0);
  std::vector<double> bx, by, rx, theta;
  for (const ReceivedFrame& f : frames) {
    for (const BallDetection& b : f.frame.balls) {
      bx.push_back(b.pos.x() - 1.0);
      by.push_back(b.pos.y() + 0.5);
    }
    for (const RobotDetection& r : f.frame.robots) {
      rx.push_back(r.pos.x() + 2.0);
      REQUIRE(r.orientation);
      theta.push_back(angleDifference(*r.orientation, 1.0));
    }
  }
  for (const auto& [samples, sigma] :
       {std::pair{bx, 0.002}, std::pair{by, 0.002}, std::pair{rx, 0.002}, std::pair{theta, 0.02}}) {
    const Moments m = moments(samples);
    CAPTURE(m.n, m.mean, m.stddev, sigma);
    REQUIRE(m.n > 2800);  // 3000 frames less 2 % dropouts and 1 % lost packets
    // Mean: standard error σ/√n; standard deviation: standard error σ/√(2n).
    CHECK(m.mean == approx(0.0, 4 * sigma / std::sqrt(m.n)));
    CHECK(m.stddev == approx(sigma, 4 * sigma / std::sqrt(2.0 * static_cast<double>(m.n))));
  }
}

TEST_CASE("frames come at each camera's rate with latencies in their bounds", "[sim][camera]") {
  CameraModelConfig config;
  CameraView a;
  a.id = 0;
  a.min = Vec2(-6, -4.5);
  a.max = Vec2(0.2, 4.5);
  a.frame_rate = 60.0;
  a.first_capture = 0.003;
  CameraView b = a;
  b.id = 5;
  b.min = Vec2(-0.2, -4.5);
  b.max = Vec2(6, 4.5);
  b.frame_rate = 75.0;
  b.first_capture = 0.0;
  config.cameras = {a, b};
  config.packet_loss = 0;
  config.reorder = 0;
  const std::vector<ReceivedFrame> frames = recordFrames(
      config, [](double) { return WorldState{}; }, 2.0);
  std::map<int, std::vector<const CameraFrame*>> by_camera;
  for (const ReceivedFrame& f : frames) {
    by_camera[f.frame.camera_id].push_back(&f.frame);
    CHECK(f.frame.t_sent - f.frame.t_capture >= config.processing_latency);
    CHECK(f.frame.t_sent - f.frame.t_capture < config.processing_latency + config.latency_jitter);
    CHECK(f.t_receive - f.frame.t_sent >= config.network_latency);
    CHECK(f.t_receive - f.frame.t_sent < config.network_latency + config.latency_jitter);
  }
  // [0, 2] s: 0.003 + k/60 ≤ 2 for k = 0..119; k/75 ≤ 2 for k = 0..150.
  REQUIRE(by_camera[0].size() == 120);
  REQUIRE(by_camera[5].size() == 151);
  for (std::size_t k = 0; k < 120; ++k) {
    CHECK(by_camera[0][k]->frame_number == k);
    CHECK(by_camera[0][k]->t_capture == approx(0.003 + static_cast<double>(k) / 60.0, 1e-12));
  }
  for (std::size_t k = 0; k < 151; ++k)
    CHECK(by_camera[5][k]->t_capture == approx(static_cast<double>(k) / 75.0, 1e-12));
  // Arrival order: receive times never decrease.
  for (std::size_t i = 1; i < frames.size(); ++i) CHECK(frames[i].t_receive >= frames[i - 1].t_receive);
}

TEST_CASE("dropouts and lost packets and false balls come at their configured rates", "[sim][camera]") {
  CameraModelConfig config = oneCamera(2);
  config.ball_dropout = 0.2;
  config.robot_dropout = 0.1;
  config.packet_loss = 0.1;
  config.false_balls = 0.5;
  const WorldState truth = staticTruth(Vec2(0, 0), Vec2(1, 1));
  const std::vector<ReceivedFrame> frames = recordFrames(
      config, [&](double) { return truth; }, 60.0);
  const double captured = 60.0 * 75.0 + 1;  // frames k/75 for k = 0..4500
  const double received = static_cast<double>(frames.size());
  double real_balls = 0, false_balls = 0, robots = 0;
  for (const ReceivedFrame& f : frames) {
    robots += static_cast<double>(f.frame.robots.size());
    for (const BallDetection& b : f.frame.balls) {
      ((b.pos - Vec2(0, 0)).norm() < 0.02 ? real_balls : false_balls) += 1;  // 10 σ of the noise
      CHECK(config.cameras[0].sees(b.pos));
    }
  }
  auto binomialSigma = [](double p, double n) { return std::sqrt(p * (1 - p) / n); };
  CHECK(1 - received / captured == approx(0.1, 4 * binomialSigma(0.1, captured)));
  CHECK(1 - real_balls / received == approx(0.2, 4 * binomialSigma(0.2, received)));
  CHECK(1 - robots / received == approx(0.1, 4 * binomialSigma(0.1, received)));
  // Poisson mean 0.5 a frame: standard error √(0.5/n). (A false ball within 2 cm of the real one
  // is counted as real; that happens with probability 0.5 × π·0.02²/(13.2 × 9.6) per frame.)
  CHECK(false_balls / received == approx(0.5, 4 * std::sqrt(0.5 / received)));
}

TEST_CASE("a camera grid tiles the field with overlapping views", "[sim][camera]") {
  const std::vector<CameraView> views = cameraGrid(fieldA(), 2, 2, 0.4, 75.0);
  REQUIRE(views.size() == 4);
  auto seenBy = [&](const Vec2& p) {
    int n = 0;
    for (const CameraView& v : views) n += v.sees(p);
    return n;
  };
  CHECK(seenBy(Vec2(0.1, 0.1)) == 4);  // the centre: in all four overlaps
  CHECK(seenBy(Vec2(0.1, 2.0)) == 2);  // on the line x = 0, away from y = 0
  CHECK(seenBy(Vec2(3.0, 2.0)) == 1);
  CHECK(seenBy(Vec2(6.6, 4.8)) == 1);  // Division A's corner with its boundary (0.6 m, 0.3 m)
  CHECK(seenBy(Vec2(-6.6, -4.8)) == 1);
  CHECK(seenBy(Vec2(6.7, 0.0)) == 0);  // beyond the boundary
  CHECK(views[0].first_capture == 0.0);
  CHECK(views[3].first_capture == approx(3.0 / (4 * 75.0), 1e-15));  // spread over one period

  SECTION("an object in an overlap is reported by both cameras and one outside every view by none") {
    CameraModelConfig config;
    config.cameras = views;
    config.ball_dropout = 0;
    config.robot_dropout = 0;
    config.packet_loss = 0;
    config.false_balls = 0;
    const WorldState truth = staticTruth(Vec2(0.1, 2.0), Vec2(7.0, 0.0));
    std::map<int, int> balls_by_camera;
    int robots = 0;
    for (const ReceivedFrame& f : recordFrames(
             config, [&](double) { return truth; }, 1.0)) {
      balls_by_camera[f.frame.camera_id] += static_cast<int>(f.frame.balls.size());
      robots += static_cast<int>(f.frame.robots.size());
    }
    CHECK(balls_by_camera[2] == 75);  // cameras 2 and 3 are the row y > 0
    CHECK(balls_by_camera[3] == 75);
    CHECK(balls_by_camera[0] == 0);
    CHECK(robots == 0);
  }
}

TEST_CASE("reordered packets arrive after later frames of their camera", "[sim][camera]") {
  auto overtaken = [](double reorder) {
    CameraModelConfig config = oneCamera(3);
    config.reorder = reorder;
    int n = 0;
    double last = -1;
    for (const ReceivedFrame& f : recordFrames(
             config, [](double) { return WorldState{}; }, 10.0)) {
      n += f.frame.t_capture < last;
      last = std::max(last, f.frame.t_capture);
    }
    return n;
  };
  // Jitter (≤ 4 ms) is below the 13.3 ms period: without reordering the order holds.
  CHECK(overtaken(0.0) == 0);
  // 10 % of 750 frames delayed 1–2 periods; each arrives after at least one later frame.
  const int n = overtaken(0.1);
  CHECK(n > 50);
  CHECK(n < 100);
}

TEST_CASE("the same seed gives the same frames and another seed others", "[sim][camera]") {
  const WorldState truth = staticTruth(Vec2(0.5, 0.5), Vec2(-0.5, 0.5));
  auto run = [&](std::uint64_t seed) {
    CameraModelConfig config;
    config.cameras = cameraGrid(fieldA(), 2, 2, 0.4, 75.0);
    config.seed = seed;
    config.false_balls = 0.3;
    return recordFrames(
        config, [&](double) { return truth; }, 2.0);
  };
  const std::vector<ReceivedFrame> a = run(4), b = run(4), c = run(5);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].t_receive == b[i].t_receive);
    REQUIRE(a[i].frame.camera_id == b[i].frame.camera_id);
    REQUIRE(a[i].frame.balls.size() == b[i].frame.balls.size());
    for (std::size_t k = 0; k < a[i].frame.balls.size(); ++k)
      REQUIRE(a[i].frame.balls[k].pos == b[i].frame.balls[k].pos);
    REQUIRE(a[i].frame.robots.size() == b[i].frame.robots.size());
    for (std::size_t k = 0; k < a[i].frame.robots.size(); ++k) {
      REQUIRE(a[i].frame.robots[k].pos == b[i].frame.robots[k].pos);
      REQUIRE(a[i].frame.robots[k].orientation == b[i].frame.robots[k].orientation);
    }
  }
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = a[i].t_receive != c[i].t_receive;
  CHECK(differs);
}

TEST_CASE("invalid camera configs are refused naming the field", "[sim][camera]") {
  CameraModelConfig config = oneCamera(1);
  CHECK_NOTHROW(validateCameraModel(config));
  CameraModelConfig empty = config;
  empty.cameras.clear();
  CHECK_THROWS_WITH(CameraModel(empty), "camera model: cameras: expected at least one camera, got none");
  CameraModelConfig twice = config;
  twice.cameras.push_back(config.cameras[0]);
  CHECK_THROWS_WITH(validateCameraModel(twice),
                    "camera model: cameras[1].id: expected unique (cameras[0] has it), got 0");
  CameraModelConfig slow = config;
  slow.cameras[0].frame_rate = 0;
  CHECK_THROWS_WITH(validateCameraModel(slow),
                    "camera model: cameras[0].frame_rate: expected a positive number, got 0");
  CameraModelConfig flat = config;
  flat.cameras[0].max.y() = flat.cameras[0].min.y();
  CHECK_THROWS_WITH(validateCameraModel(flat),
                    Catch::StartsWith("camera model: cameras[0].max: expected finite corners"));
  CameraModelConfig unlikely = config;
  unlikely.ball_dropout = 1.5;
  CHECK_THROWS_WITH(validateCameraModel(unlikely),
                    "camera model: ball_dropout: expected a probability in [0, 1], got 1.5");
  CameraModelConfig noisy = config;
  noisy.position_noise = -0.001;
  CHECK_THROWS_AS(validateCameraModel(noisy), InputError);
}

}  // namespace ssl
