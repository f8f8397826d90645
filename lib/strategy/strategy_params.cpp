#include "ssltool/strategy/strategy_params.hpp"

#include "ssltool/core/bounds.hpp"
#include "ssltool/strategy/embedded_params.hpp"

namespace ssl {
namespace {

constexpr Range kGainRange{0.01, 1e3};

// The rules' figures are ssl-facts.md's (STOP 1.5 m/s and 0.5 m, ball 6.5 m/s); the rest tuned on
// matches against chaser (tests/match/ssltool_match_test.cpp).
constexpr ParamKey<StrategyParams> kKeys[] = {
    {"strategy.stop_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "our speed limit in STOP; default 1.0 (the tracker sees up to 0.15 m/s more), under the rules' 1.5", &StrategyParams::stop_speed},
    {"strategy.stop_ball_clearance", ParamRule::kPositive, kLengthRange_m, "m",
     "our hulls' distance from the ball in STOP and at the opponent's restarts; default 0.65, over the rules' 0.5",
     &StrategyParams::stop_ball_clearance},
    {"strategy.max_kick_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "fastest kick; default 6, under the rules' 6.5", &StrategyParams::max_kick_speed},
    {"strategy.pass_kick_speed", ParamRule::kPositive, kGainRange, "1/s",
     "a pass's kick speed per metre of its length (added to the slowest pass); default 1",
     &StrategyParams::pass_kick_speed},
    {"strategy.min_pass_kick_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "the slowest pass; default 2.5", &StrategyParams::min_pass_kick_speed},
    {"strategy.possession_margin", ParamRule::kNonNegative, kDurationRange_s, "s",
     "attack (defence) once our (their) earliest arrival at the ball is this much earlier than theirs (ours); "
     "default 0.15", &StrategyParams::possession_margin},
    {"strategy.role_keep_margin", ParamRule::kNonNegative, kDurationRange_s, "s",
     "the role matching's hysteresis: a robot's cost for its last role counts this less; default 0.3",
     &StrategyParams::role_keep_margin},
    {"strategy.shot_open", ParamRule::kPositive, kLengthRange_m, "m",
     "a shot line passing this far from every opponent's centre is open; default 0.15", &StrategyParams::shot_open},
    {"strategy.pass_open", ParamRule::kPositive, kLengthRange_m, "m",
     "a pass line passing this far from every opponent's centre is feasible; default 0.25",
     &StrategyParams::pass_open},
    {"strategy.skill_hysteresis", ParamRule::kNonNegative, kLengthRange_m, "m",
     "a skill keeps its branch while its condition fails by less than this; default 0.05",
     &StrategyParams::skill_hysteresis},
    {"strategy.defense_margin", ParamRule::kNonNegative, kLengthRange_m, "m",
     "non-goalies keep their centres this far outside our defence area (beyond their radius); default 0.2",
     &StrategyParams::defense_margin},
    {"strategy.robot_clearance", ParamRule::kPositive, kLengthRange_m, "m",
     "the motion keeps robot centres this far apart; default 0.22 (two radii and 4 cm)",
     &StrategyParams::robot_clearance},
    {"strategy.position_gain", ParamRule::kPositive, kGainRange, "1/s",
     "the velocity towards a target per metre from it (capped by the braking distance); default 3",
     &StrategyParams::position_gain},
    {"strategy.heading_gain", ParamRule::kPositive, kGainRange, "1/s",
     "the turn rate per radian off the heading wanted; default 6", &StrategyParams::heading_gain},
    {"strategy.max_omega", ParamRule::kPositive, kAngularSpeedSizeRange_radps, "rad/s", "fastest turn; default 6",
     &StrategyParams::max_omega},
    {"strategy.behind_ball", ParamRule::kPositive, kLengthRange_m, "m",
     "the attacker's approach spot behind the ball on its kick line; default 0.25", &StrategyParams::behind_ball},
    {"strategy.push_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "the attacker's speed through the ball; default 1.5", &StrategyParams::push_speed},
};

constexpr ParamSection<StrategyParams> kSection{"strategy", kKeys, "data/params/strategy.json",
                                                detail::kStrategyParamsJson};

}  // namespace

const ParamSection<StrategyParams>& strategyParamsSection() { return kSection; }

}  // namespace ssl
