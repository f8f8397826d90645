#include "ssltool/imu/trackline_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "ssltool/core/error.hpp"
#include "ssltool/core/param_loader.hpp"
#include "ssl_fw/angle_planner.hpp"
#include "ssl_fw/velocity_pid.hpp"
#include "ssl_fw/yaw_correction.hpp"

namespace ssl {
namespace {

constexpr double kOnLine_m = 0.01;            // the robot has reached the line at |y| < 1 cm
constexpr float kPidIntegratorLimit = 1.0f;   // m/s: the PID's integrator share of the drive command
constexpr float kPidOutputLimit = 6.0f;       // m/s: the drive command's limit (twice robot.v_max)

constexpr double kTwoPi = 2.0 * std::numbers::pi;

enum class Case { kVision, kImu };

// `a` wrapped to (−π, π].
double wrap(double a) {
  const double r = std::remainder(a, kTwoPi);
  return r <= -std::numbers::pi ? r + kTwoPi : r;
}

// v_F rotated into a frame at yaw `yaw_rad`: R(−yaw)·v.
void toRobotFrame(double vx_F, double vy_F, double yaw_rad, double& vx_R, double& vy_R) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  vx_R = c * vx_F + s * vy_F;
  vy_R = -s * vx_F + c * vy_F;
}

TracklineResult run(const TracklineParams& p, Case which) {
  const double h = 1.0 / p.imu_rate;  // simulation step = robot control period
  const std::size_t steps = static_cast<std::size_t>(std::llround(p.duration * p.imu_rate));
  const double vision_period = 1.0 / p.vision_rate;
  const double lag = 1.0 - std::exp(-h / p.actuator_tau);  // exact first-order step over h
  const ssl_fw::AnglePlannerLimits limits{static_cast<float>(p.omega_max), static_cast<float>(p.alpha_max)};
  const float offset_cal = static_cast<float>(p.imu_offset);  // Δθ from the calibration
  const float target_yaw_ssl = 0.0f;

  std::mt19937_64 rng(static_cast<std::uint64_t>(p.seed) * 2 + (which == Case::kImu ? 1 : 0));
  std::normal_distribution<double> unit(0.0, 1.0);

  // True state.
  double x = p.start_x, y = p.start_y, yaw = p.start_yaw;
  double vx_R = 0, vy_R = 0, w = 0;  // actual body velocity (robot frame) and yaw rate

  // Robot-side command state.
  double cmd_vx_R = 0, cmd_vy_R = 0;  // case A: body velocity from the last packet
  float cmd_w = 0.0f;                 // the yaw rate commanded now
  double vx_F_sent = 0, vy_F_sent = 0;  // case B: field velocity from the last packet
  float target_yaw_imu = ssl_fw::targetYawInImuFrame(target_yaw_ssl, offset_cal);
  ssl_fw::VelocityPid pid_x{{static_cast<float>(p.velocity_kp), static_cast<float>(p.velocity_ki), 0.0f},
                            kPidIntegratorLimit, kPidOutputLimit};
  ssl_fw::VelocityPid pid_y = pid_x;
  // The yaw-rate loop on the gyro (same gains; limits in rad/s).
  ssl_fw::VelocityPid pid_w{pid_x.gains, static_cast<float>(0.5 * p.omega_max), static_cast<float>(2.0 * p.omega_max)};
  double v_imu_x = 0, v_imu_y = 0;  // IMU-integrated body velocity

  // Software state (case A's planner runs there).
  float software_w = 0.0f;
  std::size_t next_frame = 0;  // index of the next vision frame to arrive

  TracklineResult out;
  out.t.reserve(steps + 1);
  out.x.reserve(steps + 1);
  out.y.reserve(steps + 1);
  out.yaw.reserve(steps + 1);
  std::vector<double> hist_y, hist_yaw;  // true y and yaw per step, for the delayed vision frames
  hist_y.reserve(steps + 1);
  hist_yaw.reserve(steps + 1);

  for (std::size_t i = 0;; ++i) {
    const double t = static_cast<double>(i) * h;
    hist_y.push_back(y);
    hist_yaw.push_back(yaw);
    out.t.push_back(t);
    out.x.push_back(x);
    out.y.push_back(y);
    out.yaw.push_back(wrap(yaw));
    if (i == steps) break;

    // Software: every frame whose command has reached the robot by now (capture + latency ≤ t).
    while (static_cast<double>(next_frame) * vision_period + p.vision_latency <= t + 1e-12) {
      const double capture_t = static_cast<double>(next_frame) * vision_period;
      const std::size_t k = std::min(i, static_cast<std::size_t>(std::llround(capture_t / h)));
      const double y_vis = hist_y[k];
      const double yaw_vis = wrap(hist_yaw[k] + p.vision_noise * unit(rng));
      const double vx_F = p.speed;
      const double vy_F = std::clamp(-p.lateral_gain * y_vis, -p.speed, p.speed);
      if (which == Case::kVision) {
        const ssl_fw::YawRateCommand c = ssl_fw::planYawRate(static_cast<float>(yaw_vis), software_w, target_yaw_ssl,
                                                             limits, static_cast<float>(vision_period));
        software_w = c.yaw_rate_cmd_rad_s;
        cmd_w = software_w;
        toRobotFrame(vx_F, vy_F, yaw_vis, cmd_vx_R, cmd_vy_R);
      } else {
        vx_F_sent = vx_F;
        vy_F_sent = vy_F;
        target_yaw_imu = ssl_fw::targetYawInImuFrame(target_yaw_ssl, offset_cal);  // eq. (3)
      }
      ++next_frame;
    }

    // Robot: one control period.
    double drive_x = cmd_vx_R, drive_y = cmd_vy_R, drive_w = cmd_w;
    if (which == Case::kImu) {
      const double imu_yaw = yaw + p.imu_offset + p.imu_bias_drift * t + p.imu_noise * unit(rng);
      const float imu_yaw_f = static_cast<float>(wrap(imu_yaw));
      const ssl_fw::YawRateCommand c = ssl_fw::planYawRate(imu_yaw_f, cmd_w, target_yaw_imu, limits, static_cast<float>(h));
      cmd_w = c.yaw_rate_cmd_rad_s;
      const double yaw_est = ssl_fw::imuYawInVisionFrame(imu_yaw_f, offset_cal);
      double set_x = 0, set_y = 0;
      toRobotFrame(vx_F_sent, vy_F_sent, yaw_est, set_x, set_y);
      drive_x = pid_x.step(static_cast<float>(set_x), static_cast<float>(v_imu_x), static_cast<float>(h));
      drive_y = pid_y.step(static_cast<float>(set_y), static_cast<float>(v_imu_y), static_cast<float>(h));
      drive_w = pid_w.step(cmd_w, static_cast<float>(w), static_cast<float>(h));  // gyro rate (exact)
    }

    // Plant: first-order drive, then the pose with the TRUE yaw (midpoint yaw over the step).
    const double dvx = (drive_x - vx_R) * lag;
    const double dvy = (drive_y - vy_R) * lag;
    vx_R += dvx;
    vy_R += dvy;
    v_imu_x += dvx;  // the accelerometer's body-frame Δv, integrated (exact)
    v_imu_y += dvy;
    const double w_old = w;
    w += (drive_w - w) * lag;
    const double yaw_mid = yaw + 0.25 * (w_old + w) * h;
    x += (std::cos(yaw_mid) * vx_R - std::sin(yaw_mid) * vy_R) * h;
    y += (std::sin(yaw_mid) * vx_R + std::cos(yaw_mid) * vy_R) * h;
    yaw += 0.5 * (w_old + w) * h;
  }

  out.max_offset_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < out.y.size(); ++i) {
    if (std::fabs(out.y[i]) < kOnLine_m) {
      double worst = 0;
      for (std::size_t j = i; j < out.y.size(); ++j) worst = std::max(worst, std::fabs(out.y[j]));
      out.max_offset_m = worst;
      break;
    }
  }
  return out;
}

}  // namespace

TracklineComparison simulateTrackline(const TracklineParams& params) {
  validateSection(params, tracklineParamsSection(), "trackline");
  return TracklineComparison{run(params, Case::kVision), run(params, Case::kImu)};
}

}  // namespace ssl
