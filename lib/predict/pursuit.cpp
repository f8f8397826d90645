#include "ssltool/predict/pursuit.hpp"

#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/param_section.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

// The prediction itself is in predict/pursuit_impl.hpp (SSL_HD, shared with the CUDA backend); here
// are the host-only parts: input checks, batches, names and trajectories.
namespace ssl {

void validateScenario(const PursuitScenario& sc, const FieldGeometry& field, std::string_view label,
                      ScenarioNames names) {
  const bool options = names == ScenarioNames::kOptions;
  const struct {
    const char* name;
    const Vec2& v;
    bool on_field;
  } items[] = {{options ? "--ball-pos" : "ball_pos", sc.ball_pos, true},
               {options ? "--ball-vel" : "ball_vel", sc.ball_vel, false},
               {options ? "--robot-pos" : "robot_pos", sc.robot_pos, true},
               {options ? "--robot-vel" : "robot_vel", sc.robot_vel, false}};
  for (const auto& item : items) {
    if (!item.v.allFinite()) {
      throw InputError(fmt::format("{}{}: expected finite numbers, got {},{}", label, item.name, item.v.x(), item.v.y()));
    }
    if (!item.on_field) checkSpeed(item.v, label, item.name);
    if (item.on_field && !isInsideBoundary(field, item.v)) {
      throw InputError(fmt::format("{}{}: {},{} is outside the field and its boundary ({} x {} m)", label, item.name,
                                   item.v.x(), item.v.y(), field.length + 2 * field.boundary_width_goal,
                                   field.width + 2 * field.boundary_width_touch));
    }
  }
}

void validatePredictParams(const PredictParams& params, std::string_view label) {
  const double horizon = ballPhases(params.ball, kMaxSpeed_mps).stop_time;
  const double steps = horizon / params.pursuit.dt;
  if (!(steps <= kMaxScanSteps)) {
    failParam(label, "pursuit.dt",
              fmt::format("{} s makes {:.6g} search steps over the ball's longest path ({:.4g} s from {} m/s to rest), "
                          "more than the cap of {:g} (docs/bounds.md)",
                          showParamNumber(params.pursuit.dt), steps, horizon, kMaxSpeed_mps, kMaxScanSteps));
  }
}

std::vector<PursuitResult> predictBatch(const PredictParams& params, std::span<const PursuitScenario> scenarios,
                                        PredictMode mode, SearchMethod method, int threads) {
  std::vector<PursuitResult> results(scenarios.size());
  parallelFor<64>(scenarios.size(), threads,
                  [&](std::size_t k) { results[k] = predict(params, scenarios[k], mode, method); });
  return results;
}

std::string_view toString(PredictMode mode) {
  switch (mode) {
    case PredictMode::kPursuit: return "pursuit";
    case PredictMode::kIntercept: return "intercept";
    case PredictMode::kBest: return "best";
  }
  return "";
}

std::string_view toString(SearchMethod method) { return method == SearchMethod::kScan ? "scan" : "fast"; }

}  // namespace ssl

namespace ssl {

std::vector<TrajectorySample> robotTrajectory(const PredictParams& params, const PursuitScenario& scenario,
                                              const PursuitResult& result, double dt, std::string_view label) {
  SSL_DEMAND(dt > 0);
  const Profile2D profile =
      planMotion2D(scenario.robot_pos, scenario.robot_vel, result.point, result.robot_velocity, params.robot);
  std::vector<TrajectorySample> samples;
  const double t_end = profile.time;
  auto add = [&](double t) {
    const Vec2 p = positionAt(profile, t);
    const Vec2 v = velocityAt(profile, t);
    samples.push_back({t, p.x(), p.y(), v.x(), v.y()});
  };
  if (!std::isfinite(t_end)) return samples;
  const double steps = std::floor(t_end / dt + 1e-9);
  if (!(steps + 2 <= kMaxTrajectorySamples)) {
    throw InputError(fmt::format("{}the robot's motion of {:.6g} s is {:.6g} samples at {} s, more than the cap of {:g} "
                                 "(docs/bounds.md)",
                                 label, t_end, steps + 2, dt, kMaxTrajectorySamples));
  }
  const long last = static_cast<long>(steps);
  samples.reserve(static_cast<std::size_t>(last) + 2);
  for (long k = 0; k <= last; ++k) add(static_cast<double>(k) * dt);
  if (samples.back().t < t_end - 1e-12) add(t_end);
  return samples;
}

}  // namespace ssl
