// The global planning layer of the ssltool AI (the paper's first layer): what the game asks of us
// now, from the referee's command (strategy/ssltool_ai.hpp reads it each frame), and whether we
// attack or defend, from who reaches the ball first, with hysteresis.
//
// The referee keeps a restart's command (NORMAL_START after a kick-off, DIRECT_FREE_X) until the
// next stoppage; the restart is taken once the ball moved kBallMovedDistance from where it lay when
// the command came, or kRestartTimeout after it (the rules' 0.05 m and the built-in referee's
// free_kick_timeout, with margins): from then on it is normal play.
// Units SI, field frame F; times are the states' t [s].
#pragma once

#include <optional>
#include <string>

#include "ssltool/core/world_state.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

enum class GamePhase {
  kHalt,          ///< everyone stands
  kStop,          ///< ≤ stop_speed, away from the ball (also ball placement)
  kOurKickoff,    ///< PREPARE_KICKOFF for us: own half, the kicker may approach
  kTheirKickoff,  ///< their kick-off, before the ball moved: own half, outside the centre circle
  kOurRestart,    ///< our kick-off or free kick to take (NORMAL_START after ours, DIRECT_FREE ours)
  kTheirRestart,  ///< their free kick before it is taken: away from the ball
  kPlay,          ///< normal play
};

std::string_view toString(GamePhase phase);

/// Who plays the ball.
enum class Possession { kNobody, kUs, kThem };

/// A ball this far from where it lay when a restart's command came is in play [m] (rules: 0.05).
inline constexpr double kBallMovedDistance = 0.08;
/// A restart not taken within this is in play anyway [s] (the built-in referee's free_kick_timeout 5 s, less a margin).
inline constexpr double kRestartTimeout = 4.8;

/// The game phase from the commands one frame after another (it remembers the last command and
/// where the ball was when it came).
class GamePhaseTracker {
 public:
  explicit GamePhaseTracker(TeamColor us) : us_(us) {}
  /// No referee info: normal play.
  GamePhase update(const WorldState& state);
  GamePhase phase() const { return phase_; }

 private:
  TeamColor us_;
  std::string command_;          ///< the last command
  std::string previous_command_; ///< the one before it (the kick-off's PREPARE before NORMAL_START)
  double command_t_ = 0;
  std::optional<Vec2> command_ball_;
  bool in_play_ = false;
  GamePhase phase_ = GamePhase::kHalt;
};

/// Attack or defence from the earliest arrival at the ball of each team (the 2D model's lower bound),
/// a side switching once the other's earliest is later by `margin` [s].
class PossessionTracker {
 public:
  Possession update(const WorldState& state, TeamColor us, const RobotParams& robot, double margin);
  Possession possession() const { return possession_; }

 private:
  Possession possession_ = Possession::kNobody;
};

/// The earliest arrival of `team` at `target` (the lower bound of model/robot_motion_2d.hpp) [s]; +∞ without robots.
double earliestArrival(const WorldState& state, TeamColor team, const Vec2& target, const RobotParams& robot);

}  // namespace ssl
