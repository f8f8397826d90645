// The simulator's physics alone (lib/sim/physics.hpp): 11 v 11 robots driving circles while the ball
// rolls, bounces and is kicked about, on one core. The figure is simulated seconds per wall second
// (sim_s_per_s): issue #17 asks for 500× real time with vision at 75 Hz, so the physics alone must
// be well above. Commands change at 75 Hz, as a strategy's would; the world is stepped by 1/75 s.
// BM_Simulation11v11 is the whole of it: physics, cameras, packets (and the referee).
#include <cmath>
#include <cstdlib>

#include "bench/bench_main.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/sim/physics.hpp"
#include "ssltool/sim/simulation.hpp"

namespace ssl {
namespace {

constexpr double kFrame_s = 1.0 / 75;
constexpr double kSimulated_s = 10.0;  // simulated per iteration

// The parameters benchmarked: the defaults, with sim.world_scale and sim.substeps from the command
// line where given (sim_bench [SCALE [SUBSTEPS]]).
SimParams g_sim = Params::defaults().sim;

void BM_Physics11v11(benchmark::State& state) {
  Params p = Params::defaults();
  p.sim = g_sim;
  double simulated = 0;
  for (auto _ : state) {
    PhysicsWorld world(p.sim, p.robot, p.ball, p.field);
    // Each team on its half, on a grid 1.5 m apart (4 columns, 3 rows, 11 robots); each robot circles
    // with radius 0.4 m at 1.5 m/s, so neighbours stay apart and the ball meets them.
    for (int team = 0; team < 2; ++team) {
      for (int i = 0; i < 11; ++i) {
        const double x = (team == 0 ? -1 : 1) * (0.9 + 1.5 * (i % 4));
        const double y = -1.5 + 1.5 * (i / 4);
        world.addRobot(team == 0 ? TeamColor::kYellow : TeamColor::kBlue, i, Vec2(x, y), 0);
      }
    }
    world.teleportBall(Vec2(0, 0.3), Vec2(4.5, 2.0));
    const int frames = static_cast<int>(std::lround(kSimulated_s / kFrame_s));
    for (int f = 0; f < frames; ++f) {
      const double t = f * kFrame_s;
      for (int team = 0; team < 2; ++team) {
        for (int i = 0; i < 11; ++i) {
          RobotCommand c;
          c.frame = RobotCommand::Frame::kGlobal;
          const double phase = 3.75 * t + i;  // 1.5 m/s on a 0.4 m circle: 3.75 rad/s
          c.velocity = 1.5 * Vec2(-std::sin(phase), std::cos(phase));
          c.angular_velocity = 2.0;
          if (f % 75 == 0) c.kick = KickCommand{5.0, (f / 75) % 2 == 0, std::nullopt};  // kick whenever the ball is at the front
          world.setCommand(team == 0 ? TeamColor::kYellow : TeamColor::kBlue, i, c);
        }
      }
      // Keep the ball moving: a fresh push every 2 s, wherever it is.
      if (f % 150 == 149) world.teleportBall(world.ball().p_F, Vec2(-4.0 * std::cos(t), 3.0 * std::sin(t)));
      world.step(kFrame_s);
    }
    benchmark::DoNotOptimize(world.ball());
    simulated += kSimulated_s;
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Physics11v11)->Unit(benchmark::kMillisecond)->Apply(bench::withWorst);

// Receives the messages as a receiver would, keeping only their count and size.
struct CountingSink : SimulationSink {
  std::uint64_t bytes = 0, messages = 0, truths = 0;
  void message(const SimMessage& m) override {
    bytes += m.payload.size();
    ++messages;
  }
  void truth(const SimTruth&) override { ++truths; }
};

// The whole simulation (sim/simulation.hpp): the same 11 v 11 scene as BM_Physics11v11 (robots on
// circles, commands at 75 Hz, kicks), seen by four cameras at 75 Hz with the camera model's noise,
// every frame encoded as an SSL_WrapperPacket; arg 1: the built-in referee on (its messages
// encoded at 10 Hz). Issue #17 asks for 500× real time on one core.
void BM_Simulation11v11(benchmark::State& state) {
  const Params p = Params::defaults();
  SimulationConfig config;
  config.sim = g_sim;
  config.robot = p.robot;
  config.ball = p.ball;
  config.field = p.field;
  config.cameras = simCameraConfig(p.field, 1);
  if (state.range(0) != 0) config.referee = p.referee;
  config.duration = kSimulated_s;
  SimPlacement placement;
  placement.ball_p_F = Vec2(0, 0.3);
  placement.ball_v_F = Vec2(4.5, 2.0);
  for (int team = 0; team < 2; ++team) {
    for (int i = 0; i < 11; ++i) {
      const double x = (team == 0 ? -1 : 1) * (0.9 + 1.5 * (i % 4));
      const double y = -1.5 + 1.5 * (i / 4);
      placement.robots.push_back({team == 0 ? TeamColor::kYellow : TeamColor::kBlue, i, Vec2(x, y), 0});
    }
  }
  std::vector<TimedCommand> commands;
  const int frames = static_cast<int>(std::lround(kSimulated_s / kFrame_s));
  for (int f = 0; f < frames; ++f) {
    const double t = f * kFrame_s;
    for (int team = 0; team < 2; ++team) {
      for (int i = 0; i < 11; ++i) {
        TimedCommand c;
        c.t = t;
        c.robot = RobotRef{team == 0 ? TeamColor::kYellow : TeamColor::kBlue, i};
        c.command.frame = RobotCommand::Frame::kGlobal;
        const double phase = 3.75 * t + i;
        c.command.velocity = 1.5 * Vec2(-std::sin(phase), std::cos(phase));
        c.command.angular_velocity = 2.0;
        if (f % 75 == 0) c.command.kick = KickCommand{5.0, (f / 75) % 2 == 0, std::nullopt};
        commands.push_back(c);
      }
    }
  }
  double simulated = 0;
  CountingSink sink;
  for (auto _ : state) {
    runSimulation(config, placement, commands, sink);
    simulated += kSimulated_s;
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["messages"] = static_cast<double>(sink.messages) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Simulation11v11)->Arg(0)->Arg(1)->ArgName("referee")->Unit(benchmark::kMillisecond)->Apply(bench::withWorst);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) {
  using namespace ssl;
  bench::initialize(&argc, argv, 5);
  if (argc > 1) g_sim.world_scale = std::atof(argv[1]);
  if (argc > 2) g_sim.substeps = std::atof(argv[2]);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
