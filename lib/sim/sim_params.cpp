#include "ssltool/sim/sim_params.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/sim/embedded_params.hpp"

namespace ssl {
namespace {

constexpr Range kBodyLength_m{1e-3, 1.0};        // a robot's or a ball's dimension [m]
constexpr Range kReach_m{1e-4, 0.1};             // how far off the front a ball still counts [m]
constexpr Range kIterations{1, 100};             // Box2D's iterations and the substeps [−]
constexpr Range kPhysicsStep_s{1e-5, 0.005};     // the ER-Force simulator's 200 Hz at most [s]
constexpr Range kWorldScale{0.1, 1000.0};        // Box2D units per metre [−]

// The docs say where each default (data/params/sim.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<SimParams> kKeys[] = {
    {"sim.robot_height", ParamRule::kPositive, kBodyLength_m, "m",
     "a ball whose lowest point is higher flies over robots; default 0.15, the league's maximum "
     "(ER-Force's spec) [7a]",
     &SimParams::robot_height},
    {"sim.center_to_dribbler", ParamRule::kPositive, kBodyLength_m, "m",
     "from the robot's centre to its flat front, where the dribbler is; less than field.robot_radius; "
     "default 0.075 (ZJUNlict 74 mm, grSim 73 mm) [3, 7b]",
     &SimParams::center_to_dribbler},
    {"sim.dribbler_width", ParamRule::kPositive, kBodyLength_m, "m",
     "the dribbler's width on the flat front: a ball is kicked only within it; at most the front's "
     "chord; default 0.07 (ER-Force) [7a]",
     &SimParams::dribbler_width},
    {"sim.robot_mass", ParamRule::kPositive, kMassRange_kg, "kg", "default 2 (grSim) [7b]", &SimParams::robot_mass},
    {"sim.ball_mass", ParamRule::kPositive, kMassRange_kg, "kg", "default 0.046 (ER-Force) [2]", &SimParams::ball_mass},
    {"sim.ball_wall_restitution", ParamRule::kUnitInterval, Range{0, 1}, "",
     "restitution of the ball on the field walls and goals; default 0.3 (ER-Force's walls) [7a]",
     &SimParams::ball_wall_restitution},
    {"sim.ball_robot_restitution", ParamRule::kUnitInterval, Range{0, 1}, "",
     "restitution of the ball on robots; default 0.6 (ER-Force's robot body) [7a]",
     &SimParams::ball_robot_restitution},
    {"sim.max_angular_speed", ParamRule::kPositive, kAngularSpeedSizeRange_radps, "rad/s",
     "commanded angular speeds are capped at this; default 10 (ER-Force 6, Sumatra 20) [3]",
     &SimParams::max_angular_speed},
    {"sim.angular_acceleration", ParamRule::kPositive, kAngularAccelerationSizeRange_radps2, "rad/s^2",
     "the drive's angular acceleration limit; default 50 (grSim, Sumatra) [3, 7b]",
     &SimParams::angular_acceleration},
    {"sim.brake_acceleration", ParamRule::kPositive, kAccelerationRange_mps2, "m/s^2",
     "the drive's limit while slowing down, at least robot.a_max; default 6 (Sumatra's ZJUNlict brkMax) [3]",
     &SimParams::brake_acceleration},
    {"sim.max_kick_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "kick speeds are capped at this; default 6.5, the rules' limit [7a]", &SimParams::max_kick_speed},
    {"sim.chip_angle", ParamRule::kPositive, Range{1e-3, 0.5 * kPi - 1e-3}, "rad",
     "a chip kick's elevation: horizontal speed = speed cos(angle), vertical = speed sin(angle); "
     "default pi/4 (ZJUNlict's 45 degrees) [3]",
     &SimParams::chip_angle},
    {"sim.kick_reach", ParamRule::kPositive, kReach_m, "m",
     "a ball whose surface is at most this far in front of the flat front can be kicked or caught; "
     "default 0.01",
     &SimParams::kick_reach},
    {"sim.dribbler_hold_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "a dribbling robot catches a ball at its front slower than this relative to the front; default 1",
     &SimParams::dribbler_hold_speed},
    {"sim.dribbler_hold_angle", ParamRule::kPositive, Range{1e-3, 0.5 * kPi}, "rad",
     "... whose bearing from the robot's centre is within this of the heading; default 0.35 (20 degrees: "
     "the dribbler's half width seen from the centre)",
     &SimParams::dribbler_hold_angle},
    {"sim.dribbler_release_acceleration", ParamRule::kPositive, kAccelerationRange_mps2, "m/s^2",
     "a held ball is released when the front accelerates (turning included) faster than this; default 8, "
     "above sim.brake_acceleration so that a robot braking at its limit keeps the ball",
     &SimParams::dribbler_release_acceleration},
    {"sim.damping_xy_first_hop", ParamRule::kUnitInterval, Range{0, 1}, "",
     "chip model: horizontal velocity kept at the first touchdown; default 0.8 (Sumatra) [2]",
     &SimParams::damping_xy_first_hop},
    {"sim.damping_xy_other_hops", ParamRule::kUnitInterval, Range{0, 1}, "",
     "chip model: horizontal velocity kept at every later touchdown; default 0.85 (Sumatra) [2]",
     &SimParams::damping_xy_other_hops},
    {"sim.damping_z", ParamRule::kUnitInterval, Range{0, 1}, "",
     "chip model: vertical speed kept at every touchdown; default 0.47 (Sumatra) [2]", &SimParams::damping_z},
    {"sim.min_hop_height", ParamRule::kPositive, kReach_m, "m",
     "a hop lower than this ends the flight and the ball rolls; default 0.01 (Sumatra's minHopHeight) [2]",
     &SimParams::min_hop_height},
    {"sim.step", ParamRule::kPositive, kPhysicsStep_s, "s",
     "longest physics step; default 0.005 (the ER-Force simulator's 200 Hz) [7a]",
     &SimParams::step},
    {"sim.substeps", ParamRule::kPositive, kIterations, "",
     "Box2D steps per step (integer part), the drive, ball and chip models applied at each; default 1: "
     "the ball and the robots are bullets (continuous collision), so finer steps buy no contacts [7c]",
     &SimParams::substeps},
    {"sim.velocity_iterations", ParamRule::kPositive, kIterations, "",
     "Box2D's velocity iterations per Box2D step (integer part); default 8, Box2D's advice [7c]",
     &SimParams::velocity_iterations},
    {"sim.position_iterations", ParamRule::kPositive, kIterations, "",
     "Box2D's position iterations per Box2D step (integer part); default 3, Box2D's advice [7c]",
     &SimParams::position_iterations},
    {"sim.world_scale", ParamRule::kPositive, kWorldScale, "",
     "Box2D length units per metre; default 10, as the ER-Force simulator scales Bullet: Box2D's 5 mm "
     "slop becomes 0.5 mm [7a, 7c]",
     &SimParams::world_scale},
    {"sim.wheel_front_angle", ParamRule::kPositive, Range{1e-3, 0.5 * kPi - 1e-3}, "rad",
     "the front wheels' positions at +-this from the heading (the wheel velocity commands' kinematics); "
     "default 60 degrees (grSim's 60 and 300) [7b]",
     &SimParams::wheel_front_angle},
    {"sim.wheel_back_angle", ParamRule::kPositive, Range{0.5 * kPi, kPi - 1e-3}, "rad",
     "the back wheels' positions at +-this from the heading; default 135 degrees (grSim's 135 and 225) [7b]",
     &SimParams::wheel_back_angle},
    {"sim.wheel_distance", ParamRule::kPositive, kBodyLength_m, "m",
     "from the robot's centre to a wheel's contact; default 0.09 (grSim's inverse kinematics take the "
     "robot radius) [7b]",
     &SimParams::wheel_distance},
    {"sim.wheel_radius", ParamRule::kPositive, kBodyLength_m, "m",
     "grSim's wheel speed commands are in rad/s of a wheel this size; default 0.0325 (grSim) [7b]",
     &SimParams::wheel_radius},
    {"sim.command_timeout", ParamRule::kPositive, Range{0.01, 3600}, "s",
     "sim --serve: a robot whose last command over the network is older than this stops (its dribbler "
     "off, no kick armed); default 0.1, the ER-Force simulator's; offline commands hold until the next [7a]",
     &SimParams::command_timeout},
};

constexpr ParamSection<SimParams> kSection{"sim", kKeys, "data/params/sim.json", detail::kSimParamsJson};

}  // namespace

const ParamSection<SimParams>& simParamsSection() { return kSection; }

}  // namespace ssl
