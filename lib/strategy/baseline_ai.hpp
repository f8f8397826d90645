// The two baseline teams of `ssltool run-ai`, against which the strategy is measured (issue #19):
//   idle     every robot stands still (no orders);
//   chaser   every robot drives at the ball and kicks it at the opponent goal (at its centre or
//            towards a post, whichever line passes farthest from the opponents): it goes to a spot
//            behind the ball on the line from the goal through it (around the ball when it stands
//            in front of it), turns to face the goal, then drives through the ball with the kick
//            armed. No roles, no passes, and of the rules only the stoppages: it stands in HALT
//            and backs off from the ball in STOP and ball placement. The baseline every team's
//            AI must beat.
// Units SI, the field frame F; the robots' limits are the robot section's (model/robot_params.hpp).
#pragma once

#include <memory>

#include "ssltool/model/robot_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

std::unique_ptr<TeamAi> makeIdleAi(const TeamSide& side);

struct ChaserTuning {
  double behind_ball_m = 0.25;      ///< the spot behind the ball it approaches first [m]
  double aligned_m = 0.08;          ///< that near the line from the goal through the ball it pushes on [m]
  double push_speed_mps = 1.5;      ///< its speed through the ball [m/s]
  double kick_speed_mps = 6.0;      ///< under the rules' 6.5 m/s
  double position_gain = 3.0;       ///< [1/s]: the velocity towards a spot per metre from it
  double heading_gain = 6.0;        ///< [1/s]: the turn rate per radian off the heading wanted
  double max_omega_radps = 6.0;
  double stop_distance_m = 0.7;     ///< in STOP it keeps this far from the ball (the rules' 0.5 m) [m]
  double stop_speed_mps = 1.0;      ///< backing off at this (the rules' 1.5 m/s in STOP) [m/s]
};

std::unique_ptr<TeamAi> makeChaserAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot,
                                     const ChaserTuning& tuning = {});

}  // namespace ssl
