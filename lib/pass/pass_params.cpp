#include "ssltool/pass/pass_params.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/pass/embedded_params.hpp"

namespace ssl {
namespace {

constexpr Range kWeightRange{0.0, 1e3};

// The docs say where each default (data/params/pass.json) comes from (ssl-facts.md §4: the
// Falcon2023 kernel, Sumatra's pass rating, RoboTeam's pass grid).
constexpr ParamKey<PassParams> kKeys[] = {
    {"pass.max_flat_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "fastest flat kick of passes and shots; default 6, under the rules' 6.5 m/s", &PassParams::max_flat_speed},
    {"pass.max_receive_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "a flat pass is kicked so that it arrives no faster than this (slower kicks for short passes); default 3",
     &PassParams::max_receive_speed},
    {"pass.max_chip_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "fastest chip kick; default 6.5 (a first touchdown at 4.3 m at 45 degrees)", &PassParams::max_chip_speed},
    {"pass.chip_angle", ParamRule::kPositive, Range{0.01, 1.56}, "rad",
     "the chip's launch angle above the ground; default 0.7854 (45 degrees)", &PassParams::chip_angle},
    {"pass.robot_height", ParamRule::kPositive, Range{0.01, 1.0}, "m",
     "a chipped ball higher than this flies over robots; default 0.15, the rules' robot height",
     &PassParams::robot_height},
    {"pass.min_pass_distance", ParamRule::kNonNegative, kLengthRange_m, "m",
     "receive points closer to the ball score 0; default 1 (Falcon2023 SHORTEST_PASS_DIST 100 cm)",
     &PassParams::min_pass_distance},
    {"pass.ball_clearance", ParamRule::kNonNegative, kLengthRange_m, "m",
     "shot and dribble points closer to the ball score 0; default 0.2", &PassParams::ball_clearance},
    {"pass.opponent_clearance", ParamRule::kNonNegative, kLengthRange_m, "m",
     "points closer to an opponent's centre score 0; default 0.3, two robot radii and a ball", &PassParams::opponent_clearance},
    {"pass.defense_margin", ParamRule::kNonNegative, kLengthRange_m, "m",
     "points in either defense area grown by this score 0; default 0.2", &PassParams::defense_margin},
    {"pass.margin_threshold", ParamRule::kNonNegative, kDurationRange_s, "s",
     "a pass is feasible when every opponent's earliest possible arrival on the ball's path is at least this "
     "after the ball; default 0.1", &PassParams::margin_threshold},
    {"pass.margin_full", ParamRule::kPositive, kDurationRange_s, "s",
     "an interception margin this large gives the margin part its full score; default 1", &PassParams::margin_full},
    {"pass.time_full", ParamRule::kPositive, kDurationRange_s, "s",
     "a ball time this long scores 0 on the time part (a shorter pass scores more); default 3", &PassParams::time_full},
    {"pass.weight_margin", ParamRule::kPositive, kWeightRange, "",
     "weight of the margin part in the pass score (the weights are normalised by their sum); default 0.5",
     &PassParams::weight_margin},
    {"pass.weight_shot", ParamRule::kNonNegative, kWeightRange, "",
     "weight of the receiver's shot chance; default 0.3 (the lineage blends a goal-shot value)", &PassParams::weight_shot},
    {"pass.weight_time", ParamRule::kNonNegative, kWeightRange, "", "weight of the ball time part; default 0.2",
     &PassParams::weight_time},
    {"pass.shot_angle_full", ParamRule::kPositive, Range{0.001, kPi}, "rad",
     "an open goal angle this wide scores full; default 0.35 (20 degrees)", &PassParams::shot_angle_full},
    {"pass.dribble_max_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "farthest dribble point from the ball; default 1, the rules' excessive dribbling distance",
     &PassParams::dribble_max_distance},
    {"pass.dribble_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "the carrier's speed limit with the ball; default 1", &PassParams::dribble_speed},
    {"pass.dribble_acc", ParamRule::kPositive, kAccelerationRange_mps2, "m/s^2",
     "the carrier's acceleration limit with the ball; default 1.5", &PassParams::dribble_acc},
    {"pass.path_step", ParamRule::kPositive, Range{0.005, 1.0}, "m",
     "spacing of the samples along a ball path (each checked with a bound that covers its half step); default 0.1",
     &PassParams::path_step},
    {"pass.opponent_field_res", ParamRule::kPositive, Range{0.01, 1.0}, "m",
     "cell size of the per-frame field of the opponents' earliest arrival times; default 0.1 (Falcon2023's 10 cm)",
     &PassParams::opponent_field_res},
    {"pass.area_rows", ParamRule::kPositive, Range{1, 3}, "",
     "best-point areas along x (integer part): 1 front third, 2 front and middle (default, Falcon2023 AREANUM 6), "
     "3 front, middle and back", &PassParams::area_rows},
    {"pass.area_side_y", ParamRule::kPositive, Range{0.01, 10}, "",
     "the left/centre/right borders at y = ±area_side_y × field.defense_width; default 0.5 (the lineage's "
     "±penaltyWidth/2)", &PassParams::area_side_y},
    {"pass.exclusion_size", ParamRule::kNonNegative, kLengthRange_m, "m",
     "side of the square excluded around each chosen best point; default 1.3 (Falcon2023's 130 x 130 cm)",
     &PassParams::exclusion_size},
    {"pass.hold_time", ParamRule::kNonNegative, kDurationRange_s, "s",
     "the planner holds a chosen pass point this long unless it turns infeasible or the ball changes hands; "
     "default 5 (the paper's five seconds)", &PassParams::hold_time},
    {"pass.plan_rate", ParamRule::kPositive, kRateRange_Hz, "Hz",
     "rate of the planner's periodic field computation; default 10", &PassParams::plan_rate},
    {"pass.kick_delay", ParamRule::kNonNegative, kDurationRange_s, "s",
     "from the direct check's decision to the kick (the heading turns on meanwhile); default 0.02",
     &PassParams::kick_delay},
};

constexpr ParamSection<PassParams> kSection{"pass", kKeys, "data/params/pass.json", detail::kPassParamsJson};

}  // namespace

const ParamSection<PassParams>& passParamsSection() { return kSection; }

}  // namespace ssl
