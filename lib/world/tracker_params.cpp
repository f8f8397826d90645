#include "ssltool/world/tracker_params.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/world/embedded_params.hpp"

namespace ssl {
namespace {

// Noise figures: at least 1e-6 in their unit, so that a variance (its square) stays a normal double
// and no Kalman innovation is singular; at most what a filter of SSL scenes can mean.
constexpr Range kNoiseLength{1e-6, 10.0};                   // [m]
constexpr Range kNoiseAngle{1e-6, kPi};                     // [rad]
constexpr Range kNoiseSpeed{1e-6, kMaxSpeed_mps};           // [m/s]
constexpr Range kNoiseAngularSpeed{1e-6, kMaxAngularSpeed_radps};  // [rad/s]
constexpr Range kNoiseAcceleration{1e-6, 1e3};              // [m/s^1.5, rad/s^1.5]

// The docs say where each default (data/params/tracker.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<TrackerParams> kKeys[] = {
    {"tracker.max_frame_lag", ParamRule::kPositive, kDurationRange_s, "s",
     "a frame captured this much before the newest one is stale and dropped, and a detection "
     "this much older than its track is ignored; default 0.05, under four 75 Hz frames",
     &TrackerParams::max_frame_lag},
    {"tracker.clock_reset", ParamRule::kPositive, kDurationRange_s, "s",
     "a frame captured this much before the newest one means the cameras' clock restarted "
     "(vision or a simulator restarted, a log of two sessions): the tracker starts over; "
     "default 1",
     &TrackerParams::clock_reset},
    {"tracker.min_confidence", ParamRule::kUnitInterval, Range{0, 1}, "",
     "detections with a lower camera confidence are ignored; default 0 (all taken)",
     &TrackerParams::min_confidence},
    {"tracker.ball_pos_noise", ParamRule::kPositive, kNoiseLength, "m",
     "standard deviation of a ball detection; default 0.003, ssl-vision's few millimetres",
     &TrackerParams::ball_pos_noise},
    {"tracker.ball_accel_noise", ParamRule::kPositive, kNoiseAcceleration, "m/s^1.5",
     "ball process noise: q = ball_accel_noise^2 is the spectral density of the acceleration "
     "the two-phase model does not explain; default 0.3: on tracker_bench's scene, which follows the model exactly, 0.1 fits "
     "best; 0.3 leaves room for a real ball's deviations",
     &TrackerParams::ball_accel_noise},
    {"tracker.ball_init_vel_noise", ParamRule::kPositive, kNoiseSpeed, "m/s",
     "prior velocity standard deviation of a new ball track and after a kick; default 4",
     &TrackerParams::ball_init_vel_noise},
    {"tracker.ball_gate", ParamRule::kPositive, kLengthRange_m, "m",
     "a ball detection this close to a track's prediction continues it (right after an "
     "update); default 0.1",
     &TrackerParams::ball_gate},
    {"tracker.ball_gate_speed", ParamRule::kNonNegative, kSpeedRange_mps, "m/s",
     "the ball gate grows by this times the time since the track's last update, to catch "
     "kicks; default 8, a 6.5 m/s kick plus margin",
     &TrackerParams::ball_gate_speed},
    {"tracker.ball_gate_max", ParamRule::kPositive, kLengthRange_m, "m",
     "largest ball gate; farther detections start a new candidate track; default 0.5",
     &TrackerParams::ball_gate_max},
    {"tracker.ball_kick_nis", ParamRule::kPositive, kGainRange, "",
     "two detections in a row whose normalized innovation squared exceeds this are a kick "
     "or collision and reset the ball's velocity; default 25 (chi-square, 2 dof: 4e-6 by chance)",
     &TrackerParams::ball_kick_nis},
    {"tracker.ball_confirm_updates", ParamRule::kNonNegative, kGainRange, "",
     "a ball track needs this many updates (integer part) before it may be the ball; default 3",
     &TrackerParams::ball_confirm_updates},
    {"tracker.ball_stale_time", ParamRule::kPositive, kDurationRange_s, "s",
     "a ball track unseen this long loses the primary role to a fresher confirmed one; default 0.1",
     &TrackerParams::ball_stale_time},
    {"tracker.ball_timeout", ParamRule::kPositive, kDurationRange_s, "s", "a ball track unseen this long is dropped; default 1",
     &TrackerParams::ball_timeout},
    {"tracker.robot_pos_noise", ParamRule::kPositive, kNoiseLength, "m",
     "standard deviation of a robot position detection; default 0.003",
     &TrackerParams::robot_pos_noise},
    {"tracker.robot_angle_noise", ParamRule::kPositive, kNoiseAngle, "rad",
     "standard deviation of a robot orientation detection; default 0.02",
     &TrackerParams::robot_angle_noise},
    {"tracker.robot_accel_noise", ParamRule::kPositive, kNoiseAcceleration, "m/s^1.5",
     "robot translation process noise (constant-velocity model); default 1: on tracker_bench's scene "
     "(accelerations up to 3.6 m/s^2) 0.5 fits best, 1 leaves room for harder robots",
     &TrackerParams::robot_accel_noise},
    {"tracker.robot_angular_accel_noise", ParamRule::kPositive, kNoiseAcceleration, "rad/s^1.5",
     "robot rotation process noise (constant angular velocity model); default 4 (tracker_bench)",
     &TrackerParams::robot_angular_accel_noise},
    {"tracker.robot_init_vel_noise", ParamRule::kPositive, kNoiseSpeed, "m/s",
     "prior velocity standard deviation of a new robot track; default 2",
     &TrackerParams::robot_init_vel_noise},
    {"tracker.robot_init_angvel_noise", ParamRule::kPositive, kNoiseAngularSpeed, "rad/s",
     "prior angular velocity standard deviation of a new robot track; default 10",
     &TrackerParams::robot_init_angvel_noise},
    {"tracker.robot_gate", ParamRule::kPositive, kLengthRange_m, "m",
     "a robot detection farther than this from its track's prediction is rejected as a "
     "misdetection (right after an update); default 0.3",
     &TrackerParams::robot_gate},
    {"tracker.robot_gate_accel", ParamRule::kNonNegative, Range{0, kAccelerationRange_mps2.hi}, "m/s^2",
     "the robot gate grows by robot_gate_accel x dt^2 / 2 with the time dt unseen; default 6",
     &TrackerParams::robot_gate_accel},
    {"tracker.robot_confirm_updates", ParamRule::kNonNegative, kGainRange, "",
     "a robot is reported after this many updates (integer part) of its track; default 2",
     &TrackerParams::robot_confirm_updates},
    {"tracker.robot_timeout", ParamRule::kPositive, kDurationRange_s, "s",
     "a robot unseen this long is dropped and comes back with a fresh track; default 0.5",
     &TrackerParams::robot_timeout},
};

constexpr ParamSection<TrackerParams> kSection{"tracker", kKeys, "data/params/tracker.json",
                                          detail::kTrackerParamsJson};

}  // namespace

const ParamSection<TrackerParams>& trackerParamsSection() { return kSection; }

}  // namespace ssl
