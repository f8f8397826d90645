// The pass, shot and dribble point fields' parameters (pass/pass_cells.hpp, pass/best_points.hpp,
// compute/pass_planner.hpp): kick speeds, exclusions, the score's blend, the best-point areas and the
// planner's hold time. SI units (m, s, m/s, rad).
//
// The pass section of the parameters (core/param_section.hpp): the keys of PassParams with their
// units, rules and docs (pass_params.cpp), and its defaults, data/params/pass.json, compiled in.
// Trivially copyable: the CUDA kernels take it by value inside the per-frame context.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

struct PassParams {
  double max_flat_speed = 0;       ///< fastest flat kick [m/s], > 0
  double max_receive_speed = 0;    ///< a flat pass arrives no faster [m/s], > 0
  double max_chip_speed = 0;       ///< fastest chip kick [m/s], > 0
  double chip_angle = 0;           ///< the chip's launch angle above the ground [rad], in (0, π/2)
  double robot_height = 0;         ///< a chipped ball higher than this flies over robots [m], > 0
  double min_pass_distance = 0;    ///< receive points closer to the ball score 0 [m], ≥ 0
  double ball_clearance = 0;       ///< shot and dribble points closer to the ball score 0 [m], ≥ 0
  double opponent_clearance = 0;   ///< points closer to an opponent's centre score 0 [m], ≥ 0
  double defense_margin = 0;       ///< the defense areas grown by this score 0 [m], ≥ 0
  double margin_threshold = 0;     ///< a pass is feasible when its interception margin is at least this [s], ≥ 0
  double margin_full = 0;          ///< an interception margin this large scores full [s], > 0
  double time_full = 0;            ///< a ball time this long scores 0 on the time part [s], > 0
  double weight_margin = 0;        ///< the margin part's weight in the pass score [−], > 0
  double weight_shot = 0;          ///< the receiver's shot part's weight [−], ≥ 0
  double weight_time = 0;          ///< the ball time part's weight [−], ≥ 0
  double shot_angle_full = 0;      ///< an open goal angle this wide scores full [rad], > 0
  double dribble_max_distance = 0; ///< farthest dribble point from the ball [m], > 0
  double dribble_speed = 0;        ///< the carrier's speed limit with the ball [m/s], > 0
  double dribble_acc = 0;          ///< the carrier's acceleration limit with the ball [m/s²], > 0
  double path_step = 0;            ///< samples along a ball path [m], > 0
  double opponent_field_res = 0;   ///< cell size of the per-frame opponent time field [m], > 0
  double area_rows = 0;            ///< best-point areas along x: 1 (front), 2 (+ middle), 3 (+ back)
  double area_side_y = 0;          ///< the areas' left/centre/right borders at ±this × defense_width [−], > 0
  double exclusion_size = 0;       ///< side of the square excluded around a chosen best point [m], ≥ 0
  double hold_time = 0;            ///< the planner holds a chosen pass point this long [s], ≥ 0
  double plan_rate = 0;            ///< the planner's periodic call [Hz], > 0
  double kick_delay = 0;           ///< from the direct check's decision to the kick [s], ≥ 0
};

/// The pass section: the keys and the defaults of PassParams.
const ParamSection<PassParams>& passParamsSection();

}  // namespace ssl
