#include "ssltool/imu/imu_csv.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {

TEST_CASE("parseYawCsv reads rows with and without vision", "[imu][csv]") {
  const std::string text =
      "t,robot_id,imu_yaw,vision_yaw\r\n"
      "0.0,3,3.1,-3.1\r\n"
      "\n"
      " 0.0135 , 3 , 3.0 ,\n"
      "0.01,1,-1.5e-1,2\n";
  const std::vector<YawSample> rows = parseYawCsv(text, "--input log.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].t_s == 0.0);
  CHECK(rows[0].robot_id == 3);
  CHECK(rows[0].imu_yaw_rad == 3.1);
  CHECK(rows[0].vision_yaw_rad == -3.1);
  CHECK(rows[0].vision_seen);
  CHECK(rows[1].t_s == 0.0135);
  CHECK_FALSE(rows[1].vision_seen);
  CHECK(std::isnan(rows[1].vision_yaw_rad));
  CHECK(rows[2].robot_id == 1);  // another robot's clock is separate: 0.01 after 0.0135 is fine
  CHECK(rows[2].imu_yaw_rad == -0.15);
  CHECK(rows[2].vision_yaw_rad == 2.0);
}

TEST_CASE("parseYawCsv takes the columns in any order", "[imu][csv]") {
  const std::vector<YawSample> rows = parseYawCsv("vision_yaw,imu_yaw,robot_id,t\n0.5,0.25,2,1.5\n", "x");
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].t_s == 1.5);
  CHECK(rows[0].robot_id == 2);
  CHECK(rows[0].imu_yaw_rad == 0.25);
  CHECK(rows[0].vision_yaw_rad == 0.5);
}

TEST_CASE("parseYawCsv errors name the label line and column", "[imu][csv]") {
  const std::string header = "t,robot_id,imu_yaw,vision_yaw\n";
  const std::string good = "0.0,1,0,0\n0.1,1,0,0\n0.2,1,0,0\n0.3,1,0,0\n0.4,1,0,0\n";
  // Header on line 1, five good rows on lines 2 to 6, the bad one on line 7.
  CHECK_THROWS_MATCHES(parseYawCsv(header + good + "0.5,1,abc,0\n", "--input log.csv"), InputError,
                       Catch::Message("--input log.csv: line 7: imu_yaw: expected a number, got 'abc'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5,1,0,inf\n", "x"), InputError,
                       Catch::Message("x: line 2: vision_yaw: expected a finite number, got 'inf'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5,1,,0\n", "x"), InputError,
                       Catch::Message("x: line 2: imu_yaw: expected a number, got ''"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5x,1,0,0\n", "x"), InputError,
                       Catch::Message("x: line 2: t: expected a number, got '0.5x'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5,1.5,0,0\n", "x"), InputError,
                       Catch::Message("x: line 2: robot_id: expected a non-negative integer, got '1.5'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5,-2,0,0\n", "x"), InputError,
                       Catch::Message("x: line 2: robot_id: expected a non-negative integer, got '-2'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.5,1,0\n", "x"), InputError,
                       Catch::Message("x: line 2: expected 4 fields (t,robot_id,imu_yaw,vision_yaw), got 3"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.2,1,0,0\n0.3,2,0,0\n0.1,1,0,0\n", "x"), InputError,
                       Catch::Message("x: line 4: t: expected a time after 0.2 (the previous of robot 1, line 2), "
                                      "got '0.1'"));
  CHECK_THROWS_MATCHES(parseYawCsv(header + "0.2,1,0,0\n0.2,1,0,0\n", "x"), InputError,
                       Catch::Message("x: line 3: t: expected a time after 0.2 (the previous of robot 1, line 2), "
                                      "got '0.2'"));
}

TEST_CASE("times and yaws outside their bounds are refused", "[imu][csv][bounds]") {
  // t = -1e308 then 1e308: their difference overflowed and reached wrapAngle's SSL_DEMAND.
  CHECK_THROWS_MATCHES(parseYawCsv("t,robot_id,imu_yaw,vision_yaw\n-1e308,1,0,0\n1e308,1,0,0\n", "--input m.csv"),
                       InputError, Catch::Message("--input m.csv: line 2: t: expected at least -1e+10 s, got -1e+308"));
  CHECK_THROWS_MATCHES(parseImuCsv("t,robot_id,imu_yaw\n0,1,1e7\n", "--imu i.csv"), InputError,
                       Catch::Message("--imu i.csv: line 2: imu_yaw: expected at most 1e+06 rad, got 10000000"));
  CHECK_THROWS_MATCHES(parseVisionCsv("t,robot_id,vision_yaw\n2e10,1,0\n", "v"), InputError,
                       Catch::Message("v: line 2: t: expected at most 1e+10 s, got 20000000000"));
  // At the bounds themselves the rows are read, and a calibration over them is finite.
  const std::vector<YawSample> rows =
      parseYawCsv("t,robot_id,imu_yaw,vision_yaw\n-1e10,1,1e6,0.5\n0,1,0.1,0\n1e10,1,-1e6,0\n", "x");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].t_s == -1e10);
  CHECK(rows[2].imu_yaw_rad == -1e6);
  YawCalibrationOptions options;
  options.min_inliers = 2;
  for (const YawCalibration& c : calibrateYaw(rows, options)) {
    CHECK(std::isfinite(c.offset_rad));
    CHECK(std::isfinite(c.drift_rad_per_s));
  }
}

TEST_CASE("parseYawCsv errors on the header", "[imu][csv]") {
  CHECK_THROWS_MATCHES(parseYawCsv("t,robot_id,imu_yaw\n0,1,0\n", "--input log.csv"), InputError,
                       Catch::Message("--input log.csv: line 1: missing column 'vision_yaw', expected "
                                      "t,robot_id,imu_yaw,vision_yaw"));
  CHECK_THROWS_MATCHES(parseYawCsv("t,robot_id,imu_yaw,yaw\n", "x"), InputError,
                       Catch::Message("x: line 1: unknown column 'yaw', expected t,robot_id,imu_yaw,vision_yaw"));
  CHECK_THROWS_MATCHES(parseYawCsv("t,robot_id,t,imu_yaw,vision_yaw\n", "x"), InputError,
                       Catch::Message("x: line 1: column 't' appears twice"));
  CHECK_THROWS_MATCHES(parseYawCsv("", "x"), InputError,
                       Catch::Message("x: line 1: missing header, expected t,robot_id,imu_yaw,vision_yaw"));
  CHECK(parseYawCsv("t,robot_id,imu_yaw,vision_yaw\n", "x").empty());
}

TEST_CASE("parseImuCsv and parseVisionCsv read the two streams", "[imu][csv]") {
  const std::vector<ImuSample> imu = parseImuCsv("t,robot_id,imu_yaw\n0.000,0,1.0\n0.001,0,1.01\n", "--imu i.csv");
  REQUIRE(imu.size() == 2);
  CHECK(imu[1].t_s == 0.001);
  CHECK(imu[1].imu_yaw_rad == 1.01);
  const std::vector<VisionSample> vision = parseVisionCsv("t,robot_id,vision_yaw\n0.0,4,\n0.0135,4,-3\n", "v");
  REQUIRE(vision.size() == 2);
  CHECK_FALSE(vision[0].vision_seen);
  CHECK(vision[1].vision_seen);
  CHECK(vision[1].vision_yaw_rad == -3.0);
  CHECK_THROWS_MATCHES(parseImuCsv("t,robot_id,imu_yaw,vision_yaw\n", "--imu i.csv"), InputError,
                       Catch::Message("--imu i.csv: line 1: unknown column 'vision_yaw', expected t,robot_id,imu_yaw"));
  CHECK_THROWS_MATCHES(parseImuCsv("t,robot_id,imu_yaw\n0,0,\n", "i"), InputError,
                       Catch::Message("i: line 2: imu_yaw: expected a number, got ''"));
  CHECK_THROWS_MATCHES(parseVisionCsv("t,robot_id,vision_yaw\n1,4,0\n0.5,4,0\n", "v"), InputError,
                       Catch::Message("v: line 3: t: expected a time after 1 (the previous of robot 4, line 2), "
                                      "got '0.5'"));
}

TEST_CASE("writeYawCsv writes the matched log that parseYawCsv reads back", "[imu][csv]") {
  const test::TempDir temp("write_yaw_csv");
  const std::filesystem::path& dir = temp.path();
  const std::filesystem::path path = dir / "log.csv";
  const std::vector<YawSample> samples = {{0.0135, 3, 3.1, -3.1, true}, {0.02, 3, -0.25, 0.0, false}};
  writeYawCsv(path.string(), samples);
  // t with 6 decimals, yaws with 9, vision_yaw empty where vision did not see the robot.
  const std::string text = test::readFile(path);
  CHECK(text == "t,robot_id,imu_yaw,vision_yaw\n0.013500,3,3.100000000,-3.100000000\n0.020000,3,-0.250000000,\n");
  const std::vector<YawSample> back = parseYawCsv(text, "log.csv");
  REQUIRE(back.size() == 2);
  CHECK(back[0].vision_yaw_rad == -3.1);
  CHECK_FALSE(back[1].vision_seen);
}

}  // namespace ssl
