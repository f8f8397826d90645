#include "ssltool/predict/pursuit_params.hpp"

#include "ssltool/predict/embedded_params.hpp"

namespace ssl {
namespace {

// The docs say where each default (data/params/pursuit.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<PursuitParams> kKeys[] = {
    {"pursuit.dt", ParamRule::kPositive, kTimeStepRange_s, "s",
     "Algorithm 1's step; default 0.01: finer than one 74 Hz vision frame (13.5 ms)",
     &PursuitParams::dt},
    {"pursuit.t_thres", ParamRule::kPositive, kDurationRange_s, "s",
     "accept the first step with |T_k - k dt| <= t_thres; default 0.02: two steps, so a "
     "crossing of T(t) = t between steps is never skipped at robot speeds below v_max",
     &PursuitParams::t_thres},
    {"pursuit.w1", ParamRule::kNonNegative, kDurationRange_s, "s",
     "detour cost weight: the extra time to go round a ball met head on at r = 0 is 2 w1; "
     "default 1.5 s: with w2 = 2 m a robot 1 m in front of the ball pays 1.8 s, about a "
     "half circle round the ball and the braking, and on the paper's Fig. 6 scenario "
     "(ball at 0.5 or 1.5 m/s) a robot behind the ball is faster than one in front at "
     "every distance up to 2 m",
     &PursuitParams::w1},
    {"pursuit.w2", ParamRule::kPositive, kLengthRange_m, "m",
     "detour cost length scale: the cost falls by e every w2 of distance; default 2.0 m, "
     "so a robot 4 m away still pays 0.4 s for a ball met head on",
     &PursuitParams::w2},
};

constexpr ParamSection<PursuitParams> kSection{"pursuit", kKeys, "data/params/pursuit.json",
                                          detail::kPursuitParamsJson};

}  // namespace

const ParamSection<PursuitParams>& pursuitParamsSection() { return kSection; }

}  // namespace ssl
