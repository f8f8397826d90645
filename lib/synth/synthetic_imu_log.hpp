// Synthetic IMU/vision yaw logs with known truth: for the imu tests, and for `ssltool imu-calib
// --generate-log` (a log to try the calibration on).
//
// Per robot the true yaw θ(t) turns with a varying rate ω(t) = spin + Σ A·sin(2πf·t + φ) (two
// terms, integrated in closed form). The IMU reads θ(t) + offset + drift·t + noise at imu_rate_hz;
// vision frames arrive at vision_rate_hz (stamp t, small jitter) and show θ(t − latency) + noise,
// with random dropouts and one gap unseen, and a fraction of 180° flips and of misdetections
// (a uniform random yaw). Times in s, angles in rad. Seeded: one seed gives one log.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <vector>

#include "ssltool/core/angles.hpp"
#include "ssltool/imu/yaw_calibration.hpp"

namespace ssl {


struct RobotTruth {
  int robot_id = 0;
  double offset_rad = 0.0;       // Δθ at IMU time 0
  double drift_rad_per_s = 0.0;  // dΔθ/dt
  double yaw0_rad = 0.0;
  double spin_rad_per_s = 0.0;
  std::array<double, 2> amplitude_rad_per_s{};
  std::array<double, 2> frequency_hz{};
  std::array<double, 2> phase_rad{};

  /// True yaw θ(t), unwrapped.
  double yaw(double t_s) const {
    double yaw = yaw0_rad + spin_rad_per_s * t_s;
    for (std::size_t k = 0; k < 2; ++k) {
      const double w = 2.0 * kPi * frequency_hz[k];
      yaw += amplitude_rad_per_s[k] / w * (std::cos(phase_rad[k]) - std::cos(w * t_s + phase_rad[k]));
    }
    return yaw;
  }
  /// Δθ = θ^IMU − θ^SSL at IMU time t, unwrapped.
  double delta(double t_s) const { return offset_rad + drift_rad_per_s * t_s; }
};

/// A robot with the given calibration truth and a random turning motion.
inline RobotTruth randomRobot(int robot_id, double offset_rad, double drift_rad_per_s, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi), spin(-1.0, 1.0), amplitude(1.5, 4.0), frequency(0.2, 1.2);
  RobotTruth r;
  r.robot_id = robot_id;
  r.offset_rad = offset_rad;
  r.drift_rad_per_s = drift_rad_per_s;
  r.yaw0_rad = angle(rng);
  r.spin_rad_per_s = spin(rng);
  for (std::size_t k = 0; k < 2; ++k) {
    r.amplitude_rad_per_s[k] = amplitude(rng);
    r.frequency_hz[k] = frequency(rng);
    r.phase_rad[k] = angle(rng);
  }
  return r;
}

struct ImuLogConfig {
  double duration_s = 60.0;
  double vision_rate_hz = 74.0;
  double vision_jitter_s = 0.001;  // uniform ± around each frame stamp
  double imu_rate_hz = 1000.0;
  double latency_s = 0.0347;
  double imu_noise_rad = 0.5 * kDeg;
  double vision_noise_rad = 1.0 * kDeg;
  double dropout_fraction = 0.1;
  double flip_fraction = 0.03;
  double outlier_fraction = 0.03;
  double gap_start_s = 20.0;  // one stretch unseen by vision
  double gap_length_s = 2.0;
  bool with_streams = false;  // also fill imu and vision (the 1 kHz stream is large)
};

struct ImuLog {
  std::vector<YawSample> matched;  // IMU at (stamp − latency) for each vision frame: matchStreams' truth
  std::vector<ImuSample> imu;      // only with_streams
  std::vector<VisionSample> vision;
  std::map<int, std::size_t> corrupted;  // flips + misdetections injected per robot
};

inline ImuLog generateImuLog(const ImuLogConfig& config, const std::vector<RobotTruth>& robots, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> imu_noise(0.0, config.imu_noise_rad), vision_noise(0.0, config.vision_noise_rad);
  std::uniform_real_distribution<double> unit(0.0, 1.0), any_yaw(-kPi, kPi);
  std::uniform_real_distribution<double> jitter(-config.vision_jitter_s, config.vision_jitter_s);
  ImuLog log;
  const auto imuYaw = [&](const RobotTruth& r, double t_s) {
    return wrapAngle(r.yaw(t_s) + r.delta(t_s) + imu_noise(rng));
  };
  for (const RobotTruth& r : robots) {
    if (config.with_streams) {
      const auto count = static_cast<std::size_t>(config.duration_s * config.imu_rate_hz);
      for (std::size_t i = 0; i <= count; ++i) {
        const double t_s = static_cast<double>(i) / config.imu_rate_hz;
        log.imu.push_back({t_s, r.robot_id, imuYaw(r, t_s)});
      }
    }
    std::size_t& corrupted = log.corrupted[r.robot_id];
    const double period_s = 1.0 / config.vision_rate_hz;
    for (double frame_s = config.latency_s + period_s; frame_s < config.duration_s; frame_s += period_s) {
      const double t_s = frame_s + jitter(rng);
      const double seen_s = t_s - config.latency_s;  // when the camera saw the robot
      const bool in_gap = t_s >= config.gap_start_s && t_s < config.gap_start_s + config.gap_length_s;
      const bool seen = !in_gap && unit(rng) >= config.dropout_fraction;
      double vision = std::numeric_limits<double>::quiet_NaN();
      if (seen) {
        vision = r.yaw(seen_s) + vision_noise(rng);
        const double corrupt = unit(rng);
        if (corrupt < config.flip_fraction) {
          vision += kPi;
          ++corrupted;
        } else if (corrupt < config.flip_fraction + config.outlier_fraction) {
          vision = any_yaw(rng);
          ++corrupted;
        }
        vision = wrapAngle(vision);
      }
      log.matched.push_back({t_s, r.robot_id, imuYaw(r, seen_s), vision, seen});
      if (config.with_streams) log.vision.push_back({t_s, r.robot_id, vision, seen});
    }
  }
  return log;
}

}  // namespace ssl
