// JSON of the predict subcommand: scenarios in, results out (SI units, field frame).
//
// A scenario is {"ball_pos": [x, y], "ball_vel": [vx, vy], "robot_pos": [x, y], "robot_vel": [vx, vy]}
// (m, m/s). A result has the stable fields time, point, ball_velocity, robot_velocity, detour_cost,
// robot_motion_time, mode, method, ball_stopped, out_of_field, iterations, and trajectory on request.
#pragma once

#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssltool/predict/pursuit.hpp"

namespace ssl {

/// @throws InputError starting with `label` that names the missing or malformed key.
PursuitScenario scenarioFromJson(const nlohmann::json& object, std::string_view label);

nlohmann::json toJson(const PursuitResult& result);
nlohmann::json toJson(const std::vector<TrajectorySample>& trajectory);

}  // namespace ssl
