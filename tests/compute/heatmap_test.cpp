#include "ssltool/compute/heatmap.hpp"

#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/property.hpp"

#include "ssltool/compute/backends.hpp"
#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

// The paper's Fig. 6 scenario: ball at (0, 0) rolling along +y, robot at rest; a symmetric view.
HeatmapRequest paperScenario(double speed, double res = 0.1) {
  HeatmapRequest r;
  r.grid = makeGrid(-2.0, 2.0, -2.0, 2.0, res, "test");
  r.ball_vel = {0, speed};
  return r;
}

// The CLI's default maps (ssltool heatmap with no options): the paper's Fig. 6 view at 2 cm.
HeatmapRequest defaultMap(double speed) {
  HeatmapRequest r;
  r.grid = makeGrid(-2.0, 2.0, -1.5, 3.0, 0.02, "test");
  r.ball_vel = {0, speed};
  return r;
}

double cellAt(const HeatmapRequest& r, const std::vector<double>& values, double x, double y) {
  const auto i = static_cast<std::size_t>(std::lround((x - r.grid.x_min) / r.grid.res));
  const auto j = static_cast<std::size_t>(std::lround((y - r.grid.y_min) / r.grid.res));
  return values[j * r.grid.nx + i];
}

using CellResults = std::vector<std::optional<PursuitResult>>;

// Every cell's full result, nothing where the cell has no time: warm-started along each row as the
// CPU backends do (a hint per row, cleared at a cell without a time), or each cell on its own.
CellResults cellResults(const PredictParams& params, const HeatmapRequest& r, SearchMethod method, bool warm) {
  CellResults out(r.grid.cells());
  parallelFor<1>(r.grid.ny, 0, [&](std::size_t j) {
    PursuitHint hint;
    for (std::size_t i = 0; i < r.grid.nx; ++i) {
      const Vec2 p = r.grid.cellCenter(i, j);
      if (!heatmapCellHasTime(params, r, p)) {
        hint.clear();
        continue;
      }
      out[j * r.grid.nx + i] = predict(params, heatmapScenario(r, p), r.mode, method, warm ? &hint : nullptr);
    }
  });
  return out;
}

// The warm-started map against the scan (the property test's agreement: the time within Δt + t_thres,
// the point within the ball's speed times that) and against the cold fast search (the same crossing:
// the point within the ball's speed times kFastTimeTolerance_s); the CPU backends' times are the
// warm walk's, bit for bit, serial and OpenMP alike. Returns the cells whose time differs from the
// cold one by more than kFastTimeTolerance_s: both bracket the crossing to that, and where the robot's
// time there changes faster than the ball's (in front of the ball, where the robot turns round, and
// where its best split flips) the warm search brackets as the cold one does (kSteepGapSlope); left
// are cells whose slope the search misjudges.
std::size_t checkWarmMap(const Params& params, const HeatmapRequest& r) {
  const double tol_scan = params.pursuit.dt + params.pursuit.t_thres;
  const CellResults warm = cellResults(params, r, SearchMethod::kFast, true);
  const CellResults cold = cellResults(params, r, SearchMethod::kFast, false);
  const CellResults scan = cellResults(params, r, SearchMethod::kScan, false);
  const std::vector<double> serial = computeHeatmap(params, r, Backend::kSerial, 1).time;
  const std::vector<double> omp = computeHeatmap(params, r, Backend::kOmp, 2).time;
  std::size_t compared = 0, off_cold = 0;
  for (std::size_t k = 0; k < warm.size(); ++k) {
    CAPTURE(k, r.grid.cellCenter(k % r.grid.nx, k / r.grid.nx).transpose());
    if (!warm[k]) {
      REQUIRE(std::isnan(serial[k]));
      REQUIRE(std::isnan(omp[k]));
      continue;
    }
    const PursuitResult& w = *warm[k];
    const PursuitResult& c = *cold[k];
    const PursuitResult& sc = *scan[k];
    CAPTURE(w.time, c.time, sc.time, w.point.transpose(), c.point.transpose(), sc.point.transpose());
    REQUIRE(serial[k] == w.time);  // bitwise
    REQUIRE(omp[k] == w.time);
    const double ball_speed = r.ball_vel.norm();  // the fastest the ball goes
    REQUIRE(std::abs(w.time - sc.time) <= tol_scan + 1e-9);
    REQUIRE((w.point - sc.point).norm() <= std::max(ball_speed, sc.ball_velocity.norm()) * tol_scan + 1e-9);
    REQUIRE((w.point - c.point).norm() <= ball_speed * kFastTimeTolerance_s + 1e-9);
    REQUIRE(w.mode == c.mode);
    REQUIRE(w.ball_stopped == c.ball_stopped);
    REQUIRE(w.out_of_field == c.out_of_field);
    off_cold += std::abs(w.time - c.time) > kFastTimeTolerance_s;
    ++compared;
  }
  CHECK(compared > warm.size() / 2);
  return off_cold;
}

}  // namespace

TEST_CASE("makeGrid includes both ends and refuses bad grids", "[compute][grid]") {
  const GridSpec g = makeGrid(-1.0, 1.0, 0.0, 0.5, 0.25, "--grid");
  CHECK(g.nx == 9);  // −1, −0.75, …, 1
  CHECK(g.ny == 3);  // 0, 0.25, 0.5
  CHECK(g.x_max() == Approx(1.0).margin(1e-12));
  CHECK(g.cellCenter(8, 2).isApprox(Vec2(1.0, 0.5)));
  const GridSpec uneven = makeGrid(0.0, 1.0, 0.0, 0.0, 0.3, "--grid");
  CHECK(uneven.nx == 4);  // 0, 0.3, 0.6, 0.9: the last cell stays within XMAX
  CHECK(uneven.ny == 1);
  CHECK_THROWS_AS(makeGrid(1.0, 0.0, 0.0, 1.0, 0.1, "--grid"), InputError);
  CHECK_THROWS_AS(makeGrid(0.0, 1.0, 0.0, 1.0, 0.0, "--grid"), InputError);
  CHECK_THROWS_AS(makeGrid(0.0, 1.0, 0.0, std::nan(""), 0.1, "--grid"), InputError);
  CHECK_THROWS_WITH(makeGrid(-6.0, 6.0, -4.5, 4.5, 1e-4, "--res"),  // 10^10 cells
                    "--res: 120001 x 90001 cells is more than 100 million, the cap (docs/bounds.md)");
}

TEST_CASE("a heatmap request outside the bounds is refused, naming the option", "[compute][heatmap][bounds]") {
  const FieldGeometry field = Params::defaults().field;
  HeatmapRequest request;
  request.ball_vel = {0, 20};
  request.robot_vel = {-20, 0};
  CHECK_NOTHROW(validateHeatmapRequest(request, field));
  request.ball_vel = {1e200, 0};  // used to reach the ball model's SSL_DEMAND in every cell
  CHECK_THROWS_WITH(validateHeatmapRequest(request, field),
                    "--ball-vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  request.ball_vel = {0, 0};
  request.robot_vel = {0, 20.5};
  CHECK_THROWS_WITH(validateHeatmapRequest(request, field),
                    "--robot-vel: 0,20.5 m/s is faster than 20 m/s (docs/bounds.md)");
  request.robot_vel = {0, 0};
  request.ball_pos = {7, 0};
  CHECK_THROWS_WITH(validateHeatmapRequest(request, field), "--ball-pos: 7,0 is outside the field and its boundary");
}

TEST_CASE("the heatmap is the predict time per cell", "[compute][heatmap]") {
  const Params params = Params::defaults();
  HeatmapRequest r = paperScenario(1.5, 0.5);
  const HeatmapResult result = computeHeatmap(params, r, Backend::kSerial, 1);
  REQUIRE(result.time.size() == r.grid.cells());
  PursuitScenario sc;
  sc.ball_vel = r.ball_vel;
  sc.robot_pos = {1.0, -1.5};
  // Warm-started along its row: the cold time within the fast method's bracket.
  CHECK(std::abs(cellAt(r, result.time, 1.0, -1.5) - predict(params, sc, PredictMode::kPursuit, SearchMethod::kFast).time) <=
        kFastTimeTolerance_s);
  // No time at the ball's start position.
  CHECK(std::isnan(cellAt(r, result.time, 0.0, 0.0)));
}

TEST_CASE("the shared cell function is predict's time, on a Params as on its PredictParams part", "[compute][heatmap]") {
  // heatmapCell (SSL_HD, on PredictParams) is what every backend runs, the CUDA kernel included.
  const Params params = Params::defaults();
  const PredictParams predict_params = params;
  for (PredictMode mode : {PredictMode::kPursuit, PredictMode::kIntercept, PredictMode::kBest}) {
    HeatmapRequest r = paperScenario(1.5, 0.5);
    r.mode = mode;
    r.ball_pos = {0.2, -0.1};
    r.ball_vel = {0.4, 1.2};
    r.robot_vel = {-0.5, 0.3};
    for (std::size_t j = 0; j < r.grid.ny; ++j) {
      for (std::size_t i = 0; i < r.grid.nx; ++i) {
        PursuitScenario sc;
        sc.ball_pos = r.ball_pos;
        sc.ball_vel = r.ball_vel;
        sc.robot_pos = r.grid.cellCenter(i, j);
        sc.robot_vel = r.robot_vel;
        const double cell = heatmapCell(predict_params, r, sc.robot_pos);
        CAPTURE(toString(mode), i, j);
        CHECK(cell == heatmapCell(params, r, sc.robot_pos));
        if ((sc.robot_pos - sc.ball_pos).norm() < params.field.robot_radius + params.field.ball_radius) {
          CHECK(std::isnan(cell));
        } else {
          CHECK(cell == predict(params, sc, mode, SearchMethod::kFast).time);
        }
      }
    }
  }
}

TEST_CASE("cells outside the field get no time", "[compute][heatmap]") {
  const Params params = Params::defaults();
  HeatmapRequest r;
  r.grid = makeGrid(6.0, 7.0, 0.0, 0.0, 0.5, "test");  // 6.0 on the goal line, 6.5 in the boundary, 7.0 beyond
  r.ball_pos = {5.0, 0.0};
  const HeatmapResult result = computeHeatmap(params, r, Backend::kSerial, 1);
  REQUIRE(result.time.size() == 3);
  CHECK(std::isfinite(result.time[0]));
  CHECK(std::isfinite(result.time[1]));
  CHECK(std::isnan(result.time[2]));
}

TEST_CASE("serial and OpenMP give the same times, bit for bit, on any thread count", "[compute][heatmap][backend]") {
  // Each row starts its warm start cold, whichever thread takes it.
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = paperScenario(speed, 0.05);
    const HeatmapResult serial = computeHeatmap(params, r, Backend::kSerial, 1);
    for (int threads : {2, 3}) {
      const HeatmapResult omp = computeHeatmap(params, r, Backend::kOmp, threads);
      CHECK(omp.threads == threads);
      REQUIRE(serial.time.size() == omp.time.size());
      std::size_t compared = 0;
      for (std::size_t k = 0; k < serial.time.size(); ++k) {
        CAPTURE(k, threads);
        REQUIRE(std::isnan(serial.time[k]) == std::isnan(omp.time[k]));
        if (std::isnan(serial.time[k])) continue;
        REQUIRE(serial.time[k] == omp.time[k]);
        ++compared;
      }
      CHECK(compared > serial.time.size() / 2);
    }
  }
}

TEST_CASE("warm-started cells agree with the scan and the cold search on every cell of the Fig. 6 maps",
          "[compute][heatmap][property]") {
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    CAPTURE(speed);
    const std::size_t off_cold = checkWarmMap(params, defaultMap(speed));
    CHECK(off_cold == 0);  // of 45,329 cells with a time (4 at 1.5 m/s before kSteepGapSlope, in front of the ball)
  }
}

TEST_CASE("warm-started cells agree with the scan and the cold search on random maps", "[compute][heatmap][property]") {
  // Random ball state, robot velocity and mode on a 3 m x 3 m window at 5 cm.
  const Params params = Params::defaults();
  std::mt19937_64 rng(test::propertySeed(16));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto count = test::propertyCount(4);
  for (std::uint64_t m = 0; m < count; ++m) {
    HeatmapRequest r;
    const double x0 = -5.5 + 8.0 * unit(rng), y0 = -4.0 + 5.0 * unit(rng);
    r.grid = makeGrid(x0, x0 + 3.0, y0, y0 + 3.0, 0.05, "test");
    r.ball_pos = {x0 + 3.0 * unit(rng), y0 + 3.0 * unit(rng)};
    const double ball_angle = 2 * kPi * unit(rng), robot_angle = 2 * kPi * unit(rng);
    r.ball_vel = 4.0 * unit(rng) * Vec2(std::cos(ball_angle), std::sin(ball_angle));
    r.robot_vel = 2.0 * unit(rng) * Vec2(std::cos(robot_angle), std::sin(robot_angle));
    r.mode = m % 2 == 0 ? PredictMode::kPursuit : PredictMode::kBest;
    CAPTURE(m, r.ball_pos.transpose(), r.ball_vel.transpose(), r.robot_vel.transpose(), toString(r.mode));
    const std::size_t off_cold = checkWarmMap(params, r);
    CHECK(off_cold <= r.grid.cells() / 500);  // seed 1 of 16 maps: none of 3,721 cells (24, by up to 0.9 ms,
                                              // before kSteepGapSlope); 3 of 544,000 cells of 12 random 4 m x 4.5 m maps
  }
}

TEST_CASE("CUDA and serial give the same times on the default maps", "[compute][heatmap][backend][cuda]") {
  const Params params = Params::defaults();
  const BackendInfo info = backendInfo();
  if (info.cuda_devices == 0) {
    WARN("skipped: " << (info.cuda_compiled ? "no CUDA device answers (" + info.cuda_status + ")"
                                            : std::string("this build has no CUDA backend")));
    if (info.cuda_compiled) {
      // Built with CUDA but no device here: the backend must fail loudly, not return a map.
      CHECK_THROWS_AS(computeHeatmap(params, defaultMap(1.5), Backend::kCuda, 0), std::runtime_error);
    }
    return;
  }
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = defaultMap(speed);
    // The device computes every cell cold: compare with the host's cold cells (the CPU backends'
    // warm start moves a time by up to a few kFastTimeTolerance_s).
    HeatmapResult serial;
    serial.time = evaluateGrid(r.grid, Backend::kOmp, 0, [&](const Vec2& p) { return heatmapCell(params, r, p); });
    const HeatmapResult cuda = computeHeatmap(params, r, Backend::kCuda, 0);
    CHECK(cuda.backend == Backend::kCuda);
    REQUIRE(cuda.time.size() == serial.time.size());
    std::size_t compared = 0;
    for (std::size_t k = 0; k < serial.time.size(); ++k) {
      CAPTURE(speed, k, serial.time[k], cuda.time[k]);
      REQUIRE(std::isnan(serial.time[k]) == std::isnan(cuda.time[k]));
      if (std::isnan(serial.time[k])) continue;
      REQUIRE(std::abs(serial.time[k] - cuda.time[k]) <= 1e-6);
      ++compared;
    }
    CHECK(compared > serial.time.size() / 2);
  }
}

TEST_CASE("Fig. 6: behind the ball is faster than in front at equal distance", "[compute][heatmap][paper]") {
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = paperScenario(speed);
    const HeatmapResult m = computeHeatmap(params, r, Backend::kOmp, 0);
    for (double d : {0.5, 1.0, 1.5, 2.0}) {
      CAPTURE(speed, d);
      CHECK(cellAt(r, m.time, 0.0, -d) < cellAt(r, m.time, 0.0, d));
    }
  }
}

TEST_CASE("Fig. 6: the map is mirror-symmetric about the ball's line", "[compute][heatmap][paper]") {
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = paperScenario(speed);
    const HeatmapResult m = computeHeatmap(params, r, Backend::kOmp, 0);
    for (std::size_t j = 0; j < r.grid.ny; ++j) {
      for (std::size_t i = 0; i < r.grid.nx; ++i) {
        const double a = m.time[j * r.grid.nx + i];
        const double b = m.time[j * r.grid.nx + (r.grid.nx - 1 - i)];
        CAPTURE(speed, i, j);
        REQUIRE(std::isnan(a) == std::isnan(b));
        if (!std::isnan(a)) REQUIRE(std::abs(a - b) <= 1e-4);
      }
    }
  }
}

TEST_CASE("Fig. 6: on the line behind the ball, the time grows with the distance", "[compute][heatmap][paper]") {
  // The shortest time on the line behind the ball is next to the ball's own position.
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = paperScenario(speed);
    const HeatmapResult m = computeHeatmap(params, r, Backend::kOmp, 0);
    double previous = 0;
    for (double y = -0.2; y >= -2.0 + 1e-9; y -= 0.1) {
      const double t = cellAt(r, m.time, 0.0, y);
      CAPTURE(speed, y, t, previous);
      REQUIRE(std::isfinite(t));
      CHECK(t > previous);
      previous = t;
    }
  }
}

}  // namespace ssl
