// End-to-end tests of `ssltool imu-calib`: calibration from a generated log, --write-params,
// --convert-target, bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/synth/synthetic_imu_log.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {

TEST_CASE("imu-calib calibrates each robot of a generated log", "[cli][imu]") {
  const TempDir tmp("imu_cli");
  const std::string& dir = tmp.string();
  std::mt19937_64 rng(3);
  // Robot 1 near +π so that wrapping matters; robot 4 ordinary.
  const std::vector<RobotTruth> robots = {randomRobot(1, kPi - 0.01, 0.002, rng), randomRobot(4, 0.7, -0.001, rng)};
  ImuLogConfig config;
  config.duration_s = 20.0;
  config.gap_start_s = 5.0;
  const ImuLog log = generateImuLog(config, robots, 11);
  {
    std::ofstream csv(dir + "/log.csv");
    csv << "t,robot_id,imu_yaw,vision_yaw\n";
    for (const YawSample& s : log.matched) {
      csv << fmt::format("{:.6f},{},{:.9f},{}\n", s.t_s, s.robot_id, s.imu_yaw_rad,
                         s.vision_seen ? fmt::format("{:.9f}", s.vision_yaw_rad) : "");
    }
  }
  const RunResult r = runSsltool("imu-calib --json --input " + dir + "/log.csv --write-params " + dir +
                                 "/calib.json --plot " + dir + "/delta.png");
  REQUIRE(r.exit_code == 0);
  CHECK(std::filesystem::file_size(dir + "/delta.png") > 1000);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["robots"].size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& c = j["robots"][k];
    CAPTURE(k);
    CHECK(c["robot_id"] == robots[k].robot_id);
    CHECK(c["status"] == "ok");
    // Δθ at the first seen sample, against the truth there (the matched samples' time base).
    const double truth = wrapAngle(robots[k].delta(c["t_first_s"].get<double>()));
    CHECK(std::abs(wrapAngle(c["offset_rad"].get<double>() - truth)) < 0.2 * kDeg);
    CHECK(c["drift_rad_per_s"].get<double>() == Approx(robots[k].drift_rad_per_s).epsilon(0.05));
    CHECK(c["outliers"].get<int>() > 0);
  }
  // The target conversion with robot 4's latest offset: θ_IMU = wrap(θ_SSL + Δθ_end).
  const RunResult conv = runSsltool("imu-calib --convert-target 3.0 --robot 1 --calib " + dir + "/calib.json");
  REQUIRE(conv.exit_code == 0);
  const double expected = wrapAngle(3.0 + j["robots"][0]["offset_end_rad"].get<double>());
  CHECK(nlohmann::json::parse(conv.out)["theta_imu"].get<double>() == Approx(expected).margin(1e-12));
}

TEST_CASE("imu-calib refuses bad input with one line and no file", "[cli][imu]") {
  const TempDir tmp("imu_bad");
  const std::string& dir = tmp.string();
  {
    std::ofstream csv(dir + "/bad.csv");
    csv << "t,robot_id,imu_yaw,vision_yaw\n0.0,1,0.5,0.4\n0.1,1,abc,0.4\n";
  }
  const RunResult bad = runSsltool("imu-calib --input " + dir + "/bad.csv --write-params " + dir + "/out.json");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err == "ssltool imu-calib: error: --input " + dir + "/bad.csv: line 3: imu_yaw: expected a number, got 'abc'\n");
  CHECK_FALSE(std::filesystem::exists(dir + "/out.json"));
  const RunResult none = runSsltool("imu-calib");
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Catch::Contains("expected either --input FILE or both --imu FILE and --vision FILE"));
  const RunResult conv = runSsltool("imu-calib --convert-target 1 --robot 9 --calib " + dir + "/absent.json");
  CHECK(conv.exit_code == 2);
}

}  // namespace ssl::test

namespace ssl::test {

TEST_CASE("imu-calib --trackline-sim reports both cases and plots the paths", "[cli][imu]") {
  const TempDir tmp("imu_trackline");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("imu-calib --trackline-sim --json --plot " + dir + "/trackline.svg");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // The paper's observation: planning the angle on the robot from the IMU keeps closer to the line.
  CHECK(j["imu"]["max_offset_m"].get<double>() < j["vision"]["max_offset_m"].get<double>());
  CHECK(std::filesystem::exists(dir + "/trackline.svg"));
}

TEST_CASE("imu-calib --generate-log writes a log that calibrates back to its truth", "[cli][imu]") {
  const TempDir tmp("imu_generate");
  const std::string& dir = tmp.string();
  const RunResult gen = runSsltool("imu-calib --generate-log " + dir + "/log.csv --seed 5");
  REQUIRE(gen.exit_code == 0);
  CHECK_THAT(gen.out, Catch::StartsWith("robot 0: true offset 0.30000 rad"));
  const RunResult cal = runSsltool("imu-calib --json --input " + dir + "/log.csv");
  REQUIRE(cal.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(cal.out);
  REQUIRE(j["robots"].size() == 3);
  // Offsets at the first seen sample (about 1/74 s + latency after t = 0: drift moves them < 1e-4 rad).
  const double truth[] = {0.3, kPi - 0.02, -kPi + 0.05};
  for (std::size_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(std::abs(wrapAngle(j["robots"][k]["offset_rad"].get<double>() - truth[k])) < 0.2 * kDeg);
  }
}

}  // namespace ssl::test
