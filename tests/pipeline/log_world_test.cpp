// Tests of the log → world-state pipeline (pipeline/log_world.hpp) on the sample log (synth/sample_log.hpp),
// whose truth is known: the scripted scene at the states' times. Tolerances come from the camera
// model's 2 mm noise per coordinate and the tracker's benchmark (tests/bench/tracker_bench.cpp).
#include "ssltool/pipeline/log_world.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/rms_error.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/synth/sample_log.hpp"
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

}  // namespace
}  // namespace ssl
