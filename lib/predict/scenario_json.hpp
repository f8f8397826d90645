// JSON of the predict subcommand: scenarios in, results out (SI units, field frame).
//
// A scenario is {"ball_pos": [x, y], "ball_vel": [vx, vy], "robot_pos": [x, y], "robot_vel": [vx, vy]}
// (m, m/s). A result has the stable fields ball_stopped, ball_velocity, detour_cost, iterations,
// method, mode, out_of_field, point, robot_motion_time, robot_velocity, time, and trajectory on
// request, written in that (alphabetical) order, numbers rounded to core/json_number.hpp's quanta
// (positions 0.1 mm, speeds 1 mm/s, times 1 µs) or in full.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssltool/core/json_number.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {

/// @throws InputError starting with `label` that names the missing or malformed key.
PursuitScenario scenarioFromJson(const nlohmann::json& object, std::string_view label);

/// Reads scenarios from JSON text, as scenarioFromJson reads them (the same rules and messages),
/// parsed by simdjson, one parser a thread, its buffers reused from one line to the next; text that
/// simdjson does not take is parsed by nlohmann (core/simdjson_view.hpp).
class ScenarioParser {
 public:
  ScenarioParser();
  ~ScenarioParser();
  ScenarioParser(ScenarioParser&&) noexcept;
  ScenarioParser& operator=(ScenarioParser&&) noexcept;

  /// @throws InputError as scenarioFromJson, and "{label}not valid JSON: ..." for text that is not JSON.
  PursuitScenario parse(std::string_view text, std::string_view label);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Appends `result` to `out` as one compact JSON object, with "trajectory": [[t, x, y, vx, vy], ...]
/// when `trajectory` is given (robotTrajectory's samples).
void appendResultJson(std::string& out, const PursuitResult& result, NumberPrecision precision,
                      const std::vector<TrajectorySample>* trajectory = nullptr);

}  // namespace ssl
