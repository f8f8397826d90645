#include "ssltool/dribbler/dribbler_params.hpp"

#include "ssltool/dribbler/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/dribbler.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<DribblerParams> kKeys[] = {
    {"dribbler.m", ParamRule::kPositive, kMassRange_kg, "kg", "ball mass m (paper Table 1: 0.046)",
     &DribblerParams::m},
    {"dribbler.k1", ParamRule::kPositive, kStiffnessRange_Npm, "N/m", "ball-bar contact stiffness k1 (Table 1: 4000)",
     &DribblerParams::k1},
    {"dribbler.k2", ParamRule::kPositive, kStiffnessRange_Npm, "N/m", "dribbler suspension stiffness k2 (Table 1: 100)",
     &DribblerParams::k2},
    {"dribbler.c1", ParamRule::kNonNegative, kDampingRange_Nspm, "N*s/m", "ball-bar contact damping c1 (Table 1: 5)",
     &DribblerParams::c1},
    {"dribbler.c2", ParamRule::kNonNegative, kDampingRange_Nspm, "N*s/m", "dribbler suspension damping c2 (Table 1: 20)",
     &DribblerParams::c2},
    {"dribbler.v0", ParamRule::kNonNegative, kSpeedRange_mps, "m/s", "ball speed at first contact v0 (Table 1: 2)",
     &DribblerParams::v0},
    {"dribbler.f", ParamRule::kNonNegative, kForceRange_N, "N", "force pushing the ball into the bar f (Table 1: 0.13524)",
     &DribblerParams::f},
    {"dribbler.dt", ParamRule::kPositive, kTimeStepRange_s, "s", "integration step (the paper's 0.0001)",
     &DribblerParams::dt},
    {"dribbler.M", kMassRange_kg, "kg", "dribbler masses M to compare (Table 1: 0.05, 0.15, 0.25)", &DribblerParams::M},
};

constexpr ParamSection<DribblerParams> kSection{"dribbler", kKeys, "data/params/dribbler.json",
                                          detail::kDribblerParamsJson};

}  // namespace

const ParamSection<DribblerParams>& dribblerParamsSection() { return kSection; }

}  // namespace ssl
