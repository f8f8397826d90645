// A team's AI written as a Lua 5.4 play (issue #19, point 2): a file whose global function
// `play(world)` the binding calls once a frame, and which gives its robots their orders through the
// registered skills of the table `ssl` (strategy/skills.hpp, strategy/motion.hpp), within the rules
// the C++ AI keeps (strategy/ssltool_ai.hpp). One Lua state a play, made and closed with the AI.
//
// The world (a new table each frame; SI units, the field frame F, angles in rad):
//   world.t            the state's time [s]
//   world.phase        the game phase (strategy/game_state.hpp's toString): "halt", "stop",
//                      "our_kickoff", "their_kickoff", "our_restart", "their_restart", "play"
//   world.command      the referee's last command ("NORMAL_START"...), nil without a referee
//   world.color        "blue" or "yellow"
//   world.ball         {x, y, vx, vy}, nil when no ball is seen
//   world.us, world.them  arrays of robots by id: {id, x, y, vx, vy, theta, goalie}
//   world.goal_ours, world.goal_theirs  {x, y}: the goals' centres
//   world.field        {length, width, goal_width, goal_depth, defense_depth, defense_width,
//                      center_circle_radius, robot_radius, ball_radius}
// The skills (each gives robot `id` of ours its order of this frame, the last call for an id in a
// frame winning; a robot without an order stops; each returns true when it gave one, false when
// robot `id` (or the receiver) is not seen this frame, or a kick without a ball):
//   ssl.move_to(id, x, y [, heading])  to (x, y) facing `heading` (default: the ball) (moveTo)
//   ssl.kick_to(id, x, y, speed)       the ball kicked through towards (x, y) at `speed` [m/s]
//                                      (kickThrough; 0: a push)
//   ssl.pass(id, receiver_id)          kickThrough aimed at the receiver, at the strategy section's
//                                      pass speed for its length (as the C++ attacker's pass)
//   ssl.shoot(id)                      kickThrough at the clearest goal point (bestShot) at
//                                      max_kick_speed
//   ssl.receive(id [, x, y])           receiveBall, waiting at (x, y) (default: where it stands)
//   ssl.goalie(id)                     to the goalie's spot (goalieSpot), facing the ball
//   ssl.stop(id)                       stands
//   ssl.max_kick_speed                 the strategy section's [m/s]
// The rules the binding keeps whatever the play asks: in HALT no orders; in STOP (and ball
// placement) at most stop_speed; in STOP, at their kick-off and at their restarts
// stop_ball_clearance from the ball; at kick-offs the move targets in our half outside the centre
// circle (kickoffSpot); no kick and no dribbler but in play and at our restarts (a kick skill then
// waits behind the ball on its kick line, as the C++ attacker does), no kick by a non-goalie with the
// ball in our defence area (it waits likewise); non-goalies keep out of our defence area; a kick at
// most what skills.hpp's kickSpeedWithin leaves of max_kick_speed (the ball leaves with the robot's
// own motion too), as the C++ AI's kicks; in STOP
// and at their restarts and kick-off a robot the play gave no order moves out of the ball's
// clearance. The goalie is the referee's goalkeeper, else the robot the state marks.
// The sandbox: the libraries base (without dofile and loadfile; load of text chunks only; print to
// stderr), math (math.random seeded with 0), string (without dump and the pattern functions find,
// match, gmatch and gsub, whose matching runs in C beyond the instruction count) and table; no io, os,
// package, debug, coroutine or utf8. Each call of the file's chunk or of play() may run
// LuaPlayLimits::instructions VM instructions, the state hold LuaPlayLimits::memory_bytes.
// Deterministic as a match is, but for pairs() over string keys, whose order Lua's hash seed varies
// from run to run (the world's arrays, and ipairs, keep theirs).
// Left out: state shared between two plays, chips, the dribble and mark skills.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "ssltool/core/field.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/pass/pass_params.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

/// A play that failed while it played (an error in play(), its instructions or memory spent): the
/// message names the file and, where Lua knows it, the line, e.g. "play.lua:12: attempt to index
/// a nil value (field 'ball') (play() at t = 3.21 s)". Not an InputError: the CLI's exit 1.
class PlayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What one play may spend.
struct LuaPlayLimits {
  std::uint64_t instructions = 10'000'000;  ///< VM instructions a call (the chunk, one play()), > 0
  std::size_t memory_bytes = 64u << 20;     ///< the state's memory [bytes], ≥ 1 MiB
};

/// The play of the Lua file `path` for the team `side`; TeamAi::name() is the file's stem.
/// @pre limits within their ranges.
/// @throws InputError naming the file (and the line) when it cannot be read, does not compile
///         ("play.lua:3: '=' expected near 'x'"), fails while its chunk runs (an error, the
///         instructions or the memory spent) or defines no global function play. decide() throws
///         PlayError.
std::unique_ptr<TeamAi> makeLuaPlayAi(const std::string& path, const TeamSide& side, const FieldGeometry& field,
                                      const RobotParams& robot, const StrategyParams& params,
                                      const PassParams& pass, const LuaPlayLimits& limits = {});

}  // namespace ssl
