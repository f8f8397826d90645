// The ssltool team AI (issue #19; the paper's Strategy Module): each frame the global planning
// (strategy/game_state.hpp: the game phase from the referee, attack or defence), the roles
// (strategy/roles.hpp: keeper, attacker, defenders, supporters by role matching), the skills
// (strategy/skills.hpp) and the motion (strategy/motion.hpp), within the rules that bind us, with
// the margins of the strategy section (strategy/strategy_params.hpp): the STOP speed and ball
// distance, the distance at their restarts, our defence area for non-goalies, the kick-off's half
// and centre circle, the kick speed.
// Units SI, the field frame F.
#pragma once

#include <memory>

#include "ssltool/model/robot_params.hpp"
#include "ssltool/pass/pass_params.hpp"
#include "ssltool/strategy/game_state.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

std::unique_ptr<TeamAi> makeSsltoolAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot,
                                      const StrategyParams& params, const PassParams& pass);

}  // namespace ssl
