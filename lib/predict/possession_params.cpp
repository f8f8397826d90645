#include "ssltool/predict/possession_params.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/predict/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/possession.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<PossessionParams> kKeys[] = {
    {"possession.margin", ParamRule::kNonNegative, kDurationRange_s, "s",
     "contested when the two teams' best times differ by less; default 0.1, the 0.1 s "
     "of Sumatra's BallPossessionCalc timers [4]",
     &PossessionParams::margin},
    {"possession.hold_distance", ParamRule::kNonNegative, kLengthRange_m, "m",
     "a robot holds the ball when the ball's surface is at most this far beyond its front "
     "(field.robot_radius from its centre); default 0.04, ER-Force hasBallDistance and "
     "Sumatra distNear [4]",
     &PossessionParams::hold_distance},
    {"possession.hold_angle", ParamRule::kPositive, Range{0, kPi}, "rad",
     "and the ball is within this angle of the robot's heading, seen from its centre; "
     "default 0.4, half the width of a 70 mm dribbler bar at 90 mm",
     &PossessionParams::hold_angle},
    {"possession.hold_relative_speed", ParamRule::kPositive, kSpeedRange_mps, "m/s",
     "and the ball moves no faster than this relative to the robot (a kicked ball is "
     "free); default 1.8, Sumatra's EBallControl STRONG bound [4]",
     &PossessionParams::hold_relative_speed},
};

constexpr ParamSection<PossessionParams> kSection{"possession", kKeys, "data/params/possession.json",
                                          detail::kPossessionParamsJson};

}  // namespace

const ParamSection<PossessionParams>& possessionParamsSection() { return kSection; }

}  // namespace ssl
