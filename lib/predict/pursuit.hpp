// Ball pursuit and interception prediction: when and where a robot gets a moving ball.
//
// Pursuit is the paper's Algorithm 1 ("Ball Pursuit Prediction"): along the ball's predicted path
// P(t) with velocity v(t) (model/ball_model.hpp), T(t) is the robot's time to reach P(t) arriving
// with velocity v(t) (model/robot_motion_2d.hpp) plus the detour cost ω1·e^(−r/ω2)·(1 − cos θ) of
// eq. (4); the answer is the first t where T(t) meets t. Interception is the search-based method of
// 2019 the paper builds on: the first point of the path the robot reaches at rest no later than the
// ball. Pursuit accepts the first t with T(t) − t ≤ t_thres (Algorithm 1's |T_k − kΔt| ≤ t_thres,
// entered from above: T(0) ≥ 0), interception the first with T(t) ≤ t. Units: m, s, m/s in the field frame F. Not modelled: obstacles, chips, the robot's radius
// (the point is the ball's centre), and rotation.
//
// Special cases (the paper's): the ball stops before it can be caught → its stop point, with the
// robot's time to reach it at rest (plus the detour cost, for pursuit), flagged `ball_stopped`; the
// ball leaves the playing area (its field lines) first → the last point inside, flagged
// `out_of_field`. A ball faster than the robot's v_max cannot be matched in speed: pursuit waits
// until it has slowed to v_max.
//
// One source for host and device: the prediction on PredictParams is SSL_HD (defined once in
// predict/pursuit_impl.hpp), so the CUDA heatmap kernel runs the very code the CPU backends run;
// a Params (params/params.hpp) is a PredictParams, so it is passed to them as is.
#pragma once

#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/predict/predict_params.hpp"

namespace ssl {

/// One prediction problem: ball and robot state at t = 0, in the field frame.
struct PursuitScenario {
  Vec2 ball_pos = Vec2::Zero();   ///< [m]
  Vec2 ball_vel = Vec2::Zero();   ///< [m/s]
  Vec2 robot_pos = Vec2::Zero();  ///< [m]
  Vec2 robot_vel = Vec2::Zero();  ///< [m/s]
};

enum class PredictMode { kPursuit, kIntercept, kBest };
enum class SearchMethod {
  kScan,  ///< the paper's literal loop over t_k = kΔt, accepting |T_k − t_k| ≤ t_thres
  kFast   ///< the same first accepted point of the scan's grid, found without evaluating every
          ///< grid point (it skips those the gap cannot close by), then the crossing between it
          ///< and the point before refined to kFastTimeTolerance_s
};

/// The fast method's final bracket width [s].
inline constexpr double kFastTimeTolerance_s = 1e-4;

struct PursuitResult {
  double time = 0;                     ///< predicted time to get the ball [s]: the later of the robot's
                                       ///< arrival (robot_motion_time + detour_cost) and the ball's
  Vec2 point = Vec2::Zero();           ///< where [m]
  Vec2 ball_velocity = Vec2::Zero();   ///< the ball's velocity there and then [m/s]
  Vec2 robot_velocity = Vec2::Zero();  ///< the robot's arrival velocity [m/s]
  double detour_cost = 0;              ///< the part of `time` that is eq. (4)'s detour cost [s]
  double robot_motion_time = 0;        ///< the robot's travel time to `point` [s]
  PredictMode mode = PredictMode::kPursuit;  ///< which method gave the result (never kBest)
  SearchMethod method = SearchMethod::kFast;
  bool ball_stopped = false;           ///< the ball stops before it can be caught
  bool out_of_field = false;           ///< the ball leaves the field before it can be caught
  int iterations = 0;                  ///< full evaluations of T(t) (the fast method brackets with a
                                       ///< cheap lower bound of T between them, not counted)
};

/// A warm start for the fast pursuit search over a sequence of neighbouring problems (a heatmap's
/// row: the robot's start one cell further each time): the crossings (the ball's time at the accepted
/// point) of the latest problems, and the gap's slope there. predictPursuit reads its estimate and
/// records its own crossing (∞ where the ball got away: stopped or out before it could be caught);
/// an empty hint gives the cold search, and so does one cleared by a problem accepted at the
/// search's start or by the caller (heatmapCell, at a cell without a time). The answer
/// is the cold search's within kFastTimeTolerance_s, with the same first accepted grid point
/// (predict/pursuit_impl.hpp, searchFastWarm, says why; where the robot's time falls faster than the
/// ball's at the crossing, kSteepGapSlope, the search brackets as the cold one without estimates
/// does, so that the reported time stays the cold one's); interception ignores it.
struct PursuitHint {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  double t[3] = {kNone, kNone, kNone};  ///< the latest crossings, t[0] the latest; NaN: none, ∞: no
                                        ///< crossing before the ball stopped or left [s]
  double slope = kNone;                 ///< d(T(t) − t)/dt at the latest crossing [s/s]; NaN: unknown

  /// The next problem's crossing, extrapolated from the latest ones (NaN: none) [s].
  SSL_HD double estimate() const;
  SSL_HD void push(double crossing_s, double slope_sps);
  SSL_HD void clear();
};

/// Eq. (4): ω1·e^(−r/ω2)·(1 − cos θ) [s], r = |robot − ball|, θ the angle between the ball's
/// velocity and the vector from the robot to the ball (0 behind the ball, π in front of it).
/// 0 when the ball does not move or the robot is on the ball (θ undefined).
SSL_HD inline double detourCost(const PursuitParams& params, const Vec2& robot_pos, const Vec2& ball_pos,
                                const Vec2& ball_vel);

/// Pursuit (Algorithm 1). @pre the scenario is finite (see validateScenario). `hint` (kFast only;
/// may be null): a warm start, read and updated (see PursuitHint).
SSL_HD inline PursuitResult predictPursuit(const PredictParams& params, const PursuitScenario& scenario,
                                           SearchMethod method, PursuitHint* hint = nullptr);

/// Interception: the robot waits at rest on the path. @pre as predictPursuit.
SSL_HD inline PursuitResult predictInterception(const PredictParams& params, const PursuitScenario& scenario,
                                                SearchMethod method);

/// `mode` kBest runs both and returns the one with the smaller time (its `mode` says which).
/// `hint`: predictPursuit's, for the pursuit part (kPursuit, kBest).
SSL_HD inline PursuitResult predict(const PredictParams& params, const PursuitScenario& scenario, PredictMode mode,
                                    SearchMethod method, PursuitHint* hint = nullptr);

/// How validateScenario names the four quantities: JSON keys (ball_pos) or CLI options (--ball-pos).
enum class ScenarioNames { kJsonKeys, kOptions };

/// Refuses a scenario with a non-finite number, a ball or robot outside the field and its boundary,
/// or a velocity faster than kMaxSpeed_mps (core/bounds.hpp).
/// @throws InputError starting with `label` and naming the offending quantity.
void validateScenario(const PursuitScenario& scenario, const FieldGeometry& field, std::string_view label,
                      ScenarioNames names = ScenarioNames::kJsonKeys);

/// The prediction's parameters as a whole: the pursuit search over the ball's longest path (its stop
/// time from kMaxSpeed_mps, core/bounds.hpp) at pursuit.dt takes at most kMaxScanSteps steps. Each
/// key's own rule and range are the parameter loader's (Params validates both).
/// @throws InputError "{label}: pursuit.dt: ..." naming the steps and the cap.
void validatePredictParams(const PredictParams& params, std::string_view label);

/// Predictions for many scenarios on `threads` OpenMP threads (0: all); the same results whatever
/// the thread count. @pre every scenario validated.
std::vector<PursuitResult> predictBatch(const PredictParams& params, std::span<const PursuitScenario> scenarios,
                                        PredictMode mode, SearchMethod method, int threads);

std::string_view toString(PredictMode mode);
std::string_view toString(SearchMethod method);

}  // namespace ssl

namespace ssl {

/// One sample of the robot's planned motion [s, m, m, m/s, m/s].
struct TrajectorySample {
  double t, x, y, vx, vy;
};

/// The robot's planned motion to `result.point`, arriving with `result.robot_velocity` at
/// `result.robot_motion_time`: samples every `dt` from its start state, plus the arrival itself.
/// @pre dt > 0; result computed for `scenario`.
/// @throws InputError "{label}the robot's motion of 2000 s is 200001 samples at 0.01 s, more than the
///         cap of 100000 (docs/bounds.md)" past kMaxTrajectorySamples (`label` e.g. "--trajectory: ").
std::vector<TrajectorySample> robotTrajectory(const PredictParams& params, const PursuitScenario& scenario,
                                              const PursuitResult& result, double dt = 0.01,
                                              std::string_view label = "--trajectory: ");

}  // namespace ssl

#include "ssltool/predict/pursuit_impl.hpp"
