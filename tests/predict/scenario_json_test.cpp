#include "ssltool/predict/scenario_json.hpp"

#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "support/input_error.hpp"

namespace ssl {
namespace {

using nlohmann::json;

// The message of reading `text` with the simdjson parser, checked to be the nlohmann reader's
// (parseJsonText) too.
std::string errorOf(const std::string& text) {
  ScenarioParser parser;
  const std::string fast = test::inputErrorOf([&] { parser.parse(text, "line 2: "); });
  CHECK(fast == test::inputErrorOf([&] { scenarioFromJson(parseJsonText(text, "line 2: "), "line 2: "); }));
  return fast;
}

PursuitResult knownResult() {
  PursuitResult r;
  r.time = 1.8256092959415844;
  r.point = {-0.00004, 1.438450409313775};
  r.ball_velocity = {0.0, 0.5373395454987814};
  r.robot_velocity = {-0.0004, 0.5376};
  r.detour_cost = 0.216624714178333;
  r.robot_motion_time = 1.6089845817632513;
  r.mode = PredictMode::kIntercept;
  r.method = SearchMethod::kScan;
  r.ball_stopped = true;
  r.iterations = 9;
  return r;
}

}  // namespace

TEST_CASE("scenarios read with either parser, with the same messages", "[predict][json]") {
  ScenarioParser parser;
  const PursuitScenario sc =
      parser.parse(R"({"robot_vel": [0, 0.5], "ball_pos": [1, -2], "ball_vel": [0.5, 0], "robot_pos": [-3, 4], "x": 1})", "");
  CHECK(sc.ball_pos == Vec2(1, -2));
  CHECK(sc.ball_vel == Vec2(0.5, 0));
  CHECK(sc.robot_pos == Vec2(-3, 4));
  CHECK(sc.robot_vel == Vec2(0, 0.5));
  CHECK(errorOf(R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1]})") == "line 2: robot_vel: missing key");
  CHECK(errorOf(R"({"ball_pos": [0, "a"], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})") ==
        R"(line 2: ball_pos: expected [x, y], two numbers, got [0,"a"])");
  CHECK(errorOf("[1, 2]") == "line 2: expected a JSON object, got [1,2]");
  CHECK_THAT(errorOf(R"({"ball_pos": [0, 0 "ball_vel"})"), Catch::StartsWith("line 2: not valid JSON: [json.exception.parse_error"));
  CHECK_THAT(errorOf(R"({"ball_pos": [1e999, 0]})"), Catch::StartsWith("line 2: not a finite number: "));
}

TEST_CASE("appendResultJson writes the fields in nlohmann's order, rounded to the quanta or in full",
          "[predict][json]") {
  const PursuitResult r = knownResult();
  std::string rounded;
  appendResultJson(rounded, r, NumberPrecision::kRounded);
  // Times to 1 µs, the point to 0.1 mm, velocities to 1 mm/s; -0.00004 m and -0.0004 m/s round to 0.
  CHECK(rounded ==
        R"({"ball_stopped":true,"ball_velocity":[0,0.537],"detour_cost":0.216625,"iterations":9,"method":"scan",)"
        R"("mode":"intercept","out_of_field":false,"point":[0,1.4385],"robot_motion_time":1.608985,)"
        R"("robot_velocity":[0,0.538],"time":1.825609})");
  std::string full;
  appendResultJson(full, r, NumberPrecision::kFull);
  const json j = json::parse(full);
  CHECK(j["time"].get<double>() == r.time);  // every digit: the same double back
  CHECK(j["point"][1].get<double>() == r.point.y());
  CHECK(j["robot_velocity"][0].get<double>() == -0.0004);
  // The keys and their order are those nlohmann's sorted objects gave before.
  std::vector<std::string> keys;
  const json parsed = json::parse(rounded);
  for (const auto& [key, value] : parsed.items()) keys.push_back(key);
  CHECK(keys == std::vector<std::string>{"ball_stopped", "ball_velocity", "detour_cost", "iterations", "method", "mode",
                                         "out_of_field", "point", "robot_motion_time", "robot_velocity", "time"});
}

TEST_CASE("appendResultJson adds the trajectory's samples when given", "[predict][json]") {
  const std::vector<TrajectorySample> trajectory = {{0.0, 1.0, -1.0, 0.0, 0.0}, {0.01, 0.99987843, -0.99987412, -0.0243141, 0.0251759}};
  std::string out;
  appendResultJson(out, knownResult(), NumberPrecision::kRounded, &trajectory);
  CHECK_THAT(out, Catch::EndsWith(R"("time":1.825609,"trajectory":[[0,1,-1,0,0],[0.01,0.9999,-0.9999,-0.024,0.025]]})"));
  std::string empty;
  const std::vector<TrajectorySample> none;
  appendResultJson(empty, knownResult(), NumberPrecision::kRounded, &none);
  CHECK_THAT(empty, Catch::EndsWith(R"("trajectory":[]})"));
}

}  // namespace ssl
