// Benchmark of the tracker (lib/world/tracker.hpp): accuracy against the truth of the scripted
// scene of issue #8 (synth/scripted_scene.hpp) seen through the camera model (sim/camera_model.hpp),
// and throughput on one core.
//
// BM_TrackerAccuracy, one iteration (its time is that of the pass, not a figure): after each accepted
// frame, the tracker's state at the newest capture time is compared with the truth at that time.
// Counters, in mm, mm/s, mrad and mrad/s: RMSE (_rmse), worst error (_worst) and samples (_n) of the
// ball's position, its velocity (all samples; outside the first 0.1 s after each kick, where the
// filter restarts and needs a few frames; and of those, where the ball rolls at 1–4 m/s), and of the
// robots' position, velocity, orientation and angular velocity (velocities from 0.3 s after a track
// starts: a fresh track starts at rest); the positions' RMSE per coordinate (x and y pooled: RMSE/√2);
// frames in view without the ball, robots missing and ghosts; frames received, accepted, kicks detected.
// BM_TrackerThroughput: each iteration feeds the recorded frames through a fresh tracker, with a
// worldState() per frame, on one thread. Counters: frames/s, and camera_seconds/s, the seconds of
// camera frames (at the cameras' frame rates) tracked per second: the real-time factor.
// Usage: build/bench/tracker_bench [noise_m=0.002] [seed=1] [cameras=4] [rate_hz=75]
//                                  [params.json (an overlay, e.g. of the tracker section)]
//                                  [Google Benchmark flags]   (throughput: 5 repetitions unless told)
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "ssltool/core/angles.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/sim/camera_model.hpp"
#include "ssltool/synth/scripted_scene.hpp"
#include "ssltool/world/tracker.hpp"
#include "support/rms_error.hpp"

namespace ssl {
namespace {

using Error = test::RmsError;

/// The scene, the cameras and the frames they recorded, made once from the command line.
struct Setup {
  Params params;
  ScriptedScene scene;
  CameraModelConfig config;
  std::vector<ReceivedFrame> frames;
  std::string label;
};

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

/// RMSE, worst and samples of `e` as counters `<name>_rmse`, `_worst`, `_n`, in `unit` (1e3: mm or mrad).
void addErrorCounters(benchmark::State& state, const std::string& name, const Error& e, double unit = 1e3) {
  state.counters[name + "_rmse"] = unit * e.rms();
  state.counters[name + "_worst"] = unit * e.worst;
  state.counters[name + "_n"] = static_cast<double>(e.n);
}

void BM_TrackerAccuracy(benchmark::State& state, const Setup& setup) {
  Error ball_pos, ball_vel, ball_vel_rolling, ball_vel_all;
  Error robot_pos, robot_vel, robot_theta, robot_omega;
  long ball_missing = 0, ball_expected = 0, robot_missing = 0, robot_expected = 0, robot_ghosts = 0;
  TrackerStats stats;
  for (auto _ : state) {
    Tracker tracker(setup.params.tracker, setup.params.ball);
    std::vector<double> kick_times;
    for (const BallKick& k : setup.scene.script().ball.kicks) kick_times.push_back(k.t);
    for (const ReceivedFrame& rf : setup.frames) {
      if (tracker.addFrame(rf.frame) != FrameVerdict::kAccepted) continue;
      const double t = *tracker.newestCaptureTime();
      if (rf.frame.t_capture != t) continue;
      const WorldState est = tracker.worldState(t);
      const WorldState truth = setup.scene.at(t);
      if (t > 0.2 && truth.ball && seenByAny(setup.config.cameras, truth.ball->pos)) {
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
        if (!seenByAny(setup.config.cameras, r.pos)) continue;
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
    stats = tracker.stats();
  }
  addErrorCounters(state, "ball_pos_mm", ball_pos);
  state.counters["ball_pos_per_coord_rmse_mm"] = 1e3 * ball_pos.rms() / std::sqrt(2.0);
  addErrorCounters(state, "ball_vel_all_mm/s", ball_vel_all);
  addErrorCounters(state, "ball_vel_mm/s", ball_vel);
  addErrorCounters(state, "ball_vel_rolling_mm/s", ball_vel_rolling);
  addErrorCounters(state, "robot_pos_mm", robot_pos);
  state.counters["robot_pos_per_coord_rmse_mm"] = 1e3 * robot_pos.rms() / std::sqrt(2.0);
  addErrorCounters(state, "robot_vel_mm/s", robot_vel);
  addErrorCounters(state, "robot_theta_mrad", robot_theta);
  addErrorCounters(state, "robot_omega_mrad/s", robot_omega);
  state.counters["ball_missing"] = static_cast<double>(ball_missing);
  state.counters["ball_expected"] = static_cast<double>(ball_expected);
  state.counters["robot_missing"] = static_cast<double>(robot_missing);
  state.counters["robot_expected"] = static_cast<double>(robot_expected);
  state.counters["robot_ghosts"] = static_cast<double>(robot_ghosts);
  state.counters["frames_received"] = static_cast<double>(setup.frames.size());
  state.counters["frames_accepted"] = static_cast<double>(stats.frames_accepted);
  state.counters["kicks_detected"] = static_cast<double>(stats.kicks);
  state.SetLabel(setup.label);
}

void BM_TrackerThroughput(benchmark::State& state, const Setup& setup) {
  for (auto _ : state) {
    Tracker tracker(setup.params.tracker, setup.params.ball);
    for (const ReceivedFrame& rf : setup.frames) {
      tracker.addFrame(rf.frame);
      const WorldState w = tracker.worldState();
      benchmark::DoNotOptimize(w.robots.data());
    }
  }
  double camera_rate = 0;  // [frames/s]
  for (const CameraView& v : setup.config.cameras) camera_rate += v.frame_rate;
  const auto n = static_cast<double>(setup.frames.size());
  state.counters["frames"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["camera_seconds"] = benchmark::Counter(n / camera_rate, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(setup.label);
}

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) {
  using namespace ssl;
  bench::initialize(&argc, argv, 5);
  const double noise = argc > 1 ? std::atof(argv[1]) : 0.002;
  const auto seed = static_cast<std::uint64_t>(argc > 2 ? std::atoll(argv[2]) : 1);
  const int n_cameras = argc > 3 ? std::atoi(argv[3]) : 4;
  const double rate = argc > 4 ? std::atof(argv[4]) : 75.0;
  bool unknown_flag = false;  // one Google Benchmark does not know
  for (int i = 1; i < argc; ++i) unknown_flag = unknown_flag || argv[i][0] == '-';
  if (argc > 6 || unknown_flag || (n_cameras != 1 && n_cameras != 2 && n_cameras != 4 && n_cameras != 8)) {
    std::fprintf(stderr, "usage: tracker_bench [noise_m] [seed] [cameras: 1, 2, 4 or 8] [rate_hz] [params.json] "
                         "[--benchmark_...]\n");
    return 2;
  }
  const Params params = argc > 5 ? loadParams({"A", argv[5]}) : Params::defaults();
  Setup setup{params, ScriptedScene(standardScene(params.field), params.ball), {}, {}, {}};
  const int columns = n_cameras == 8 ? 4 : std::min(n_cameras, 2);  // 1×1, 2×1, 2×2, 4×2
  setup.config.cameras = cameraGrid(params.field, columns, n_cameras / columns, 0.4, rate);
  setup.config.position_noise = noise;
  setup.config.seed = seed;
  setup.frames = recordFrames(
      setup.config, [&](double t) { return setup.scene.at(t); }, setup.scene.duration());
  char label[160];
  std::snprintf(label, sizeof label, "standard scene %.0f s, %d cameras at %.0f Hz, noise %.1f mm, seed %llu",
                setup.scene.duration(), n_cameras, rate, noise * 1e3, static_cast<unsigned long long>(seed));
  setup.label = label;

  benchmark::RegisterBenchmark("BM_TrackerAccuracy", [&](benchmark::State& s) { BM_TrackerAccuracy(s, setup); })
      ->Iterations(1)->Repetitions(1)->Unit(benchmark::kMillisecond);
  bench::withWorst(benchmark::RegisterBenchmark("BM_TrackerThroughput",
                                                [&](benchmark::State& s) { BM_TrackerThroughput(s, setup); })
                       ->UseRealTime()
                       ->Unit(benchmark::kMillisecond));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
