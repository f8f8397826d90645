// The simulator's scripts (sim/sim_script_json.hpp): good files read as written, bad ones refused
// with a message naming the file, the line and the key.
#include "ssltool/sim/sim_script_json.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "ssltool/core/error.hpp"

namespace ssl {

TEST_CASE("a placement reads the ball and the robots as written", "[sim][script]") {
  const SimPlacement p = placementFromJson(
      R"({"ball": {"pos": [1.5, -0.5], "vel": [2, 0]},
          "robots": [{"team": "blue", "id": 3, "pos": [-1, 2], "orientation": 1.25},
                     {"team": "yellow", "id": 3, "pos": [1, 2]}]})",
      "--place p.json: ");
  CHECK(p.ball_p_F == Vec2(1.5, -0.5));
  CHECK(p.ball_v_F == Vec2(2, 0));
  REQUIRE(p.robots.size() == 2);
  CHECK(p.robots[0].team == TeamColor::kBlue);
  CHECK(p.robots[0].id == 3);
  CHECK(p.robots[0].p_F == Vec2(-1, 2));
  CHECK(p.robots[0].theta == 1.25);
  CHECK(p.robots[1].team == TeamColor::kYellow);
  CHECK(p.robots[1].theta == 0);
  CHECK(p.source == "--place p.json: ");
}

TEST_CASE("a bad placement is refused naming the key", "[sim][script]") {
  const std::string l = "--place p.json: ";
  CHECK_THROWS_WITH(placementFromJson(R"({"balls": {}})", l), "--place p.json: balls: unknown key");
  CHECK_THROWS_WITH(placementFromJson(R"({"robots": [{"team": "red", "id": 0, "pos": [0, 0]}]})", l),
                    "--place p.json: robots[0].team: expected \"blue\" or \"yellow\", got \"red\"");
  CHECK_THROWS_WITH(placementFromJson(R"({"robots": [{"team": "blue", "id": 16, "pos": [0, 0]}]})", l),
                    "--place p.json: robots[0].id: expected an id in 0..15, got 16");
  CHECK_THROWS_WITH(placementFromJson(R"({"robots": [{"team": "blue", "id": 1}]})", l),
                    "--place p.json: robots[0].pos: missing key");
  CHECK_THROWS_WITH(placementFromJson(R"({"robots": [{"team": "blue", "id": 1, "pos": [0, 0], "speed": 1}]})", l),
                    "--place p.json: robots[0].speed: unknown key");
  CHECK_THROWS_WITH(placementFromJson(R"({"robots": [{"team": "blue", "id": 1, "pos": [0, 0]},
                                                    {"team": "blue", "id": 1, "pos": [1, 0]}]})", l),
                    "--place p.json: robots[1]: a second blue robot 1");
  CHECK_THROWS_WITH(placementFromJson("[1", l), Catch::StartsWith("--place p.json: not valid JSON"));
  // Hostile texts go through the bounded parse (core/json_text.hpp): an input error, not a crash.
  CHECK_THROWS_AS(placementFromJson(R"({"ball": {"pos": [1e999, 0]}})", l), InputError);
  CHECK_THROWS_AS(placementFromJson(std::string(100000, '['), l), InputError);
  CHECK_THROWS_AS(commandsFromJsonLines(R"({"t": 1e999, "team": "blue", "id": 0, "vel_local": [0, 0, 0]})", l),
                  InputError);
  CHECK_THROWS_AS(placementFromJson(R"({"ball": {"pos": [0]}})", l), InputError);
}

TEST_CASE("commands read one a line, blank lines skipped", "[sim][script]") {
  const std::vector<TimedCommand> c = commandsFromJsonLines(
      "{\"t\": 0, \"team\": \"blue\", \"id\": 0, \"vel_local\": [1, 0.5, 2]}\n"
      "\n"
      "{\"t\": 1.5, \"team\": \"yellow\", \"id\": 2, \"vel_global\": [0, -1, 0], \"kick\": {\"speed\": 3, \"chip\": true}, "
      "\"dribbler\": true}\n",
      "--commands c.jsonl: ");
  REQUIRE(c.size() == 2);
  CHECK(c[0].command.frame == RobotCommand::Frame::kLocal);
  CHECK(c[0].command.velocity == Vec2(1, 0.5));
  CHECK(c[0].command.angular_velocity == 2);
  CHECK(!c[0].command.kick);
  CHECK(!c[0].command.dribbler);
  CHECK(c[1].t == 1.5);
  CHECK(c[1].robot == RobotRef{TeamColor::kYellow, 2});
  CHECK(c[1].command.frame == RobotCommand::Frame::kGlobal);
  REQUIRE(c[1].command.kick);
  CHECK(c[1].command.kick->speed_mps == 3);
  CHECK(c[1].command.kick->chip);
  CHECK(c[1].command.dribbler);
  CHECK(c[1].source == "--commands c.jsonl: line 3: ");
}

TEST_CASE("a bad command line is refused naming the line and the key", "[sim][script]") {
  const std::string l = "--commands c.jsonl: ";
  const std::string good = "{\"t\": 1, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0]}\n";
  CHECK_THROWS_WITH(commandsFromJsonLines(good + "{\"t\": 0.5, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0]}", l),
                    "--commands c.jsonl: line 2: t: 0.5 s is before the previous line's 1 s (times must not decrease)");
  CHECK_THROWS_WITH(commandsFromJsonLines(good + "{\"t\": 2, \"team\": \"blue\", \"id\": 0, \"vel\": [0, 0, 0]}", l),
                    "--commands c.jsonl: line 2: vel: unknown key");
  CHECK_THROWS_WITH(commandsFromJsonLines("{\"t\": 2, \"team\": \"blue\", \"id\": 0}", l),
                    "--commands c.jsonl: line 1: expected exactly one of vel_local and vel_global");
  CHECK_THROWS_WITH(commandsFromJsonLines("{\"t\": 2, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0]}", l),
                    "--commands c.jsonl: line 1: vel_local: expected [forward, left, angular], three numbers, got [0,0]");
  CHECK_THROWS_WITH(
      commandsFromJsonLines("{\"t\": 2, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0], \"kick\": {\"speed\": -1}}", l),
      "--commands c.jsonl: line 1: kick.speed: expected a speed ≥ 0 m/s, got -1");
  CHECK_THROWS_WITH(
      commandsFromJsonLines("{\"t\": 2, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0], \"dribbler\": 1}", l),
      "--commands c.jsonl: line 1: dribbler: expected true or false, got 1");
  CHECK_THROWS_WITH(commandsFromJsonLines(good + good + "{oops", l), Catch::StartsWith("--commands c.jsonl: line 3: not valid JSON"));
}

}  // namespace ssl
