// Benchmarks of the motion models: nanoseconds per query of the ball model, the 1D robot profile
// and the 2D robot arrival time.
//
// Each benchmark cycles through kQueries pre-generated, seeded random queries (SSL ranges: positions
// ±6 m, speeds ±3 m/s, kicks up to 6.5 m/s), so the figure is not that of one cached case. Five
// repetitions unless told; the console shows mean, median, stddev, cv, max and min of the per-query
// time [ns] and of items_per_second (bench_main.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "bench_main.hpp"
#include "support/random_motion_queries.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/model/robot_motion_1d.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl {
namespace {

constexpr std::size_t kQueries = 1024;  // a power of two: the index wraps with a mask
constexpr std::size_t kMask = kQueries - 1;
constexpr unsigned kSeed = 20240613;

struct BallQuery {
  Vec2 p0;          ///< [m]
  Vec2 v0;          ///< [m/s]
  double t = 0;     ///< [s]
  double distance = 0;  ///< [m]
};

struct Robot1DQuery {
  double p0 = 0, v0 = 0, pt = 0, vt = 0;  ///< [m], [m/s]
  MotionLimits1D limits;
};

using Robot2DQuery = test::RobotMotionQuery;

std::vector<BallQuery> ballQueries() {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), angle(-3.14159265358979, 3.14159265358979),
      speed(0.5, 6.5), time(0.0, 4.0), dist(0.0, 8.0);
  std::vector<BallQuery> q(kQueries);
  for (BallQuery& b : q) {
    const double heading = angle(rng), s = speed(rng);
    b.p0 = {pos(rng), pos(rng)};
    b.v0 = {s * std::cos(heading), s * std::sin(heading)};
    b.t = time(rng);
    b.distance = dist(rng);  // some beyond the stop: the infinite branch is timed too
  }
  return q;
}

std::vector<Robot1DQuery> robot1DQueries() {
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), vel(-3.0, 3.0), vmax(1.0, 4.0), amax(1.0, 6.0),
      unit(-1.0, 1.0);
  std::vector<Robot1DQuery> q(kQueries);
  for (Robot1DQuery& r : q) {
    r.limits = {vmax(rng), amax(rng)};
    r.p0 = pos(rng);
    r.pt = pos(rng);
    r.v0 = vel(rng);
    r.vt = unit(rng) * std::min(3.0, r.limits.v_max);
  }
  return q;
}

std::vector<Robot2DQuery> robot2DQueries() {
  std::mt19937_64 rng(kSeed + 2);
  std::vector<Robot2DQuery> q(kQueries);
  for (Robot2DQuery& r : q) r = test::randomRobotMotionQuery(rng);
  return q;
}

void BM_PredictBallPosition(benchmark::State& state) {
  const BallParams params = Params::defaults().ball;
  const std::vector<BallQuery> q = ballQueries();
  std::size_t i = 0;
  for (auto _ : state) {
    const BallQuery& b = q[i++ & kMask];
    Vec2 p = predictBallPosition(params, b.p0, b.v0, b.t);
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations());
}

// ballPhases + ballTimeToTravel per query: what a caller with only (v0, distance) pays.
void BM_BallTimeToTravel(benchmark::State& state) {
  const BallParams params = Params::defaults().ball;
  const std::vector<BallQuery> q = ballQueries();
  std::size_t i = 0;
  for (auto _ : state) {
    const BallQuery& b = q[i++ & kMask];
    const BallPhases phases = ballPhases(params, b.v0.norm());
    double t = ballTimeToTravel(phases, params, b.distance);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PlanMotion1D(benchmark::State& state) {
  const std::vector<Robot1DQuery> q = robot1DQueries();
  std::size_t i = 0;
  for (auto _ : state) {
    const Robot1DQuery& r = q[i++ & kMask];
    double t = planMotion1D(r.p0, r.v0, r.pt, r.vt, r.limits).time;
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PredictRobotArrivalTime(benchmark::State& state) {
  const std::vector<Robot2DQuery> q = robot2DQueries();
  std::size_t i = 0;
  for (auto _ : state) {
    const Robot2DQuery& r = q[i++ & kMask];
    double t = predictRobotArrivalTime(r.p0, r.v0, r.pt, r.vt, r.robot);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_PredictBallPosition)->Apply(bench::withWorst)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_BallTimeToTravel)->Apply(bench::withWorst)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_PlanMotion1D)->Apply(bench::withWorst)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_PredictRobotArrivalTime)->Apply(bench::withWorst)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
