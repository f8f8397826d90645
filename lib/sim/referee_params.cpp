#include "ssltool/sim/referee_params.hpp"

#include <fmt/format.h>

#include "ssltool/sim/embedded_params.hpp"

namespace ssl {
namespace {

// A yellow card's time goes on the wire as uint32 µs (Referee.TeamInfo.yellow_card_times).
constexpr Range kCardDurationRange_s{0.0, 4294.0};
// Robots a team may field: the league's robot ids 0..15.
constexpr Range kRobotCountRange{1.0, 16.0};

// The docs say where each default (data/params/referee.json) comes from (ssl-facts.md sections in brackets).
constexpr ParamKey<RefereeParams> kKeys[] = {
    {"referee.half_duration", ParamRule::kPositive, kDurationRange_s, "s",
     "length of each half; default 300, the game controller's 5 min [1b]", &RefereeParams::half_duration},
    {"referee.half_time_duration", ParamRule::kPositive, kDurationRange_s, "s",
     "the break between the halves (HALT); default 300, the game controller's 5 min [1b]",
     &RefereeParams::half_time_duration},
    {"referee.stop_duration", ParamRule::kPositive, kDurationRange_s, "s",
     "a stoppage (goal, ball out, no progress, a half's start) holds STOP this long before the restart "
     "command; more than placement_delay; default 4: 1 s to the placement, foul_grace (2 s) for the robots "
     "to clear the placed ball, 1 s when its distance counts",
     &RefereeParams::stop_duration},
    {"referee.placement_delay", ParamRule::kNonNegative, kDurationRange_s, "s",
     "this long into a stoppage's STOP the referee teleports the ball to the placement target (the "
     "teams do not place); default 1",
     &RefereeParams::placement_delay},
    {"referee.kickoff_ready_delay", ParamRule::kPositive, kDurationRange_s, "s",
     "PREPARE_KICKOFF_X is followed by NORMAL_START after this; default 3", &RefereeParams::kickoff_ready_delay},
    {"referee.free_kick_timeout", ParamRule::kPositive, kDurationRange_s, "s",
     "a kick-off or free kick not taken within this is in play anyway; default 5, Division A's [7d]",
     &RefereeParams::free_kick_timeout},
    {"referee.in_play_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "a kick-off or free kick is taken once the ball moved this far from where it was at the command; "
     "default 0.05, the rules' [7d]",
     &RefereeParams::in_play_distance},
    {"referee.no_progress_timeout", ParamRule::kPositive, kDurationRange_s, "s",
     "ball in play within no_progress_distance of one point this long: STOP, placement where it is, "
     "FORCE_START; default 5, Division A's [7d]",
     &RefereeParams::no_progress_timeout},
    {"referee.no_progress_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "the ball makes progress once it moved this far; default 0.1, the game controller's [7d]",
     &RefereeParams::no_progress_distance},
    {"referee.stop_max_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "a robot faster in STOP commits a foul (BOT_TOO_FAST_IN_STOP, once a robot a stoppage); default 1.5 [7d]",
     &RefereeParams::stop_max_speed},
    {"referee.stop_ball_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "a robot whose hull (robot_radius of the field) comes closer to the ball's centre in STOP, or at "
     "the opponent's free kick before it is taken, commits a foul (once a robot a stoppage); default 0.5 [7d]",
     &RefereeParams::stop_ball_distance},
    {"referee.foul_grace", ParamRule::kNonNegative, kDurationRange_s, "s",
     "STOP's fouls count only this long after the STOP and after the ball's placement; default 2 [7d]",
     &RefereeParams::foul_grace},
    {"referee.max_ball_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "a ball faster (3D) after a robot's touch is that team's foul (BOT_KICKED_BALL_TOO_FAST); default 6.5 [7d]",
     &RefereeParams::max_ball_speed},
    {"referee.crash_speed", ParamRule::kPositive, kSpeedLimitRange_mps, "m/s",
     "two opponents' contact with their velocity difference along their centre line above this is a "
     "crash, the faster robot's foul; default 1.5 [7d]",
     &RefereeParams::crash_speed},
    {"referee.crash_drawn_speed_difference", ParamRule::kNonNegative, kSpeedRange_mps, "m/s",
     "a crash whose robots' speeds differ by less is both teams' foul; default 0.3 [7d]",
     &RefereeParams::crash_drawn_speed_difference},
    {"referee.goal_max_ball_height", ParamRule::kPositive, kLengthRange_m, "m",
     "a ball crossing the goal line between the posts higher than this (its bottom above the floor) is "
     "no goal but out over the goal line; default 0.15, the rules' [7d]",
     &RefereeParams::goal_max_ball_height},
    {"referee.placement_line_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "free kick placements keep this from the touch and goal lines (a corner kick's offsets); default 0.2 [7d]",
     &RefereeParams::placement_line_distance},
    {"referee.goal_kick_distance", ParamRule::kPositive, kLengthRange_m, "m",
     "a goal kick is placed this far from its goal line (and placement_line_distance from the touch line); "
     "default 1 [7d]",
     &RefereeParams::goal_kick_distance},
    {"referee.placement_defense_distance", ParamRule::kNonNegative, kLengthRange_m, "m",
     "free kick placements keep this from either defense area (moved out along the nearer axis); default 1 [7d]",
     &RefereeParams::placement_defense_distance},
    {"referee.fouls_per_yellow_card", ParamRule::kNonNegative, kGainRange, "",
     "every this many fouls (integer part) give the team a yellow card; 0: no cards; default 3, the game "
     "controller's [7d]",
     &RefereeParams::fouls_per_yellow_card},
    {"referee.yellow_card_duration", ParamRule::kPositive, kCardDurationRange_s, "s",
     "a yellow card's time, counted while the game is not halted; default 120 [7d]",
     &RefereeParams::yellow_card_duration},
    {"referee.max_robots", ParamRule::kPositive, kRobotCountRange, "",
     "robots a team may field (integer part), one fewer per active yellow card (max_allowed_bots); "
     "default 11, Division A's [1b]",
     &RefereeParams::max_robots},
};

void checkRelations(const RefereeParams& p, std::string_view label) {
  if (!(p.placement_delay < p.stop_duration)) {
    failParam(label, "referee.placement_delay",
              fmt::format("{} s is not less than referee.stop_duration ({} s): the ball would be placed after "
                          "the restart",
                          showParamNumber(p.placement_delay), showParamNumber(p.stop_duration)));
  }
}

constexpr ParamSection<RefereeParams> kSection{"referee", kKeys, "data/params/referee.json",
                                               detail::kRefereeParamsJson, &checkRelations};

}  // namespace

const ParamSection<RefereeParams>& refereeParamsSection() { return kSection; }

}  // namespace ssl
