#include "ssltool/predict/possession_json.hpp"

#include "ssltool/core/json_string.hpp"
#include "ssltool/core/json_vec2.hpp"

namespace ssl {
namespace {

// A name the library wrote (a team, a method, a verdict): plain ASCII, nothing to escape.
void appendName(std::string& out, std::string_view name) {
  out += '"';
  out += name;
  out += '"';
}

void appendRobot(std::string& out, TeamColor team, int id) {
  out += "\"id\":";
  appendJsonInt(out, id);
  out += ",\"team\":";
  appendName(out, toString(team));
}

// {"id", "method", "point", "reaction_delay", "team", "time"} or null.
void appendCatch(std::string& out, const std::optional<RobotCatch>& c, NumberPrecision precision) {
  if (!c) {
    out += "null";
    return;
  }
  out += "{\"id\":";
  appendJsonInt(out, c->id);
  out += ",\"method\":";
  appendName(out, toString(c->result.mode));
  out += ",\"point\":";
  appendJsonVec2(out, c->result.point, kPositionDecimals, precision);
  out += ",\"reaction_delay\":";
  appendJsonNumber(out, c->delay, kTimeDecimals, precision);
  out += ",\"team\":";
  appendName(out, toString(c->team));
  out += ",\"time\":";
  appendJsonNumber(out, c->time, kTimeDecimals, precision);
  out += '}';
}

// {"point", "time"}
void appendTimeAndPoint(std::string& out, double time, const Vec2& point, NumberPrecision precision) {
  out += "{\"point\":";
  appendJsonVec2(out, point, kPositionDecimals, precision);
  out += ",\"time\":";
  appendJsonNumber(out, time, kTimeDecimals, precision);
  out += '}';
}

}  // namespace

void appendPossessionJson(std::string& out, const PossessionResult& r, double t, const PossessionJsonOptions& options) {
  const NumberPrecision precision = options.precision;
  // Room for the whole object at once (about 300 bytes rounded, 150 a robot; more in full).
  out.reserve(out.size() + 600 + (options.all_robots ? 250 * r.robots.size() : 0));
  out += "{\"holders\":[";
  bool first = true;
  for (const std::optional<RobotRef>& h : {r.our_holder, r.their_holder}) {
    if (!h) continue;
    out += first ? "{" : ",{";
    appendRobot(out, h->team, h->id);
    out += '}';
    first = false;
  }
  out += "],\"margin\":";
  appendJsonNumber(out, r.margin, kTimeDecimals, precision);
  if (!options.opponent.empty()) {
    out += ",\"opponent\":";
    appendJsonString(out, options.opponent);
  }
  out += ",\"our_best\":";
  appendCatch(out, r.our_best, precision);
  out += ",\"possession\":";
  appendName(out, toString(r.verdict));
  if (options.all_robots) {
    out += ",\"robots\":[";
    for (std::size_t i = 0; i < r.robots.size(); ++i) {
      const RobotTimes& rt = r.robots[i];
      out += i == 0 ? "{\"id\":" : ",{\"id\":";
      appendJsonInt(out, rt.chosen.id);
      out += ",\"intercept\":";
      appendTimeAndPoint(out, rt.intercept_time, rt.intercept_point, precision);
      out += ",\"method\":";
      appendName(out, toString(rt.chosen.result.mode));
      out += ",\"pursuit\":";
      appendTimeAndPoint(out, rt.pursuit_time, rt.pursuit_point, precision);
      out += ",\"team\":";
      appendName(out, toString(rt.chosen.team));
      out += ",\"time\":";
      appendJsonNumber(out, rt.chosen.time, kTimeDecimals, precision);
      out += '}';
    }
    out += ']';
  }
  out += ",\"t\":";
  appendJsonNumber(out, t, kTimeDecimals, precision);
  out += ",\"their_best\":";
  appendCatch(out, r.their_best, precision);
  out += '}';
}

}  // namespace ssl
