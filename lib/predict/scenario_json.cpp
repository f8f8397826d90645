#include "ssltool/predict/scenario_json.hpp"

#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_vec2.hpp"

namespace ssl {
namespace {
using nlohmann::json;

// The member `key` of `object`, [x, y].
Vec2 requiredVec2(const json& object, const char* key, std::string_view label) {
  if (!object.contains(key)) {
    throw InputError(fmt::format("{}{}: missing key", label, key));
  }
  return vec2FromJson(object.at(key), label, key);
}
}  // namespace

PursuitScenario scenarioFromJson(const json& object, std::string_view label) {
  if (!object.is_object()) {
    throw InputError(fmt::format("{}expected a JSON object, got {}", label, shownValue(object.dump())));
  }
  PursuitScenario sc;
  sc.ball_pos = requiredVec2(object, "ball_pos", label);
  sc.ball_vel = requiredVec2(object, "ball_vel", label);
  sc.robot_pos = requiredVec2(object, "robot_pos", label);
  sc.robot_vel = requiredVec2(object, "robot_vel", label);
  return sc;
}

json toJson(const PursuitResult& r) {
  return json{{"time", r.time},
              {"point", vec2ToJson(r.point)},
              {"ball_velocity", vec2ToJson(r.ball_velocity)},
              {"robot_velocity", vec2ToJson(r.robot_velocity)},
              {"detour_cost", r.detour_cost},
              {"robot_motion_time", r.robot_motion_time},
              {"mode", toString(r.mode)},
              {"method", toString(r.method)},
              {"ball_stopped", r.ball_stopped},
              {"out_of_field", r.out_of_field},
              {"iterations", r.iterations}};
}

json toJson(const std::vector<TrajectorySample>& trajectory) {
  json out = json::array();
  for (const TrajectorySample& s : trajectory) out.push_back(json::array({s.t, s.x, s.y, s.vx, s.vy}));
  return out;
}

}  // namespace ssl
