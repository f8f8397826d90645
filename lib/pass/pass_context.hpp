// The per-frame context of the pass, shot and dribble fields (pass/pass_cells.hpp): the ball, both
// teams, our carrier and the parameters, built once per world state, and the shared per-frame field
// that makes a cell cheap: every opponent's earliest possible arrival, a lower bound, on a grid over
// the field and its boundary (OpponentTimeField).
//
// The field's value at a node g is min over opponents of reachTimeLowerBound(|g − q| − reach −
// slack) (pass/robot_bounds.hpp), after the opponent profile's reaction delay d: for d seconds an
// opponent keeps its velocity (the time it passes within reach + slack of g on that line, if it does),
// then d + the bound from q + v·d; reach = field.robot_radius + field.ball_radius (an opponent touches
// the ball when its centre is that close) and slack = res·√2/2 + path_step/2: so the value at the
// node nearest a point p bounds from below every opponent's time to any point within path_step/2 of
// p. The cells look up a ball path's samples there instead of predicting every opponent. Units: m, s,
// m/s; field frame F. Not modelled: robots as obstacles to our own receivers.
//
// PassContext has fixed-size robot arrays (16 a team) and no heap: the CUDA kernels take
// it by value; its field pointer is the host's (PassFrame owns the values) or, in a kernel, the
// device's copy. PassFrame is the host's owner; copying it re-points the copy's context.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/host_device.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/pass/pass_params.hpp"

namespace ssl {

/// Robots a team may field in a context (the league's ids 0..kMaxRobotId).
inline constexpr int kMaxTeamRobots = kMaxRobotId + 1;

/// Lower bounds of the opponents' arrival times on a grid (see the header comment).
struct OpponentTimeField {
  double x_min = 0, y_min = 0;  ///< the first node [m]
  double res = 0;               ///< node spacing [m]
  double inv_res = 0;           ///< 1 / res [1/m]
  int nx = 0, ny = 0;
  const double* values = nullptr;  ///< nx·ny values [s], values[j·nx + i]; +∞ without opponents

  /// The value at the node nearest `p_F` (clamped to the grid).
  SSL_HD double at(const Vec2& p_F) const {
    int i = static_cast<int>(std::floor((p_F.x() - x_min) * inv_res + 0.5));
    int j = static_cast<int>(std::floor((p_F.y() - y_min) * inv_res + 0.5));
    i = i < 0 ? 0 : (i >= nx ? nx - 1 : i);
    j = j < 0 ? 0 : (j >= ny ? ny - 1 : j);
    return values[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
  }
};

/// One robot of a context.
struct PassRobot {
  Vec2 pos = Vec2::Zero();   ///< [m]
  Vec2 vel = Vec2::Zero();   ///< [m/s]
  Vec2 stop = Vec2::Zero();  ///< where it comes to rest braking at its team's a_max [m] (ours)
  double brake_time = 0;     ///< how long that takes [s] (ours)
  int id = 0;
  bool goalie = false;
};

struct PassContext {
  PassParams pass;
  BallParams ball;
  RobotParams ours;    ///< our robots' limits
  RobotParams theirs;  ///< the opponents' limits (their profile)
  double their_reaction_delay = 0;  ///< [s]: for so long an opponent keeps its velocity (their profile)
  FieldGeometry field;
  Vec2 ball_pos = Vec2::Zero();  ///< where passes and dribbles start [m]
  double attack_sign = 1;        ///< +1: we shoot at the goal on x = +length/2; −1: on x = −length/2
  int carrier = -1;              ///< index into `our` of the robot with the ball; −1: none
  double chip_sin = 0, chip_cos = 0, chip_sin2 = 0;  ///< sin, cos of pass.chip_angle and sin of twice it
  int n_our = 0;
  PassRobot our[kMaxTeamRobots];
  int n_their = 0;
  PassRobot their[kMaxTeamRobots];
  OpponentTimeField opponent_time;
};

/// The host's per-frame context with the opponent time field it points to.
class PassFrame {
 public:
  PassFrame() = default;
  PassFrame(const PassFrame& other) : context_(other.context_), values_(other.values_) { repoint(); }
  PassFrame& operator=(const PassFrame& other) {
    context_ = other.context_;
    values_ = other.values_;
    repoint();
    return *this;
  }

  const PassContext& context() const { return context_; }
  const std::vector<double>& opponentTimes() const { return values_; }

 private:
  friend PassFrame makePassFrame(const PassContext&, int);
  void repoint() { context_.opponent_time.values = values_.data(); }
  PassContext context_;
  std::vector<double> values_;
};

/// The parameters a context is built from.
struct PassSetup {
  PassParams pass;
  BallParams ball;
  RobotParams ours;
  RobotParams theirs;
  double their_reaction_delay = 0;  ///< [s], ≥ 0 (predict/possession.hpp's OpponentProfile)
  FieldGeometry field;
  double attack_sign = 1;  ///< ±1, see PassContext
};

/// The context of `state` (ours = state.ours): the ball (or, without one, the carrier's front),
/// both teams' robots, the carrier (`carrier_id` of ours; none given: our robot that is nearest to
/// the ball). @pre state validated with `ours` set (predict/possession.hpp validatePossessionState).
/// @throws InputError starting with `label` when the state has no ball and no carrier, its ball is
///         outside the field and its boundary, or it names a carrier that is not in it.
PassContext makePassContext(const PassSetup& setup, const WorldState& state, std::optional<int> carrier_id,
                            std::string_view label);

/// The frame of `context`: the opponent time field over the field and its boundary at
/// pass.opponent_field_res, computed on `threads` OpenMP threads (0: all; the values do not depend on it).
PassFrame makePassFrame(const PassContext& context, int threads = 1);

}  // namespace ssl
