#include "ssltool/core/world_state_json.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/json_vec2.hpp"

namespace ssl {
namespace {

using nlohmann::json;

[[noreturn]] void fail(std::string_view label, std::string_view key, std::string_view message) {
  throw InputError(fmt::format("{}{}: {}", label, key, message));
}

const json* find(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

double readNumber(const json& value, std::string_view label, std::string_view key) {
  if (!value.is_number()) fail(label, key, fmt::format("expected a number, got {}", value.dump()));
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(label, key, fmt::format("expected a finite number, got {}", value.dump()));
  return v;
}

const json& required(const json& object, const char* key, std::string_view label, std::string_view name) {
  const json* value = find(object, key);
  if (value == nullptr) fail(label, name, "missing key");
  return *value;
}

TeamColor readTeam(const json& value, std::string_view label, std::string_view key) {
  const std::optional<TeamColor> team = value.is_string() ? teamFromString(value.get<std::string>()) : std::nullopt;
  if (!team) fail(label, key, fmt::format("expected \"blue\" or \"yellow\", got {}", value.dump()));
  return *team;
}

int readInt(const json& value, std::string_view label, std::string_view key, int lo, int hi) {
  if (!value.is_number_integer() || value.get<long long>() < lo || value.get<long long>() > hi) {
    fail(label, key, fmt::format("expected an integer in {}..{}, got {}", lo, hi, value.dump()));
  }
  return value.get<int>();
}

BallState readBall(const json& value, std::string_view label) {
  if (!value.is_object()) fail(label, "ball", fmt::format("expected an object or null, got {}", value.dump()));
  BallState ball;
  ball.pos = vec2FromJson(required(value, "pos", label, "ball.pos"), label, "ball.pos");
  if (const json* vel = find(value, "vel")) ball.vel = vec2FromJson(*vel, label, "ball.vel");
  return ball;
}

RobotState readRobot(const json& value, std::string_view label, std::size_t index) {
  const std::string at = fmt::format("robots[{}]", index);
  const auto key = [&](const char* name) { return fmt::format("{}.{}", at, name); };
  if (!value.is_object()) fail(label, at, fmt::format("expected an object, got {}", value.dump()));
  RobotState robot;
  robot.team = readTeam(required(value, "team", label, key("team")), label, key("team"));
  robot.id = readInt(required(value, "id", label, key("id")), label, key("id"), 0, kMaxRobotId);
  robot.pos = vec2FromJson(required(value, "pos", label, key("pos")), label, key("pos"));
  robot.vel = vec2FromJson(required(value, "vel", label, key("vel")), label, key("vel"));
  robot.orientation =
      wrapAngle(readNumber(required(value, "orientation", label, key("orientation")), label, key("orientation")));
  if (const json* w = find(value, "angular_velocity")) robot.angular_velocity = readNumber(*w, label, key("angular_velocity"));
  if (const json* g = find(value, "goalie")) {
    if (!g->is_boolean()) fail(label, key("goalie"), fmt::format("expected true or false, got {}", g->dump()));
    robot.goalie = g->get<bool>();
  }
  return robot;
}

RefereeInfo readReferee(const json& value, std::string_view label) {
  if (!value.is_object()) fail(label, "referee", fmt::format("expected an object, got {}", value.dump()));
  RefereeInfo referee;
  const auto text = [&](const char* name, std::string& out) {
    if (const json* v = find(value, name)) {
      if (!v->is_string()) fail(label, fmt::format("referee.{}", name), fmt::format("expected a string, got {}", v->dump()));
      out = v->get<std::string>();
    }
  };
  text("stage", referee.stage);
  text("command", referee.command);
  if (const json* v = find(value, "yellow_goalkeeper")) {
    referee.yellow_goalkeeper = readInt(*v, label, "referee.yellow_goalkeeper", -1, kMaxRobotId);
  }
  if (const json* v = find(value, "blue_goalkeeper")) {
    referee.blue_goalkeeper = readInt(*v, label, "referee.blue_goalkeeper", -1, kMaxRobotId);
  }
  return referee;
}

/// `text` as a JSON string, escaped as nlohmann's dump() escapes it.
void appendJsonString(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

std::optional<TeamColor> teamFromString(std::string_view text) {
  if (text == "blue") return TeamColor::kBlue;
  if (text == "yellow") return TeamColor::kYellow;
  return std::nullopt;
}

WorldState worldStateFromJson(const json& object, std::string_view label) {
  if (!object.is_object()) {
    throw InputError(fmt::format("{}expected a JSON object (a world state), got {}", label, object.dump()));
  }
  WorldState state;
  if (const json* t = find(object, "t")) state.t = readNumber(*t, label, "t");
  if (const json* ours = find(object, "ours")) state.ours = readTeam(*ours, label, "ours");
  if (const json* ball = find(object, "ball"); ball != nullptr && !ball->is_null()) state.ball = readBall(*ball, label);
  const json& robots = required(object, "robots", label, "robots");
  if (!robots.is_array()) fail(label, "robots", fmt::format("expected an array, got {}", robots.dump()));
  state.robots.reserve(robots.size());
  // Where each (team, id) was first seen, to name both robots of a duplicate.
  std::array<std::array<int, kMaxRobotId + 1>, 2> seen{};
  for (auto& team : seen) team.fill(-1);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotState robot = readRobot(robots[i], label, i);
    int& first = seen[robot.team == TeamColor::kBlue ? 1 : 0][static_cast<std::size_t>(robot.id)];
    if (first >= 0) {
      fail(label, fmt::format("robots[{}]", i),
           fmt::format("{} robot {} appears twice (also robots[{}])", toString(robot.team), robot.id, first));
    }
    first = static_cast<int>(i);
    state.robots.push_back(robot);
  }
  if (const json* referee = find(object, "referee"); referee != nullptr && !referee->is_null()) {
    state.referee = readReferee(*referee, label);
  }
  return state;
}

WorldState parseWorldState(std::string_view text, std::string_view label) {
  json object;
  try {
    object = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}not valid JSON: {}", label, e.what()));
  } catch (const json::exception& e) {
    throw InputError(fmt::format("{}not a finite number: {}", label, e.what()));
  }
  return worldStateFromJson(object, label);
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
