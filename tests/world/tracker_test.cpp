// Tests of the tracker (lib/world/tracker.hpp) on scenes with known truth: scripted scenes
// (synth/scripted_scene.hpp) seen through the camera model (sim/camera_model.hpp), and hand-made
// frames for the exact cases. Units: m, s, rad. Tolerances are stated with their origin: the
// camera noise is 2 mm per coordinate unless a test says otherwise.
#include "ssltool/world/tracker.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "support/rms_error.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/sim/camera_model.hpp"
#include "ssltool/synth/scripted_scene.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

const Params& defaults() {
  static const Params p = Params::defaults();
  return p;
}

// Two cameras side by side over Division A (x < 0 and x > 0), overlapping 0.4 m around x = 0.
CameraModelConfig twoCameras(std::uint64_t seed) {
  CameraModelConfig c;
  c.cameras = cameraGrid(defaults().field, 2, 1, 0.4, 75.0);
  c.seed = seed;
  return c;
}

// A robot script moving at constant velocity from `start`, orientation theta0 + spin·t.
RobotScript straightRobot(TeamColor team, int id, Vec2 start, Vec2 vel, double theta0, double spin) {
  RobotScript r;
  r.team = team;
  r.id = id;
  r.center = start;
  r.drift = vel;
  r.theta0 = theta0;
  r.spin = spin;
  return r;
}

// One estimate after an accepted frame, at the newest capture time, with the truth then.
struct Sample {
  double t;
  WorldState est;
  WorldState truth;
  std::vector<RobotTrackInfo> robot_tracks;
  std::vector<BallTrackInfo> ball_tracks;
};

// Feeds the frames in arrival order; records a sample after every accepted frame that is the newest.
std::vector<Sample> track(Tracker& tracker, const ScriptedScene& scene, const std::vector<ReceivedFrame>& frames) {
  std::vector<Sample> samples;
  for (const ReceivedFrame& rf : frames) {
    if (tracker.addFrame(rf.frame) != FrameVerdict::kAccepted) continue;
    const double t = *tracker.newestCaptureTime();
    if (rf.frame.t_capture != t) continue;
    samples.push_back({t, tracker.worldState(t), scene.at(t), tracker.robotTracks(), tracker.ballTracks()});
  }
  return samples;
}

std::vector<ReceivedFrame> record(const CameraModelConfig& config, const ScriptedScene& scene) {
  return recordFrames(
      config, [&](double t) { return scene.at(t); }, scene.duration());
}

const RobotState* findRobot(const WorldState& w, TeamColor team, int id) {
  for (const RobotState& r : w.robots) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

// A frame of camera `camera` at `t` holding the given detections.
CameraFrame frameAt(int camera, std::uint32_t number, double t, std::vector<BallDetection> balls,
                    std::vector<RobotDetection> robots) {
  CameraFrame f;
  f.camera_id = camera;
  f.frame_number = number;
  f.t_capture = t;
  f.t_sent = t + 0.004;
  f.balls = std::move(balls);
  f.robots = std::move(robots);
  return f;
}

RobotDetection robotDetection(int id, Vec2 pos, std::optional<double> theta) {
  RobotDetection d;
  d.team = TeamColor::kBlue;
  d.id = id;
  d.pos = pos;
  d.orientation = theta;
  return d;
}

}  // namespace

// Truth: one kick of 2.69 m/s at t = 0.2 s along (1, 0.4), rolling on from 1.72 m/s at 0.52 s
// (k_switch = 0.64, acc_slide = −3 m/s²) to rest at 6.8 s; two cameras, the path crosses x = 0.
TEST_CASE("a kicked ball's estimated velocity follows the two-phase model until it stops", "[world][tracker]") {
  SceneScript script;
  script.duration = 7.5;
  script.ball.start = Vec2(-4.0, -2.0);
  const Vec2 kick_vel = Vec2(2.5, 1.0);
  script.ball.kicks = {{0.2, kick_vel}};
  const ScriptedScene scene(script, defaults().ball);
  CameraModelConfig config = twoCameras(3);
  config.false_balls = 0;
  Tracker tracker(defaults().tracker, defaults().ball);
  const std::vector<Sample> samples = track(tracker, scene, record(config, scene));

  test::RmsError velocity_error;
  bool decelerated_sliding = false;
  for (const Sample& s : samples) {
    if (s.t < 0.3) continue;  // the first 0.1 s after the kick: the filter restarts on it
    REQUIRE(s.est.ball);
    velocity_error.add((s.est.ball->vel - s.truth.ball->vel).norm());
    // Mid-slide (0.4 s): the truth has lost 3 m/s² × 0.2 s = 0.6 m/s; the estimate must follow.
    if (std::abs(s.t - 0.4) < 0.01) decelerated_sliding = s.est.ball->vel.norm() < kick_vel.norm() - 0.5;
  }
  const double rmse = velocity_error.rms(), worst = velocity_error.worst;
  INFO("velocity RMSE " << rmse << " m/s, worst " << worst << " m/s over " << velocity_error.n << " samples");
  CHECK(rmse <= 0.05);  // the target is 0.1 m/s; 2 mm noise gives about 0.03 (tracker_bench)
  CHECK(worst <= 0.15);
  CHECK(decelerated_sliding);
  CHECK(tracker.stats().kicks == 1);
  // At rest at the end: the model's stop point, no residual speed.
  const Sample& last = samples.back();
  const Vec2 stop = ballStopPoint(defaults().ball, scene.ballAt(0.2).pos, kick_vel);
  CHECK((last.est.ball->pos - stop).norm() <= 0.005);  // 2.5 σ of one detection
  CHECK(last.est.ball->vel.norm() <= 0.1);             // the filter's velocity noise at rest is about 0.03 m/s RMS
}

TEST_CASE("a robot crossing from one camera's view into another's keeps one track without a jump", "[world][tracker]") {
  SceneScript script;
  script.duration = 3.0;
  script.robots = {straightRobot(TeamColor::kYellow, 3, Vec2(-2.0, 0.5), Vec2(1.5, 0.0), 0.3, 0.0)};
  const ScriptedScene scene(script, defaults().ball);
  const CameraModelConfig config = twoCameras(5);
  Tracker tracker(defaults().tracker, defaults().ball);
  const std::vector<Sample> samples = track(tracker, scene, record(config, scene));

  std::set<std::uint64_t> track_ids;
  double worst = 0, worst_step = 0;
  std::optional<Vec2> prev_est, prev_truth;
  int in_overlap = 0;
  for (const Sample& s : samples) {
    REQUIRE(s.robot_tracks.size() == 1);  // no duplicate, ever
    track_ids.insert(s.robot_tracks[0].track_id);
    const RobotState* e = findRobot(s.est, TeamColor::kYellow, 3);
    if (e == nullptr) continue;  // before confirmation
    REQUIRE(s.est.robots.size() == 1);
    const Vec2 truth = s.truth.robots[0].pos;
    worst = std::max(worst, (e->pos - truth).norm());
    if (prev_est) worst_step = std::max(worst_step, ((e->pos - *prev_est) - (truth - *prev_truth)).norm());
    prev_est = e->pos;
    prev_truth = truth;
    in_overlap += std::abs(truth.x()) < 0.2;
  }
  CHECK(track_ids.size() == 1);
  CHECK(tracker.stats().robot_tracks_started == 1);
  CHECK(in_overlap > 20);     // 0.27 s in the overlap at 2 × 75 Hz: the crossing was tested
  CHECK(worst <= 0.01);       // 5 σ of one coordinate's noise
  CHECK(worst_step <= 0.01);  // a step beyond the truth's; 5 σ of one coordinate's noise
}

TEST_CASE("duplicate detections of one object are merged", "[world][tracker]") {
  SECTION("two overlapping cameras seeing a ball and a robot give one track each") {
    SceneScript script;
    script.duration = 2.0;
    script.ball.start = Vec2(0.05, -1.0);  // in the overlap |x| < 0.2
    script.robots = {straightRobot(TeamColor::kBlue, 7, Vec2(-0.1, 1.0), Vec2::Zero(), 1.0, 0.0)};
    const ScriptedScene scene(script, defaults().ball);
    CameraModelConfig config = twoCameras(9);
    config.false_balls = 0;
    Tracker tracker(defaults().tracker, defaults().ball);
    const std::vector<Sample> samples = track(tracker, scene, record(config, scene));
    for (const Sample& s : samples) {
      REQUIRE(s.ball_tracks.size() == 1);
      REQUIRE(s.robot_tracks.size() == 1);
    }
    // Both cameras fed the tracks: 2 × 75 Hz × 2 s less dropouts (2 %) and lost packets (1 %).
    CHECK(samples.back().robot_tracks[0].updates > 280);
    CHECK(samples.back().ball_tracks[0].updates > 280);
    CHECK((samples.back().est.ball->pos - Vec2(0.05, -1.0)).norm() <= 0.002);
  }
  SECTION("two detections of one id or one ball in one frame: the nearer one is taken") {
    Tracker tracker(defaults().tracker, defaults().ball);
    const Vec2 p(1.0, 1.0);
    for (std::uint32_t k = 0; k < 10; ++k) {
      const double t = k / 75.0;
      // The second ball and robot 3 cm off: inside the gates, so duplicates, not new tracks.
      tracker.addFrame(frameAt(0, k, t, {{p, 0, 0.9}, {p + Vec2(0.03, 0), 0, 0.9}},
                               {robotDetection(2, p, 0.0), robotDetection(2, p + Vec2(0, 0.03), 0.0)}));
    }
    CHECK(tracker.ballTracks().size() == 1);
    CHECK(tracker.robotTracks().size() == 1);
    CHECK(tracker.stats().ball_duplicates == 10);  // one a frame, the first frame's next to the new candidate
    CHECK(tracker.stats().robot_duplicates == 10);
    const WorldState w = tracker.worldState();
    REQUIRE(w.ball);
    CHECK(w.ball->pos.x() == approx(1.0, 1e-9));  // the nearer detection is exactly p every frame
    REQUIRE(w.robots.size() == 1);
    CHECK(w.robots[0].pos.y() == approx(1.0, 1e-9));
  }
}

TEST_CASE("orientation through ±pi: no 2 pi spin and an angular velocity of the right sign", "[world][tracker]") {
  for (const double spin : {3.0, -3.0}) {
    CAPTURE(spin);
    SceneScript script;
    script.duration = 3.0;
    // θ = 2.5 + spin·t crosses ±π at t = 0.21 s (spin > 0) or 1.88 s (spin < 0), and again later.
    script.robots = {straightRobot(TeamColor::kBlue, 1, Vec2(2.0, 1.0), Vec2::Zero(), 2.5, spin)};
    const ScriptedScene scene(script, defaults().ball);
    Tracker tracker(defaults().tracker, defaults().ball);
    const std::vector<Sample> samples = track(tracker, scene, record(twoCameras(11), scene));
    std::optional<double> prev;
    double worst_step = 0, worst_error = 0, omega_sum_sq = 0;
    int n = 0;
    bool sign_right = true;
    for (const Sample& s : samples) {
      const RobotState* e = findRobot(s.est, TeamColor::kBlue, 1);
      if (e == nullptr) continue;
      if (prev) worst_step = std::max(worst_step, std::abs(angleDifference(e->orientation, *prev)));
      prev = e->orientation;
      CHECK(e->orientation > -kPi);
      CHECK(e->orientation <= kPi);
      if (s.t < 0.5) continue;  // the fresh track starts at zero angular velocity
      worst_error = std::max(worst_error, std::abs(angleDifference(e->orientation, s.truth.robots[0].orientation)));
      omega_sum_sq += (e->angular_velocity - spin) * (e->angular_velocity - spin);
      ++n;
      sign_right = sign_right && e->angular_velocity * spin > 0;
    }
    CHECK(worst_step <= 0.15);                  // one 13 ms frame turns 0.04 rad; a 2π spin would show here
    CHECK(worst_error <= 0.05);                 // 2.5 σ of the 0.02 rad orientation noise
    CHECK(sign_right);                          // at every sample from 0.5 s
    CHECK(std::sqrt(omega_sum_sq / n) <= 0.5);  // |ω| = 3 rad/s; tracker_bench gives 0.3–0.5 rad/s RMS
  }
  SECTION("detections alternating at pi - 0.01 and -pi + 0.01 average to pi") {
    Tracker tracker(defaults().tracker, defaults().ball);
    for (std::uint32_t k = 0; k < 60; ++k) {
      const double theta = k % 2 == 0 ? kPi - 0.01 : -kPi + 0.01;
      tracker.addFrame(frameAt(0, k, k / 75.0, {}, {robotDetection(4, Vec2(0, 0), theta)}));
    }
    const WorldState w = tracker.worldState();
    REQUIRE(w.robots.size() == 1);
    CHECK(std::abs(angleDifference(w.robots[0].orientation, kPi)) <= 0.01);  // within the ±0.01 rad swing
    CHECK(std::abs(w.robots[0].angular_velocity) <= 1.0);  // a spin through 2π per frame would be ~470 rad/s
  }
}

TEST_CASE("a robot switched off is dropped after the timeout and comes back with a fresh track", "[world][tracker]") {
  SceneScript script;
  script.duration = 3.0;
  RobotScript r = straightRobot(TeamColor::kYellow, 5, Vec2(-1.0, -1.0), Vec2(1.0, 0.5), 0.0, 1.0);
  r.absent = {{1.0, 2.0}};  // off for 1 s; it moves on meanwhile (a robot taken out and put back)
  script.robots = {r};
  const ScriptedScene scene(script, defaults().ball);
  Tracker tracker(defaults().tracker, defaults().ball);
  const std::vector<Sample> samples = track(tracker, scene, record(twoCameras(13), scene));
  const double timeout = defaults().tracker.robot_timeout;  // 0.5 s
  std::set<std::uint64_t> before, after;
  for (const Sample& s : samples) {
    const RobotState* e = findRobot(s.est, TeamColor::kYellow, 5);
    if (s.t < 1.0) {
      for (const RobotTrackInfo& i : s.robot_tracks) before.insert(i.track_id);
    } else if (s.t < 1.0 + timeout - 0.02) {
      CHECK(e != nullptr);  // unseen, but not for long: predicted on
    } else if (s.t > 1.0 + timeout + 0.02 && s.t < 2.0) {
      CHECK(e == nullptr);  // dropped
      CHECK(s.robot_tracks.empty());
    } else if (s.t > 2.05) {
      REQUIRE(e != nullptr);
      for (const RobotTrackInfo& i : s.robot_tracks) after.insert(i.track_id);
      // A fresh filter: right where the robot is, not where the old track's velocity would put it.
      CHECK((e->pos - s.truth.robots[0].pos).norm() <= 0.01);
    }
  }
  REQUIRE(before.size() == 1);
  REQUIRE(after.size() == 1);
  CHECK(*before.begin() != *after.begin());
  CHECK(tracker.stats().robot_tracks_dropped == 1);
  CHECK(tracker.stats().robot_tracks_started == 2);
}

TEST_CASE("out-of-order and repeated and stale frames are dropped while late frames of another camera are used",
          "[world][tracker]") {
  Tracker tracker(defaults().tracker, defaults().ball);
  const auto robotAt = [](double t) { return robotDetection(1, Vec2(1.0 * t, 0), 0.0); };
  for (std::uint32_t k = 0; k < 20; ++k) {
    const double t = k / 75.0;
    REQUIRE(tracker.addFrame(frameAt(0, k, t, {}, {robotAt(t)})) == FrameVerdict::kAccepted);
  }
  const double t_new = 19 / 75.0;
  const WorldState before = tracker.worldState(t_new);
  // Camera 0 again, captured before its last frame (a packet overtaken), or repeated.
  CHECK(tracker.addFrame(frameAt(0, 17, 17 / 75.0, {}, {robotDetection(1, Vec2(5, 5), 0.0)})) ==
        FrameVerdict::kOutOfOrder);
  CHECK(tracker.addFrame(frameAt(0, 19, t_new, {}, {robotDetection(1, Vec2(5, 5), 0.0)})) == FrameVerdict::kOutOfOrder);
  // Camera 1 with a frame from 0.1 s ago (beyond max_frame_lag = 0.05 s): stale.
  CHECK(tracker.addFrame(frameAt(1, 0, t_new - 0.1, {}, {robotDetection(1, Vec2(5, 5), 0.0)})) == FrameVerdict::kStale);
  const WorldState after = tracker.worldState(t_new);
  REQUIRE(after.robots.size() == 1);
  CHECK(after.robots[0].pos == before.robots[0].pos);  // untouched, exactly
  CHECK(after.robots[0].vel == before.robots[0].vel);
  CHECK(tracker.stats().frames_out_of_order == 2);
  CHECK(tracker.stats().frames_stale == 1);
  // Camera 1, 5 ms older than the newest frame: a late measurement, applied.
  CHECK(tracker.addFrame(frameAt(1, 1, t_new - 0.005, {}, {robotAt(t_new - 0.005)})) == FrameVerdict::kAccepted);
  CHECK(tracker.robotTracks()[0].updates == 21);
  CHECK(tracker.worldState(t_new).robots[0].pos.x() == approx(t_new, 1e-3));

  SECTION("a restart of the capture clock starts the tracker over") {
    const double t_back = t_new - 2.0;  // 2 s back, beyond clock_reset = 1 s
    CHECK(tracker.addFrame(frameAt(0, 0, t_back, {}, {robotDetection(1, Vec2(3, 3), 0.0)})) == FrameVerdict::kAccepted);
    CHECK(tracker.stats().clock_resets == 1);
    CHECK(*tracker.newestCaptureTime() == t_back);
    const std::vector<RobotTrackInfo> tracks = tracker.robotTracks();
    REQUIRE(tracks.size() == 1);
    CHECK(tracks[0].updates == 1);  // a fresh track at the new detection
    CHECK(tracks[0].first_seen == t_back);
  }
  SECTION("a stream with many reordered packets is tracked as well as an ordered one") {
    SceneScript script;
    script.duration = 3.0;
    script.robots = {straightRobot(TeamColor::kYellow, 2, Vec2(-2.0, 0.0), Vec2(1.2, 0.3), 0.0, 0.5)};
    const ScriptedScene scene(script, defaults().ball);
    CameraModelConfig config = twoCameras(17);
    config.reorder = 0.2;
    Tracker t(defaults().tracker, defaults().ball);
    const std::vector<Sample> samples = track(t, scene, record(config, scene));
    double sum_sq = 0;
    int n = 0;
    for (const Sample& s : samples) {
      if (const RobotState* e = findRobot(s.est, TeamColor::kYellow, 2)) {
        sum_sq += (e->pos - s.truth.robots[0].pos).squaredNorm();
        ++n;
      }
    }
    CHECK(t.stats().frames_out_of_order > 50);  // 20 % of 450 frames, most overtaken
    CHECK(std::sqrt(sum_sq / n) <= 0.0028);     // below the 2-D noise √2 × 2 mm
  }
}

TEST_CASE("false balls do not take over the primary ball", "[world][tracker]") {
  SceneScript script;
  script.duration = 4.0;
  script.ball.start = Vec2(-2.0, 1.0);
  script.ball.kicks = {{1.0, Vec2(1.5, -0.5)}};
  const ScriptedScene scene(script, defaults().ball);
  CameraModelConfig config = twoCameras(19);
  config.false_balls = 0.5;  // one misdetection every other frame, anywhere in the view
  std::vector<ReceivedFrame> frames = record(config, scene);
  // And a persistent one (an orange shoe) at (1, 2) in every frame of camera 1 from t = 0.5 s.
  for (ReceivedFrame& f : frames) {
    if (f.frame.camera_id == 1 && f.frame.t_capture >= 0.5) f.frame.balls.push_back({Vec2(1.0, 2.0), 0, 0.9});
  }
  Tracker tracker(defaults().tracker, defaults().ball);
  const std::vector<Sample> samples = track(tracker, scene, frames);
  std::size_t most_tracks = 0;
  double worst = 0;
  for (const Sample& s : samples) {
    most_tracks = std::max(most_tracks, s.ball_tracks.size());
    if (s.t < 0.1 || (s.t >= 1.0 && s.t < 1.1)) continue;  // confirmation; the kick's restart
    REQUIRE(s.est.ball);
    worst = std::max(worst, (s.est.ball->pos - s.truth.ball->pos).norm());
  }
  CHECK(most_tracks >= 2);  // the false balls were tracked as candidates...
  CHECK(tracker.stats().ball_tracks_started > 100);
  CHECK(worst <= 0.02);  // ...and never reported: 10 σ, ≪ any false ball's offset
}

TEST_CASE("a ball hidden and kicked meanwhile is found again where it reappears", "[world][tracker]") {
  SceneScript script;
  script.duration = 3.0;
  script.ball.start = Vec2(-1.0, 0.5);
  script.ball.kicks = {{1.2, Vec2(2.0, 0.0)}};
  script.ball.hidden = {{1.0, 1.6}};  // under a robot; it comes out 0.8 m further
  const ScriptedScene scene(script, defaults().ball);
  CameraModelConfig config = twoCameras(23);
  config.false_balls = 0;
  Tracker tracker(defaults().tracker, defaults().ball);
  const std::vector<Sample> samples = track(tracker, scene, record(config, scene));
  for (const Sample& s : samples) {
    if (s.t < 1.6 + 0.1) continue;  // a new candidate needs ball_confirm_updates detections
    REQUIRE(s.est.ball);
    CHECK((s.est.ball->pos - s.truth.ball->pos).norm() <= 0.02);
  }
}

TEST_CASE("the same frames give the same states and another seed other frames", "[world][tracker]") {
  const ScriptedScene scene(standardScene(defaults().field), defaults().ball);
  CameraModelConfig config;
  config.cameras = cameraGrid(defaults().field, 2, 2, 0.4, 75.0);
  config.seed = 7;
  auto run = [&](const CameraModelConfig& c) {
    SceneScript short_script = scene.script();
    short_script.duration = 2.0;
    short_script.ball.kicks.resize(1);  // the kick at 0.5 s
    const ScriptedScene s(short_script, defaults().ball);
    Tracker tracker(defaults().tracker, defaults().ball);
    return track(tracker, s, record(c, s));
  };
  const std::vector<Sample> a = run(config);
  const std::vector<Sample> b = run(config);
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() > 500);
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(a[i].t == b[i].t);
    REQUIRE(a[i].est.robots.size() == b[i].est.robots.size());
    for (std::size_t k = 0; k < a[i].est.robots.size(); ++k) {
      REQUIRE(a[i].est.robots[k].pos == b[i].est.robots[k].pos);
      REQUIRE(a[i].est.robots[k].orientation == b[i].est.robots[k].orientation);
      REQUIRE(a[i].est.robots[k].angular_velocity == b[i].est.robots[k].angular_velocity);
    }
    REQUIRE(a[i].est.ball.has_value() == b[i].est.ball.has_value());
    if (a[i].est.ball) REQUIRE(a[i].est.ball->vel == b[i].est.ball->vel);
  }
  config.seed = 8;
  const std::vector<Sample> c = run(config);
  bool differs = c.size() != a.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) {
    differs = a[i].est.ball.has_value() != c[i].est.ball.has_value() ||
              (a[i].est.ball && a[i].est.ball->pos != c[i].est.ball->pos);
  }
  CHECK(differs);
}

TEST_CASE("worldState predicts to a requested time (latency compensation)", "[world][tracker]") {
  SceneScript script;
  script.duration = 2.0;
  script.robots = {straightRobot(TeamColor::kBlue, 9, Vec2(-2.0, -1.0), Vec2(1.5, 0.5), 0.0, 2.0)};
  script.ball.start = Vec2(-3.0, 2.0);
  script.ball.kicks = {{0.1, Vec2(2.0, 0.0)}};
  const ScriptedScene scene(script, defaults().ball);
  Tracker tracker(defaults().tracker, defaults().ball);
  track(tracker, scene, record(twoCameras(29), scene));
  const double t = *tracker.newestCaptureTime();
  for (const double ahead : {0.05, 0.1}) {
    CAPTURE(ahead);
    const WorldState w = tracker.worldState(t + ahead);
    const WorldState truth = scene.at(t + ahead);
    CHECK(w.t == t + ahead);
    REQUIRE(w.robots.size() == 1);
    // Constant velocity: exact but for the noise of the estimate (position ~2 mm, velocity ~0.08 m/s).
    CHECK((w.robots[0].pos - truth.robots[0].pos).norm() <= 0.004 + 0.1 * ahead);
    CHECK(std::abs(angleDifference(w.robots[0].orientation, truth.robots[0].orientation)) <= 0.04 + 0.5 * ahead);
    REQUIRE(w.ball);
    CHECK((w.ball->pos - truth.ball->pos).norm() <= 0.01);  // rolling per the model
    CHECK((w.ball->vel - truth.ball->vel).norm() <= 0.05);
  }
}

TEST_CASE("the ball model can be replaced by the geometry packet's", "[world][tracker]") {
  BallParams sticky = defaults().ball;
  sticky.acc_roll = -0.6;  // a slower carpet than the defaults' −0.26 m/s²
  SceneScript script;
  script.duration = 3.0;
  script.ball.start = Vec2(-3.0, 0.0);
  script.ball.kicks = {{0.1, Vec2(3.0, 0.0)}};
  const ScriptedScene scene(script, sticky);
  CameraModelConfig config = twoCameras(31);
  config.false_balls = 0;
  const std::vector<ReceivedFrame> frames = record(config, scene);
  // The ball rolls at 1.3 m/s at 1.5 s; 0.9 s on (within ball_timeout = 1 s), the two models differ
  // by (0.6 − 0.26)/2 × 0.9² = 0.14 m.
  auto predictionError = [&](Tracker& tracker) {
    for (const ReceivedFrame& f : frames) {
      if (f.frame.t_capture <= 1.5) tracker.addFrame(f.frame);
    }
    const double t0 = *tracker.newestCaptureTime();
    const WorldState w = tracker.worldState(t0 + 0.9);
    REQUIRE(w.ball);
    return (w.ball->pos - scene.ballAt(t0 + 0.9).pos).norm();
  };
  Tracker default_model(defaults().tracker, defaults().ball);
  Tracker packet_model(defaults().tracker, defaults().ball);
  packet_model.setBallModel(sticky);
  CHECK(packet_model.ballModel().acc_roll == -0.6);
  const double e_default = predictionError(default_model);
  const double e_packet = predictionError(packet_model);
  CHECK(e_default >= 0.1);
  CHECK(e_packet <= 0.02);
  BallParams broken = sticky;
  broken.acc_roll = 0.1;
  CHECK_THROWS_WITH(packet_model.setBallModel(broken), "ball model: acc_roll: expected a negative number, got 0.1");
  CHECK(packet_model.ballModel().acc_roll == -0.6);
}

TEST_CASE("invalid frames are refused naming the field and leave the tracker unchanged", "[world][tracker]") {
  Tracker tracker(defaults().tracker, defaults().ball);
  tracker.addFrame(frameAt(0, 0, 0.0, {}, {robotDetection(1, Vec2(0, 0), 0.0)}));
  CHECK_THROWS_WITH(tracker.addFrame(frameAt(0, 1, 0.01, {}, {robotDetection(16, Vec2(0, 0), 0.0)})),
                    "camera frame (camera 0, frame 1): robots[0].id: expected 0..15, got 16");
  CHECK_THROWS_WITH(tracker.addFrame(frameAt(40, 1, 0.01, {}, {})),
                    "camera frame (camera 40, frame 1): camera_id: expected 0..31, got 40");
  CHECK_THROWS_WITH(tracker.addFrame(frameAt(0, 1, 0.01, {{Vec2(0, 0), 0, 1.5}}, {})),
                    "camera frame (camera 0, frame 1): balls[0].confidence: expected a number in [0, 1], got 1.5");
  CHECK_THROWS_WITH(tracker.addFrame(frameAt(0, 1, 0.01, {{Vec2(std::nan(""), 0), 0, 1}}, {})),
                    Catch::StartsWith("camera frame (camera 0, frame 1): balls[0].pos: expected finite"));
  CHECK_THROWS_AS(tracker.addFrame(frameAt(0, 1, std::nan(""), {}, {})), InputError);
  CHECK(tracker.stats().frames_accepted == 1);
  // The refused frames did not advance camera 0's clock: its next frame is taken.
  CHECK(tracker.addFrame(frameAt(0, 1, 0.01, {}, {robotDetection(1, Vec2(0, 0), 0.0)})) == FrameVerdict::kAccepted);
}

}  // namespace ssl
