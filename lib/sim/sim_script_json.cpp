#include "ssltool/sim/sim_script_json.hpp"

#include <cmath>
#include <initializer_list>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/json_vec2.hpp"
#include "ssltool/core/json_view.hpp"
#include "ssltool/core/text_file.hpp"
#include "ssltool/core/world_state_json.hpp"

namespace ssl {
namespace {

using Json = nlohmann::json;

void requireObject(const Json& j, std::string_view label, std::string_view key) {
  if (!j.is_object()) throw InputError(fmt::format("{}{}expected a JSON object, got {}", label, key, shownValue(j.dump())));
}

/// Refuses a key of `object` not in `known`.
void refuseUnknown(const Json& object, std::initializer_list<std::string_view> known, std::string_view label,
                   std::string_view prefix) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    bool ok = false;
    for (std::string_view k : known) ok = ok || it.key() == k;
    if (!ok) throw InputError(fmt::format("{}{}{}: unknown key", label, prefix, it.key()));
  }
}

double finiteNumber(const Json& j, std::string_view label, const std::string& key) {
  if (!j.is_number() || !std::isfinite(j.get<double>())) {
    throw InputError(fmt::format("{}{}: expected a finite number, got {}", label, key, shownValue(j.dump())));
  }
  return j.get<double>();
}

bool boolean(const Json& j, std::string_view label, const std::string& key) {
  if (!j.is_boolean()) throw InputError(fmt::format("{}{}: expected true or false, got {}", label, key, shownValue(j.dump())));
  return j.get<bool>();
}

TeamColor team(const Json& j, std::string_view label, const std::string& key) {
  const std::optional<TeamColor> t = j.is_string() ? teamFromString(j.get_ref<const std::string&>()) : std::nullopt;
  if (!t) throw InputError(fmt::format("{}{}: expected \"blue\" or \"yellow\", got {}", label, key, shownValue(j.dump())));
  return *t;
}

int robotId(const Json& j, std::string_view label, const std::string& key) {
  if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > kMaxRobotId) {
    throw InputError(fmt::format("{}{}: expected an id in 0..{}, got {}", label, key, kMaxRobotId, shownValue(j.dump())));
  }
  return static_cast<int>(j.get<long long>());
}

const Json& required(const Json& object, std::string_view name, std::string_view label, const std::string& key) {
  const auto it = object.find(name);
  if (it == object.end()) throw InputError(fmt::format("{}{}: missing key", label, key));
  return *it;
}

}  // namespace

SimPlacement placementFromJson(std::string_view text, std::string_view label) {
  const Json j = parseJsonText(text, label);
  requireObject(j, label, "");
  refuseUnknown(j, {"ball", "robots"}, label, "");
  SimPlacement p;
  p.source = std::string(label);
  if (const auto ball = j.find("ball"); ball != j.end()) {
    requireObject(*ball, label, "ball: ");
    refuseUnknown(*ball, {"pos", "vel"}, label, "ball.");
    p.ball_p_F = readVec2(NlohmannView(required(*ball, "pos", label, "ball.pos")), label, JsonKey("ball.pos"));
    if (const auto vel = ball->find("vel"); vel != ball->end()) {
      p.ball_v_F = readVec2(NlohmannView(*vel), label, JsonKey("ball.vel"));
    }
  }
  if (const auto robots = j.find("robots"); robots != j.end()) {
    if (!robots->is_array()) {
      throw InputError(fmt::format("{}robots: expected an array, got {}", label, shownValue(robots->dump())));
    }
    for (std::size_t i = 0; i < robots->size(); ++i) {
      const Json& r = (*robots)[i];
      const std::string key = fmt::format("robots[{}]", i);
      requireObject(r, label, key + ": ");
      refuseUnknown(r, {"team", "id", "pos", "orientation"}, label, key + ".");
      SimPlacement::Robot robot;
      robot.team = team(required(r, "team", label, key + ".team"), label, key + ".team");
      robot.id = robotId(required(r, "id", label, key + ".id"), label, key + ".id");
      robot.p_F = readVec2(NlohmannView(required(r, "pos", label, key + ".pos")), label, JsonKey("robots", i, "pos"));
      if (const auto o = r.find("orientation"); o != r.end()) {
        robot.theta = finiteNumber(*o, label, key + ".orientation");
      }
      for (const SimPlacement::Robot& other : p.robots) {
        if (other.team == robot.team && other.id == robot.id) {
          throw InputError(fmt::format("{}{}: a second {} robot {}", label, key, toString(robot.team), robot.id));
        }
      }
      p.robots.push_back(robot);
    }
  }
  return p;
}

SimPlacement readPlacementFile(const std::string& path) {
  const std::string label = fmt::format("--place {}: ", path);
  return placementFromJson(readTextFile(path, label), label);
}

std::vector<TimedCommand> commandsFromJsonLines(std::string_view text, std::string_view label) {
  std::vector<TimedCommand> out;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    const std::string where = fmt::format("{}line {}: ", label, line_number);
    const Json j = parseJsonText(line, where);
    requireObject(j, where, "");
    refuseUnknown(j, {"t", "team", "id", "vel_local", "vel_global", "kick", "dribbler"}, where, "");
    TimedCommand c;
    c.source = where;
    c.t = finiteNumber(required(j, "t", where, "t"), where, "t");
    if (c.t < 0) throw InputError(fmt::format("{}t: expected a time ≥ 0 s, got {}", where, c.t));
    if (!out.empty() && c.t < out.back().t) {
      throw InputError(fmt::format("{}t: {} s is before the previous line's {} s (times must not decrease)", where,
                                   c.t, out.back().t));
    }
    c.robot.team = team(required(j, "team", where, "team"), where, "team");
    c.robot.id = robotId(required(j, "id", where, "id"), where, "id");
    const bool local = j.contains("vel_local"), global = j.contains("vel_global");
    if (local == global) {
      throw InputError(fmt::format("{}expected exactly one of vel_local and vel_global", where));
    }
    const std::string vkey = local ? "vel_local" : "vel_global";
    const Json& v = j.at(vkey);
    if (!v.is_array() || v.size() != 3) {
      throw InputError(fmt::format("{}{}: expected [{}, angular], three numbers, got {}", where, vkey,
                                   local ? "forward, left" : "vx, vy", shownValue(v.dump())));
    }
    const double a = finiteNumber(v[0], where, vkey + "[0]");
    const double b = finiteNumber(v[1], where, vkey + "[1]");
    c.command.frame = local ? RobotCommand::Frame::kLocal : RobotCommand::Frame::kGlobal;
    c.command.velocity = Vec2(a, b);
    c.command.angular_velocity = finiteNumber(v[2], where, vkey + "[2]");
    if (const auto kick = j.find("kick"); kick != j.end()) {
      requireObject(*kick, where, "kick: ");
      refuseUnknown(*kick, {"speed", "chip"}, where, "kick.");
      KickCommand k;
      k.speed_mps = finiteNumber(required(*kick, "speed", where, "kick.speed"), where, "kick.speed");
      if (k.speed_mps < 0) throw InputError(fmt::format("{}kick.speed: expected a speed ≥ 0 m/s, got {}", where, k.speed_mps));
      if (const auto chip = kick->find("chip"); chip != kick->end()) k.chip = boolean(*chip, where, "kick.chip");
      c.command.kick = k;
    }
    if (const auto d = j.find("dribbler"); d != j.end()) c.command.dribbler = boolean(*d, where, "dribbler");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<TimedCommand> readCommandsFile(const std::string& path) {
  const std::string label = fmt::format("--commands {}: ", path);
  return commandsFromJsonLines(readTextFile(path, label), label);
}

}  // namespace ssl
