#include "ssltool/protocol/league_packets.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "proto/ssl_gc_game_event.pb.h"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"

namespace ssl {
namespace {

CameraFrame sampleFrame() {
  CameraFrame f;
  f.camera_id = 3;
  f.frame_number = 4242;
  f.t_capture = 1700000000.125;
  f.t_sent = 1700000000.129;
  f.balls.push_back({Vec2(1.0, -0.5), 0.0, 0.9});
  f.robots.push_back({TeamColor::kYellow, 7, Vec2(-2.0, 1.25), 3.0, 0.8});
  f.robots.push_back({TeamColor::kBlue, 2, Vec2(0.5, 0.25), std::nullopt, 0.7});
  return f;
}

TEST_CASE("a camera frame is sent in the league's millimetres and read back in metres") {
  const std::string bytes = encodeVisionPacket(sampleFrame());
  SSL_WrapperPacket wire;
  REQUIRE(wire.ParseFromString(bytes));
  REQUIRE(wire.has_detection());
  const SSL_DetectionFrame& d = wire.detection();
  CHECK(d.camera_id() == 3);
  CHECK(d.frame_number() == 4242);
  CHECK(d.t_capture() == 1700000000.125);
  REQUIRE(d.balls_size() == 1);
  CHECK(d.balls(0).x() == Approx(1000.0f));
  CHECK(d.balls(0).y() == Approx(-500.0f));
  REQUIRE(d.robots_yellow_size() == 1);
  REQUIRE(d.robots_blue_size() == 1);
  CHECK(d.robots_yellow(0).robot_id() == 7);
  CHECK(d.robots_yellow(0).x() == Approx(-2000.0f));
  CHECK_FALSE(d.robots_blue(0).has_orientation());

  const auto back = decodeVisionPacket(bytes);
  REQUIRE(back);
  REQUIRE(back->detection);
  CHECK_FALSE(back->geometry);
  const CameraFrame& f = *back->detection;
  CHECK(f.camera_id == 3);
  CHECK(f.t_sent == 1700000000.129);
  REQUIRE(f.balls.size() == 1);
  CHECK(f.balls[0].pos.x() == Approx(1.0));
  CHECK(f.balls[0].confidence == Approx(0.9));
  REQUIRE(f.robots.size() == 2);
  CHECK(f.robots[0].team == TeamColor::kYellow);
  CHECK(f.robots[0].pos.y() == Approx(1.25));
  REQUIRE(f.robots[0].orientation);
  CHECK(*f.robots[0].orientation == Approx(3.0));
  CHECK(f.robots[1].team == TeamColor::kBlue);
  CHECK_FALSE(f.robots[1].orientation);
}

TEST_CASE("geometry and its ball model cross the boundary in SI units") {
  VisionGeometry g;
  g.field.length = 12.0;
  g.field.width = 9.0;
  g.field.goal_width = 1.8;
  g.field.goal_depth = 0.18;
  g.field.defense_depth = 1.8;
  g.field.defense_width = 3.6;
  g.field.boundary_width_touch = 0.3;
  g.field.boundary_width_goal = 0.6;
  g.field.center_circle_radius = 0.5;
  g.field.ball_radius = 0.0215;
  g.field.robot_radius = 0.09;
  g.ball_model = BallParams{-3.0, -0.26, 0.64};
  const std::string bytes = encodeVisionPacket(sampleFrame(), &g);
  SSL_WrapperPacket wire;
  REQUIRE(wire.ParseFromString(bytes));
  CHECK(wire.geometry().field().field_length() == 12000);
  CHECK(wire.geometry().field().boundary_width_goal_line() == 600);
  CHECK(wire.geometry().models().straight_two_phase().acc_roll() == -0.26);
  const auto back = decodeVisionPacket(bytes);
  REQUIRE(back);
  REQUIRE(back->geometry);
  CHECK(back->geometry->field.width == Approx(9.0));
  CHECK(back->geometry->field.boundary_width_goal == Approx(0.6));
  CHECK(back->geometry->field.ball_radius == Approx(0.0215));
  REQUIRE(back->geometry->ball_model);
  CHECK(back->geometry->ball_model->k_switch == 0.64);
  // Without a chip model or calibrations, none is sent.
  CHECK_FALSE(wire.geometry().models().has_chip_fixed_loss());
  CHECK(wire.geometry().calib_size() == 0);
}

TEST_CASE("the geometry's chip model and camera calibrations are sent and read back") {
  VisionGeometry g;
  g.field.length = 12.0;
  g.field.width = 9.0;
  g.chip_model = ChipBallDamping{0.8, 0.85, 0.47};
  g.calibrated_camera_ids = {0, 1, 2, 3};
  const std::string bytes = encodeVisionPacket(sampleFrame(), &g);
  SSL_WrapperPacket wire;
  REQUIRE(wire.ParseFromString(bytes));
  CHECK(wire.geometry().models().chip_fixed_loss().damping_z() == 0.47);  // doubles on the wire: exact
  REQUIRE(wire.geometry().calib_size() == 4);
  CHECK(wire.geometry().calib(2).camera_id() == 2);
  CHECK(wire.geometry().calib(2).q3() == 1.0f);  // the identity rotation: no lens model here
  const auto back = decodeVisionPacket(bytes);
  REQUIRE(back);
  REQUIRE(back->geometry);
  REQUIRE(back->geometry->chip_model);
  CHECK(back->geometry->chip_model->xy_first_hop == 0.8);
  CHECK(back->geometry->chip_model->xy_other_hops == 0.85);
  CHECK(back->geometry->calibrated_camera_ids == std::vector<std::uint32_t>{0, 1, 2, 3});
  CHECK_FALSE(back->geometry->ball_model);
}

TEST_CASE("a packet is not trusted: garbage is refused and non-finite detections dropped") {
  CHECK_FALSE(decodeVisionPacket("\x0a\x05garbage"));
  CHECK_FALSE(decodeReferee("\xff\xff\xff"));
  CameraFrame f = sampleFrame();
  f.balls.push_back({Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0), 0.0, 1.0});
  f.robots.push_back({TeamColor::kBlue, 3, Vec2(0.0, std::numeric_limits<double>::infinity()), 0.0, 1.0});
  const auto back = decodeVisionPacket(encodeVisionPacket(f));
  REQUIRE(back);
  REQUIRE(back->detection);
  CHECK(back->detection->balls.size() == 1);
  CHECK(back->detection->robots.size() == 2);
}

TEST_CASE("a referee message round trips with its names and goalkeepers") {
  RefereeMessage m;
  m.info = {"NORMAL_SECOND_HALF", "DIRECT_FREE_BLUE", 1, 4};
  m.command_counter = 17;
  m.packet_timestamp_us = 1'700'000'000'000'000;
  m.yellow_name = "Yellow FC";
  m.blue_name = "Blue United";
  m.blue_team_on_positive_half = true;
  const std::string bytes = encodeReferee(m);
  Referee wire;
  REQUIRE(wire.ParseFromString(bytes));
  CHECK(wire.stage() == Referee::NORMAL_SECOND_HALF);
  CHECK(wire.command() == Referee::DIRECT_FREE_BLUE);
  CHECK(wire.blue().goalkeeper() == 4);
  const auto back = decodeReferee(bytes);
  REQUIRE(back);
  CHECK(back->info.stage == "NORMAL_SECOND_HALF");
  CHECK(back->info.command == "DIRECT_FREE_BLUE");
  CHECK(back->info.yellow_goalkeeper == 1);
  CHECK(back->info.blue_goalkeeper == 4);
  CHECK(back->command_counter == 17);
  CHECK(back->yellow_name == "Yellow FC");
  REQUIRE(back->blue_team_on_positive_half);
  CHECK(*back->blue_team_on_positive_half);

  m.info.stage = "HALF_TIME_SNACKS";
  CHECK_THROWS_AS(encodeReferee(m), InputError);
}

TEST_CASE("a referee message round trips with its team infos, placement target, stage time and next command") {
  RefereeMessage m;
  m.info = {"NORMAL_FIRST_HALF", "STOP", 2, 7};
  m.command_counter = 42;
  m.packet_timestamp_us = 1'700'000'123'000'000;
  m.command_timestamp_us = 1'700'000'120'500'000;
  m.yellow_name = "Yellow FC";
  m.blue_name = "Blue United";
  m.blue_team_on_positive_half = false;
  m.yellow.score = 2;
  m.yellow.red_cards = 1;
  m.yellow.yellow_card_times = {12.5, 97.25};
  m.yellow.yellow_cards = 3;
  m.yellow.timeouts = 3;
  m.yellow.timeout_time = 212.75;
  m.yellow.foul_counter = 7;
  m.yellow.ball_placement_failures = 1;
  m.yellow.can_place_ball = false;
  m.yellow.max_allowed_bots = 10;
  m.yellow.bot_substitution_intent = true;
  m.yellow.ball_placement_failures_reached = false;
  m.yellow.bot_substitution_allowed = true;
  m.yellow.bot_substitutions_left = 4;
  m.yellow.bot_substitution_time_left = 9.5;
  m.blue.score = 1;
  m.blue.foul_counter = 0;
  m.blue.can_place_ball = true;
  m.blue.max_allowed_bots = 11;
  m.stage_time_left = -1.25;               // overrun: negative on the wire too
  m.designated_position = Vec2(-4.3, 2.8);  // a goal kick's corner, Division A
  m.next_command = "DIRECT_FREE_BLUE";
  m.current_action_time_remaining = 4.5;
  m.status_message = "ball left the field over the goal line";
  const std::string bytes = encodeReferee(m);

  // The wire in the league's units: µs and mm (4.3 m -> -4300 mm as a float).
  Referee wire;
  REQUIRE(wire.ParseFromString(bytes));
  CHECK(wire.command_timestamp() == 1'700'000'120'500'000u);
  CHECK(wire.stage_time_left() == -1'250'000);
  CHECK(wire.designated_position().x() == -4300.0f);
  CHECK(wire.designated_position().y() == 2800.0f);
  CHECK(wire.next_command() == Referee::DIRECT_FREE_BLUE);
  CHECK(wire.current_action_time_remaining() == 4'500'000);
  REQUIRE(wire.yellow().yellow_card_times_size() == 2);
  CHECK(wire.yellow().yellow_card_times(0) == 12'500'000u);
  CHECK(wire.yellow().yellow_card_times(1) == 97'250'000u);
  CHECK(wire.yellow().timeout_time() == 212'750'000u);
  CHECK(wire.yellow().bot_substitution_time_left() == 9'500'000u);
  CHECK(wire.yellow().goalkeeper() == 2);
  CHECK(wire.blue().goalkeeper() == 7);
  CHECK(wire.blue().timeouts() == 4);                // the defaults: the game controller's 4 timeouts
  CHECK(wire.blue().timeout_time() == 300'000'000u);  // and 5 min of timeout time
  CHECK_FALSE(wire.blue().has_ball_placement_failures());  // absent optionals stay absent
  CHECK_FALSE(wire.blue().has_bot_substitution_intent());

  const auto back = decodeReferee(bytes);
  REQUIRE(back);
  CHECK(back->info.stage == "NORMAL_FIRST_HALF");
  CHECK(back->info.command == "STOP");
  CHECK(back->command_counter == 42);
  CHECK(back->packet_timestamp_us == m.packet_timestamp_us);
  CHECK(back->command_timestamp_us == m.command_timestamp_us);
  CHECK(back->blue_team_on_positive_half == std::optional<bool>(false));
  // Durations chosen as whole µs and counters: exact both ways.
  CHECK(back->yellow == m.yellow);
  CHECK(back->blue == m.blue);
  REQUIRE(back->stage_time_left);
  CHECK(*back->stage_time_left == -1.25);
  // mm as float: -4300 and 2800 are exact floats, and back in m within a double's rounding of 1e-3 x.
  REQUIRE(back->designated_position);
  CHECK(back->designated_position->x() == Approx(-4.3).margin(1e-12));
  CHECK(back->designated_position->y() == Approx(2.8).margin(1e-12));
  CHECK(back->next_command == m.next_command);
  CHECK(back->current_action_time_remaining == m.current_action_time_remaining);
  CHECK(back->status_message == m.status_message);
  // Encoding the decoded message gives the same bytes.
  CHECK(encodeReferee(*back) == bytes);
}

TEST_CASE("a referee message's game events round trip, each in its sub-message") {
  RefereeMessage m;
  m.info = {"NORMAL_FIRST_HALF", "STOP", 0, 0};
  m.packet_timestamp_us = 1'000'000;
  const auto event = [](std::string type) {
    RefereeGameEvent e;
    e.type = std::move(type);
    e.created_timestamp_us = 900'000;
    return e;
  };
  // Values that floats hold exactly (multiples of 1/8), so that the round trip is exact.
  RefereeGameEvent goal = event("GOAL");
  goal.by_team = TeamColor::kYellow;
  goal.kicking_team = TeamColor::kBlue;  // an own goal
  goal.by_bot = 5;
  goal.location = Vec2(6.125, -0.25);
  goal.max_ball_height = 0.125;
  RefereeGameEvent out = event("BALL_LEFT_FIELD_TOUCH_LINE");
  out.by_team = TeamColor::kBlue;
  out.by_bot = 4;
  out.location = Vec2(1.5, 4.625);
  RefereeGameEvent fast = event("BOT_TOO_FAST_IN_STOP");
  fast.by_team = TeamColor::kYellow;
  fast.by_bot = 2;
  fast.location = Vec2(2.0, 2.0);
  fast.speed = 2.5;
  RefereeGameEvent close = event("DEFENDER_TOO_CLOSE_TO_KICK_POINT");
  close.by_team = TeamColor::kBlue;
  close.by_bot = 1;
  close.distance = 0.375;
  RefereeGameEvent defender = event("DEFENDER_IN_DEFENSE_AREA");
  defender.by_team = TeamColor::kBlue;
  defender.by_bot = 3;
  defender.distance = 0.5;
  RefereeGameEvent kick = event("BOT_KICKED_BALL_TOO_FAST");
  kick.by_team = TeamColor::kYellow;
  kick.by_bot = 1;
  kick.speed = 7.25;
  RefereeGameEvent unique = event("BOT_CRASH_UNIQUE");
  unique.by_team = TeamColor::kYellow;
  unique.by_bot = 2;
  unique.other_bot = 6;
  unique.speed = 2.0;
  unique.speed_difference = 1.5;
  RefereeGameEvent drawn = event("BOT_CRASH_DRAWN");
  drawn.by_bot = 7;
  drawn.other_bot = 8;
  drawn.location = Vec2(-3.0, 0.5);
  drawn.speed = 2.0;
  drawn.speed_difference = 0.0;
  RefereeGameEvent progress = event("NO_PROGRESS_IN_GAME");
  progress.location = Vec2(1.0, 1.0);
  progress.time = 5.0;
  RefereeGameEvent cards = event("MULTIPLE_FOULS");  // no sub-message here: its type alone
  m.game_events = {goal, out, fast, close, defender, kick, unique, drawn, progress, cards};
  const std::string bytes = encodeReferee(m);

  Referee wire;
  REQUIRE(wire.ParseFromString(bytes));
  REQUIRE(wire.game_events_size() == 10);
  CHECK(wire.game_events(0).goal().by_team() == Team::YELLOW);
  CHECK(wire.game_events(0).goal().kicking_team() == Team::BLUE);
  CHECK(wire.game_events(1).ball_left_field_touch_line().location().y() == 4.625f);  // m on the wire
  CHECK(wire.game_events(4).defender_in_defense_area().by_bot() == 3);
  CHECK(wire.game_events(7).bot_crash_drawn().bot_blue() == 8);
  CHECK(wire.game_events(9).type() == GameEvent::MULTIPLE_FOULS);
  const auto back = decodeReferee(bytes);
  REQUIRE(back);
  REQUIRE(back->game_events.size() == 10);
  for (std::size_t i = 0; i < m.game_events.size(); ++i) {
    CAPTURE(m.game_events[i].type);
    CHECK(back->game_events[i] == m.game_events[i]);
  }

  RefereeMessage bad = m;
  bad.game_events = {event("GOAL")};  // its by_team is required on the wire
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad.game_events = {event("FOUL_OF_THE_CENTURY")};
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad.game_events = {fast};
  bad.game_events[0].by_bot = 16;
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
}

TEST_CASE("a referee message without the new fields is sent without them, and bad values are refused") {
  RefereeMessage m;
  m.info = {"NORMAL_FIRST_HALF_PRE", "HALT", 0, 0};
  m.packet_timestamp_us = 5'000'000;
  Referee wire;
  REQUIRE(wire.ParseFromString(encodeReferee(m)));
  CHECK(wire.command_timestamp() == 5'000'000u);  // the packet's time when none is given
  CHECK_FALSE(wire.has_stage_time_left());
  CHECK_FALSE(wire.has_designated_position());
  CHECK_FALSE(wire.has_next_command());
  CHECK_FALSE(wire.yellow().has_foul_counter());
  const auto back = decodeReferee(wire.SerializeAsString());
  REQUIRE(back);
  CHECK_FALSE(back->designated_position);
  CHECK_FALSE(back->next_command);
  CHECK_FALSE(back->yellow.foul_counter);

  RefereeMessage bad = m;
  bad.next_command = "PENALTY_FOR_EVERYONE";
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad = m;
  bad.yellow.yellow_card_times = {-1.0};
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad = m;
  bad.blue.timeout_time = 5000.0;  // beyond (2^32 - 1) us
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad = m;
  bad.stage_time_left = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
  bad = m;
  bad.designated_position = Vec2(std::numeric_limits<double>::infinity(), 0.0);
  CHECK_THROWS_AS(encodeReferee(bad), InputError);
}

}  // namespace
}  // namespace ssl
