// End-to-end tests of `ssltool heatmap`: files, sidecar fields, CSV, errors.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/compute/backends.hpp"
#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
}  // namespace

TEST_CASE("heatmap writes PNG and SVG and CSV and a JSON sidecar per map", "[cli][heatmap]") {
  const TempDir tmp("heatmap");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("heatmap --grid -1:1:-1:1 --res 0.1 --ball-vel 0,1 --ball-vel 1,0 --out " + dir);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  for (const std::string name : {"pursuit_vx0.00_vy1.00", "pursuit_vx1.00_vy0.00"}) {
    CAPTURE(name);
    for (const char* ext : {".png", ".svg", ".csv", ".json"}) {
      CHECK(std::filesystem::exists(dir + "/" + name + ext));
    }
    const nlohmann::json side = nlohmann::json::parse(readFile(dir + "/" + name + ".json"));
    CHECK(side["grid"]["nx"] == 21);
    CHECK(side["grid"]["ny"] == 21);
    CHECK(side["backend"] == (backendInfo().cuda_devices > 0 ? "cuda" : "omp"));  // --backend auto
    CHECK(side["compute_seconds"].get<double>() >= 0.0);
    CHECK(side["threads"].get<int>() >= 1);
    CHECK(side["mode"] == "pursuit");
    const std::string csv = readFile(dir + "/" + name + ".csv");
    CHECK(csv.rfind("x,y,time\n", 0) == 0);
    std::size_t lines = 0, empty = 0;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      ++lines;
      empty += line.back() == ',';
    }
    CHECK(lines == 21 * 21);
    CHECK(empty == 5);  // the ball's cell and its 4 neighbours 0.1 m away: within 0.09 + 0.0215 m
  }
}

TEST_CASE("heatmap --json prints the sidecars", "[cli][heatmap]") {
  const TempDir tmp("heatmap_json");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("heatmap --json --grid 0:1:0:1 --res 0.5 --backend serial --out " + dir);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["maps"].size() == 2);  // the paper's 0.5 and 1.5 m/s
  CHECK(j["maps"][0]["ball_vel"][1] == 0.5);
  CHECK(j["maps"][1]["ball_vel"][1] == 1.5);
  CHECK(j["maps"][0]["backend"] == "serial");
}

TEST_CASE("heatmap refuses bad grids and an absent CUDA device", "[cli][heatmap]") {
  const TempDir tmp("heatmap_bad");
  const std::string& dir = tmp.string();
  const RunResult grid = runSsltool("heatmap --grid 1:0:0:1 --out " + dir);
  CHECK(grid.exit_code == 2);
  CHECK_THAT(grid.err, Catch::StartsWith("ssltool heatmap: error: --grid: "));
  const RunResult words = runSsltool("heatmap --grid a:b:c:d --out " + dir);
  CHECK(words.exit_code == 2);
  CHECK(words.err == "ssltool heatmap: error: --grid: expected XMIN:XMAX:YMIN:YMAX, got 'a:b:c:d'\n");
  const RunResult vel = runSsltool("heatmap --ball-vel 1 --out " + dir);
  CHECK(vel.exit_code == 2);
  CHECK(vel.err == "ssltool heatmap: error: --ball-vel: expected two numbers, got '1'\n");
  if (backendInfo().cuda_devices == 0) {
    const RunResult cuda = runSsltool("heatmap --backend cuda --grid 0:1:0:1 --res 0.5 --out " + dir);
    CHECK(cuda.exit_code == 1);
    CHECK_THAT(cuda.err, Catch::StartsWith("ssltool heatmap: error: --backend cuda: "));
  }
  CHECK(std::filesystem::is_empty(dir));  // nothing written by the refused runs
}

TEST_CASE("heatmap --backend cuda runs where a device answers", "[cli][heatmap][cuda]") {
  const BackendInfo info = backendInfo();
  if (info.cuda_devices == 0) {
    WARN("skipped: " << (info.cuda_compiled ? "no CUDA device answers (" + info.cuda_status + ")"
                                            : std::string("this build has no CUDA backend")));
    return;
  }
  const TempDir tmp("heatmap_cuda");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("heatmap --json --grid 0:1:0:1 --res 0.5 --backend cuda --out " + dir);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["maps"].size() == 2);
  CHECK(j["maps"][0]["backend"] == "cuda");
  CHECK(j["maps"][0]["threads"] == 9);  // one device thread per cell
  CHECK(j["maps"][0]["cells_with_time"] == 8);  // all but the ball's cell
}

}  // namespace ssl::test

namespace ssl::test {

TEST_CASE("heatmap shows a progress line on a terminal only", "[cli][heatmap]") {
  const TempDir tmp("heatmap_progress");
  const std::string& dir = tmp.string();
  // A map that takes more than a second on two cores (the line appears after one): the whole field
  // at 1.2 cm in best mode, whose interception half is never warm-started (4.4 s in December 2026;
  // pursuit alone, warm-started, takes 0.7 s at 1.5 cm).
  const std::string args = "heatmap --backend omp --full-field --res 0.012 --mode best --ball-vel 1,1 --out " + dir;
  // `script` gives the command a terminal; its output is what the terminal showed.
  const std::string log = dir + "/tty.log";
  const std::string command = std::string("script -qec \"'") + SSLTOOL_BINARY + "' " + args + "\" " + log +
                              " >/dev/null 2>&1 </dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  CHECK_THAT(s.str(), Catch::Contains("ssltool heatmap: best_vx1.00_vy1.00: "));
  CHECK_THAT(s.str(), Catch::Contains("%"));
  // Not a terminal: silent on stderr (a small map will do).
  const RunResult piped = runSsltool("heatmap --backend omp --ball-vel 1,1 --out " + dir);
  CHECK(piped.exit_code == 0);
  CHECK(piped.err.empty());
}

}  // namespace ssl::test
