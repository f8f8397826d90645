#include "ssltool/core/world_state_json.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/json_string.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/json_vec2.hpp"
#include "ssltool/core/simdjson_view.hpp"

namespace ssl {
namespace {

using nlohmann::json;

// The reading rules, once for both views (core/json_view.hpp): nlohmann's and simdjson's.

[[noreturn]] void fail(std::string_view label, const JsonKey& key, std::string_view message) {
  throw InputError(fmt::format("{}{}: {}", label, key.text(), message));
}

template <class View>
double readNumber(const View& value, std::string_view label, const JsonKey& key) {
  if (!value.isNumber()) fail(label, key, fmt::format("expected a number, got {}", shownValue(value.dump())));
  const double v = value.number();
  if (!std::isfinite(v)) fail(label, key, fmt::format("expected a finite number, got {}", shownValue(value.dump())));
  return v;
}

template <class View>
const View& required(const std::optional<View>& value, std::string_view label, const JsonKey& name) {
  if (!value) fail(label, name, "missing key");
  return *value;
}

template <class View>
TeamColor readTeam(const View& value, std::string_view label, const JsonKey& key) {
  const std::optional<TeamColor> team = value.isString() ? teamFromString(value.string()) : std::nullopt;
  if (!team) fail(label, key, fmt::format("expected \"blue\" or \"yellow\", got {}", shownValue(value.dump())));
  return *team;
}

template <class View>
int readInt(const View& value, std::string_view label, const JsonKey& key, int lo, int hi) {
  const std::optional<long long> v = value.isInteger() ? value.integer() : std::nullopt;
  if (!v || *v < lo || *v > hi) {
    fail(label, key, fmt::format("expected an integer in {}..{}, got {}", lo, hi, shownValue(value.dump())));
  }
  return static_cast<int>(*v);
}

template <class View>
BallState readBall(const View& value, std::string_view label) {
  if (!value.isObject()) fail(label, "ball", fmt::format("expected an object or null, got {}", shownValue(value.dump())));
  const auto [pos, vel] = value.members(std::array<std::string_view, 2>{"pos", "vel"});
  BallState ball;
  ball.pos = readVec2(required(pos, label, "ball.pos"), label, "ball.pos");
  if (vel) ball.vel = readVec2(*vel, label, "ball.vel");
  return ball;
}

// The keys of a robot, in the order of the members() below.
constexpr std::array<std::string_view, 7> kRobotKeys = {"team", "id", "pos", "vel", "orientation",
                                                        "angular_velocity", "goalie"};

template <class View>
RobotState readRobot(const View& value, std::string_view label, std::size_t index) {
  const auto key = [&](std::string_view name) { return JsonKey("robots", index, name); };
  if (!value.isObject()) fail(label, JsonKey("robots", index, ""), fmt::format("expected an object, got {}", shownValue(value.dump())));
  const auto [team, id, pos, vel, orientation, w, goalie] = value.members(kRobotKeys);
  RobotState robot;
  robot.team = readTeam(required(team, label, key("team")), label, key("team"));
  robot.id = readInt(required(id, label, key("id")), label, key("id"), 0, kMaxRobotId);
  robot.pos = readVec2(required(pos, label, key("pos")), label, key("pos"));
  robot.vel = readVec2(required(vel, label, key("vel")), label, key("vel"));
  robot.orientation = wrapAngle(readNumber(required(orientation, label, key("orientation")), label, key("orientation")));
  if (w) robot.angular_velocity = readNumber(*w, label, key("angular_velocity"));
  if (goalie) {
    if (!goalie->isBool()) fail(label, key("goalie"), fmt::format("expected true or false, got {}", shownValue(goalie->dump())));
    robot.goalie = goalie->boolean();
  }
  return robot;
}

template <class View>
RefereeInfo readReferee(const View& value, std::string_view label) {
  if (!value.isObject()) fail(label, "referee", fmt::format("expected an object, got {}", shownValue(value.dump())));
  const auto [stage, command, yellow, blue] =
      value.members(std::array<std::string_view, 4>{"stage", "command", "yellow_goalkeeper", "blue_goalkeeper"});
  RefereeInfo referee;
  const auto text = [&](const std::optional<View>& v, const char* name, std::string& out) {
    if (!v) return;
    if (!v->isString()) fail(label, JsonKey(fmt::format("referee.{}", name)), fmt::format("expected a string, got {}", shownValue(v->dump())));
    out = std::string(v->string());
  };
  text(stage, "stage", referee.stage);
  text(command, "command", referee.command);
  if (yellow) referee.yellow_goalkeeper = readInt(*yellow, label, "referee.yellow_goalkeeper", -1, kMaxRobotId);
  if (blue) referee.blue_goalkeeper = readInt(*blue, label, "referee.blue_goalkeeper", -1, kMaxRobotId);
  return referee;
}

template <class View>
WorldState readWorldState(const View& object, std::string_view label) {
  if (!object.isObject()) {
    throw InputError(fmt::format("{}expected a JSON object (a world state), got {}", label, shownValue(object.dump())));
  }
  const auto [t, ours, ball, robots, referee] =
      object.members(std::array<std::string_view, 5>{"t", "ours", "ball", "robots", "referee"});
  WorldState state;
  if (t) state.t = readNumber(*t, label, "t");
  if (ours) state.ours = readTeam(*ours, label, "ours");
  if (ball && !ball->isNull()) state.ball = readBall(*ball, label);
  const View& list = required(robots, label, "robots");
  if (!list.isArray()) fail(label, "robots", fmt::format("expected an array, got {}", shownValue(list.dump())));
  state.robots.reserve(list.size());
  // Where each (team, id) was first seen, to name both robots of a duplicate.
  std::array<std::array<int, kMaxRobotId + 1>, 2> seen{};
  for (auto& team : seen) team.fill(-1);
  list.forEach([&](const View& value) {
    const std::size_t i = state.robots.size();
    const RobotState robot = readRobot(value, label, i);
    int& first = seen[robot.team == TeamColor::kBlue ? 1 : 0][static_cast<std::size_t>(robot.id)];
    if (first >= 0) {
      fail(label, JsonKey("robots", i, ""),
           fmt::format("{} robot {} appears twice (also robots[{}])", toString(robot.team), robot.id, first));
    }
    first = static_cast<int>(i);
    state.robots.push_back(robot);
  });
  if (referee && !referee->isNull()) state.referee = readReferee(*referee, label);
  return state;
}

}  // namespace

std::optional<TeamColor> teamFromString(std::string_view text) {
  if (text == "blue") return TeamColor::kBlue;
  if (text == "yellow") return TeamColor::kYellow;
  return std::nullopt;
}

WorldState worldStateFromJson(const json& object, std::string_view label) {
  return readWorldState(NlohmannView(object), label);
}

struct WorldStateParser::Impl {
  SimdjsonParser parser;
};

WorldStateParser::WorldStateParser() : impl_(std::make_unique<Impl>()) {}
WorldStateParser::~WorldStateParser() = default;
WorldStateParser::WorldStateParser(WorldStateParser&&) noexcept = default;
WorldStateParser& WorldStateParser::operator=(WorldStateParser&&) noexcept = default;

WorldState WorldStateParser::parse(std::string_view text, std::string_view label) {
  return impl_->parser.read(text, label, [&](const auto& view) { return readWorldState(view, label); });
}

WorldState parseWorldState(std::string_view text, std::string_view label) {
  return WorldStateParser().parse(text, label);
}

json toJson(const WorldState& state) {
  json out = json::object();
  out["t"] = state.t;
  if (state.ours) out["ours"] = toString(*state.ours);
  out["ball"] = state.ball ? json{{"pos", vec2ToJson(state.ball->pos)}, {"vel", vec2ToJson(state.ball->vel)}} : json(nullptr);
  json robots = json::array();
  for (const RobotState& r : state.robots) {
    robots.push_back(json{{"team", toString(r.team)},
                          {"id", r.id},
                          {"pos", vec2ToJson(r.pos)},
                          {"vel", vec2ToJson(r.vel)},
                          {"orientation", r.orientation},
                          {"angular_velocity", r.angular_velocity},
                          {"goalie", r.goalie}});
  }
  out["robots"] = std::move(robots);
  if (state.referee) {
    out["referee"] = json{{"stage", state.referee->stage},
                          {"command", state.referee->command},
                          {"yellow_goalkeeper", state.referee->yellow_goalkeeper},
                          {"blue_goalkeeper", state.referee->blue_goalkeeper}};
  }
  return out;
}

void appendWorldStateJson(std::string& out, const WorldState& state, NumberPrecision precision) {
  // The keys in toJson()'s order: nlohmann's objects keep theirs sorted.
  out += "{\"ball\":";
  if (state.ball) {
    out += "{\"pos\":";
    appendJsonVec2(out, state.ball->pos, kPositionDecimals, precision);
    out += ",\"vel\":";
    appendJsonVec2(out, state.ball->vel, kSpeedDecimals, precision);
    out += '}';
  } else {
    out += "null";
  }
  if (state.ours) {
    out += ",\"ours\":\"";
    out += toString(*state.ours);
    out += '"';
  }
  if (state.referee) {
    out += ",\"referee\":{\"blue_goalkeeper\":";
    appendJsonInt(out, state.referee->blue_goalkeeper);
    out += ",\"command\":";
    appendJsonString(out, state.referee->command);
    out += ",\"stage\":";
    appendJsonString(out, state.referee->stage);
    out += ",\"yellow_goalkeeper\":";
    appendJsonInt(out, state.referee->yellow_goalkeeper);
    out += '}';
  }
  out += ",\"robots\":[";
  for (std::size_t k = 0; k < state.robots.size(); ++k) {
    const RobotState& r = state.robots[k];
    out += k == 0 ? "{\"angular_velocity\":" : ",{\"angular_velocity\":";
    appendJsonNumber(out, r.angular_velocity, kSpeedDecimals, precision);
    out += r.goalie ? ",\"goalie\":true,\"id\":" : ",\"goalie\":false,\"id\":";
    appendJsonInt(out, r.id);
    out += ",\"orientation\":";
    appendJsonNumber(out, r.orientation, kAngleDecimals, precision);
    out += ",\"pos\":";
    appendJsonVec2(out, r.pos, kPositionDecimals, precision);
    out += ",\"team\":\"";
    out += toString(r.team);
    out += "\",\"vel\":";
    appendJsonVec2(out, r.vel, kSpeedDecimals, precision);
    out += '}';
  }
  out += "],\"t\":";
  appendJsonNumber(out, state.t, kTimeDecimals, precision);
  out += '}';
}

}  // namespace ssl
