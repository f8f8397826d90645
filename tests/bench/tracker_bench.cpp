// Benchmark of the tracker (lib/world/tracker.hpp): accuracy against the truth of the scripted
// scene of issue #8 (synth/scripted_scene.hpp) seen through the camera model (sim/camera_model.hpp),
// and throughput on one core.
//
// Accuracy: after each accepted frame, the tracker's state at the newest capture time is compared
// with the truth at that time: RMSE and worst error of the ball's position and velocity, and of the
// robots' position, velocity, orientation and angular velocity. The ball's velocity is scored
// outside the first 0.1 s after each kick (the filter restarts on a kick and needs a few frames),
// and again over the samples where the ball rolls at 1–4 m/s. Robot velocities are scored from
// 0.3 s after a track starts (a fresh track starts at rest).
// Throughput: the recorded frames fed through a fresh tracker, with a worldState() per frame, on one
// thread; frames per second, and the real-time factor against the cameras' frame rates.
// Usage: build/bench/tracker_bench [noise_m=0.002] [seed=1] [repetitions=5] [cameras=4] [rate_hz=75]
//                                  [params.json (an overlay, e.g. of the tracker section)]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.hpp"
#include "ssltool/core/angles.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/sim/camera_model.hpp"
#include "support/rms_error.hpp"

#include "ssltool/synth/scripted_scene.hpp"
#include "ssltool/world/tracker.hpp"

namespace {

using namespace ssl;

using Error = ssl::test::RmsError;

void print(const char* what, const char* unit, const Error& e) {
  std::printf("  %-44s %10.4f %10.4f %8ld  %s\n", what, e.rms(), e.worst, e.n, unit);
}

// A 2-D error's RMSE per coordinate (x and y pooled): RMSE/√2.
void printPerCoordinate(const char* what, const char* unit, const Error& e) {
  std::printf("  %-44s %10.4f %10s %8ld  %s\n", what, e.rms() / std::sqrt(2.0), "", e.n, unit);
}

const RobotState* find(const WorldState& w, TeamColor team, int id) {
  for (const RobotState& r : w.robots) {
    if (r.team == team && r.id == id) return &r;
  }
  return nullptr;
}

bool seenByAny(const std::vector<CameraView>& views, const Vec2& p) {
  for (const CameraView& v : views) {
    if (v.sees(p)) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const double noise = argc > 1 ? std::atof(argv[1]) : 0.002;
  const auto seed = static_cast<std::uint64_t>(argc > 2 ? std::atoll(argv[2]) : 1);
  const int reps = argc > 3 ? std::atoi(argv[3]) : 5;
  const int n_cameras = argc > 4 ? std::atoi(argv[4]) : 4;
  const double rate = argc > 5 ? std::atof(argv[5]) : 75.0;
  if (n_cameras != 1 && n_cameras != 2 && n_cameras != 4 && n_cameras != 8) {
    std::fprintf(stderr, "tracker_bench: cameras must be 1, 2, 4 or 8\n");
    return 2;
  }

  const Params params = argc > 6 ? loadParams({"A", argv[6]}) : Params::defaults();
  const ScriptedScene scene(standardScene(params.field), params.ball);
  CameraModelConfig config;
  const int columns = n_cameras == 8 ? 4 : std::min(n_cameras, 2);  // 1×1, 2×1, 2×2, 4×2
  config.cameras = cameraGrid(params.field, columns, n_cameras / columns, 0.4, rate);
  config.position_noise = noise;
  config.seed = seed;
  const std::vector<ReceivedFrame> frames = recordFrames(
      config, [&](double t) { return scene.at(t); }, scene.duration());
  const double t_end = scene.duration();

  std::printf(
      "tracker benchmark: standard scene (%zu robots, 4 kicks, %.0f s), %d cameras at %.0f Hz, "
      "noise %.1f mm, seed %llu\n",
      scene.script().robots.size(), t_end, n_cameras, rate, noise * 1e3, static_cast<unsigned long long>(seed));
  std::printf(
      "camera faults: ball/robot dropout %.0f%%/%.0f%%, %.2f false balls a frame, packet loss %.0f%%, "
      "reordered %.0f%%; %zu frames received\n",
      100 * config.ball_dropout, 100 * config.robot_dropout, config.false_balls, 100 * config.packet_loss,
      100 * config.reorder, frames.size());

  // --- accuracy ---
  Tracker tracker(params.tracker, params.ball);
  Error ball_pos, ball_vel, ball_vel_rolling, ball_vel_all;
  Error robot_pos, robot_vel, robot_theta, robot_omega;
  long ball_missing = 0, ball_expected = 0, robot_missing = 0, robot_expected = 0, robot_ghosts = 0;
  std::vector<double> kick_times;
  for (const BallKick& k : scene.script().ball.kicks) kick_times.push_back(k.t);
  for (const ReceivedFrame& rf : frames) {
    if (tracker.addFrame(rf.frame) != FrameVerdict::kAccepted) continue;
    const double t = *tracker.newestCaptureTime();
    if (rf.frame.t_capture != t) continue;
    const WorldState est = tracker.worldState(t);
    const WorldState truth = scene.at(t);
    if (t > 0.2 && truth.ball && seenByAny(config.cameras, truth.ball->pos)) {
      ++ball_expected;
      if (!est.ball) {
        ++ball_missing;
      } else {
        ball_pos.add((est.ball->pos - truth.ball->pos).norm());
        const double e_vel = (est.ball->vel - truth.ball->vel).norm();
        ball_vel_all.add(e_vel);
        bool after_kick = false;
        for (double tk : kick_times) after_kick = after_kick || (t >= tk && t < tk + 0.1);
        if (!after_kick) {
          ball_vel.add(e_vel);
          const double speed = truth.ball->vel.norm();
          if (speed >= 1.0 && speed <= 4.0) ball_vel_rolling.add(e_vel);
        }
      }
    }
    const std::vector<RobotTrackInfo> tracks = tracker.robotTracks();
    for (const RobotState& r : truth.robots) {
      if (!seenByAny(config.cameras, r.pos)) continue;
      const RobotState* e = find(est, r.team, r.id);
      ++robot_expected;
      if (e == nullptr) {
        ++robot_missing;
        continue;
      }
      robot_pos.add((e->pos - r.pos).norm());
      robot_theta.add(angleDifference(e->orientation, r.orientation));
      double first_seen = t;
      for (const RobotTrackInfo& info : tracks) {
        if (info.team == r.team && info.id == r.id) first_seen = info.first_seen;
      }
      if (t - first_seen >= 0.3) {
        robot_vel.add((e->vel - r.vel).norm());
        robot_omega.add(e->angular_velocity - r.angular_velocity);
      }
    }
    for (const RobotState& e : est.robots) {
      if (find(truth, e.team, e.id) == nullptr) ++robot_ghosts;
    }
  }
  const TrackerStats& st = tracker.stats();
  std::printf(
      "frames accepted %llu, out of order %llu, stale %llu; kicks detected %llu (scripted %zu); "
      "ball tracks started %llu\n",
      static_cast<unsigned long long>(st.frames_accepted), static_cast<unsigned long long>(st.frames_out_of_order),
      static_cast<unsigned long long>(st.frames_stale), static_cast<unsigned long long>(st.kicks), kick_times.size(),
      static_cast<unsigned long long>(st.ball_tracks_started));
  std::printf("accuracy at the newest capture time, against the truth:\n");
  std::printf("  %-44s %10s %10s %8s\n", "quantity", "RMSE", "worst", "samples");
  print("ball position", "m", ball_pos);
  printPerCoordinate("ball position, per coordinate", "m", ball_pos);
  print("ball velocity, all samples", "m/s", ball_vel_all);
  print("ball velocity, outside 0.1 s after kicks", "m/s", ball_vel);
  print("ball velocity, rolling 1-4 m/s, ditto", "m/s", ball_vel_rolling);
  print("robot position", "m", robot_pos);
  printPerCoordinate("robot position, per coordinate", "m", robot_pos);
  print("robot velocity (tracks older than 0.3 s)", "m/s", robot_vel);
  print("robot orientation", "rad", robot_theta);
  print("robot angular velocity (ditto)", "rad/s", robot_omega);
  std::printf("  ball missing in %ld of %ld frames it was in view; robots missing %ld of %ld, ghosts %ld\n",
              ball_missing, ball_expected, robot_missing, robot_expected, robot_ghosts);
  std::printf("  detection noise %.4f m per coordinate (a 2-D detection error of %.4f m RMS)\n", noise,
              noise * std::sqrt(2.0));

  // --- throughput ---
  std::vector<double> rates;
  double checksum = 0;
  for (int r = 0; r < reps; ++r) {
    Tracker t(params.tracker, params.ball);
    const auto t0 = std::chrono::steady_clock::now();
    for (const ReceivedFrame& rf : frames) {
      t.addFrame(rf.frame);
      const WorldState w = t.worldState();
      checksum += static_cast<double>(w.robots.size());
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(static_cast<double>(frames.size()) / s);
  }
  const bench::Stats th = bench::summarize(rates, bench::Worst::kSmallest);
  double camera_rate = 0;
  for (const CameraView& v : config.cameras) camera_rate += v.frame_rate;
  std::printf(
      "throughput (one thread, addFrame + worldState per frame, %d repetitions): %.0f frames/s "
      "(stddev %.0f, worst %.0f) = %.0fx real time for %d cameras at %.0f Hz (%.0f frames/s)\n",
      reps, th.mean, th.stddev, th.worst, th.mean / camera_rate, n_cameras, rate, camera_rate);
  std::printf("(checksum %.0f)\n", checksum);
  return 0;
}
