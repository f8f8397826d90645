// Tests of the log → world-state pipeline (pipeline/log_world.hpp) on the sample log (synth/sample_log.hpp),
// whose truth is known: the scripted scene at the states' times. Tolerances come from the camera
// model's 2 mm noise per coordinate and the tracker's benchmark (tests/bench/tracker_bench.cpp).
#include "ssltool/pipeline/log_world.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "support/grsim_log.hpp"
#include "support/rms_error.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/synth/sample_log.hpp"
#include "ssltool/world/tracker.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

const Params& defaults() {
  static const Params p = Params::defaults();
  return p;
}

// The 15 s sample log, plain, made once per test process; its folder goes when the process exits.
const std::string& sampleLog() {
  static const test::TempDir dir("log_world");
  static const std::string path = [] {
    const std::string p = dir.string() + "/sample.log";
    writeSampleLog(p, defaults().field, defaults().ball, SampleLogOptions{});
    return p;
  }();
  return path;
}

std::vector<WorldState> statesOf(const std::string& path, const LogWorldOptions& options, LogWorldStats* stats = nullptr) {
  std::vector<WorldState> states;
  const LogWorldStats s = forEachWorldState(path, defaults().tracker, defaults().ball, options, [&](const WorldState& w) { states.push_back(w); });
  if (stats != nullptr) *stats = s;
  return states;
}

const std::vector<WorldState>& allStates() {
  static const std::vector<WorldState> states = statesOf(sampleLog(), LogWorldOptions{});
  return states;
}

bool seenByAny(const std::vector<CameraView>& views, const Vec2& p) {
  for (const CameraView& v : views) {
    if (v.sees(p)) return true;
  }
  return false;
}

using Rmse = test::RmsError;

TEST_CASE("forEachWorldState tracks the sample log close to the scene's truth at the states' times") {
  const ScriptedScene scene = sampleScene(defaults().field, defaults().ball);
  const CameraModelConfig cameras = sampleCameraConfig(defaults().field, 1);
  LogWorldStats stats;
  const std::vector<WorldState> states = statesOf(sampleLog(), LogWorldOptions{}, &stats);
  REQUIRE_FALSE(stats.damage);
  CHECK(stats.undecodable == 0);
  CHECK(stats.geometry_packets == 6);  // t = 0, 3, 6, 9, 12, 15
  CHECK(stats.referee_messages >= 150);
  CHECK(stats.states == states.size());
  // One state a frame that advances the capture time: about 4 × 75 Hz × 15 s, less lost packets.
  CHECK(states.size() > 4300);
  CHECK(states.size() <= stats.frames_accepted);
  for (std::size_t i = 1; i < states.size(); ++i) REQUIRE(states[i].t > states[i - 1].t);

  std::vector<double> kicks;
  for (const BallKick& k : scene.script().ball.kicks) kicks.push_back(k.t);
  Rmse robot_pos, robot_vel, robot_theta, ball_pos, ball_vel;
  long ghosts = 0, missing = 0, expected = 0;
  for (const WorldState& est : states) {
    if (est.t < 1.0) continue;  // tracks settle
    const WorldState truth = scene.at(est.t);
    for (const RobotState& r : truth.robots) {
      if (!seenByAny(cameras.cameras, r.pos)) continue;
      ++expected;
      const RobotState* e = nullptr;
      for (const RobotState& c : est.robots) {
        if (c.team == r.team && c.id == r.id) e = &c;
      }
      if (e == nullptr) {
        ++missing;
        continue;
      }
      robot_pos.add((e->pos - r.pos).norm());
      robot_theta.add(angleDifference(e->orientation, r.orientation));
      // Velocities of the robots that leave (yellow 0) or are switched off (blue 0) restart.
      if (r.id != 0) robot_vel.add((e->vel - r.vel).norm());
    }
    for (const RobotState& e : est.robots) {
      bool in_truth = false;
      for (const RobotState& r : truth.robots) in_truth = in_truth || (r.team == e.team && r.id == e.id);
      // A robot just gone stays reported for the tracker's robot_timeout.
      if (!in_truth) {
        bool recently = false;
        for (const RobotState& r : scene.at(est.t - defaults().tracker.robot_timeout).robots) {
          recently = recently || (r.team == e.team && r.id == e.id);
        }
        if (!recently) ++ghosts;
      }
    }
    if (truth.ball && est.ball && seenByAny(cameras.cameras, truth.ball->pos)) {
      bool after_kick = false;
      for (double tk : kicks) after_kick = after_kick || (est.t >= tk && est.t < tk + 0.15);
      if (!after_kick) {
        ball_pos.add((est.ball->pos - truth.ball->pos).norm());
        ball_vel.add((est.ball->vel - truth.ball->vel).norm());
      }
    }
  }
  INFO("robot pos RMSE " << robot_pos.rms() << " worst " << robot_pos.worst << "; vel RMSE " << robot_vel.rms()
                         << "; theta RMSE " << robot_theta.rms() << "; ball pos RMSE " << ball_pos.rms()
                         << " worst " << ball_pos.worst << "; ball vel RMSE " << ball_vel.rms() << " worst "
                         << ball_vel.worst << "; missing " << missing << " of " << expected << ", ghosts " << ghosts);
  CHECK(robot_pos.n > 50000);
  CHECK(robot_pos.rms() < 0.003);  // below the 2.8 mm RMS of a 2-D detection
  CHECK(robot_pos.worst < 0.03);     // 1.2 cm measured (the dodging robots)
  CHECK(robot_vel.rms() < 0.15);
  CHECK(robot_theta.rms() < 0.03);
  CHECK(ball_pos.n > 3000);
  CHECK(ball_pos.rms() < 0.005);  // 1.8 mm measured
  CHECK(ball_pos.worst < 0.02);
  CHECK(ball_vel.rms() < 0.1);  // issue #8's target; 0.03 m/s measured
  CHECK(missing < expected / 100);
  CHECK(ghosts == 0);
}

TEST_CASE("forEachWorldState sets referee and goalie flags from the log's referee messages") {
  const std::vector<WorldState>& states = allStates();
  REQUIRE_FALSE(states.empty());
  int goalies_seen = 0;
  for (const WorldState& w : states) {
    REQUIRE(w.referee);  // the first referee message (t = 0) comes before every frame
    CHECK(w.referee->yellow_goalkeeper == kSampleYellowGoalkeeper);
    CHECK(w.referee->blue_goalkeeper == kSampleBlueGoalkeeper);
    for (const RobotState& r : w.robots) {
      const bool keeper = r.id == (r.team == TeamColor::kYellow ? kSampleYellowGoalkeeper : kSampleBlueGoalkeeper);
      REQUIRE(r.goalie == keeper);
      goalies_seen += r.goalie ? 1 : 0;
    }
  }
  CHECK(goalies_seen > 2 * 4000);
  // The schedule, seen at the states' times (receive ≈ capture + 5–8 ms).
  auto at = [&](double t) -> const WorldState& {
    for (const WorldState& w : states) {
      if (w.t >= t) return w;
    }
    return states.back();
  };
  CHECK(states.front().referee->command == "HALT");
  CHECK(states.front().referee->stage == "NORMAL_FIRST_HALF_PRE");
  CHECK(at(0.35).referee->command == "PREPARE_KICKOFF_YELLOW");
  CHECK(at(1.0).referee->command == "NORMAL_START");
  CHECK(at(1.0).referee->stage == "NORMAL_FIRST_HALF");
  CHECK(at(8.0).referee->command == "STOP");
  CHECK(at(10.0).referee->command == "FORCE_START");
  CHECK(states.back().referee->command == "HALT");
}

TEST_CASE("forEachWorldState honours every from and to without changing the states") {
  const std::vector<WorldState>& all = allStates();
  LogWorldOptions window;
  window.from_s = 2.0;
  window.to_s = 4.0;
  LogWorldStats stats;
  const std::vector<WorldState> part = statesOf(sampleLog(), window, &stats);
  REQUIRE(part.size() > 500);
  CHECK(part.size() < 650);  // 2 s of 4 × 75 Hz
  CHECK(stats.states == part.size());
  // Receive time ≈ capture time + 5–8 ms: the window's states lie within it, shifted by the latency.
  CHECK(part.front().t > 1.98);
  CHECK(part.front().t < 2.0);
  CHECK(part.back().t < 4.0);
  CHECK(part.back().t > 3.98);
  // The same states as in the full run (the tracker saw every frame from the start).
  std::size_t first = 0;
  while (first < all.size() && all[first].t < part.front().t) ++first;
  REQUIRE(first + part.size() <= all.size());
  for (std::size_t i = 0; i < part.size(); ++i) REQUIRE(toJson(part[i]) == toJson(all[first + i]));

  LogWorldOptions every = window;
  every.every = 7;
  const std::vector<WorldState> thinned = statesOf(sampleLog(), every);
  REQUIRE(thinned.size() == (part.size() + 6) / 7);
  for (std::size_t i = 0; i < thinned.size(); ++i) REQUIRE(toJson(thinned[i]) == toJson(part[7 * i]));

  LogWorldOptions bad;
  bad.every = 0;
  CHECK_THROWS_AS(statesOf(sampleLog(), bad), InputError);
  bad = {};
  bad.from_s = 3;
  bad.to_s = 2;
  CHECK_THROWS_AS(statesOf(sampleLog(), bad), InputError);
  bad = {};
  bad.from_s = -1;
  CHECK_THROWS_AS(statesOf(sampleLog(), bad), InputError);
}

TEST_CASE("forEachWorldState on a damaged log gives the states before the damage and says where") {
  const test::TempDir tmp("log_world_damage");
  const std::string& dir = tmp.string();
  const std::string cut = dir + "/cut.log";
  const auto size = std::filesystem::file_size(sampleLog());
  {
    std::ifstream in(sampleLog(), std::ios::binary);
    std::string bytes(size, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(size / 2));
  }
  LogWorldStats stats;
  const std::vector<WorldState> states = statesOf(cut, LogWorldOptions{}, &stats);
  REQUIRE(stats.damage);
  CHECK(stats.damage->offset > 0);
  CHECK(stats.damage->offset <= size / 2);
  CHECK(stats.damage->message.find("cut short") != std::string::npos);
  const std::vector<WorldState>& all = allStates();
  REQUIRE(states.size() > all.size() / 3);
  REQUIRE(states.size() < all.size());
  for (std::size_t i = 0; i < states.size(); ++i) REQUIRE(toJson(states[i]) == toJson(all[i]));

  // Not a log at all: an InputError, no state.
  const std::string text = dir + "/notes.txt";
  std::ofstream(text) << "not a log\n";
  int calls = 0;
  CHECK_THROWS_AS(forEachWorldState(text, defaults().tracker, defaults().ball, {}, [&](const WorldState&) { ++calls; }), InputError);
  CHECK_THROWS_AS(forEachRawFrame(text, {}, [&](const CameraFrame&, std::int64_t) { ++calls; }), InputError);
  CHECK(calls == 0);
}

TEST_CASE("forEachRawFrame gives the camera model's frames as recorded") {
  const ScriptedScene scene = sampleScene(defaults().field, defaults().ball);
  const std::vector<ReceivedFrame> recorded = recordFrames(
      sampleCameraConfig(defaults().field, 1), [&](double t) { return scene.at(t); }, scene.duration());
  std::vector<CameraFrame> frames;
  std::vector<std::int64_t> receive;
  const LogWorldStats stats = forEachRawFrame(sampleLog(), {}, [&](const CameraFrame& f, std::int64_t ns) {
    frames.push_back(f);
    receive.push_back(ns);
  });
  REQUIRE(frames.size() == recorded.size());
  CHECK(stats.states == frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const CameraFrame& a = frames[i];
    const CameraFrame& b = recorded[i].frame;
    REQUIRE(a.camera_id == b.camera_id);
    REQUIRE(a.frame_number == b.frame_number);
    REQUIRE(a.t_capture == b.t_capture);
    REQUIRE(receive[i] == kSampleLogStart_ns + std::llround(recorded[i].t_receive * 1e9));
    REQUIRE(a.robots.size() == b.robots.size());
    REQUIRE(a.balls.size() == b.balls.size());
    for (std::size_t k = 0; k < a.robots.size(); ++k) {
      REQUIRE(a.robots[k].id == b.robots[k].id);
      REQUIRE((a.robots[k].pos - b.robots[k].pos).norm() < 1e-3);  // mm in float on the wire
    }
  }
  LogWorldOptions every;
  every.every = 4;
  const LogWorldStats thinned = forEachRawFrame(sampleLog(), every, [](const CameraFrame&, std::int64_t) {});
  CHECK(thinned.states == (frames.size() + 3) / 4);
}

TEST_CASE("writeSampleLog is deterministic and refuses a bad duration") {
  const test::TempDir tmp("sample_log");
  const std::string& dir = tmp.string();
  SampleLogOptions options;
  options.duration = 2;
  writeSampleLog(dir + "/a.log.gz", defaults().field, defaults().ball, options);
  writeSampleLog(dir + "/b.log.gz", defaults().field, defaults().ball, options);
  options.seed = 2;
  writeSampleLog(dir + "/c.log.gz", defaults().field, defaults().ball, options);
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(dir + "/a.log.gz") == bytes(dir + "/b.log.gz"));
  CHECK(bytes(dir + "/a.log.gz") != bytes(dir + "/c.log.gz"));
  CHECK(LogReader(dir + "/a.log.gz").compressed());
  options.duration = 0;
  CHECK_THROWS_AS(writeSampleLog(dir + "/d.log", defaults().field, defaults().ball, options), InputError);
  options.duration = 4000;
  CHECK_THROWS_AS(writeSampleLog(dir + "/d.log", defaults().field, defaults().ball, options), InputError);
  CHECK_FALSE(std::filesystem::exists(dir + "/d.log"));
}

// grSim-like frames: `steps` capture times 1/60 s apart, from 100 s, each seen by four cameras
// stamped with that one time and sent one after another (the order of `cameras`); camera k sees
// yellow robot k only, cameras 0 and 2 both see the ball, rolling along x at 1 m/s.
std::vector<CameraFrame> sharedTimeFrames(int steps, std::vector<int> cameras = {0, 1, 2, 3}) {
  std::vector<CameraFrame> frames;
  for (int k = 0; k < steps; ++k) {
    const double t = 100.0 + k / 60.0;
    for (int cam : cameras) {
      CameraFrame f;
      f.camera_id = cam;
      f.frame_number = static_cast<std::uint32_t>(k);
      f.t_capture = t;
      f.t_sent = t;
      f.robots.push_back({TeamColor::kYellow, cam, Vec2(-2.0 + cam, 1.0), 0.1 * cam, 0.9});
      if (cam % 2 == 0) f.balls.push_back({Vec2(-1.0 + (t - 100.0), 0.0), 0.0, 0.9});
      frames.push_back(f);
    }
  }
  return frames;
}

// The frames as a log, received 1 ms after each other.
void writeFrames(const std::string& path, const std::vector<CameraFrame>& frames) {
  LogWriter writer(path);
  std::int64_t t_ns = 1'700'000'000'000'000'000;
  for (const CameraFrame& f : frames) {
    LogMessage m;
    m.timestamp_ns = t_ns;
    t_ns += 1'000'000;
    m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
    m.payload = encodeVisionPacket(f);
    writer.write(m);
  }
  writer.close();
}

// The tracker's state after each frame `is_last` picks, fed the frames as the log carries them.
std::vector<WorldState> trackerStates(const std::vector<CameraFrame>& frames, const std::function<bool(std::size_t)>& is_last) {
  Tracker tracker(defaults().tracker, defaults().ball);
  std::vector<WorldState> states;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    CameraFrame f = frames[i];
    f = decodeVisionPacket(encodeVisionPacket(f))->detection.value();  // as the wire rounds it (mm in float)
    tracker.addFrame(f);
    if (is_last(i)) states.push_back(tracker.worldState());
  }
  return states;
}

TEST_CASE("forEachWorldState makes one state per capture time of cameras that share one, after the last of them") {
  const test::TempDir tmp("log_world_shared");
  const std::vector<CameraFrame> frames = sharedTimeFrames(60);
  const std::string path = tmp.string() + "/shared.log";
  writeFrames(path, frames);
  LogWorldStats stats;
  const std::vector<WorldState> states = statesOf(path, LogWorldOptions{}, &stats);
  CHECK(stats.frames_accepted == 240);
  CHECK(stats.frames_dropped == 0);
  REQUIRE(states.size() == 60);  // not 240 states at 60 times
  // Each the tracker's state once all four cameras of its time are in: every robot is there.
  const std::vector<WorldState> expected = trackerStates(frames, [](std::size_t i) { return i % 4 == 3; });
  REQUIRE(expected.size() == states.size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    CAPTURE(k);
    REQUIRE(states[k].t == 100.0 + static_cast<double>(k) / 60.0);
    REQUIRE(toJson(states[k]) == toJson(expected[k]));
    if (k >= 1) REQUIRE(states[k].robots.size() == 4);  // confirmed after two updates
  }
  // A camera missing from some steps: the steps still make one state each, at their own time.
  std::vector<CameraFrame> lossy;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i % 37 != 5) lossy.push_back(frames[i]);
  }
  writeFrames(tmp.string() + "/lossy.log", lossy);
  const std::vector<WorldState> lossy_states = statesOf(tmp.string() + "/lossy.log", LogWorldOptions{});
  REQUIRE(lossy_states.size() == 60);
  for (std::size_t k = 0; k < lossy_states.size(); ++k) REQUIRE(lossy_states[k].t == states[k].t);
}

TEST_CASE("forEachWorldState on cameras with their own capture times makes a state after each frame, as before") {
  // ssl-vision: the sample log's four cameras each have their own t_capture. Its states are the
  // tracker's after each frame that advances the newest capture time, none delayed or merged.
  std::vector<CameraFrame> frames;
  forEachRawFrame(sampleLog(), {}, [&](const CameraFrame& f, std::int64_t) { frames.push_back(f); });
  Tracker tracker(defaults().tracker, defaults().ball);
  std::vector<WorldState> expected;
  for (const CameraFrame& f : frames) {
    if (tracker.addFrame(f) == FrameVerdict::kAccepted && f.t_capture == tracker.newestCaptureTime()) {
      expected.push_back(tracker.worldState());
    }
  }
  const std::vector<WorldState>& states = allStates();
  REQUIRE(states.size() == expected.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    WorldState e = expected[i];
    e.referee = states[i].referee;
    for (std::size_t r = 0; r < e.robots.size() && r < states[i].robots.size(); ++r) e.robots[r].goalie = states[i].robots[r].goalie;
    REQUIRE(toJson(states[i]) == toJson(e));
  }
}

TEST_CASE("forEachWorldState skips and counts frames whose capture time is not plausible") {
  const test::TempDir tmp("log_world_bad_time");
  const std::vector<CameraFrame> clean = sharedTimeFrames(30, {0});  // one camera: a state per frame
  std::vector<CameraFrame> bad;
  const double wild[] = {1e308, std::numeric_limits<double>::quiet_NaN(), -5.0, 100.25 + 2 * 86400.0,
                         std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < clean.size(); ++i) {
    bad.push_back(clean[i]);
    if (i % 6 == 2) {
      CameraFrame f = clean[i];
      f.camera_id = 1;  // another camera, so that the tracker would take it
      f.t_capture = wild[i / 6];
      bad.push_back(f);
    }
  }
  writeFrames(tmp.string() + "/clean.log", clean);
  writeFrames(tmp.string() + "/bad.log", bad);
  LogWorldStats stats;
  const std::vector<WorldState> states = statesOf(tmp.string() + "/bad.log", LogWorldOptions{}, &stats);
  CHECK(stats.frames_bad_time == 5);
  CHECK(stats.frames_dropped == 5);
  CHECK(stats.frames_accepted == 30);
  // The same states as without the wild frames: they never reached the tracker.
  const std::vector<WorldState> expected = statesOf(tmp.string() + "/clean.log", LogWorldOptions{});
  REQUIRE(states.size() == expected.size());
  for (std::size_t i = 0; i < states.size(); ++i) REQUIRE(toJson(states[i]) == toJson(expected[i]));
  for (std::size_t i = 1; i < states.size(); ++i) REQUIRE(states[i].t > states[i - 1].t);
}

// Whether a state holds a number that is neither 0 nor of a sane size (the 8.75e-283 the resting
// ball's x read before the filters met exact detections, cv_covariance.hpp).
bool hasTinyNumber(const nlohmann::json& j) {
  if (j.is_number_float()) return j.get<double>() != 0.0 && std::abs(j.get<double>()) < 1e-200;
  bool tiny = false;
  if (j.is_structured()) {
    for (const auto& item : j) tiny = tiny || hasTinyNumber(item);
  }
  return tiny;
}

TEST_CASE("forEachWorldState on the grSim recording: one state per capture time, clean numbers", "[grsim]") {
  const std::optional<std::string> log = test::grsimLog();
  if (!log) {
    WARN(test::grsimLogMissing());
    return;
  }
  std::set<double> capture_times;
  forEachRawFrame(*log, {}, [&](const CameraFrame& f, std::int64_t) { capture_times.insert(f.t_capture); });
  REQUIRE(capture_times.size() == test::kGrsimCaptureTimes);
  LogWorldStats stats;
  const std::vector<WorldState> states = statesOf(*log, LogWorldOptions{}, &stats);
  CHECK(stats.frames_accepted == test::kGrsimVisionPackets);
  CHECK(stats.frames_bad_time == 0);
  REQUIRE(states.size() == capture_times.size());  // 4,704 at 1,176 distinct times before
  auto time = capture_times.begin();
  for (std::size_t i = 0; i < states.size(); ++i, ++time) {
    CAPTURE(i);
    REQUIRE(states[i].t == *time);
    REQUIRE_FALSE(hasTinyNumber(toJson(states[i])));
    if (i > 0) REQUIRE(states[i].robots.size() == 22u);  // 11 v 11, each confirmed by its second update
  }
  // The ball comes to rest near (0, 0.83) m, seen at x = 0 exactly: it reads 0, and rests.
  REQUIRE(states.back().ball);
  CHECK(states.back().ball->pos.x() == 0.0);
  CHECK(states.back().ball->pos.y() == Approx(0.83).margin(0.01));
  CHECK(states.back().ball->vel.norm() == 0.0);
}

}  // namespace
}  // namespace ssl
