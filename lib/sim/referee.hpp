// The built-in referee: a game controller for the built-in simulator, sufficient for a match, that
// reads the simulation's truth each step and says what the simulator must do (teleport the ball) and
// what the Referee message says (protocol/league_packets.hpp's RefereeMessage, sent as the game
// controller sends it).
//
// It knows nothing of the physics: each step the simulator hands it a RefereeObservation (the true
// ball and robots, who touched the ball last, the contacts that began) and applies the returned
// RefereeAction. Time is the observation's t [s] alone (no wall clock): the same observations give
// the same messages; the messages' Unix time stamps are RefereeSetup::start_epoch_us + t.
// SI units, field frame F (core/field.hpp); the wire's µs and mm are protocol's.
//
// The match (ssl-facts.md §1b, §7d): NORMAL_FIRST_HALF_PRE (STOP, the ball placed at the centre,
// PREPARE_KICKOFF_X, NORMAL_START) → NORMAL_FIRST_HALF (half_duration) → NORMAL_HALF_TIME (HALT,
// half_time_duration) → NORMAL_SECOND_HALF_PRE (the other team kicks off) → NORMAL_SECOND_HALF →
// POST_GAME (HALT). The stage time runs while the command is not HALT. Stoppages, each a STOP with
// the placement target as designated_position and the restart as next_command, the ball teleported
// placement_delay into the STOP and the restart stop_duration after it:
//   - a goal (the ball's centre a ball radius beyond the goal line, between the posts, its bottom at
//     most goal_max_ball_height high): the scorer's score + 1, kick-off (PREPARE_KICKOFF_X, then
//     NORMAL_START) for the team that conceded;
//   - over a touch line: DIRECT_FREE_X for the opponent of the last toucher, placed
//     placement_line_distance inside the crossing point;
//   - over a goal line: by the defending team last, a corner kick for the attackers at the corner
//     (placement_line_distance from both lines); else a goal kick for the defenders (goal_kick_distance
//     from the goal line, placement_line_distance from the touch line);
//   - no progress (the ball in play within no_progress_distance for no_progress_timeout): placed where
//     it is, FORCE_START.
// Free kick placements keep placement_line_distance from the lines and placement_defense_distance
// from both defense areas. A kick-off or free kick is taken once the ball moved in_play_distance (or
// after free_kick_timeout); the command stays, as the game controller keeps it, until the next stoppage.
// Fouls (counted a team and a kind, added to the team's foul_counter, a yellow card every
// fouls_per_yellow_card): see FoulKind. Each stoppage and foul is also a game event of the message
// (GOAL, BALL_LEFT_FIELD_*, NO_PROGRESS_IN_GAME, BOT_TOO_FAST_IN_STOP, DEFENDER_TOO_CLOSE_TO_KICK_POINT,
// DEFENDER_IN_DEFENSE_AREA, BOT_KICKED_BALL_TOO_FAST, BOT_CRASH_UNIQUE / _DRAWN; being near the ball in
// STOP has no event type), kept until the game next continues (NORMAL_START, FORCE_START, DIRECT_FREE).
// With no last toucher a ball over a touch line goes to the team defending that half, over a goal
// line to a goal kick.
//
// Left out: penalty kicks (a defender's touch in its own defense area is counted, play goes on),
// timeouts, extra time and shoot-outs, red cards, robot substitution, ball placement by the teams
// (can_place_ball is false: the referee places), double touch, excessive dribbling, the keeper's
// holding time, switching sides at half time.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/sim/referee_params.hpp"
#include "ssltool/sim/robot_contact.hpp"

namespace ssl {

/// What the physics knows at one step: SI units, field frame F.
struct RefereeObservation {
  double t = 0;                    ///< simulated time [s], non-decreasing from one update to the next
  Vec2 ball_p_F = Vec2::Zero();    ///< ball centre [m]
  Vec2 ball_v_F = Vec2::Zero();    ///< ball ground velocity [m/s]
  double ball_z = 0;               ///< height of the ball's bottom above the floor [m], 0 on the ground
  double ball_vz = 0;              ///< ball vertical velocity [m/s]
  struct Robot {
    TeamColor team = TeamColor::kYellow;
    int id = 0;                    ///< 0..kMaxRobotId, unique within its team
    Vec2 p_F = Vec2::Zero();       ///< robot centre [m]
    Vec2 v_F = Vec2::Zero();       ///< [m/s]
  };
  std::vector<Robot> robots;
  std::optional<RobotRef> last_touch;    ///< who touched the ball last, none before anyone has
  std::vector<RobotRef> ball_contacts;   ///< the robots that touched the ball since the last update
  /// Two robots that began touching since the last update (each contact reported once), with their
  /// velocities just before the impact [m/s].
  using Contact = RobotContact;
  std::vector<Contact> contacts;
};

/// What the simulator must do after an update.
struct RefereeAction {
  std::optional<Vec2> place_ball;  ///< teleport the ball here p_F [m], at rest on the floor
};

/// The fouls the referee counts (each adds 1 to the team's foul_counter).
enum class FoulKind {
  kStopSpeed,            ///< faster than stop_max_speed in STOP (once a robot a stoppage, after foul_grace)
  kStopBallDistance,     ///< nearer than stop_ball_distance to the ball in STOP (likewise)
  kFreeKickDistance,     ///< nearer than stop_ball_distance at the opponent's free kick before it is taken (once a robot a kick)
  kDefenderInDefenseArea,///< a non-goalkeeper entirely inside its own defense area began touching the ball
  kBallSpeed,            ///< the ball got faster than max_ball_speed (3D): the last toucher's team
  kCrash,                ///< opponents' contact faster than crash_speed: the faster robot, both when drawn
};
inline constexpr int kFoulKindCount = 6;

/// "stop_speed", "stop_ball_distance", "free_kick_distance", "defender_in_defense_area",
/// "ball_speed", "crash".
std::string_view toString(FoulKind kind);

/// Fouls counted a team and a kind.
struct FoulCounts {
  std::array<std::array<int, kFoulKindCount>, 2> counts{};  ///< [team: yellow 0, blue 1][kind]

  int count(TeamColor team, FoulKind kind) const {
    return counts[team == TeamColor::kYellow ? 0 : 1][static_cast<int>(kind)];
  }
  int total(TeamColor team) const;
};

/// The teams and the clock of a match.
struct RefereeSetup {
  std::string yellow_name = "Yellow";
  std::string blue_name = "Blue";
  int yellow_goalkeeper = 0;               ///< goalkeeper's robot id, 0..kMaxRobotId
  int blue_goalkeeper = 0;
  bool blue_team_on_positive_half = false; ///< true: blue's goal at +x (both halves)
  TeamColor first_kickoff = TeamColor::kYellow;  ///< kicks off the first half; the other the second
  std::uint64_t start_epoch_us = 0;        ///< Unix time [µs] of observation t = 0
};

/// The game controller's stages the referee goes through.
enum class GameStage { kFirstHalfPre, kFirstHalf, kHalfTime, kSecondHalfPre, kSecondHalf, kPostGame };
/// The game controller's commands the referee issues.
enum class GameCommand {
  kHalt, kStop, kNormalStart, kForceStart, kPrepareKickoffYellow, kPrepareKickoffBlue,
  kDirectFreeYellow, kDirectFreeBlue,
};
/// The proto's names: "NORMAL_FIRST_HALF_PRE" ... "POST_GAME", "HALT" ... "DIRECT_FREE_BLUE".
std::string_view toString(GameStage stage);
std::string_view toString(GameCommand command);

class BuiltInReferee {
 public:
  /// @pre `params` and `field` validated. @throws InputError when a goalkeeper id is outside
  /// 0..kMaxRobotId or a team name is longer than kMaxTeamNameLength.
  BuiltInReferee(const RefereeParams& params, const FieldGeometry& field, RefereeSetup setup);

  /// Advances the state machine to `observation.t`: the first call starts the match (STOP, the ball
  /// to the centre). @throws InputError when t is not finite or goes back, a robot's or the
  /// ball's values are not finite, or a contact names a robot the observation lacks.
  RefereeAction update(const RefereeObservation& observation);

  /// Halts the game now (HALT, stage time stops) until resume().
  void halt();
  /// After halt(): STOP, then what was to follow (the pending restart, or FORCE_START when the
  /// ball was in play), placing the ball where it is.
  void resume();

  /// The Referee message of the current state, stamped with the last observation's time.
  RefereeMessage message() const;
  const FoulCounts& fouls() const { return fouls_; }
  GameStage stage() const { return stage_; }
  GameCommand command() const { return command_; }
  std::uint32_t commandCounter() const { return command_counter_; }
  int score(TeamColor team) const { return static_cast<int>(teamInfo(team).score); }
  /// True once the kick-off or free kick was taken (or after FORCE_START), until the next stoppage.
  bool ballInPlay() const { return ball_in_play_; }

  static constexpr std::size_t kMaxTeamNameLength = 256;

 private:
  enum class Restart { kNone, kKickoff, kFreeKick, kForceStart };

  RefereeTeamInfo& teamInfo(TeamColor team) { return team == TeamColor::kYellow ? yellow_ : blue_; }
  const RefereeTeamInfo& teamInfo(TeamColor team) const { return team == TeamColor::kYellow ? yellow_ : blue_; }
  TeamColor defenderOfSide(double x) const;  ///< the team whose goal is on the side of x
  int goalkeeperOf(TeamColor team) const;

  void issue(GameCommand command);
  void stoppage(Vec2 place_F, Restart restart, TeamColor restart_team, std::string reason);
  void startRestart();
  void advanceClocks(double dt);
  void checkBall(const RefereeObservation& o);
  void checkFouls(const RefereeObservation& o);
  void addFoul(TeamColor team, FoulKind kind);
  void addEvent(RefereeGameEvent event);
  Vec2 freeKickPosition(Vec2 p_F) const;

  RefereeParams params_;
  FieldGeometry field_;
  RefereeSetup setup_;

  bool started_ = false;
  double t_ = 0;                    ///< last observation's time [s]
  GameStage stage_ = GameStage::kFirstHalfPre;
  GameCommand command_ = GameCommand::kHalt;
  std::uint32_t command_counter_ = 0;
  double command_t_ = 0;            ///< when the current command was issued [s]
  double stage_time_left_ = 0;      ///< [s]
  RefereeTeamInfo yellow_, blue_;
  FoulCounts fouls_;

  // The stoppage and its restart.
  std::optional<Vec2> designated_;  ///< placement target p_F [m]
  bool placement_pending_ = false;  ///< the teleport is still to come
  double placed_t_ = 0;             ///< when the ball was last placed [s]
  Restart restart_ = Restart::kNone;
  TeamColor restart_team_ = TeamColor::kYellow;
  std::optional<GameCommand> halted_from_;  ///< the command halt() interrupted
  std::string status_;
  std::vector<RefereeGameEvent> events_;  ///< since the game last continued

  // Play.
  bool ball_in_play_ = false;
  Vec2 restart_ball_F_ = Vec2::Zero();  ///< the ball at the restart command [m]
  Vec2 progress_ball_F_ = Vec2::Zero(); ///< the ball when it last made progress [m]
  double progress_t_ = 0;
  Vec2 last_ball_F_ = Vec2::Zero();

  // Foul memory: who has been counted this stoppage, what touched or was fast at the last step.
  std::vector<RobotRef> counted_stop_speed_, counted_stop_distance_, counted_free_kick_;
  std::vector<RobotRef> previous_contacts_;
  bool ball_was_fast_ = false;
};

}  // namespace ssl
