// Tests of the built-in referee (lib/sim/referee.hpp) on hand-built observations, no physics: the
// test moves the ball and the robots itself and applies the referee's teleports. The expected
// times and places follow from data/params/referee.json's defaults and Division A's field
// (12 x 9 m, goal 1.8 m, defense area 1.8 x 3.6 m, ball radius 0.0215 m, robot radius 0.09 m):
// a stoppage's STOP, the ball placed 1 s into it, the restart 4 s into it; PREPARE_KICKOFF to
// NORMAL_START 3 s; free kick and no-progress timeouts 5 s; halves and the break 300 s.
#include "ssltool/sim/referee.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

const FieldGeometry& fieldA() {
  static const FieldGeometry f = Params::defaults().field;
  return f;
}
const RefereeParams& defaults() {
  static const RefereeParams p = Params::defaults().referee;
  return p;
}

// Positions compare exactly where they are sums of the field's decimal values (e.g. 4.5 - 0.2);
// this is one double rounding of each [m].
constexpr double kPlaceTolerance_m = 1e-12;
// A time step that is exact in binary, so that t and the stage clock hit the expected times exactly [s].
constexpr double kStep_s = 0.125;

/// A match with the test as its physics: the referee's teleports move `obs.ball_p_F`.
struct Match {
  BuiltInReferee referee;
  RefereeObservation obs;
  std::vector<GameCommand> commands;      // each command as it was issued
  std::vector<std::uint32_t> counters;    // its command_counter
  std::vector<Vec2> placements;           // each teleport

  explicit Match(RefereeSetup setup = {}, const RefereeParams& params = defaults())
      : referee(params, fieldA(), std::move(setup)) {}

  void act() {
    const std::uint32_t before = referee.commandCounter();
    const RefereeAction action = referee.update(obs);
    if (action.place_ball) {
      obs.ball_p_F = *action.place_ball;
      obs.ball_v_F = Vec2::Zero();
      obs.ball_z = 0;
      placements.push_back(*action.place_ball);
    }
    if (referee.commandCounter() != before) {
      commands.push_back(referee.command());
      counters.push_back(referee.commandCounter());
    }
  }
  /// Steps of kStep_s until t reaches `t_end` (inclusive).
  void runUntil(double t_end) {
    while (obs.t + kStep_s <= t_end + 1e-9) {
      obs.t += kStep_s;
      act();
    }
  }
  /// From t = 0 through the first half's kick-off: the match running at t = 7 s.
  void kickOff() {
    act();           // t = 0: STOP, placement at the centre pending
    runUntil(7.0);   // 1 s: placed; 4 s: PREPARE_KICKOFF; 7 s: NORMAL_START
  }
};

TEST_CASE("the match starts with STOP, the ball at the centre, the kick-off and NORMAL_START") {
  Match m;
  m.obs.ball_p_F = Vec2(1.0, -2.0);
  m.act();
  CHECK(m.referee.stage() == GameStage::kFirstHalfPre);
  CHECK(m.referee.command() == GameCommand::kStop);
  RefereeMessage msg = m.referee.message();
  REQUIRE(msg.designated_position);
  CHECK(msg.designated_position->norm() == 0.0);
  CHECK(msg.next_command == std::optional<std::string>("PREPARE_KICKOFF_YELLOW"));
  m.runUntil(7.0);
  REQUIRE(m.placements.size() == 1);
  CHECK(m.placements[0].norm() == 0.0);
  CHECK(m.commands == std::vector<GameCommand>{GameCommand::kStop, GameCommand::kPrepareKickoffYellow,
                                               GameCommand::kNormalStart});
  CHECK(m.counters == std::vector<std::uint32_t>{1, 2, 3});
  CHECK(m.referee.stage() == GameStage::kFirstHalf);
  CHECK(m.referee.message().stage_time_left == std::optional<double>(300.0));
  CHECK_FALSE(m.referee.ballInPlay());
  // The kick-off is taken once the ball moved 0.05 m: 0.04 is not, 0.06 is.
  m.obs.ball_p_F = Vec2(0.04, 0.0);
  m.runUntil(7.5);
  CHECK_FALSE(m.referee.ballInPlay());
  m.obs.ball_p_F = Vec2(0.06, 0.0);
  m.runUntil(7.625);
  CHECK(m.referee.ballInPlay());
  CHECK(m.referee.command() == GameCommand::kNormalStart);  // the command stays, as the game controller's
}

TEST_CASE("a goal scores and restarts with the kick-off of the team that conceded") {
  RefereeSetup setup;
  setup.blue_team_on_positive_half = true;  // blue defends +x: yellow scores there
  setup.start_epoch_us = 1'700'000'000'000'000;
  Match m(setup);
  m.kickOff();
  m.obs.last_touch = RobotRef{TeamColor::kYellow, 1};
  m.obs.ball_p_F = Vec2(5.9, 0.3);
  m.runUntil(7.5);
  CHECK(m.referee.command() == GameCommand::kNormalStart);
  // Wholly over the goal line (centre beyond 6 + 0.0215), between the posts (|y| < 0.9), on the floor.
  m.obs.ball_p_F = Vec2(6.03, 0.3);
  m.runUntil(7.625);
  CHECK(m.referee.score(TeamColor::kYellow) == 1);
  CHECK(m.referee.score(TeamColor::kBlue) == 0);
  CHECK(m.referee.command() == GameCommand::kStop);
  RefereeMessage msg = m.referee.message();
  CHECK(msg.yellow.score == 1);
  CHECK(msg.next_command == std::optional<std::string>("PREPARE_KICKOFF_BLUE"));
  CHECK(msg.command_timestamp_us == std::optional<std::uint64_t>(setup.start_epoch_us + 7'625'000));
  REQUIRE(msg.game_events.size() == 1);
  CHECK(msg.game_events[0].type == "GOAL");
  CHECK(msg.game_events[0].by_team == std::optional<TeamColor>(TeamColor::kYellow));
  CHECK(msg.game_events[0].kicking_team == std::optional<TeamColor>(TeamColor::kYellow));
  CHECK(msg.game_events[0].by_bot == std::optional<int>(1));
  m.runUntil(7.625 + 7.0);  // placement at +1 s, PREPARE_KICKOFF_BLUE at +4 s, NORMAL_START at +7 s
  CHECK(m.commands == std::vector<GameCommand>{GameCommand::kStop, GameCommand::kPrepareKickoffYellow,
                                               GameCommand::kNormalStart, GameCommand::kStop,
                                               GameCommand::kPrepareKickoffBlue, GameCommand::kNormalStart});
  CHECK(m.counters == std::vector<std::uint32_t>{1, 2, 3, 4, 5, 6});
  CHECK(m.referee.message().game_events.empty());  // cleared when the game continued (NORMAL_START)
  REQUIRE(m.placements.size() == 2);
  CHECK(m.placements[1].norm() == 0.0);
  CHECK(m.referee.message().packet_timestamp_us == setup.start_epoch_us + 14'625'000);

  // A ball over the bar's height (bottom 0.2 m > 0.15 m) between the posts is no goal: last
  // touched by the attackers (yellow), a goal kick for blue.
  m.obs.ball_p_F = Vec2(3.0, 0.0);
  m.runUntil(15.0);
  m.obs.ball_p_F = Vec2(6.03, 0.3);
  m.obs.ball_z = 0.2;
  m.runUntil(15.125);
  CHECK(m.referee.score(TeamColor::kYellow) == 1);
  CHECK(m.referee.message().next_command == std::optional<std::string>("DIRECT_FREE_BLUE"));
}

TEST_CASE("a robot faster than 1.5 m/s in STOP commits a foul, once a stoppage, after the grace") {
  Match m;
  RefereeObservation::Robot fast{TeamColor::kYellow, 2, Vec2(2.0, 2.0), Vec2(2.0, 0.0)};
  RefereeObservation::Robot legal{TeamColor::kBlue, 3, Vec2(-2.0, 2.0), Vec2(0.0, 1.4)};
  m.obs.robots = {fast, legal};
  m.act();          // t = 0: STOP
  m.runUntil(1.875);  // within the 2 s grace
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kStopSpeed) == 0);
  m.runUntil(3.5);  // past it, still in STOP (the kick-off comes at 4 s): many steps, one foul
  CHECK(m.referee.command() == GameCommand::kStop);
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kStopSpeed) == 1);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kStopSpeed) == 0);
  CHECK(m.referee.fouls().total(TeamColor::kBlue) == 0);
  CHECK(m.referee.message().yellow.foul_counter == std::optional<std::uint32_t>(1));
  CHECK(m.referee.message().blue.foul_counter == std::optional<std::uint32_t>(0));

  // Every third foul is a yellow card (120 s; one robot fewer allowed): two more speeders.
  m.obs.robots.push_back({TeamColor::kYellow, 4, Vec2(2.0, -2.0), Vec2(0.0, -1.6)});
  m.obs.robots.push_back({TeamColor::kYellow, 5, Vec2(3.0, -2.0), Vec2(1.2, 1.2)});  // |v| = 1.70 m/s
  m.runUntil(3.625);
  const RefereeMessage msg = m.referee.message();
  CHECK(msg.yellow.foul_counter == std::optional<std::uint32_t>(3));
  CHECK(msg.yellow.yellow_cards == 1);
  CHECK(msg.yellow.yellow_card_times == std::vector<double>{120.0});
  CHECK(msg.yellow.max_allowed_bots == std::optional<std::uint32_t>(10));
}

TEST_CASE("the distance fouls: 0.5 m from the ball in STOP and at the opponent's free kick") {
  Match m;
  // Hull to ball: 0.5 - 0.09 = 0.41 m (too close) and 0.6 - 0.09 = 0.51 m (clear).
  m.obs.robots = {{TeamColor::kBlue, 1, Vec2(0.5, 0.0), Vec2::Zero()},
                  {TeamColor::kYellow, 1, Vec2(-0.6, 0.0), Vec2::Zero()}};
  m.act();
  m.runUntil(2.875);  // placed at 1 s: the grace runs to 3 s
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kStopBallDistance) == 0);
  m.runUntil(3.5);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kStopBallDistance) == 1);
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kStopBallDistance) == 0);

  // A free kick for yellow (blue kicked the ball over a touch line): blue near the ball is a foul,
  // yellow near it is not.
  m.obs.robots.clear();
  m.runUntil(7.5);  // kick-off taken below
  m.obs.ball_p_F = Vec2(1.0, 1.0);
  m.obs.last_touch = RobotRef{TeamColor::kBlue, 1};
  m.runUntil(7.625);
  m.obs.ball_p_F = Vec2(1.0, 4.53);
  m.runUntil(7.75);
  m.runUntil(7.75 + 4.0);
  REQUIRE(m.referee.command() == GameCommand::kDirectFreeYellow);
  const Vec2 ball = m.obs.ball_p_F;  // (1, 4.3)
  m.obs.robots = {{TeamColor::kBlue, 2, ball + Vec2(0.4, 0.0), Vec2::Zero()},
                  {TeamColor::kYellow, 2, ball + Vec2(-0.2, 0.0), Vec2::Zero()}};
  m.runUntil(12.0);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kFreeKickDistance) == 1);
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kFreeKickDistance) == 0);
}

TEST_CASE("ball over a touch line: placed 0.2 m inside where it crossed, a free kick for the other team") {
  Match m;
  m.kickOff();
  m.obs.last_touch = RobotRef{TeamColor::kBlue, 4};
  m.obs.ball_p_F = Vec2(1.5, 4.0);
  m.runUntil(7.5);
  m.obs.ball_p_F = Vec2(1.5, 4.5 + 0.0215 + 0.005);  // wholly over y = 4.5
  m.runUntil(7.625);
  CHECK(m.referee.command() == GameCommand::kStop);
  RefereeMessage msg = m.referee.message();
  REQUIRE(msg.designated_position);
  CHECK(msg.designated_position->x() == Approx(1.5).margin(kPlaceTolerance_m));
  CHECK(msg.designated_position->y() == Approx(4.3).margin(kPlaceTolerance_m));  // 4.5 - 0.2
  CHECK(msg.next_command == std::optional<std::string>("DIRECT_FREE_YELLOW"));
  m.runUntil(7.625 + 1.0);
  REQUIRE(m.placements.size() == 2);
  CHECK(m.placements[1].x() == Approx(1.5).margin(kPlaceTolerance_m));
  CHECK(m.placements[1].y() == Approx(4.3).margin(kPlaceTolerance_m));
  m.runUntil(7.625 + 4.0);
  CHECK(m.referee.command() == GameCommand::kDirectFreeYellow);
  CHECK_FALSE(m.referee.message().designated_position);  // present only while the placement is asked for

  // Yellow last, near a corner: over the touch line at x = 5.95 (y < 0): placed at x = 6 - 0.2.
  m.obs.last_touch = RobotRef{TeamColor::kYellow, 1};
  m.obs.ball_p_F = Vec2(5.95, -4.53);
  m.runUntil(11.75);
  msg = m.referee.message();
  REQUIRE(msg.designated_position);
  CHECK(msg.designated_position->x() == Approx(5.8).margin(kPlaceTolerance_m));
  CHECK(msg.designated_position->y() == Approx(-4.3).margin(kPlaceTolerance_m));
  CHECK(msg.next_command == std::optional<std::string>("DIRECT_FREE_BLUE"));
}

TEST_CASE("ball over a goal line: a goal kick when the attackers touched it last, else a corner kick") {
  RefereeSetup setup;
  setup.blue_team_on_positive_half = true;  // blue defends the +x goal line
  struct Case {
    TeamColor last;
    const char* next;
    double x, y;  // expected placement [m]
  };
  // Goal kick: 1 m from the goal line, 0.2 m from the touch line on the side it left (y < 0).
  // Corner kick: 0.2 m from both.
  const Case cases[] = {{TeamColor::kYellow, "DIRECT_FREE_BLUE", 5.0, -4.3}, {TeamColor::kBlue, "DIRECT_FREE_YELLOW", 5.8, -4.3}};
  for (const Case& c : cases) {
    CAPTURE(toString(c.last));
    Match m(setup);
    m.kickOff();
    m.obs.last_touch = RobotRef{c.last, 2};
    m.obs.ball_p_F = Vec2(5.5, -2.0);
    m.runUntil(7.5);
    m.obs.ball_p_F = Vec2(6.03, -2.0);  // beyond the goal line, outside the posts
    m.runUntil(7.625);
    const RefereeMessage msg = m.referee.message();
    CHECK(msg.next_command == std::optional<std::string>(c.next));
    REQUIRE(msg.designated_position);
    CHECK(msg.designated_position->x() == Approx(c.x).margin(kPlaceTolerance_m));
    CHECK(msg.designated_position->y() == Approx(c.y).margin(kPlaceTolerance_m));
    CHECK(m.referee.score(TeamColor::kYellow) + m.referee.score(TeamColor::kBlue) == 0);
  }
}

TEST_CASE("no progress for 5 s: STOP, the ball placed where it is, FORCE_START") {
  Match m;
  m.kickOff();
  m.obs.ball_p_F = Vec2(1.0, 1.0);  // the kick-off taken, then the ball lies still
  m.runUntil(7.125);
  REQUIRE(m.referee.ballInPlay());
  m.obs.ball_p_F = Vec2(1.04, 1.03);  // within 0.1 m: no progress
  m.runUntil(12.0);
  CHECK(m.referee.command() == GameCommand::kNormalStart);
  m.runUntil(12.125);  // 5 s after 7.125
  CHECK(m.referee.command() == GameCommand::kStop);
  RefereeMessage msg = m.referee.message();
  CHECK(msg.next_command == std::optional<std::string>("FORCE_START"));
  REQUIRE(msg.designated_position);
  CHECK(msg.designated_position->x() == Approx(1.04).margin(kPlaceTolerance_m));
  CHECK(msg.designated_position->y() == Approx(1.03).margin(kPlaceTolerance_m));
  m.runUntil(12.125 + 4.0);
  CHECK(m.referee.command() == GameCommand::kForceStart);
  CHECK(m.referee.ballInPlay());
  CHECK(m.counters.back() == 5);  // STOP, PREPARE_KICKOFF, NORMAL_START, STOP, FORCE_START
}

TEST_CASE("half time after the half length, the second half kicked off by the other team, then the end") {
  Match m;
  m.kickOff();  // NORMAL_START at 7 s: the first half's 300 s start
  m.obs.ball_p_F = Vec2(0.5, 0.0);
  // A HALT of 10 s stops the half's clock: the half then ends at 7 + 300 + 10 s.
  m.runUntil(50.0);
  m.referee.halt();
  const double left = *m.referee.message().stage_time_left;
  CHECK(left == 300.0 - 43.0);
  m.runUntil(60.0);
  CHECK(*m.referee.message().stage_time_left == left);
  m.referee.resume();
  CHECK(m.referee.command() == GameCommand::kStop);
  CHECK(m.referee.message().next_command == std::optional<std::string>("FORCE_START"));
  m.runUntil(316.875);
  CHECK(m.referee.stage() == GameStage::kFirstHalf);
  m.runUntil(317.0);
  CHECK(m.referee.stage() == GameStage::kHalfTime);
  CHECK(m.referee.command() == GameCommand::kHalt);
  CHECK(m.referee.message().stage_time_left == std::optional<double>(300.0));
  m.runUntil(617.0);  // the break's 300 s
  CHECK(m.referee.stage() == GameStage::kSecondHalfPre);
  CHECK(m.referee.command() == GameCommand::kStop);
  CHECK(m.referee.message().next_command == std::optional<std::string>("PREPARE_KICKOFF_BLUE"));
  m.runUntil(624.0);  // placement, PREPARE_KICKOFF_BLUE at +4 s, NORMAL_START at +7 s
  CHECK(m.referee.stage() == GameStage::kSecondHalf);
  CHECK(m.referee.message().stage_time_left == std::optional<double>(300.0));
  m.runUntil(924.0);
  CHECK(m.referee.stage() == GameStage::kPostGame);
  CHECK(m.referee.command() == GameCommand::kHalt);
}

TEST_CASE("ball speed, crashes and a defender in its own defense area are counted fouls") {
  RefereeSetup setup;
  setup.blue_team_on_positive_half = true;  // blue's defense area at +x
  setup.blue_goalkeeper = 0;
  Match m(setup);
  m.obs.robots = {{TeamColor::kBlue, 0, Vec2(5.5, 0.5), Vec2::Zero()},
                  {TeamColor::kBlue, 3, Vec2(5.5, 0.0), Vec2::Zero()},
                  {TeamColor::kYellow, 1, Vec2(-1.0, 0.0), Vec2::Zero()},
                  {TeamColor::kYellow, 2, Vec2(-3.0, 3.0), Vec2::Zero()},
                  {TeamColor::kBlue, 2, Vec2(-2.82, 3.0), Vec2::Zero()}};
  m.kickOff();

  // Ball speed: 6.71 m/s (3D: 6 along the floor, 3 up: sqrt(36 + 9)) after yellow's kick,
  // counted once while it stays fast; 6.4 m/s is legal.
  m.obs.last_touch = RobotRef{TeamColor::kYellow, 1};
  m.obs.ball_v_F = Vec2(6.0, 0.0);
  m.obs.ball_vz = 3.0;
  m.runUntil(7.5);
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kBallSpeed) == 1);
  m.obs.ball_v_F = Vec2(6.4, 0.0);
  m.obs.ball_vz = 0.0;
  m.runUntil(8.0);
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kBallSpeed) == 1);

  // Crashes between yellow 2 and blue 2 (centres 0.18 m apart along x).
  const auto crash = [&](Vec2 v_a, Vec2 v_b) {
    m.obs.contacts = {{RobotRef{TeamColor::kYellow, 2}, RobotRef{TeamColor::kBlue, 2}, v_a, v_b}};
    m.obs.t += kStep_s;
    m.act();
    m.obs.contacts.clear();
  };
  crash(Vec2(2.0, 0.0), Vec2::Zero());  // 2 m/s along the centre line, yellow faster: yellow's
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kCrash) == 1);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kCrash) == 0);
  crash(Vec2(1.0, 0.0), Vec2(-1.0, 0.0));  // 2 m/s, equal speeds: drawn, both
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kCrash) == 2);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kCrash) == 1);
  {
    // The game events since NORMAL_START: the fast ball (yellow 1's kick), then the two crashes:
    // yellow 2 the violator against blue 2, then drawn.
    const std::vector<RefereeGameEvent> events = m.referee.message().game_events;
    REQUIRE(events.size() == 3);
    CHECK(events[0].type == "BOT_KICKED_BALL_TOO_FAST");
    CHECK(events[0].by_bot == std::optional<int>(1));
    REQUIRE(events[0].speed);
    CHECK(*events[0].speed == Approx(std::sqrt(45.0)).epsilon(1e-12));
    CHECK(events[1].type == "BOT_CRASH_UNIQUE");
    CHECK(events[1].by_team == std::optional<TeamColor>(TeamColor::kYellow));
    CHECK(events[1].by_bot == std::optional<int>(2));
    CHECK(events[1].other_bot == std::optional<int>(2));
    CHECK(events[1].speed == std::optional<double>(2.0));
    CHECK(events[1].speed_difference == std::optional<double>(2.0));
    CHECK(events[2].type == "BOT_CRASH_DRAWN");
    REQUIRE(events[2].location);
    CHECK(events[2].location->x() == Approx(-2.91).margin(kPlaceTolerance_m));  // the midpoint
  }
  crash(Vec2(0.0, 2.0), Vec2::Zero());  // across the centre line: 0 m/s along it, no crash
  crash(Vec2(1.4, 0.0), Vec2::Zero());  // 1.4 m/s: below 1.5
  CHECK(m.referee.fouls().count(TeamColor::kYellow, FoulKind::kCrash) == 2);

  // Blue 3 wholly inside its defense area (x in [4.2, 6], |y| <= 1.8: 5.5 +- 0.09) touches the ball:
  // once while the contact lasts; the goalkeeper (blue 0) there is no foul.
  m.obs.ball_contacts = {RobotRef{TeamColor::kBlue, 3}, RobotRef{TeamColor::kBlue, 0}};
  m.runUntil(9.0);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kDefenderInDefenseArea) == 1);
  m.obs.ball_contacts.clear();
  m.runUntil(9.125);
  m.obs.ball_contacts = {RobotRef{TeamColor::kBlue, 3}};
  m.runUntil(9.25);
  CHECK(m.referee.fouls().count(TeamColor::kBlue, FoulKind::kDefenderInDefenseArea) == 2);

  // A contact naming a robot the observation lacks is refused.
  m.obs.contacts = {{RobotRef{TeamColor::kYellow, 9}, RobotRef{TeamColor::kBlue, 2}, Vec2::Zero(), Vec2::Zero()}};
  m.obs.t += kStep_s;
  CHECK_THROWS_AS(m.referee.update(m.obs), InputError);
}

TEST_CASE("the referee's message encodes and decodes with every new field") {
  RefereeSetup setup;
  setup.yellow_name = "Yellow FC";
  setup.blue_name = "Blue United";
  setup.yellow_goalkeeper = 1;
  setup.blue_goalkeeper = 2;
  setup.blue_team_on_positive_half = true;
  setup.start_epoch_us = 1'700'000'000'000'000;
  Match m(setup);
  m.obs.robots = {{TeamColor::kYellow, 3, Vec2(2.0, 2.0), Vec2(2.0, 0.0)}};
  m.kickOff();  // yellow 3 sped in the opening STOP: one foul
  m.obs.robots.clear();
  m.obs.last_touch = RobotRef{TeamColor::kBlue, 4};
  m.obs.ball_p_F = Vec2(-2.0, 4.0);
  m.runUntil(7.5);
  m.obs.ball_p_F = Vec2(-2.0, 4.53);
  m.runUntil(7.625);  // STOP: placement at (-2, 4.3), DIRECT_FREE_YELLOW next

  const RefereeMessage msg = m.referee.message();
  const auto back = decodeReferee(encodeReferee(msg));
  REQUIRE(back);
  CHECK(back->info.stage == "NORMAL_FIRST_HALF");
  CHECK(back->info.command == "STOP");
  CHECK(back->info.yellow_goalkeeper == 1);
  CHECK(back->info.blue_goalkeeper == 2);
  CHECK(back->command_counter == 4);
  CHECK(back->packet_timestamp_us == setup.start_epoch_us + 7'625'000);
  CHECK(back->command_timestamp_us == std::optional<std::uint64_t>(setup.start_epoch_us + 7'625'000));
  CHECK(back->yellow_name == "Yellow FC");
  CHECK(back->blue_team_on_positive_half == std::optional<bool>(true));
  CHECK(back->yellow == msg.yellow);
  CHECK(back->blue == msg.blue);
  CHECK(back->yellow.foul_counter == std::optional<std::uint32_t>(1));
  CHECK(back->yellow.can_place_ball == std::optional<bool>(false));
  CHECK(back->yellow.max_allowed_bots == std::optional<std::uint32_t>(11));
  // 300 - 0.625 s of the half gone: whole µs, exact.
  CHECK(back->stage_time_left == std::optional<double>(299.375));
  REQUIRE(back->designated_position);
  CHECK(back->designated_position->x() == Approx(-2.0).margin(1e-9));  // float mm: 1e-9 m is far below its rounding
  CHECK(back->designated_position->y() == Approx(4.3).margin(1e-9));
  CHECK(back->next_command == std::optional<std::string>("DIRECT_FREE_YELLOW"));
  CHECK(back->current_action_time_remaining == std::optional<double>(4.0));
  CHECK(back->status_message == msg.status_message);
  // The stoppage's game event (the speeding's went when the kick-off started the game): blue touched
  // the ball last, where it was seen out (a float on the wire: 4.53 to within 1e-6 m).
  REQUIRE(back->game_events.size() == 1);
  const RefereeGameEvent& out = back->game_events[0];
  CHECK(out.type == "BALL_LEFT_FIELD_TOUCH_LINE");
  CHECK(out.by_team == std::optional<TeamColor>(TeamColor::kBlue));
  CHECK(out.by_bot == std::optional<int>(4));
  REQUIRE(out.location);
  CHECK(out.location->x() == -2.0);
  CHECK(out.location->y() == Approx(4.53).margin(1e-6));
  CHECK(out.created_timestamp_us == std::optional<std::uint64_t>(setup.start_epoch_us + 7'625'000));
}

TEST_CASE("the referee refuses observations that go back in time or are not finite, and bad goalkeepers") {
  Match m;
  m.obs.t = 1.0;
  m.act();
  m.obs.t = 0.5;
  CHECK_THROWS_AS(m.referee.update(m.obs), InputError);
  m.obs.t = 2.0;
  m.obs.ball_p_F = Vec2(std::nan(""), 0.0);
  CHECK_THROWS_AS(m.referee.update(m.obs), InputError);
  RefereeSetup bad;
  bad.blue_goalkeeper = 16;
  CHECK_THROWS_AS(BuiltInReferee(defaults(), fieldA(), bad), InputError);
}

/// A random game of `steps` steps of 0.05 s: the ball drifts and is kicked about (out of the field
/// now and then), four robots move at random speeds, random touches and contacts. Returns every
/// step's encoded message, checking the invariants on the way.
std::vector<std::string> randomGame(std::uint64_t seed, std::uint64_t steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  BuiltInReferee referee(defaults(), fieldA(), RefereeSetup{});
  RefereeObservation o;
  o.robots = {{TeamColor::kYellow, 0, Vec2(-3.0, 0.0), Vec2::Zero()}, {TeamColor::kYellow, 1, Vec2(-1.0, 1.0), Vec2::Zero()},
              {TeamColor::kBlue, 0, Vec2(3.0, 0.0), Vec2::Zero()}, {TeamColor::kBlue, 1, Vec2(1.0, -1.0), Vec2::Zero()}};
  std::vector<std::string> messages;
  std::uint32_t counter = 0;
  GameStage stage = GameStage::kFirstHalfPre;
  double stage_left = 0;
  for (std::uint64_t k = 0; k < steps; ++k) {
    CAPTURE(seed, k);
    o.t = 0.05 * static_cast<double>(k);
    if (chance(rng) < 0.02) o.ball_v_F = 4.0 * Vec2(unit(rng), unit(rng));  // a kick, up to 5.7 m/s
    o.ball_p_F += 0.05 * o.ball_v_F;
    o.last_touch = RobotRef{chance(rng) < 0.5 ? TeamColor::kYellow : TeamColor::kBlue, chance(rng) < 0.5 ? 0 : 1};
    for (RefereeObservation::Robot& r : o.robots) {
      r.v_F = 2.0 * Vec2(unit(rng), unit(rng));
      r.p_F = clampToField(fieldA(), r.p_F + 0.05 * r.v_F);
    }
    o.ball_contacts.clear();
    if (chance(rng) < 0.05) o.ball_contacts.push_back(*o.last_touch);
    o.contacts.clear();
    if (chance(rng) < 0.05) o.contacts.push_back({{TeamColor::kYellow, 0}, {TeamColor::kBlue, 0}, o.robots[0].v_F, o.robots[2].v_F});
    const RefereeAction action = referee.update(o);
    if (action.place_ball) {
      // Placements lie in the field.
      CHECK(isInsideField(fieldA(), *action.place_ball));
      o.ball_p_F = *action.place_ball;
      o.ball_v_F = Vec2::Zero();
    }
    // One new command an update at most, counted one by one.
    const std::uint32_t now = referee.commandCounter();
    CHECK((now == counter || now == counter + 1));
    counter = now;
    const RefereeMessage msg = referee.message();
    // The stage clock only runs down within a stage.
    if (referee.stage() == stage) CHECK(*msg.stage_time_left <= stage_left);
    stage = referee.stage();
    stage_left = *msg.stage_time_left;
    // The team infos' foul counters are the fouls counted.
    CHECK(msg.yellow.foul_counter == std::optional<std::uint32_t>(referee.fouls().total(TeamColor::kYellow)));
    CHECK(msg.blue.foul_counter == std::optional<std::uint32_t>(referee.fouls().total(TeamColor::kBlue)));
    // Every message encodes and decodes.
    std::string bytes = encodeReferee(msg);
    const auto back = decodeReferee(bytes);
    REQUIRE(back);
    CHECK(back->command_counter == now);
    messages.push_back(std::move(bytes));
  }
  return messages;
}

TEST_CASE("random games: invariants hold, every message encodes, and the same game gives the same bytes", "[property]") {
  const std::uint64_t steps = test::propertyCount(8000);  // 400 s: through half time
  const std::uint64_t seed = test::propertySeed();
  const std::vector<std::string> first = randomGame(seed, steps);
  const std::vector<std::string> second = randomGame(seed, steps);
  CHECK(first == second);
}

}  // namespace
}  // namespace ssl
