#include "ssltool/core/world_state_json.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "support/input_error.hpp"
#include "support/property.hpp"
#include "support/random_world_states.hpp"

namespace ssl {
namespace {

using nlohmann::json;

// The message of reading `text` with the simdjson parser (what the JSON Lines batches use), checked
// to be the nlohmann reader's (parseJsonText) too: one set of rules, one wording.
std::string errorOf(const std::string& text) {
  WorldStateParser parser;
  const std::string fast = test::inputErrorOf([&] { parser.parse(text, "s.json: "); });
  CHECK(fast == test::inputErrorOf([&] { worldStateFromJson(parseJsonText(text, "s.json: "), "s.json: "); }));
  return fast;
}

const char* kState = R"({"t": 12.5, "ours": "yellow",
  "ball": {"pos": [1.0, -0.5], "vel": [0.3, 0.4]},
  "robots": [
    {"team": "blue", "id": 0, "pos": [-5.5, 0.1], "vel": [0, 0], "orientation": 0.0, "goalie": true},
    {"team": "yellow", "id": 3, "pos": [2, 1], "vel": [-1, 0.5], "orientation": 4.0, "angular_velocity": 1.5},
    {"team": "blue", "id": 3, "pos": [0, 0], "vel": [0, 0], "orientation": -1.0, "extra": "ignored"}],
  "referee": {"stage": "NORMAL_FIRST_HALF", "command": "FORCE_START", "yellow_goalkeeper": 1, "blue_goalkeeper": 0}})";

}  // namespace

TEST_CASE("a world state reads from the issue's schema", "[io][world_state]") {
  const WorldState s = parseWorldState(kState, "s.json: ");
  CHECK(s.t == 12.5);
  REQUIRE(s.ours);
  CHECK(*s.ours == TeamColor::kYellow);
  REQUIRE(s.ball);
  CHECK(s.ball->pos == Vec2(1.0, -0.5));
  CHECK(s.ball->vel == Vec2(0.3, 0.4));
  REQUIRE(s.robots.size() == 3);
  CHECK(s.robots[0].team == TeamColor::kBlue);
  CHECK(s.robots[0].goalie);
  CHECK(s.robots[1].team == TeamColor::kYellow);
  CHECK(s.robots[1].id == 3);
  CHECK(s.robots[1].vel == Vec2(-1, 0.5));
  // 4.0 rad wraps to 4 − 2π = −2.28319 rad.
  CHECK(s.robots[1].orientation == Approx(4.0 - 2.0 * std::numbers::pi).margin(1e-12));
  CHECK(s.robots[1].angular_velocity == 1.5);
  CHECK_FALSE(s.robots[1].goalie);
  CHECK(s.robots[2].angular_velocity == 0.0);  // absent: 0
  REQUIRE(s.referee);
  CHECK(s.referee->stage == "NORMAL_FIRST_HALF");
  CHECK(s.referee->command == "FORCE_START");
  CHECK(s.referee->yellow_goalkeeper == 1);
  CHECK(s.referee->blue_goalkeeper == 0);
}

TEST_CASE("the optional keys default to no t and no ours and no ball and no referee", "[io][world_state]") {
  const WorldState s = parseWorldState(R"({"robots": []})", "");
  CHECK(s.t == 0.0);
  CHECK_FALSE(s.ours);
  CHECK_FALSE(s.ball);
  CHECK(s.robots.empty());
  CHECK_FALSE(s.referee);
  CHECK_FALSE(parseWorldState(R"({"ball": null, "robots": []})", "").ball);
  const WorldState resting = parseWorldState(R"({"ball": {"pos": [1, 2]}, "robots": []})", "");
  REQUIRE(resting.ball);
  CHECK(resting.ball->vel == Vec2::Zero());
}

TEST_CASE("toJson writes a state that reads back equal", "[io][world_state]") {
  const WorldState s = parseWorldState(kState, "");
  const json j = toJson(s);
  CHECK(j["ours"] == "yellow");
  CHECK(j["robots"][2].contains("goalie"));
  CHECK_FALSE(j["robots"][2].contains("extra"));
  const WorldState back = worldStateFromJson(json::parse(j.dump()), "");
  CHECK(back.t == s.t);
  CHECK(back.ours == s.ours);
  CHECK(back.ball->pos == s.ball->pos);
  CHECK(back.ball->vel == s.ball->vel);
  REQUIRE(back.robots.size() == s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    CAPTURE(i);
    CHECK(back.robots[i].team == s.robots[i].team);
    CHECK(back.robots[i].id == s.robots[i].id);
    CHECK(back.robots[i].pos == s.robots[i].pos);
    CHECK(back.robots[i].vel == s.robots[i].vel);
    CHECK(back.robots[i].orientation == s.robots[i].orientation);  // exact: dump keeps every digit
    CHECK(back.robots[i].angular_velocity == s.robots[i].angular_velocity);
    CHECK(back.robots[i].goalie == s.robots[i].goalie);
  }
  CHECK(back.referee->command == s.referee->command);
  CHECK(back.referee->blue_goalkeeper == s.referee->blue_goalkeeper);
  CHECK(toJson(back) == j);

  WorldState bare;
  const json b = toJson(bare);
  CHECK(b["ball"].is_null());
  CHECK_FALSE(b.contains("ours"));
  CHECK_FALSE(b.contains("referee"));
  CHECK_FALSE(worldStateFromJson(b, "").ball);
}

TEST_CASE("malformed states are refused with the key and the value and the rule", "[io][world_state]") {
  CHECK(errorOf("[1, 2]") == "s.json: expected a JSON object (a world state), got [1,2]");
  CHECK_THAT(errorOf("{\"robots\": ["), Catch::StartsWith("s.json: not valid JSON: "));
  CHECK(errorOf(R"({"ours": "red", "robots": []})") == R"(s.json: ours: expected "blue" or "yellow", got "red")");
  CHECK(errorOf(R"({"ours": "blue"})") == "s.json: robots: missing key");
  CHECK(errorOf(R"({"robots": {}})") == "s.json: robots: expected an array, got {}");
  CHECK(errorOf(R"({"robots": [{"id": 1, "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})") ==
        "s.json: robots[0].team: missing key");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})") ==
        "s.json: robots[0].id: missing key");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "id": 16, "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})") ==
        "s.json: robots[0].id: expected an integer in 0..15, got 16");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "id": 1.5, "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})") ==
        "s.json: robots[0].id: expected an integer in 0..15, got 1.5");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "id": 1, "pos": [0], "vel": [0, 0], "orientation": 0}]})") ==
        "s.json: robots[0].pos: expected [x, y], two numbers, got [0]");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "id": 1, "pos": [0, 0], "vel": [0, 0]}]})") ==
        "s.json: robots[0].orientation: missing key");
  CHECK(errorOf(R"({"robots": [{"team": "blue", "id": 1, "pos": [0, 0], "vel": [0, 0], "orientation": 0,
                    "goalie": 1}]})") == "s.json: robots[0].goalie: expected true or false, got 1");
  CHECK(errorOf(R"({"ball": {"vel": [0, 0]}, "robots": []})") == "s.json: ball.pos: missing key");
  CHECK(errorOf(R"({"ball": [0, 0], "robots": []})") == "s.json: ball: expected an object or null, got [0,0]");
  CHECK(errorOf(R"({"t": "now", "robots": []})") == R"(s.json: t: expected a number, got "now")");
  CHECK(errorOf(R"({"robots": [], "referee": {"blue_goalkeeper": 20}})") ==
        "s.json: referee.blue_goalkeeper: expected an integer in -1..15, got 20");
  CHECK_THAT(errorOf(R"({"t": 1e999, "robots": []})"), Catch::StartsWith("s.json: not a finite number"));
}

TEST_CASE("two robots with the same team and id are refused naming both", "[io][world_state]") {
  const char* text = R"({"robots": [
    {"team": "blue", "id": 2, "pos": [0, 0], "vel": [0, 0], "orientation": 0},
    {"team": "yellow", "id": 2, "pos": [1, 0], "vel": [0, 0], "orientation": 0},
    {"team": "blue", "id": 2, "pos": [2, 0], "vel": [0, 0], "orientation": 0}]})";
  CHECK(errorOf(text) == "s.json: robots[2]: blue robot 2 appears twice (also robots[0])");
}

TEST_CASE("the simdjson parser reads what the nlohmann reader reads, edge cases included", "[io][world_state]") {
  WorldStateParser parser;
  // One parser for many states, its buffers reused: a large state, then a small one.
  const WorldState big = parser.parse(kState, "");
  const WorldState small = parser.parse(R"({"robots": []})", "");
  CHECK(big.robots.size() == 3);
  CHECK(small.robots.empty());
  CHECK(toJson(big) == toJson(worldStateFromJson(json::parse(kState), "")));
  // A key given twice: the last one counts, in both.
  const char* twice = R"({"t": 1, "t": 2, "robots": []})";
  CHECK(parser.parse(twice, "").t == 2.0);
  CHECK(worldStateFromJson(json::parse(twice), "").t == 2.0);
  // -0 is an integer (id 0); 1.0 is not; an integer beyond 64 bits, which simdjson cannot hold, is
  // read by nlohmann (a double) and refused by the same rule.
  const auto robot = [](const std::string& id) {
    return R"({"robots": [{"team": "blue", "id": )" + id + R"(, "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})";
  };
  CHECK(parser.parse(robot("-0"), "").robots[0].id == 0);
  CHECK(errorOf(robot("1.0")) == "s.json: robots[0].id: expected an integer in 0..15, got 1.0");
  CHECK(errorOf(robot("18446744073709551615")) ==
        "s.json: robots[0].id: expected an integer in 0..15, got 18446744073709551615");
  CHECK(errorOf(robot("184467440737095516160")) ==
        "s.json: robots[0].id: expected an integer in 0..15, got 1.844674407370955e+20");
  // The bound on nesting (kMaxJsonDepth, 64 levels) is the same: simdjson takes 64 levels, and a
  // deeper text is refused with parseJsonText's message.
  const auto nested = [](int levels) {
    return "{\"robots\": [], \"x\": " + std::string(levels - 1, '[') + std::string(levels - 1, ']') + "}";
  };
  CHECK(parser.parse(nested(64), "").robots.empty());
  CHECK(errorOf(nested(65)) == "s.json: JSON nested deeper than 64 levels (line 1, column 84)");
  // Text that is not JSON gets nlohmann's message, whichever parser was asked.
  std::string nlohmann_message;
  try {
    const json never = json::parse("{\"robots\": [}");
  } catch (const json::parse_error& e) {
    nlohmann_message = e.what();
  }
  CHECK(errorOf("{\"robots\": [}") == "s.json: not valid JSON: " + nlohmann_message);
}

TEST_CASE("team names", "[io][world_state]") {
  CHECK(teamFromString("blue") == TeamColor::kBlue);
  CHECK(teamFromString("yellow") == TeamColor::kYellow);
  CHECK_FALSE(teamFromString("Blue"));
  CHECK(toString(TeamColor::kBlue) == "blue");
}

namespace {
std::string fastJson(const WorldState& w, NumberPrecision precision) {
  std::string text;
  appendWorldStateJson(text, w, precision);
  return text;
}

/// Every number of `rounded` is that of `full` within half the quantum of its key's quantity.
void checkRounded(const json& rounded, const json& full, const std::string& key) {
  CAPTURE(key);
  if (full.is_object()) {
    REQUIRE(rounded.is_object());
    REQUIRE(rounded.size() == full.size());
    for (auto it = full.begin(); it != full.end(); ++it) checkRounded(rounded.at(it.key()), it.value(), it.key());
  } else if (full.is_array()) {
    REQUIRE(rounded.size() == full.size());
    for (std::size_t i = 0; i < full.size(); ++i) checkRounded(rounded[i], full[i], key);
  } else if (full.is_number_float()) {
    const int decimals = key == "pos" ? kPositionDecimals
                         : key == "t" ? kTimeDecimals
                         : key == "orientation" ? kAngleDecimals
                                                : kSpeedDecimals;  // vel, angular_velocity
    CHECK(std::abs(rounded.get<double>() - full.get<double>()) <= 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9));
  } else {
    CHECK(rounded == full);
  }
}
}  // namespace

TEST_CASE("appendWorldStateJson writes toJson's keys in its order, numbers in full or rounded", "[io][world_state]") {
  std::vector<WorldState> states = test::randomWorldStates(200, test::propertySeed());
  states.push_back(WorldState{});  // no ball, no robots, no ours, no referee
  states.push_back(parseWorldState(kState, ""));
  states.back().robots[1].vel = {-0.0, 1e-300};  // a negative zero and a denormal-sized value
  RefereeInfo odd;
  odd.stage = "quote \" backslash \\ newline \n tab \t control \x01 \x1f caf\xc3\xa9";
  odd.command = "";
  states.back().referee = odd;
  states.push_back(states.back());
  states.back().t = std::numeric_limits<double>::quiet_NaN();  // not finite: null, as dump() writes it
  for (std::size_t i = 0; i < states.size(); ++i) {
    CAPTURE(i);
    const WorldState& w = states[i];
    const std::string full = fastJson(w, NumberPrecision::kFull);
    const std::string dumped = toJson(w).dump();
    // ordered_json keeps the keys in the order of the text: equal means same keys, same order, same values.
    CHECK(nlohmann::ordered_json::parse(full) == nlohmann::ordered_json::parse(dumped));
    CHECK(full.find('\n') == std::string::npos);
    const std::string rounded = fastJson(w, NumberPrecision::kRounded);
    CHECK(nlohmann::ordered_json::parse(rounded).dump().size() <= nlohmann::ordered_json::parse(full).dump().size());
    checkRounded(json::parse(rounded), json::parse(full), "");
    CHECK(rounded.find("-0,") == std::string::npos);
    CHECK(rounded.find("-0]") == std::string::npos);
  }
  // The strings are escaped as dump() escapes them.
  const std::string text = fastJson(states[states.size() - 2], NumberPrecision::kFull);
  CHECK(text.find(json(odd.stage).dump()) != std::string::npos);
  // Rounded: the quanta of core/json_number.hpp, shortest text.
  WorldState one;
  one.t = 12.0000004;
  one.ball = BallState{{1.23456789, -0.00004}, {0.5, 2.0004}};
  RobotState r;
  r.pos = {0.1, 0.2};
  r.orientation = std::numbers::pi;
  r.angular_velocity = -1e-9;
  one.robots = {r};
  CHECK(fastJson(one, NumberPrecision::kRounded) ==
        R"({"ball":{"pos":[1.2346,0],"vel":[0.5,2]},"robots":[{"angular_velocity":0,"goalie":false,"id":0,)"
        R"("orientation":3.142,"pos":[0.1,0.2],"team":"yellow","vel":[0,0]}],"t":12})");
}

}  // namespace ssl
