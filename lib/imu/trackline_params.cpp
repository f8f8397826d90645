#include "ssltool/imu/trackline_params.hpp"

#include <fmt/format.h>

#include "ssltool/imu/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/trackline.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<TracklineParams> kKeys[] = {
    {"trackline.speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s", "speed along the line; default 1.5, a typical SSL drive",
     &TracklineParams::speed},
    {"trackline.lateral_gain", ParamRule::kPositive, kGainRange, "1/s",
     "software pulls toward the line with v_y = -lateral_gain y (|v_y| <= speed); default 3",
     &TracklineParams::lateral_gain},
    {"trackline.start_x", ParamRule::kFinite, kPositionRange_m, "m", "start position x; default 0",
     &TracklineParams::start_x},
    {"trackline.start_y", ParamRule::kFinite, kPositionRange_m, "m", "start distance from the line y = 0; default -0.5",
     &TracklineParams::start_y},
    {"trackline.start_yaw", ParamRule::kFinite, kAngleRange_rad, "rad",
     "start heading; the target heading is 0 (along the line); default 2.5, a large turn made "
     "while reaching the line",
     &TracklineParams::start_yaw},
    {"trackline.duration", ParamRule::kPositive, kDurationRange_s, "s", "simulated time; default 4",
     &TracklineParams::duration},
    {"trackline.vision_rate", ParamRule::kPositive, kRateRange_Hz, "Hz",
     "vision frames and software cycles per second; default 74, the paper's camera rate",
     &TracklineParams::vision_rate},
    {"trackline.vision_latency", ParamRule::kNonNegative, kDurationRange_s, "s",
     "from camera capture to the command reaching the robot; default 0.035",
     &TracklineParams::vision_latency},
    {"trackline.vision_noise", ParamRule::kNonNegative, kAngleSizeRange_rad, "rad", "standard deviation of the vision yaw; default 0.01",
     &TracklineParams::vision_noise},
    {"trackline.imu_rate", ParamRule::kPositive, kRateRange_Hz, "Hz",
     "IMU samples and robot control cycles per second (also the simulation step); default 1000",
     &TracklineParams::imu_rate},
    {"trackline.imu_noise", ParamRule::kNonNegative, kAngleSizeRange_rad, "rad", "standard deviation of the IMU yaw; default 0.002",
     &TracklineParams::imu_noise},
    {"trackline.imu_bias_drift", ParamRule::kFinite, kAngularSpeedRange_radps, "rad/s",
     "IMU yaw drift left after the calibration; default 0.002",
     &TracklineParams::imu_bias_drift},
    {"trackline.imu_offset", ParamRule::kFinite, kAngleRange_rad, "rad",
     "IMU yaw offset from the vision frame at power-on (eq. (3)'s delta theta, calibrated); "
     "default 1.0",
     &TracklineParams::imu_offset},
    {"trackline.omega_max", ParamRule::kPositive, kAngularSpeedSizeRange_radps, "rad/s", "yaw-rate limit of the angle planner; default 6",
     &TracklineParams::omega_max},
    {"trackline.alpha_max", ParamRule::kPositive, kAngularAccelerationSizeRange_radps2, "rad/s^2", "yaw-acceleration limit of the angle planner; default 20",
     &TracklineParams::alpha_max},
    {"trackline.actuator_tau", ParamRule::kPositive, kDurationRange_s, "s",
     "first-order lag of the drive, body velocity and yaw rate; default 0.05",
     &TracklineParams::actuator_tau},
    {"trackline.velocity_kp", ParamRule::kNonNegative, kGainRange, "",
     "case B: robot velocity PID proportional gain on the IMU-integrated velocity; default 2",
     &TracklineParams::velocity_kp},
    {"trackline.velocity_ki", ParamRule::kNonNegative, kGainRange, "1/s", "case B: robot velocity PID integral gain; default 20",
     &TracklineParams::velocity_ki},
    {"trackline.seed", ParamRule::kNonNegative, kSeedRange, "", "noise seed (integer part used); default 1",
     &TracklineParams::seed},
};

// The simulation's steps (one a control period) and vision frames within the caps.
void checkRelations(const TracklineParams& p, std::string_view label) {
  const auto cap = [&](std::string_view key, double count, std::string_view what) {
    if (!(count <= kMaxSimulationSteps)) {
      failParam(label, key,
                fmt::format("{} is {:.6g}, more than the cap of {:g} (docs/bounds.md)", what, count, kMaxSimulationSteps));
    }
  };
  cap("trackline.duration", p.duration * p.imu_rate, "duration x imu_rate (the simulation steps)");
  cap("trackline.duration", p.duration * p.vision_rate, "duration x vision_rate (the vision frames)");
}

constexpr ParamSection<TracklineParams> kSection{"trackline", kKeys, "data/params/trackline.json",
                                          detail::kTracklineParamsJson, &checkRelations};

}  // namespace

const ParamSection<TracklineParams>& tracklineParamsSection() { return kSection; }

}  // namespace ssl
