#include "ssltool/model/robot_params.hpp"

#include "ssltool/model/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/robot.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<RobotParams> kKeys[] = {
    {"robot.v_max", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s", "translation speed limit; default 3.0, ZJUNlict velMax [3]",
     &RobotParams::v_max},
    {"robot.a_max", ParamRule::kPositive, kAccelerationRange_mps2, "m/s^2",
     "one acceleration limit for speeding up and braking; default 3.5, ZJUNlict accMax [3]",
     &RobotParams::a_max},
};

constexpr ParamSection<RobotParams> kSection{"robot", kKeys, "data/params/robot.json",
                                          detail::kRobotParamsJson};

}  // namespace

const ParamSection<RobotParams>& robotParamsSection() { return kSection; }

}  // namespace ssl
