// The built-in referee's parameters (sim/referee.hpp): the match's durations, the restarts' delays,
// the rules' limits behind each foul and the placement offsets, SI units.
//
// The referee section of the parameters (core/param_section.hpp): the keys of RefereeParams with
// their units, rules and docs (referee_params.cpp), and its defaults, data/params/referee.json,
// compiled in: the league's rules and the game controller's Division A defaults (ssl-facts.md §1b,
// §1e, §7d). Counts are numbers whose integer part counts, as every key of a section is a number.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The built-in referee (sim/referee.hpp). Every duration ≥ 0 unless said, every length and speed > 0.
struct RefereeParams {
  double half_duration = 0;          ///< length of each half [s], > 0
  double half_time_duration = 0;     ///< the break between the halves [s], > 0
  double stop_duration = 0;          ///< a stoppage's STOP before the restart command [s], > placement_delay
  double placement_delay = 0;        ///< into the STOP, when the referee teleports the ball [s], ≥ 0
  double kickoff_ready_delay = 0;    ///< PREPARE_KICKOFF_X to NORMAL_START [s], > 0
  double free_kick_timeout = 0;      ///< a kick-off or free kick not taken is in play anyway after [s], > 0
  double in_play_distance = 0;       ///< a kick-off or free kick is taken once the ball moved this far [m], > 0
  double no_progress_timeout = 0;    ///< ball in play and hardly moving this long: STOP, FORCE_START [s], > 0
  double no_progress_distance = 0;   ///< "hardly moving": within this of where it was [m], > 0
  double stop_max_speed = 0;         ///< robot speed limit in STOP [m/s], > 0
  double stop_ball_distance = 0;     ///< robots keep this from the ball in STOP and at an opponent's free kick [m], > 0
  double foul_grace = 0;             ///< STOP fouls count only this long after the STOP or the placement [s], ≥ 0
  double max_ball_speed = 0;         ///< ball speed limit, 3D [m/s], > 0
  double crash_speed = 0;            ///< robots' velocity difference along their centre line above which a contact is a crash [m/s], > 0
  double crash_drawn_speed_difference = 0;  ///< both robots at fault when their speeds differ by less [m/s], ≥ 0
  double goal_max_ball_height = 0;   ///< a ball higher (its bottom above the floor) over the goal line is no goal [m], > 0
  double placement_line_distance = 0;     ///< free kick placements keep this from the field lines [m], > 0
  double goal_kick_distance = 0;          ///< a goal kick is placed this far from the goal line [m], > 0
  double placement_defense_distance = 0;  ///< free kick placements keep this from either defense area [m], ≥ 0
  double fouls_per_yellow_card = 0;  ///< every this many fouls of a team give it a yellow card [−]; 0: none (integer part)
  double yellow_card_duration = 0;   ///< a yellow card's time [s], > 0, at most 4294
  double max_robots = 0;             ///< robots a team may field without cards [−], in [1, 16] (integer part)
};

/// The referee section: the keys and the defaults of RefereeParams.
const ParamSection<RefereeParams>& refereeParamsSection();

}  // namespace ssl
