#include "ssltool/model/ball_params.hpp"

#include "ssltool/model/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/ball.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<BallParams> kKeys[] = {
    {"ball.acc_slide", ParamRule::kNegative, kDecelerationRange_mps2, "m/s^2",
     "deceleration while the ball slides; default -3.0, TIGERs Sumatra BallParameters accSlide [2]",
     &BallParams::acc_slide},
    {"ball.acc_roll", ParamRule::kNegative, kDecelerationRange_mps2, "m/s^2",
     "deceleration while the ball rolls; default -0.26, TIGERs Sumatra accRoll [2]",
     &BallParams::acc_roll},
    {"ball.k_switch", ParamRule::kUnitInterval, Range{0, 1}, "",
     "sliding ends when the speed has fallen to k_switch x the initial speed; default 0.64, "
     "TIGERs Sumatra kSwitch [2]",
     &BallParams::k_switch},
};

constexpr ParamSection<BallParams> kSection{"ball", kKeys, "data/params/ball.json",
                                          detail::kBallParamsJson};

}  // namespace

const ParamSection<BallParams>& ballParamsSection() { return kSection; }

}  // namespace ssl
