#include "ssltool/predict/scenario_json.hpp"

#include <array>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_vec2.hpp"
#include "ssltool/core/simdjson_view.hpp"

namespace ssl {
namespace {

// The reading rules, once for both views (core/json_view.hpp).
template <class View>
PursuitScenario readScenario(const View& object, std::string_view label) {
  if (!object.isObject()) {
    throw InputError(fmt::format("{}expected a JSON object, got {}", label, shownValue(object.dump())));
  }
  constexpr std::array<std::string_view, 4> kKeys = {"ball_pos", "ball_vel", "robot_pos", "robot_vel"};
  const std::array<std::optional<View>, 4> values = object.members(kKeys);
  std::array<Vec2, 4> v;
  for (std::size_t k = 0; k < kKeys.size(); ++k) {
    if (!values[k]) throw InputError(fmt::format("{}{}: missing key", label, kKeys[k]));
    v[k] = readVec2(*values[k], label, kKeys[k]);
  }
  PursuitScenario sc;
  sc.ball_pos = v[0];
  sc.ball_vel = v[1];
  sc.robot_pos = v[2];
  sc.robot_vel = v[3];
  return sc;
}

void appendBool(std::string& out, bool value) { out += value ? "true" : "false"; }

}  // namespace

PursuitScenario scenarioFromJson(const nlohmann::json& object, std::string_view label) {
  return readScenario(NlohmannView(object), label);
}

struct ScenarioParser::Impl {
  SimdjsonParser parser;
};

ScenarioParser::ScenarioParser() : impl_(std::make_unique<Impl>()) {}
ScenarioParser::~ScenarioParser() = default;
ScenarioParser::ScenarioParser(ScenarioParser&&) noexcept = default;
ScenarioParser& ScenarioParser::operator=(ScenarioParser&&) noexcept = default;

PursuitScenario ScenarioParser::parse(std::string_view text, std::string_view label) {
  return impl_->parser.read(text, label, [&](const auto& view) { return readScenario(view, label); });
}

void appendResultJson(std::string& out, const PursuitResult& r, NumberPrecision precision,
                      const std::vector<TrajectorySample>* trajectory) {
  const auto number = [&](double value, int decimals) { appendJsonNumber(out, value, decimals, precision); };
  // Room for the whole object at once (about 250 bytes rounded, 400 in full; 60 a sample).
  out.reserve(out.size() + 400 + (trajectory != nullptr ? 100 * trajectory->size() : 0));
  out += "{\"ball_stopped\":";
  appendBool(out, r.ball_stopped);
  out += ",\"ball_velocity\":";
  appendJsonVec2(out, r.ball_velocity, kSpeedDecimals, precision);
  out += ",\"detour_cost\":";
  number(r.detour_cost, kTimeDecimals);
  out += ",\"iterations\":";
  appendJsonInt(out, r.iterations);
  out += ",\"method\":\"";
  out += toString(r.method);
  out += "\",\"mode\":\"";
  out += toString(r.mode);
  out += "\",\"out_of_field\":";
  appendBool(out, r.out_of_field);
  out += ",\"point\":";
  appendJsonVec2(out, r.point, kPositionDecimals, precision);
  out += ",\"robot_motion_time\":";
  number(r.robot_motion_time, kTimeDecimals);
  out += ",\"robot_velocity\":";
  appendJsonVec2(out, r.robot_velocity, kSpeedDecimals, precision);
  out += ",\"time\":";
  number(r.time, kTimeDecimals);
  if (trajectory != nullptr) {
    out += ",\"trajectory\":[";
    for (std::size_t i = 0; i < trajectory->size(); ++i) {
      const TrajectorySample& s = (*trajectory)[i];
      out += i == 0 ? "[" : ",[";
      number(s.t, kTimeDecimals);
      out += ',';
      number(s.x, kPositionDecimals);
      out += ',';
      number(s.y, kPositionDecimals);
      out += ',';
      number(s.vx, kSpeedDecimals);
      out += ',';
      number(s.vy, kSpeedDecimals);
      out += ']';
    }
    out += ']';
  }
  out += '}';
}

}  // namespace ssl
