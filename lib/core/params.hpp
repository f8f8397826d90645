// Tunable parameters of every algorithm, loaded from JSON and validated in one place.
//
// Defaults live in data/params/defaults.json (sections ball, robot, pursuit, dribbler, trackline, possession, tracker) and the field
// geometry in data/params/field-a.json / field-b.json; all three are compiled into the library, so a
// binary needs no data directory. A user file overlays a JSON object on the defaults: only the keys
// it names change. Units are SI and are listed, with each key's range, by paramSpecs().
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/core/field.hpp"

namespace ssl {

/// The two-phase straight ball model (ssl-facts.md §2): slide, then roll.
struct BallParams {
  double acc_slide = 0;  ///< deceleration while sliding [m/s²], < 0
  double acc_roll = 0;   ///< deceleration while rolling [m/s²], < 0
  double k_switch = 0;   ///< sliding ends at k_switch × initial speed, in [0, 1]
};

/// Robot translation limits: one acceleration bound for speeding up and braking.
struct RobotParams {
  double v_max = 0;  ///< [m/s], > 0
  double a_max = 0;  ///< [m/s²], > 0
};

/// The paper's Algorithm 1 and its detour cost ω1·e^(−r/ω2)·(1 − cos θ).
struct PursuitParams {
  double dt = 0;       ///< search step Δt [s], > 0
  double t_thres = 0;  ///< acceptance threshold |T_k − kΔt| [s], > 0
  double w1 = 0;       ///< detour cost weight ω1 [s], ≥ 0
  double w2 = 0;       ///< detour cost length scale ω2 [m], > 0
};

/// The paper's 2-DOF dribbler contact model, eqs. (1)-(2), Table 1.
struct DribblerParams {
  double m = 0;               ///< ball mass [kg], > 0
  std::vector<double> M;      ///< dribbler masses to simulate [kg], each > 0, at least one
  double k1 = 0;              ///< ball–bar contact stiffness [N/m], > 0
  double k2 = 0;              ///< dribbler suspension stiffness [N/m], > 0
  double c1 = 0;              ///< ball–bar contact damping [N·s/m], ≥ 0
  double c2 = 0;              ///< dribbler suspension damping [N·s/m], ≥ 0
  double v0 = 0;              ///< ball speed at first contact [m/s], ≥ 0
  double f = 0;               ///< force pushing the ball into the bar [N], ≥ 0
  double dt = 0;              ///< integration step [s], > 0
};

/// The trackline experiment of the paper's "IMU For v2023 Robot" (Fig. 5), simulated by
/// imu/trackline_sim.hpp: a robot drives from a start pose onto the line y = 0 and along +x, its
/// angle planned in software from vision (case A) or on the robot from the IMU (case B).
struct TracklineParams {
  double speed = 0;           ///< speed along the line (+x) [m/s], > 0
  double lateral_gain = 0;    ///< software's pull toward the line: v_y = −lateral_gain·y [1/s], > 0
  double start_x = 0;         ///< start position x [m], finite
  double start_y = 0;         ///< start position y (distance from the line) [m], finite
  double start_yaw = 0;       ///< start heading (target heading is 0) [rad], finite
  double duration = 0;        ///< simulated time [s], > 0
  double vision_rate = 0;     ///< vision frames (and software cycles) per second [Hz], > 0
  double vision_latency = 0;  ///< capture-to-robot latency of a vision-based command [s], ≥ 0
  double vision_noise = 0;    ///< standard deviation of the vision yaw [rad], ≥ 0
  double imu_rate = 0;        ///< IMU samples and robot control cycles per second [Hz], > 0
  double imu_noise = 0;       ///< standard deviation of the IMU yaw [rad], ≥ 0
  double imu_bias_drift = 0;  ///< IMU yaw drift not removed by the calibration [rad/s], finite
  double imu_offset = 0;      ///< Δθ = θ^IMU − θ^SSL at power-on, known from calibration [rad], finite
  double omega_max = 0;       ///< yaw-rate limit of the angle planner [rad/s], > 0
  double alpha_max = 0;       ///< yaw-acceleration limit of the angle planner [rad/s²], > 0
  double actuator_tau = 0;    ///< first-order lag of the drive (body velocity and yaw rate) [s], > 0
  double velocity_kp = 0;     ///< robot velocity PID proportional gain (case B) [−], ≥ 0
  double velocity_ki = 0;     ///< robot velocity PID integral gain (case B) [1/s], ≥ 0
  double seed = 0;            ///< noise seed (its integer part) [−], ≥ 0
};

/// Ball possession (predict/possession.hpp): when the two teams' best times count as a tie, and
/// when a robot holds the ball at its dribbler, which is at the robot's front, field.robot_radius
/// from its centre.
struct PossessionParams {
  double margin = 0;               ///< contested when the best times differ by less [s], ≥ 0
  double hold_distance = 0;        ///< at the dribbler: ball surface at most this far beyond the front [m], ≥ 0
  double hold_angle = 0;           ///< and within this angle of the heading, seen from the centre [rad], > 0
  double hold_relative_speed = 0;  ///< and no faster than this relative to the robot [m/s], > 0
};

/// The tracker (world/tracker.hpp): Kalman filters of the ball and the robots, association gates,
/// kick detection and timeouts. Noise figures are standard deviations; "process noise" is the
/// spectral density q = noise² of the white acceleration the motion model does not explain.
struct TrackerParams {
  double max_frame_lag = 0;          ///< frames older than the newest capture by more are stale [s], > 0
  double clock_reset = 0;            ///< a frame this much older than the newest means a clock reset [s], > 0
  double min_confidence = 0;         ///< detections below are ignored [−], in [0, 1]
  double ball_pos_noise = 0;         ///< ball measurement noise [m], > 0
  double ball_accel_noise = 0;       ///< ball process noise [m/s^1.5], > 0
  double ball_init_vel_noise = 0;    ///< prior velocity noise of a new or reset ball track [m/s], > 0
  double ball_gate = 0;              ///< ball association gate right after an update [m], > 0
  double ball_gate_speed = 0;        ///< growth of the ball gate with the time unseen [m/s], ≥ 0
  double ball_gate_max = 0;          ///< largest ball gate [m], > 0
  double ball_kick_nis = 0;          ///< normalized innovation² beyond which a kick is suspected [−], > 0
  double ball_confirm_updates = 0;   ///< updates before a ball track may be the ball [−], ≥ 0 (integer part)
  double ball_stale_time = 0;        ///< a ball track unseen longer loses to a fresher one [s], > 0
  double ball_timeout = 0;           ///< a ball track unseen longer is dropped [s], > 0
  double robot_pos_noise = 0;        ///< robot position measurement noise [m], > 0
  double robot_angle_noise = 0;      ///< robot orientation measurement noise [rad], > 0
  double robot_accel_noise = 0;      ///< robot translation process noise [m/s^1.5], > 0
  double robot_angular_accel_noise = 0;  ///< robot rotation process noise [rad/s^1.5], > 0
  double robot_init_vel_noise = 0;   ///< prior velocity noise of a new robot track [m/s], > 0
  double robot_init_angvel_noise = 0;///< prior angular velocity noise of a new robot track [rad/s], > 0
  double robot_gate = 0;             ///< robot association gate right after an update [m], > 0
  double robot_gate_accel = 0;       ///< the robot gate grows by robot_gate_accel·Δt²/2 unseen [m/s²], ≥ 0
  double robot_confirm_updates = 0;  ///< updates before a robot is reported [−], ≥ 0 (integer part)
  double robot_timeout = 0;          ///< a robot unseen longer is dropped [s], > 0
};

struct Params {
  BallParams ball;
  RobotParams robot;
  PursuitParams pursuit;
  FieldGeometry field;
  DribblerParams dribbler;
  TracklineParams trackline;
  PossessionParams possession;
  TrackerParams tracker;

  /// The compiled-in defaults with Division A's field.
  static Params defaults();
};

/// The parameters of the prediction (ball model, robot limits, pursuit, field): the part of Params
/// that the SSL_HD predict path takes, trivially copyable so that a CUDA kernel can take it by value
/// (Params itself holds a std::vector).
struct PredictParams {
  BallParams ball;
  RobotParams robot;
  PursuitParams pursuit;
  FieldGeometry field;
};
static_assert(std::is_trivially_copyable_v<PredictParams>);

/// The prediction's part of `params`.
inline PredictParams predictParams(const Params& params) {
  return PredictParams{params.ball, params.robot, params.pursuit, params.field};
}

/// Where a set of parameters comes from: a division (or a field file) and an optional overlay.
struct ParamsSource {
  std::string division = "A";  ///< "A", "B", or the path of a field geometry JSON file
  std::string params_file;     ///< JSON overlay; empty for none
};

/// Loads the defaults, the field of `source.division`, then overlays `source.params_file`.
/// @throws InputError naming the option, the file, the key and the value on any unreadable file,
///         invalid JSON, unknown key, wrong type or out-of-range, NaN or infinite value.
Params loadParams(const ParamsSource& source);

/// Overlays the JSON object `overlay` on `base`; `label` prefixes error messages ("--params p.json").
/// Only the keys `overlay` names change; the result is validated whole.
/// @throws InputError as loadParams.
Params overlayParams(const Params& base, const nlohmann::json& overlay, std::string_view label);

/// Checks every field of `params` against its range.
/// @throws InputError naming `label`, the key and the value.
void validateParams(const Params& params, std::string_view label);

/// The parameters as JSON, in the file schema (so a dump can be edited and passed back).
nlohmann::json toJson(const Params& params);

/// One tunable key: its dotted name, unit and rule, for documentation and --help.
struct ParamSpec {
  std::string_view key;   ///< e.g. "robot.v_max"
  std::string_view unit;  ///< e.g. "m/s"; "" for dimensionless
  std::string_view rule;  ///< e.g. "positive number"
  std::string_view doc;   ///< what it means and where its default comes from
};
std::span<const ParamSpec> paramSpecs();

}  // namespace ssl
