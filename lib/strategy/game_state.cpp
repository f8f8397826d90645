#include "ssltool/strategy/game_state.hpp"

#include <algorithm>
#include <limits>

#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl {
namespace {

bool ourCommand(const std::string& command, TeamColor us) {
  return command.ends_with(us == TeamColor::kBlue ? "_BLUE" : "_YELLOW");
}

}  // namespace

std::string_view toString(GamePhase phase) {
  switch (phase) {
    case GamePhase::kHalt: return "halt";
    case GamePhase::kStop: return "stop";
    case GamePhase::kOurKickoff: return "our_kickoff";
    case GamePhase::kTheirKickoff: return "their_kickoff";
    case GamePhase::kOurRestart: return "our_restart";
    case GamePhase::kTheirRestart: return "their_restart";
    case GamePhase::kPlay: return "play";
  }
  return "play";
}

GamePhase GamePhaseTracker::update(const WorldState& state) {
  if (!state.referee) return phase_ = GamePhase::kPlay;
  const std::string& command = state.referee->command;
  if (command != command_) {
    previous_command_ = command_;
    command_ = command;
    command_t_ = state.t;
    command_ball_.reset();
    in_play_ = false;
  }
  if (!command_ball_ && state.ball) command_ball_ = state.ball->pos;
  if (!in_play_ && ((state.ball && command_ball_ && (state.ball->pos - *command_ball_).norm() > kBallMovedDistance) ||
                    state.t - command_t_ > kRestartTimeout))
    in_play_ = true;

  if (command == "HALT" || command.starts_with("TIMEOUT")) return phase_ = GamePhase::kHalt;
  if (command == "STOP" || command.starts_with("BALL_PLACEMENT")) return phase_ = GamePhase::kStop;
  if (command.starts_with("PREPARE_KICKOFF"))
    return phase_ = ourCommand(command, us_) ? GamePhase::kOurKickoff : GamePhase::kTheirKickoff;
  if (command == "NORMAL_START" && previous_command_.starts_with("PREPARE_KICKOFF") && !in_play_)
    return phase_ = ourCommand(previous_command_, us_) ? GamePhase::kOurRestart : GamePhase::kTheirKickoff;
  if ((command.starts_with("DIRECT_FREE") || command.starts_with("INDIRECT_FREE")) && !in_play_)
    return phase_ = ourCommand(command, us_) ? GamePhase::kOurRestart : GamePhase::kTheirRestart;
  return phase_ = GamePhase::kPlay;
}

double earliestArrival(const WorldState& state, TeamColor team, const Vec2& target, const RobotParams& robot) {
  double best = std::numeric_limits<double>::infinity();
  for (const RobotState& r : state.robots) {
    if (r.team != team) continue;
    Vec2 v = r.vel;
    if (v.norm() > robot.v_max) v *= robot.v_max / v.norm();  // the bound's precondition
    best = std::min(best, robotArrivalTimeLowerBound(r.pos, v, target, Vec2::Zero(), robot));
  }
  return best;
}

Possession PossessionTracker::update(const WorldState& state, TeamColor us, const RobotParams& robot, double margin) {
  if (!state.ball) return possession_;
  const double ours = earliestArrival(state, us, state.ball->pos, robot);
  const double theirs = earliestArrival(state, opponentOf(us), state.ball->pos, robot);
  if (ours + margin < theirs) possession_ = Possession::kUs;
  else if (theirs + margin < ours) possession_ = Possession::kThem;
  return possession_;
}

}  // namespace ssl
