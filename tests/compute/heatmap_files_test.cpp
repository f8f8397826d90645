#include "ssltool/compute/heatmap_files.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

/// A 3 x 130 grid (more rows than one CSV chunk of 64) with one cell without a time.
struct Map {
  GridSpec grid{-0.1, 0.5, 0.1, 3, 130};
  std::vector<double> time;
  HeatmapFigure figure;
  Map() {
    for (std::size_t k = 0; k < grid.cells(); ++k) time.push_back(0.5 + 0.001 * static_cast<double>(k));
    time[4] = std::numeric_limits<double>::quiet_NaN();
    figure.nx = grid.nx;
    figure.ny = grid.ny;
    figure.x_min = grid.x_min;
    figure.y_min = grid.y_min;
    figure.res = grid.res;
    figure.values = time;
  }
};

}  // namespace

TEST_CASE("HeatmapFiles opens four temporaries, then commits the four files together", "[compute][heatmap]") {
  const test::TempDir tmp("heatmap_files");
  const std::string base = (tmp.path() / "map").string();
  const Map map;
  for (const int threads : {1, 2}) {
    CAPTURE(threads);
    {
      HeatmapFiles files(base);
      CHECK(entries(tmp.path()) == (threads == 1 ? 4U : 8U));  // four temporaries (beside the first run's files)
      CHECK(liveTemporaryCount() == 4);
      files.write(map.figure, map.grid, map.time, "{\"sidecar\": true}\n", threads);
    }
    CHECK(entries(tmp.path()) == 4);
    CHECK(liveTemporaryCount() == 0);
    CHECK(test::readFile(base + ".json") == "{\"sidecar\": true}\n");
    CHECK(test::readFile(base + ".png").substr(1, 3) == "PNG");
    CHECK(test::readFile(base + ".svg").find("</svg>") != std::string::npos);
    // The CSV: header, one row a cell by y then x, the time empty where there is none, the rows of
    // every chunk in order.
    const std::string csv = test::readFile(base + ".csv");
    CHECK(csv.rfind("x,y,time\n-0.1000,0.5000,0.500000\n0.0000,0.5000,0.501000\n0.1000,0.5000,0.502000\n"
                    "-0.1000,0.6000,0.503000\n0.0000,0.6000,\n", 0) == 0);
    CHECK(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == 1 + 3 * 130);
    CHECK(csv.find("0.1000,13.4000,0.889000\n") == csv.size() - 24);  // the last cell, (2, 129)
  }
}

TEST_CASE("HeatmapFiles leaves none of the four files when one fails", "[compute][heatmap]") {
  const test::TempDir tmp("heatmap_files_fail");
  const std::string base = (tmp.path() / "map").string();
  Map map;
  map.figure.res = 0;  // the figure is refused after the CSV could be written
  {
    HeatmapFiles files(base);
    CHECK_THROWS_AS(files.write(map.figure, map.grid, map.time, "{}\n", 2), InputError);
  }
  CHECK(fs::is_empty(tmp.path()));
  // A directory that cannot hold the files fails when they are opened, before any compute.
  CHECK_THROWS_WITH(HeatmapFiles((tmp.path() / "missing" / "map").string()), Catch::Contains("cannot create file"));
  CHECK(fs::is_empty(tmp.path()));
}

}  // namespace ssl
