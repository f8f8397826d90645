#include "ssltool/compute/heatmap.hpp"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/compute/backends.hpp"
#include "ssltool/core/error.hpp"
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
  CHECK(cellAt(r, result.time, 1.0, -1.5) == predict(params, sc, PredictMode::kPursuit, SearchMethod::kFast).time);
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

TEST_CASE("serial and OpenMP give the same times", "[compute][heatmap][backend]") {
  const Params params = Params::defaults();
  for (double speed : {0.5, 1.5}) {
    const HeatmapRequest r = paperScenario(speed, 0.05);
    const HeatmapResult serial = computeHeatmap(params, r, Backend::kSerial, 1);
    const HeatmapResult omp = computeHeatmap(params, r, Backend::kOmp, 2);
    CHECK(omp.threads == 2);
    REQUIRE(serial.time.size() == omp.time.size());
    std::size_t compared = 0;
    for (std::size_t k = 0; k < serial.time.size(); ++k) {
      CAPTURE(k);
      REQUIRE(std::isnan(serial.time[k]) == std::isnan(omp.time[k]));
      if (std::isnan(serial.time[k])) continue;
      REQUIRE(std::abs(serial.time[k] - omp.time[k]) <= 1e-6);
      ++compared;
    }
    CHECK(compared > serial.time.size() / 2);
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
    const HeatmapResult serial = computeHeatmap(params, r, Backend::kSerial, 1);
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
