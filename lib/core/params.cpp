#include "ssltool/core/params.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/embedded_params.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

using nlohmann::json;

enum class Rule { kPositive, kNegative, kNonNegative, kUnitInterval, kFinite, kPositiveList };

struct Entry {
  std::string_view section;
  std::string_view name;
  Rule rule;
  ParamSpec spec;
  double& (*scalar)(Params&);
  std::vector<double>& (*list)(Params&);
};

std::string_view ruleText(Rule rule) {
  switch (rule) {
    case Rule::kPositive: return "a positive number";
    case Rule::kNegative: return "a negative number";
    case Rule::kNonNegative: return "a number >= 0";
    case Rule::kUnitInterval: return "a number in [0, 1]";
    case Rule::kFinite: return "a finite number";
    case Rule::kPositiveList: return "a non-empty list of positive numbers";
  }
  return "";
}

#define SSL_PARAM(SECTION, NAME, RULE, UNIT, DOC)                                              \
  Entry {                                                                                      \
    #SECTION, #NAME, Rule::RULE, ParamSpec{#SECTION "." #NAME, UNIT, {}, DOC},                 \
        +[](Params& p) -> double& { return p.SECTION.NAME; }, nullptr                         \
  }

// The one schema of every tunable key. Defaults are in data/params/*.json; the docs say where each
// default comes from (ssl-facts.md sections in brackets).
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t = {
        SSL_PARAM(ball, acc_slide, kNegative, "m/s^2",
                  "deceleration while the ball slides; default -3.0, TIGERs Sumatra BallParameters accSlide [2]"),
        SSL_PARAM(ball, acc_roll, kNegative, "m/s^2",
                  "deceleration while the ball rolls; default -0.26, TIGERs Sumatra accRoll [2]"),
        SSL_PARAM(ball, k_switch, kUnitInterval, "",
                  "sliding ends when the speed has fallen to k_switch x the initial speed; default 0.64, "
                  "TIGERs Sumatra kSwitch [2]"),
        SSL_PARAM(robot, v_max, kPositive, "m/s", "translation speed limit; default 3.0, ZJUNlict velMax [3]"),
        SSL_PARAM(robot, a_max, kPositive, "m/s^2",
                  "one acceleration limit for speeding up and braking; default 3.5, ZJUNlict accMax [3]"),
        SSL_PARAM(pursuit, dt, kPositive, "s",
                  "Algorithm 1's step; default 0.01: finer than one 74 Hz vision frame (13.5 ms)"),
        SSL_PARAM(pursuit, t_thres, kPositive, "s",
                  "accept the first step with |T_k - k dt| <= t_thres; default 0.02: two steps, so a "
                  "crossing of T(t) = t between steps is never skipped at robot speeds below v_max"),
        SSL_PARAM(pursuit, w1, kNonNegative, "s",
                  "detour cost weight: the extra time to go round a ball met head on at r = 0 is 2 w1; "
                  "default 1.5 s: with w2 = 2 m a robot 1 m in front of the ball pays 1.8 s, about a "
                  "half circle round the ball and the braking, and on the paper's Fig. 6 scenario "
                  "(ball at 0.5 or 1.5 m/s) a robot behind the ball is faster than one in front at "
                  "every distance up to 2 m"),
        SSL_PARAM(pursuit, w2, kPositive, "m",
                  "detour cost length scale: the cost falls by e every w2 of distance; default 2.0 m, "
                  "so a robot 4 m away still pays 0.4 s for a ball met head on"),
        SSL_PARAM(field, length, kPositive, "m", "between the goal lines (rules: A 12, B 9) [1e]"),
        SSL_PARAM(field, width, kPositive, "m", "between the touch lines (rules: A 9, B 6) [1e]"),
        SSL_PARAM(field, goal_width, kPositive, "m", "goal inner width (A 1.8, B 1.0) [1e]"),
        SSL_PARAM(field, goal_depth, kPositive, "m", "goal inner depth (0.18) [1e]"),
        SSL_PARAM(field, defense_depth, kPositive, "m", "defense area along x (A 1.8, B 1.0) [1e]"),
        SSL_PARAM(field, defense_width, kPositive, "m", "defense area along y (A 3.6, B 2.0) [1e]"),
        SSL_PARAM(field, boundary_width_touch, kNonNegative, "m", "carpet beyond the touch lines (0.3) [1e]"),
        SSL_PARAM(field, boundary_width_goal, kNonNegative, "m", "carpet beyond the goal lines (A 0.6, B 0.3) [1e]"),
        SSL_PARAM(field, center_circle_radius, kPositive, "m", "centre circle radius (0.5) [1e]"),
        SSL_PARAM(field, ball_radius, kPositive, "m", "ball radius (0.0215) [1e]"),
        SSL_PARAM(field, robot_radius, kPositive, "m", "assumed robot radius (0.09) [1e]"),
        SSL_PARAM(dribbler, m, kPositive, "kg", "ball mass m (paper Table 1: 0.046)"),
        SSL_PARAM(dribbler, k1, kPositive, "N/m", "ball-bar contact stiffness k1 (Table 1: 4000)"),
        SSL_PARAM(dribbler, k2, kPositive, "N/m", "dribbler suspension stiffness k2 (Table 1: 100)"),
        SSL_PARAM(dribbler, c1, kNonNegative, "N*s/m", "ball-bar contact damping c1 (Table 1: 5)"),
        SSL_PARAM(dribbler, c2, kNonNegative, "N*s/m", "dribbler suspension damping c2 (Table 1: 20)"),
        SSL_PARAM(dribbler, v0, kNonNegative, "m/s", "ball speed at first contact v0 (Table 1: 2)"),
        SSL_PARAM(dribbler, f, kNonNegative, "N", "force pushing the ball into the bar f (Table 1: 0.13524)"),
        SSL_PARAM(dribbler, dt, kPositive, "s", "integration step (the paper's 0.0001)"),
        SSL_PARAM(trackline, speed, kPositive, "m/s", "speed along the line; default 1.5, a typical SSL drive"),
        SSL_PARAM(trackline, lateral_gain, kPositive, "1/s",
                  "software pulls toward the line with v_y = -lateral_gain y (|v_y| <= speed); default 3"),
        SSL_PARAM(trackline, start_x, kFinite, "m", "start position x; default 0"),
        SSL_PARAM(trackline, start_y, kFinite, "m", "start distance from the line y = 0; default -0.5"),
        SSL_PARAM(trackline, start_yaw, kFinite, "rad",
                  "start heading; the target heading is 0 (along the line); default 2.5, a large turn made "
                  "while reaching the line"),
        SSL_PARAM(trackline, duration, kPositive, "s", "simulated time; default 4"),
        SSL_PARAM(trackline, vision_rate, kPositive, "Hz",
                  "vision frames and software cycles per second; default 74, the paper's camera rate"),
        SSL_PARAM(trackline, vision_latency, kNonNegative, "s",
                  "from camera capture to the command reaching the robot; default 0.035"),
        SSL_PARAM(trackline, vision_noise, kNonNegative, "rad", "standard deviation of the vision yaw; default 0.01"),
        SSL_PARAM(trackline, imu_rate, kPositive, "Hz",
                  "IMU samples and robot control cycles per second (also the simulation step); default 1000"),
        SSL_PARAM(trackline, imu_noise, kNonNegative, "rad", "standard deviation of the IMU yaw; default 0.002"),
        SSL_PARAM(trackline, imu_bias_drift, kFinite, "rad/s",
                  "IMU yaw drift left after the calibration; default 0.002"),
        SSL_PARAM(trackline, imu_offset, kFinite, "rad",
                  "IMU yaw offset from the vision frame at power-on (eq. (3)'s delta theta, calibrated); "
                  "default 1.0"),
        SSL_PARAM(trackline, omega_max, kPositive, "rad/s", "yaw-rate limit of the angle planner; default 6"),
        SSL_PARAM(trackline, alpha_max, kPositive, "rad/s^2", "yaw-acceleration limit of the angle planner; default 20"),
        SSL_PARAM(trackline, actuator_tau, kPositive, "s",
                  "first-order lag of the drive, body velocity and yaw rate; default 0.05"),
        SSL_PARAM(trackline, velocity_kp, kNonNegative, "",
                  "case B: robot velocity PID proportional gain on the IMU-integrated velocity; default 2"),
        SSL_PARAM(trackline, velocity_ki, kNonNegative, "1/s", "case B: robot velocity PID integral gain; default 20"),
        SSL_PARAM(trackline, seed, kNonNegative, "", "noise seed (integer part used); default 1"),
        SSL_PARAM(possession, margin, kNonNegative, "s",
                  "contested when the two teams' best times differ by less; default 0.1, the 0.1 s "
                  "of Sumatra's BallPossessionCalc timers [4]"),
        SSL_PARAM(possession, hold_distance, kNonNegative, "m",
                  "a robot holds the ball when the ball's surface is at most this far beyond its front "
                  "(field.robot_radius from its centre); default 0.04, ER-Force hasBallDistance and "
                  "Sumatra distNear [4]"),
        SSL_PARAM(possession, hold_angle, kPositive, "rad",
                  "and the ball is within this angle of the robot's heading, seen from its centre; "
                  "default 0.4, half the width of a 70 mm dribbler bar at 90 mm"),
        SSL_PARAM(possession, hold_relative_speed, kPositive, "m/s",
                  "and the ball moves no faster than this relative to the robot (a kicked ball is "
                  "free); default 1.8, Sumatra's EBallControl STRONG bound [4]"),
        SSL_PARAM(tracker, max_frame_lag, kPositive, "s",
                  "a frame captured this much before the newest one is stale and dropped, and a detection "
                  "this much older than its track is ignored; default 0.05, under four 75 Hz frames"),
        SSL_PARAM(tracker, clock_reset, kPositive, "s",
                  "a frame captured this much before the newest one means the cameras' clock restarted "
                  "(vision or a simulator restarted, a log of two sessions): the tracker starts over; "
                  "default 1"),
        SSL_PARAM(tracker, min_confidence, kUnitInterval, "",
                  "detections with a lower camera confidence are ignored; default 0 (all taken)"),
        SSL_PARAM(tracker, ball_pos_noise, kPositive, "m",
                  "standard deviation of a ball detection; default 0.003, ssl-vision's few millimetres"),
        SSL_PARAM(tracker, ball_accel_noise, kPositive, "m/s^1.5",
                  "ball process noise: q = ball_accel_noise^2 is the spectral density of the acceleration "
                  "the two-phase model does not explain; default 0.3: on tracker_bench's scene, which follows the model exactly, 0.1 fits "
                  "best; 0.3 leaves room for a real ball's deviations"),
        SSL_PARAM(tracker, ball_init_vel_noise, kPositive, "m/s",
                  "prior velocity standard deviation of a new ball track and after a kick; default 4"),
        SSL_PARAM(tracker, ball_gate, kPositive, "m",
                  "a ball detection this close to a track's prediction continues it (right after an "
                  "update); default 0.1"),
        SSL_PARAM(tracker, ball_gate_speed, kNonNegative, "m/s",
                  "the ball gate grows by this times the time since the track's last update, to catch "
                  "kicks; default 8, a 6.5 m/s kick plus margin"),
        SSL_PARAM(tracker, ball_gate_max, kPositive, "m",
                  "largest ball gate; farther detections start a new candidate track; default 0.5"),
        SSL_PARAM(tracker, ball_kick_nis, kPositive, "",
                  "two detections in a row whose normalized innovation squared exceeds this are a kick "
                  "or collision and reset the ball's velocity; default 25 (chi-square, 2 dof: 4e-6 by chance)"),
        SSL_PARAM(tracker, ball_confirm_updates, kNonNegative, "",
                  "a ball track needs this many updates (integer part) before it may be the ball; default 3"),
        SSL_PARAM(tracker, ball_stale_time, kPositive, "s",
                  "a ball track unseen this long loses the primary role to a fresher confirmed one; default 0.1"),
        SSL_PARAM(tracker, ball_timeout, kPositive, "s", "a ball track unseen this long is dropped; default 1"),
        SSL_PARAM(tracker, robot_pos_noise, kPositive, "m",
                  "standard deviation of a robot position detection; default 0.003"),
        SSL_PARAM(tracker, robot_angle_noise, kPositive, "rad",
                  "standard deviation of a robot orientation detection; default 0.02"),
        SSL_PARAM(tracker, robot_accel_noise, kPositive, "m/s^1.5",
                  "robot translation process noise (constant-velocity model); default 1: on tracker_bench's scene "
                  "(accelerations up to 3.6 m/s^2) 0.5 fits best, 1 leaves room for harder robots"),
        SSL_PARAM(tracker, robot_angular_accel_noise, kPositive, "rad/s^1.5",
                  "robot rotation process noise (constant angular velocity model); default 4 (tracker_bench)"),
        SSL_PARAM(tracker, robot_init_vel_noise, kPositive, "m/s",
                  "prior velocity standard deviation of a new robot track; default 2"),
        SSL_PARAM(tracker, robot_init_angvel_noise, kPositive, "rad/s",
                  "prior angular velocity standard deviation of a new robot track; default 10"),
        SSL_PARAM(tracker, robot_gate, kPositive, "m",
                  "a robot detection farther than this from its track's prediction is rejected as a "
                  "misdetection (right after an update); default 0.3"),
        SSL_PARAM(tracker, robot_gate_accel, kNonNegative, "m/s^2",
                  "the robot gate grows by robot_gate_accel x dt^2 / 2 with the time dt unseen; default 6"),
        SSL_PARAM(tracker, robot_confirm_updates, kNonNegative, "",
                  "a robot is reported after this many updates (integer part) of its track; default 2"),
        SSL_PARAM(tracker, robot_timeout, kPositive, "s",
                  "a robot unseen this long is dropped and comes back with a fresh track; default 0.5"),
    };
    t.push_back(Entry{"dribbler", "M", Rule::kPositiveList,
                      ParamSpec{"dribbler.M", "kg", {}, "dribbler masses M to compare (Table 1: 0.05, 0.15, 0.25)"},
                      nullptr, +[](Params& p) -> std::vector<double>& { return p.dribbler.M; }});
    for (Entry& e : t) {
      e.spec.rule = ruleText(e.rule);
    }
    return t;
  }();
  return table;
}
#undef SSL_PARAM

constexpr std::string_view kSections[] = {"ball", "robot", "pursuit", "field", "dribbler", "trackline", "possession", "tracker"};

std::string show(const json& value) { return value.dump(); }

std::string showNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

[[noreturn]] void fail(std::string_view label, std::string_view key, std::string_view message) {
  throw InputError(fmt::format("{}: {}: {}", label, key, message));
}

bool satisfies(Rule rule, double v) {
  if (!std::isfinite(v)) return false;
  switch (rule) {
    case Rule::kPositive: return v > 0;
    case Rule::kNegative: return v < 0;
    case Rule::kNonNegative: return v >= 0;
    case Rule::kUnitInterval: return v >= 0 && v <= 1;
    case Rule::kFinite: return true;
    case Rule::kPositiveList: return v > 0;
  }
  return false;
}

double readNumber(const json& value, std::string_view label, const Entry& e, std::string_view what) {
  if (!value.is_number()) {
    fail(label, e.spec.key, fmt::format("expected {}, got {}", what, show(value)));
  }
  return value.get<double>();
}

void assign(Params& params, const Entry& e, const json& value, std::string_view label) {
  if (e.scalar != nullptr) {
    e.scalar(params) = readNumber(value, label, e, ruleText(e.rule));
    return;
  }
  if (!value.is_array() || value.empty()) {
    fail(label, e.spec.key, fmt::format("expected {}, got {}", ruleText(e.rule), show(value)));
  }
  std::vector<double> list;
  for (const json& item : value) {
    list.push_back(readNumber(item, label, e, ruleText(e.rule)));
  }
  e.list(params) = std::move(list);
}

std::string sectionKeys(std::string_view section) {
  std::string keys;
  for (const Entry& e : entries()) {
    if (e.section == section) {
      keys += keys.empty() ? "" : ", ";
      keys += e.name;
    }
  }
  return keys;
}

// Applies the keys of one section object. With `require_all`, every key of the section must appear
// (the built-in defaults and a --division field file are complete descriptions, not overlays).
void applySection(Params& params, std::string_view section, const json& object, std::string_view label,
                  bool require_all) {
  if (!object.is_object()) {
    fail(label, section, fmt::format("expected an object, got {}", show(object)));
  }
  for (const auto& [name, value] : object.items()) {
    const Entry* found = nullptr;
    for (const Entry& e : entries()) {
      if (e.section == section && e.name == name) found = &e;
    }
    if (found == nullptr) {
      fail(label, fmt::format("{}.{}", section, name),
           fmt::format("unknown key ({} has: {})", section, sectionKeys(section)));
    }
    assign(params, *found, value, label);
  }
  if (require_all) {
    for (const Entry& e : entries()) {
      if (e.section == section && !object.contains(std::string(e.name))) {
        fail(label, e.spec.key, "missing key");
      }
    }
  }
}

json parseJson(std::string_view text, std::string_view label) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message carries the line and column of the problem.
    throw InputError(fmt::format("{}: not valid JSON: {}", label, e.what()));
  } catch (const json::exception& e) {
    // out_of_range.406: a number too large for a double (1e999), which would be infinite.
    throw InputError(fmt::format("{}: not a finite number: {}", label, e.what()));
  }
}

json readJsonFile(const std::string& path, std::string_view label) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{}: cannot read the file", label));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(fmt::format("{}: cannot read the file", label));
  }
  return parseJson(text.str(), label);
}

void validateSections(const Params& params, std::string_view label, std::string_view only_section);

FieldGeometry fieldFromJson(const json& object, std::string_view label) {
  Params params;
  applySection(params, "field", object, label, /*require_all=*/true);
  validateSections(params, label, "field");
  return params.field;
}

}  // namespace

void validateParams(const Params& params, std::string_view label) { validateSections(params, label, ""); }

namespace {
void validateSections(const Params& params_in, std::string_view label, std::string_view only_section) {
  Params params = params_in;  // the accessors of the schema table take a mutable reference
  for (const Entry& e : entries()) {
    if (!only_section.empty() && e.section != only_section) continue;
    if (e.scalar != nullptr) {
      const double v = e.scalar(params);
      if (!satisfies(e.rule, v)) {
        fail(label, e.spec.key, fmt::format("expected {}, got {}", ruleText(e.rule), showNumber(v)));
      }
    } else {
      const std::vector<double>& list = e.list(params);
      if (list.empty()) fail(label, e.spec.key, fmt::format("expected {}, got []", ruleText(e.rule)));
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!satisfies(e.rule, list[i])) {
          fail(label, fmt::format("{}[{}]", e.spec.key, i),
               fmt::format("expected a positive number, got {}", showNumber(list[i])));
        }
      }
    }
  }
  const FieldGeometry& f = params.field;
  auto atMost = [&](std::string_view key, double v, std::string_view bound_key, double bound) {
    if (v > bound) {
      fail(label, key, fmt::format("expected at most {} ({}), got {}", bound_key, showNumber(bound), showNumber(v)));
    }
  };
  atMost("field.goal_width", f.goal_width, "field.width", f.width);
  atMost("field.defense_width", f.defense_width, "field.width", f.width);
  atMost("field.defense_depth", f.defense_depth, "field.length / 2", 0.5 * f.length);
}
}  // namespace

Params overlayParams(const Params& base, const json& overlay, std::string_view label) {
  if (!overlay.is_object()) {
    throw InputError(fmt::format("{}: expected a JSON object at the top level, got {}", label, show(overlay)));
  }
  Params params = base;
  for (const auto& [section, object] : overlay.items()) {
    bool known = false;
    for (std::string_view s : kSections) known = known || s == section;
    if (!known) {
      fail(label, section, "unknown section (expected ball, robot, pursuit, field, dribbler, trackline, possession or tracker)");
    }
    applySection(params, section, object, label, /*require_all=*/false);
  }
  validateParams(params, label);
  return params;
}

Params Params::defaults() {
  // Parsed once; an immutable value, not state.
  static const Params kDefaults = [] {
    constexpr std::string_view kLabel = "built-in defaults (data/params/defaults.json)";
    const json object = parseJson(detail::kDefaultParamsJson, kLabel);
    Params params;
    params.field = fieldFromJson(parseJson(detail::kFieldAJson, "data/params/field-a.json"), "data/params/field-a.json");
    for (std::string_view section : kSections) {
      if (section == "field") continue;
      if (!object.contains(std::string(section))) fail(kLabel, section, "missing section");
      applySection(params, section, object.at(std::string(section)), kLabel, /*require_all=*/true);
    }
    validateParams(params, kLabel);
    return params;
  }();
  return kDefaults;
}

Params loadParams(const ParamsSource& source) {
  Params params = Params::defaults();
  if (source.division == "B" || source.division == "b") {
    params.field = fieldFromJson(parseJson(detail::kFieldBJson, "data/params/field-b.json"), "data/params/field-b.json");
  } else if (source.division != "A" && source.division != "a") {
    if (source.division.empty()) {
      throw InputError("--division: expected A, B or a field JSON file, got ''");
    }
    const std::string label = fmt::format("--division {} (expected A, B or a field JSON file)", source.division);
    params.field = fieldFromJson(readJsonFile(source.division, label), label);
  }
  if (!source.params_file.empty()) {
    const std::string label = fmt::format("--params {}", source.params_file);
    params = overlayParams(params, readJsonFile(source.params_file, label), label);
  }
  return params;
}

json toJson(const Params& params_in) {
  Params params = params_in;
  json out = json::object();
  for (const Entry& e : entries()) {
    json& section = out[std::string(e.section)];
    if (e.scalar != nullptr) {
      section[std::string(e.name)] = e.scalar(params);
    } else {
      section[std::string(e.name)] = e.list(params);
    }
  }
  return out;
}

std::span<const ParamSpec> paramSpecs() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> s;
    for (const Entry& e : entries()) s.push_back(e.spec);
    return s;
  }();
  return specs;
}

}  // namespace ssl
