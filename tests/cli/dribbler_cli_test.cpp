// End-to-end tests of `ssltool dribbler-sim`: the default runs, JSON, CSV, plots, sweeps, errors.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {

TEST_CASE("dribbler-sim --json gives one run per default M with every parameter", "[cli][dribbler]") {
  const RunResult r = runSsltool("dribbler-sim --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["runs"].size() == 3);
  CHECK(j["runs"][0]["M"] == 0.05);
  CHECK(j["runs"][2]["M"] == 0.25);
  for (const char* key : {"m", "k1", "k2", "c1", "c2", "v0", "f", "dt", "t_end", "max_gap", "bounces", "x1_peak",
                          "x1_steady", "settle_time"}) {
    CAPTURE(key);
    CHECK(j["runs"][1].contains(key));
  }
  CHECK(j["runs"][0]["max_gap"].get<double>() < j["runs"][2]["max_gap"].get<double>());
}

TEST_CASE("dribbler-sim writes its CSV and Fig. 2", "[cli][dribbler]") {
  const TempDir tmp("dribbler");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("dribbler-sim --t-end 0.1 --M 0.05,0.1 --csv " + dir + "/run.csv --plot " + dir + "/fig2.png");
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/run.csv");
  std::string header;
  std::getline(in, header);
  CHECK(header == "t,M,x1,x2,v1,v2,contact");
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  CHECK(lines >= 2 * 1001);  // two runs of 1000 steps plus their switches
  CHECK(std::filesystem::file_size(dir + "/fig2.png") > 1000);
}

TEST_CASE("dribbler-sim sweeps in two dimensions and plots a heatmap", "[cli][dribbler]") {
  const TempDir tmp("dribbler_sweep");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("dribbler-sim --json --t-end 0.5 --sweep M=0.05:0.25:3 --sweep c2=10:30:2 --plot " +
                                 dir + "/sweep.svg");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["runs"].size() == 6);
  CHECK(j["runs"][5]["M"] == 0.25);
  CHECK(j["runs"][5]["c2"] == 30.0);
  CHECK(std::filesystem::exists(dir + "/sweep.svg"));
}

TEST_CASE("dribbler-sim --pivot reduces the bar and runs it", "[cli][dribbler]") {
  const RunResult r = runSsltool("dribbler-sim --pivot --t-end 0.2");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("pivot bar: I = 0.00012 kg*m^2 about the pivot -> M = 0.075 kg, k2 = 100 N/m"));
}

TEST_CASE("dribbler-sim refuses bad input with exit 2", "[cli][dribbler]") {
  const RunResult mass = runSsltool("dribbler-sim --M 0.1,-0.2");
  CHECK(mass.exit_code == 2);
  CHECK(mass.err == "ssltool dribbler-sim: error: --M: expected a positive number, got -0.2\n");
  const RunResult k = runSsltool("dribbler-sim --k2 0");
  CHECK(k.exit_code == 2);
  CHECK(k.err == "ssltool dribbler-sim: error: --k2: expected a positive number, got 0\n");
  const RunResult dt = runSsltool("dribbler-sim --dt -1e-4");
  CHECK(dt.exit_code == 2);
  const RunResult sweep = runSsltool("dribbler-sim --sweep k1=2:1:3");
  CHECK(sweep.exit_code == 2);
  CHECK(sweep.err == "ssltool dribbler-sim: error: --sweep k1=2:1:3: START 2 is after STOP 1\n");
  const RunResult n = runSsltool("dribbler-sim --sweep k1=1:2:0");
  CHECK(n.exit_code == 2);
  const RunResult pivot = runSsltool("dribbler-sim --pivot --contact-distance 0");
  CHECK(pivot.exit_code == 2);
}

}  // namespace ssl::test
