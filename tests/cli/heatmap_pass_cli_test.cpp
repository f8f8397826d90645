// End-to-end tests of `ssltool heatmap --function pass|shoot|dribble`: files, CSV columns, best
// points, errors.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {

const std::string kState = std::string(SSL_SOURCE_DIR) + "/data/states/pass_state.json";

}  // namespace

TEST_CASE("heatmap --function pass writes the field's four files with its parts", "[cli][heatmap][pass]") {
  const TempDir tmp("heatmap_pass");
  const std::string& dir = tmp.string();
  for (const std::string function : {"pass", "shoot", "dribble"}) {
    CAPTURE(function);
    const RunResult r =
        runSsltool("heatmap --function " + function + " --state " + kState + " --backend omp --threads 2 --out " + dir);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    for (const char* ext : {".png", ".svg", ".csv", ".json"}) CHECK(std::filesystem::exists(dir + "/" + function + ext));
    const nlohmann::json side = nlohmann::json::parse(readFile(dir + "/" + function + ".json"));
    // The playing area at 10 cm: 120 x 90 cells in Division A.
    CHECK(side["grid"]["nx"] == 120);
    CHECK(side["grid"]["ny"] == 90);
    CHECK(side["function"] == function);
    CHECK(side["backend"] == "omp");
    CHECK(side["carrier"] == 6);  // our robot nearest to the ball
    const std::string csv = readFile(dir + "/" + function + ".csv");
    const std::string header = csv.substr(0, csv.find('\n'));
    if (function == "pass") {
      CHECK(header == "x,y,score,margin,ball_time,receiver_time,interception_margin,shot_angle,kick_speed,chip,receiver");
    } else if (function == "shoot") {
      CHECK(header == "x,y,score,open_angle,goal_angle,direction,goal_distance,ball_time");
    } else {
      CHECK(header == "x,y,score,margin,carrier_time,opponent_time,shot_angle,distance");
    }
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 120 * 90);
  }
}

TEST_CASE("heatmap --best-points prints the best point of each area", "[cli][heatmap][pass]") {
  const TempDir tmp("heatmap_best");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("heatmap --function shoot --state " + kState + " --best-points --json --out " + dir);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["points"].is_array());
  REQUIRE(!j["points"].empty());
  for (const auto& p : j["points"]) {
    CHECK(p["pos"].size() == 2);
    CHECK(p["score"].get<double>() > 0.0);
    CHECK(p["score"].get<double>() <= 1.0);
    CHECK(p["parts"].contains("open_angle"));
    CHECK(p["area"].get<std::string>().find('-') != std::string::npos);
  }
  // The best of all comes first.
  CHECK(j["points"][0]["score"].get<double>() >= j["points"].back()["score"].get<double>());
  const RunResult text = runSsltool("heatmap --function shoot --state " + kState + " --best-points --out " + dir);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("front-") != std::string::npos);
}

TEST_CASE("heatmap pass fields refuse bad input with exit 2", "[cli][heatmap][pass]") {
  const TempDir tmp("heatmap_pass_bad");
  const std::string& dir = tmp.string();
  const RunResult no_state = runSsltool("heatmap --function pass --out " + dir);
  CHECK(no_state.exit_code == 2);
  CHECK(no_state.err.find("--state") != std::string::npos);
  const RunResult pursuit_option = runSsltool("heatmap --function pass --state " + kState + " --ball-vel 1,0 --out " + dir);
  CHECK(pursuit_option.exit_code == 2);
  CHECK(pursuit_option.err.find("--ball-vel: only with --function pursuit") != std::string::npos);
  CHECK(runSsltool("heatmap --function lob --state " + kState + " --out " + dir).exit_code == 2);
  const RunResult pursuit_state = runSsltool("heatmap --state " + kState + " --out " + dir);  // pursuit maps take none
  CHECK(pursuit_state.exit_code == 2);
  CHECK(pursuit_state.err.find("--state: only with --function pass, shoot or dribble") != std::string::npos);
  CHECK(runSsltool("heatmap --attack -x --out " + dir).exit_code == 2);
  std::ofstream(dir + "/no_ours.json") << R"({"ball": {"pos": [0, 0], "vel": [0, 0]}, "robots": []})";
  const RunResult no_ours = runSsltool("heatmap --function pass --state " + dir + "/no_ours.json --out " + dir);
  CHECK(no_ours.exit_code == 2);
  CHECK(no_ours.err.find("ours") != std::string::npos);
  const RunResult bad_carrier = runSsltool("heatmap --function pass --state " + kState + " --carrier 14 --out " + dir);
  CHECK(bad_carrier.exit_code == 2);
  CHECK(bad_carrier.err.find("--carrier 14") != std::string::npos);
  // Nothing was written by the failed runs.
  CHECK_FALSE(std::filesystem::exists(dir + "/pass.csv"));
}

}  // namespace ssl::test
