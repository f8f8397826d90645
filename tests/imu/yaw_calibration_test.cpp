#include "ssltool/imu/yaw_calibration.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/synth/synthetic_imu_log.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;


constexpr double kExact_rad = 1e-12;
constexpr double kOffsetTol_rad = 0.2 * kDeg;  // issue 6: offset within 0.2°
constexpr double kDriftRelTol = 0.05;          // issue 6: drift within 5 %
constexpr double kLatencyTol_s = 0.002;        // issue 6: latency within 2 ms
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

YawSample sample(double t_s, int id, double imu_rad, double vision_rad) { return {t_s, id, imu_rad, vision_rad, true}; }

/// Truth Δθ at a matched sample's stamp: the IMU was read at stamp − latency.
double truthDelta(const RobotTruth& r, double stamp_s, double latency_s) { return r.delta(stamp_s - latency_s); }

/// Checks one calibration against the generator's truth.
void checkAgainstTruth(const YawCalibration& cal, const RobotTruth& truth, const ImuLog& log,
                       double latency_s) {
  CAPTURE(cal.robot_id, truth.offset_rad, truth.drift_rad_per_s, cal.offset_rad, cal.drift_rad_per_s);
  REQUIRE(cal.status == YawCalibrationStatus::ok);
  const double offset_error = angleDifference(cal.offset_rad, truthDelta(truth, cal.t_first_s, latency_s));
  const double end_error = angleDifference(cal.offset_end_rad, truthDelta(truth, cal.t_last_s, latency_s));
  CHECK(offset_error == approx(0.0, kOffsetTol_rad));
  CHECK(end_error == approx(0.0, kOffsetTol_rad));
  CHECK(cal.drift_rad_per_s == approx(truth.drift_rad_per_s, kDriftRelTol * std::abs(truth.drift_rad_per_s)));
  CHECK(cal.offset_deg == approx(cal.offset_rad / kDeg, 1e-9));
  std::size_t seen = 0;
  for (const YawSample& s : log.matched) seen += s.robot_id == cal.robot_id && s.vision_seen ? 1 : 0;
  CHECK(cal.samples == seen);
  // Every flip is caught; a misdetection landing within the gate of the truth is not (a few per
  // cent of them), and a few noise tails are rejected: slack 1 % of the samples plus 3.
  const double corrupted = static_cast<double>(log.corrupted.at(cal.robot_id));
  CHECK(static_cast<double>(cal.outliers) == approx(corrupted, 0.01 * static_cast<double>(seen) + 3.0));
  // The residual RMS is the noise of both sensors: √(0.5² + 1²)° ≈ 1.12°, a little less once trimmed.
  CHECK(cal.rms_rad == approx(1.12 * kDeg, 0.2 * kDeg));
}

}  // namespace

TEST_CASE("calibrateYaw keeps an offset alternating across pi near pi", "[imu][calibration]") {
  // Δθ = 3.1, −3.1, 3.1, −3.1: unwrapped 3.1 and 2π − 3.1, whose mean is exactly π (not 0).
  const std::vector<YawSample> samples = {sample(0.0, 2, 3.1, 0.0), sample(1.0, 2, -3.0, 0.1),
                                          sample(2.0, 2, 0.05, -3.05), sample(3.0, 2, -3.1, 0.0)};
  YawCalibrationOptions options;
  options.fit_drift = false;
  const std::vector<YawCalibration> cal = calibrateYaw(samples, options);
  REQUIRE(cal.size() == 1);
  CHECK(cal[0].robot_id == 2);
  REQUIRE(cal[0].status == YawCalibrationStatus::ok);
  CHECK(std::abs(cal[0].offset_rad) == approx(kPi, 1e-9));
  CHECK(cal[0].drift_rad_per_s == 0.0);
  CHECK(cal[0].samples == 4);
  CHECK(cal[0].outliers == 0);
  // Residuals ±(π − 3.1) around π.
  CHECK(cal[0].rms_rad == approx(kPi - 3.1, 1e-9));
  CHECK_FALSE(cal[0].has_latency);
}

TEST_CASE("calibrateYaw fits a drift that crosses pi by hand", "[imu][calibration]") {
  // Δθ = π − 0.02, π + 0.02 (written −π + 0.02), π at t = 0, 1, 2 s. Least squares on the unwrapped
  // values: slope = (−1·(−0.02) + 0 + 1·0)/2 = 0.01 rad/s, mean π at t = 1, so a = π − 0.01 and
  // Δθ(2) = π + 0.01, wrapped to −π + 0.01.
  const std::vector<YawSample> samples = {sample(0.0, 1, kPi - 0.02, 0.0), sample(1.0, 1, 0.5, 0.5 + kPi - 0.02),
                                          sample(2.0, 1, kPi - 1.0, -1.0)};
  const std::vector<YawCalibration> cal = calibrateYaw(samples, YawCalibrationOptions{});
  REQUIRE(cal.size() == 1);
  REQUIRE(cal[0].status == YawCalibrationStatus::ok);
  CHECK(cal[0].offset_rad == approx(kPi - 0.01, 1e-9));
  CHECK(cal[0].offset_end_rad == approx(-kPi + 0.01, 1e-9));
  CHECK(cal[0].drift_rad_per_s == approx(0.01, 1e-9));
  CHECK(cal[0].t_first_s == 0.0);
  CHECK(cal[0].t_last_s == 2.0);
  CHECK(cal[0].outliers == 0);
}

TEST_CASE("calibrateYaw rejects a 180 degree flip and a misdetection", "[imu][calibration]") {
  // Ten samples with Δθ = −3.13 ± 0.001 (alternating), vision flipped at the fourth and misread
  // at the eighth: those two are the outliers, the offset stays −3.13 (the ± cancel, slope ≈ 0).
  std::vector<YawSample> samples;
  for (int i = 0; i < 10; ++i) {
    const double t_s = 0.1 * i, vision = 0.3 * i;
    const double delta = -3.13 + (i % 2 == 0 ? 0.001 : -0.001);
    samples.push_back(sample(t_s, 5, vision + delta, vision));
  }
  samples[3].vision_yaw_rad += kPi;
  samples[7].vision_yaw_rad += 1.0;
  YawCalibrationOptions options;
  options.fit_drift = false;
  const std::vector<YawCalibration> cal = calibrateYaw(samples, options);
  REQUIRE(cal.size() == 1);
  REQUIRE(cal[0].status == YawCalibrationStatus::ok);
  CHECK(cal[0].outliers == 2);
  CHECK(cal[0].samples == 10);
  // Inliers: the five even i at −3.129 and the odd i = 1, 5, 9 at −3.131; the offset is their mean.
  CHECK(cal[0].offset_rad == approx((5.0 * -3.129 + 3.0 * -3.131) / 8.0, 1e-9));
}

TEST_CASE("calibrateYaw reports robots with too few samples", "[imu][calibration]") {
  const std::vector<YawSample> samples = {sample(0.0, 7, 0.1, 0.0), sample(1.0, 7, 0.1, 0.0),
                                          {0.0, 3, 0.2, kNaN, false}, sample(0.0, 4, 0.3, 0.0),
                                          sample(0.5, 4, 0.3, 0.0), sample(1.0, 4, 0.3, 0.0)};
  const std::vector<YawCalibration> cal = calibrateYaw(samples, YawCalibrationOptions{});
  REQUIRE(cal.size() == 3);
  CHECK(cal[0].robot_id == 3);  // sorted by id; never seen
  CHECK(cal[0].status == YawCalibrationStatus::too_few_samples);
  CHECK(cal[0].samples == 0);
  CHECK(std::isnan(cal[0].offset_rad));
  CHECK(cal[1].robot_id == 4);
  CHECK(cal[1].status == YawCalibrationStatus::ok);
  CHECK(cal[1].offset_rad == approx(0.3, kExact_rad));
  CHECK(cal[1].drift_rad_per_s == approx(0.0, kExact_rad));
  CHECK(cal[2].robot_id == 7);  // two samples under min_inliers = 3
  CHECK(cal[2].status == YawCalibrationStatus::too_few_samples);
  CHECK(cal[2].samples == 2);
  CHECK(std::isnan(cal[2].drift_rad_per_s));
}

TEST_CASE("YawCalibrationOptions validate names the field", "[imu][calibration]") {
  YawCalibrationOptions options;
  options.outlier_mad_factor = -1.0;
  CHECK_THROWS_MATCHES(calibrateYaw({}, options), InputError,
                       Catch::Message("outlier_mad_factor: expected a positive number, got -1"));
  options = {};
  options.min_inliers = 1;
  CHECK_THROWS_MATCHES(options.validate(), InputError, Catch::Message("min_inliers: expected at least 2, got 1"));
  options = {};
  options.outlier_floor_rad = 4.0;
  CHECK_THROWS_AS(options.validate(), InputError);
}

TEST_CASE("calibrateYaw on a generated log with offsets near plus and minus pi", "[imu][calibration]") {
  std::mt19937_64 rng(11);
  // Robot 0 crosses +π after 5 s, robot 1 crosses −π after 10 s; 2 and 3 stay clear of it.
  const std::vector<RobotTruth> robots = {
      randomRobot(0, kPi - 0.01, 0.002, rng), randomRobot(1, -kPi + 0.02, -0.002, rng),
      randomRobot(2, 0.7, 0.002, rng), randomRobot(3, -2.0, -0.0015, rng)};
  const ImuLogConfig config;
  const ImuLog log = generateImuLog(config, robots, 12);
  const std::vector<YawCalibration> cal = calibrateYaw(log.matched, YawCalibrationOptions{});
  REQUIRE(cal.size() == robots.size());
  for (std::size_t i = 0; i < robots.size(); ++i) {
    CHECK(cal[i].robot_id == robots[i].robot_id);
    checkAgainstTruth(cal[i], robots[i], log, config.latency_s);
  }
}

TEST_CASE("calibrateYaw property: random offsets and drifts", "[imu][calibration][property]") {
  const std::uint64_t count = test::propertyCount(4), seed = test::propertySeed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-kPi, kPi), drift(0.001, 0.003), sign(-1.0, 1.0);
  ImuLogConfig config;
  config.duration_s = 60.0;
  for (std::uint64_t run = 0; run < count; ++run) {
    std::vector<RobotTruth> robots;
    for (int id = 0; id < 2; ++id) {
      robots.push_back(randomRobot(id, offset(rng), drift(rng) * (sign(rng) < 0 ? -1.0 : 1.0), rng));
    }
    const ImuLog log = generateImuLog(config, robots, rng());
    const std::vector<YawCalibration> cal = calibrateYaw(log.matched, YawCalibrationOptions{});
    CAPTURE(seed, run);
    REQUIRE(cal.size() == robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) checkAgainstTruth(cal[i], robots[i], log, config.latency_s);
  }
}

TEST_CASE("matchStreams interpolates the IMU yaw across pi", "[imu][match]") {
  // IMU of robot 1: 3.0 at 0 s, −3.1 at 0.01 s (a turn of 2π − 6.1 = 0.1832 rad across π).
  // Vision stamped 0.025 s with latency 0.02 s reads the IMU at 0.005 s, halfway:
  // 3.0 + 0.0916 = π − 0.05.
  const std::vector<ImuSample> imu = {{0.0, 1, 3.0}, {0.01, 1, -3.1}, {0.2, 1, 0.0}};
  const std::vector<VisionSample> vision = {{0.025, 1, 0.4, true},  {0.015, 1, 0.1, true},  // before the IMU
                                            {0.026, 1, kNaN, false}, {0.1, 1, 0.0, true},   // in a 0.19 s gap
                                            {0.025, 9, 0.0, true}};                       // no IMU
  const std::vector<YawSample> matched = matchStreams(imu, vision, 0.02);
  REQUIRE(matched.size() == 2);
  CHECK(matched[0].t_s == 0.025);
  CHECK(matched[0].robot_id == 1);
  CHECK(matched[0].imu_yaw_rad == approx(kPi - 0.05, 1e-12));
  CHECK(matched[0].vision_yaw_rad == 0.4);
  CHECK(matched[0].vision_seen);
  CHECK_FALSE(matched[1].vision_seen);  // unseen samples pass through, yaw NaN
  CHECK(std::isnan(matched[1].vision_yaw_rad));
  CHECK(matched[1].imu_yaw_rad == approx(3.0 + 0.6 * (2.0 * kPi - 6.1), 1e-12));  // at 0.006 s
}

TEST_CASE("estimateVisionLatency finds the generated latency", "[imu][latency]") {
  std::mt19937_64 rng(21);
  const std::vector<RobotTruth> robots = {randomRobot(0, 1.0, 0.002, rng),
                                                randomRobot(1, -kPi + 0.01, -0.002, rng)};
  ImuLogConfig config;
  config.duration_s = 30.0;
  config.with_streams = true;
  const ImuLog log = generateImuLog(config, robots, 22);
  for (const RobotTruth& r : robots) {
    std::vector<double> imu_t, imu_yaw, vision_t, vision_yaw;
    for (const ImuSample& s : log.imu) {
      if (s.robot_id != r.robot_id) continue;
      imu_t.push_back(s.t_s);
      imu_yaw.push_back(s.imu_yaw_rad);
    }
    for (const VisionSample& s : log.vision) {
      if (s.robot_id != r.robot_id || !s.vision_seen) continue;
      vision_t.push_back(s.t_s);
      vision_yaw.push_back(s.vision_yaw_rad);
    }
    const double latency_s = estimateVisionLatency(imu_t, imu_yaw, vision_t, vision_yaw, 0.15, 0.002);
    CAPTURE(r.robot_id);
    CHECK(latency_s == approx(config.latency_s, kLatencyTol_s));
  }
}

TEST_CASE("calibrateYawStreams runs latency matching and fit end to end", "[imu][latency][calibration]") {
  std::mt19937_64 rng(31);
  const std::vector<RobotTruth> robots = {randomRobot(0, kPi - 0.005, 0.002, rng),
                                                randomRobot(3, -0.4, -0.002, rng)};
  ImuLogConfig config;
  config.with_streams = true;
  config.latency_s = 0.0613;
  const ImuLog log = generateImuLog(config, robots, 32);
  const std::vector<YawCalibration> cal = calibrateYawStreams(log.imu, log.vision, YawCalibrationOptions{}, 0.15, 0.002);
  REQUIRE(cal.size() == 2);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    CAPTURE(i);
    REQUIRE(cal[i].status == YawCalibrationStatus::ok);
    CHECK(cal[i].has_latency);
    CHECK(cal[i].latency_s == approx(config.latency_s, kLatencyTol_s));
    const double offset_error = angleDifference(cal[i].offset_rad, truthDelta(robots[i], cal[i].t_first_s, config.latency_s));
    CHECK(offset_error == approx(0.0, kOffsetTol_rad));
    CHECK(cal[i].drift_rad_per_s == approx(robots[i].drift_rad_per_s, kDriftRelTol * 0.002));
  }
}

TEST_CASE("estimateVisionLatency refuses bad ranges and a robot that does not turn", "[imu][latency]") {
  std::vector<double> imu_t, imu_yaw, vision_t, vision_yaw;
  for (int i = 0; i <= 2000; ++i) {
    imu_t.push_back(0.001 * i);
    imu_yaw.push_back(0.5);
  }
  for (int k = 0; k < 140; ++k) {
    vision_t.push_back(0.2 + 0.0135 * k);
    vision_yaw.push_back(0.1);
  }
  CHECK_THROWS_MATCHES(estimateVisionLatency(imu_t, imu_yaw, vision_t, vision_yaw, 0.0, 0.001), InputError,
                       Catch::Message("max latency: expected a positive number of seconds, got 0"));
  CHECK_THROWS_AS(estimateVisionLatency(imu_t, imu_yaw, vision_t, vision_yaw, 0.1, 0.2), InputError);
  // The scan's latencies are capped (core/bounds.hpp): 1e300 s at 1 ms steps would never end.
  CHECK_THROWS_MATCHES(estimateVisionLatency(imu_t, imu_yaw, vision_t, vision_yaw, 1e300, 0.001), InputError,
                       Catch::Message("max latency: latencies to try (max latency / step): 1e+303, more than the cap "
                                      "of 1e+06 (docs/bounds.md)"));
  CHECK_THROWS_MATCHES(
      estimateVisionLatency(imu_t, imu_yaw, vision_t, vision_yaw, 0.1, 0.01), InputError,
      Catch::Message("latency: the yaw rate never varies (the robot does not turn), so no latency can be seen"));
  const std::vector<double> few_t(vision_t.begin(), vision_t.begin() + 5), few_yaw(5, 0.1);
  CHECK_THROWS_AS(estimateVisionLatency(imu_t, imu_yaw, few_t, few_yaw, 0.1, 0.01), InputError);
}

}  // namespace ssl
