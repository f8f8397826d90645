#include "ssltool/predict/possession.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/core/text_file.hpp"
#include "ssltool/predict/embedded_params.hpp"

namespace ssl {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxRobotsPerTeam = kMaxRobotId + 1;
// An opponent's reaction delay [s]: during it the robot keeps its velocity, so that at
// kMaxSpeed_mps it stays within a few fields of where it was.
constexpr Range kReactionDelayRange_s{0.0, 10.0};
// A robot is skipped only when its lower bound exceeds its team's best time by more than this [s],
// so that rounding in the bound never drops a robot that ties.
constexpr double kBoundSlack_s = 1e-9;

// How a team's predictions run: its limits, its method and its reaction delay.
struct TeamRule {
  PredictParams params;
  PredictMode mode = PredictMode::kBest;
  double delay = 0;
};

// The ball when the team starts to react: `delay` seconds on along its path, which ends where the
// ball stops or leaves the field (pursuit_impl.hpp's BallPath, the path every prediction uses).
BallState ballAfter(const PredictParams& params, const BallState& ball, double delay) {
  if (!(delay > 0)) return ball;
  const PursuitScenario sc{ball.pos, ball.vel, Vec2::Zero(), Vec2::Zero()};
  const detail::pursuit::BallPath path = detail::pursuit::makeBallPath(params, sc);
  const double t = std::min(delay, path.t_end);
  return BallState{path.positionAt(t), path.velocityAt(t)};
}

RobotCatch catchOf(const RobotState& robot, const TeamRule& rule, const BallState& ball, SearchMethod method) {
  RobotCatch c;
  c.team = robot.team;
  c.id = robot.id;
  c.delay = rule.delay;
  // During the delay the robot keeps its velocity.
  c.scenario = PursuitScenario{ball.pos, ball.vel, robot.pos + robot.vel * rule.delay, robot.vel};
  c.result = predict(rule.params, c.scenario, rule.mode, method);
  c.time = rule.delay + c.result.time;
  return c;
}

// The earlier of two catches; a tie goes to the smaller id (so that the answer does not depend on
// the order robots are predicted in).
bool better(const RobotCatch& a, const std::optional<RobotCatch>& best) {
  return !best || a.time < best->time || (a.time == best->time && a.id < best->id);
}

// The team's best robot: robots in the order of their lower bounds, predicted until the next bound
// exceeds the best time found. Under kBest the method with the smaller bound runs first, and the
// other only where it could still be the one predict() picks and make the robot the best.
std::optional<RobotCatch> bestOfTeam(const WorldState& state, TeamColor team, const TeamRule& rule,
                                     const BallState& ball, SearchMethod method, int& predictions) {
  struct Candidate {
    double bound;      // of the robot's time, the delay included [s]
    double pursuit;    // of the pursuit's result time (from the end of the delay) [s]; ∞ when not used
    double intercept;  // of the interception's [s]; ∞ when not used
    int id;
    std::size_t index;
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<Candidate, kMaxRobotsPerTeam> candidates{};
  std::size_t n = 0;
  const bool pursues = rule.mode != PredictMode::kIntercept, intercepts = rule.mode != PredictMode::kPursuit;
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    const RobotState& r = state.robots[i];
    if (r.team != team || r.goalie) continue;
    SSL_DEMAND(n < candidates.size());  // validatePossessionState: ids 0..15, each once
    const PursuitScenario sc{ball.pos, ball.vel, r.pos + r.vel * rule.delay, r.vel};
    const double bp = pursues ? catchTimeLowerBound(rule.params, sc, PredictMode::kPursuit) : kInf;
    const double bi = intercepts ? catchTimeLowerBound(rule.params, sc, PredictMode::kIntercept) : kInf;
    candidates[n++] = {rule.delay + std::min(bp, bi), bp, bi, r.id, i};
  }
  std::sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(n),
            [](const Candidate& a, const Candidate& b) { return a.bound < b.bound || (a.bound == b.bound && a.id < b.id); });
  std::optional<RobotCatch> best;
  // Whether a robot whose time is at least `t` (delay included) may still be the team's best.
  const auto canBeat = [&](double t) { return !best || t <= best->time + kBoundSlack_s; };
  for (std::size_t k = 0; k < n; ++k) {
    const Candidate& cand = candidates[k];
    if (!canBeat(cand.bound)) break;
    const RobotState& robot = state.robots[cand.index];
    if (rule.mode != PredictMode::kBest) {
      const RobotCatch c = catchOf(robot, rule, ball, method);
      ++predictions;
      if (better(c, best)) best = c;
      continue;
    }
    const bool intercept_first = cand.intercept <= cand.pursuit;
    TeamRule first_rule = rule, second_rule = rule;
    first_rule.mode = intercept_first ? PredictMode::kIntercept : PredictMode::kPursuit;
    second_rule.mode = intercept_first ? PredictMode::kPursuit : PredictMode::kIntercept;
    RobotCatch c = catchOf(robot, first_rule, ball, method);
    ++predictions;
    // predict(kBest) takes the interception only when its time is strictly smaller: the second
    // method matters where its bound leaves it a chance of being picked, and of beating the best.
    const double second_bound = intercept_first ? cand.pursuit : cand.intercept;
    const bool may_be_picked = intercept_first ? second_bound <= c.result.time : second_bound < c.result.time;
    if (may_be_picked && (canBeat(c.time) || canBeat(rule.delay + second_bound))) {
      const RobotCatch other = catchOf(robot, second_rule, ball, method);
      ++predictions;
      const RobotCatch& intercept = intercept_first ? c : other;
      const RobotCatch& pursuit = intercept_first ? other : c;
      const int iterations = c.result.iterations + other.result.iterations;
      c = intercept.result.time < pursuit.result.time ? intercept : pursuit;
      c.result.iterations = iterations;
    }
    if (better(c, best)) best = c;
  }
  return best;
}

// Every robot of the state with both methods (PossessionOptions::all_robots); the bests from them.
void predictAll(const WorldState& state, const TeamRule& ours, const TeamRule& theirs, const BallState& ball_ours,
                const BallState& ball_theirs, SearchMethod method, PossessionResult& out) {
  const TeamColor our_team = *state.ours;
  for (const RobotState& r : state.robots) {
    if (r.goalie) continue;
    const bool is_ours = r.team == our_team;
    const TeamRule& rule = is_ours ? ours : theirs;
    const BallState& ball = is_ours ? ball_ours : ball_theirs;
    RobotTimes times;
    TeamRule pursuit_rule = rule, intercept_rule = rule;
    pursuit_rule.mode = PredictMode::kPursuit;
    intercept_rule.mode = PredictMode::kIntercept;
    const RobotCatch pursuit = catchOf(r, pursuit_rule, ball, method);
    const RobotCatch intercept = catchOf(r, intercept_rule, ball, method);
    out.predictions += 2;
    times.pursuit_time = pursuit.time;
    times.intercept_time = intercept.time;
    times.pursuit_point = pursuit.result.point;
    times.intercept_point = intercept.result.point;
    switch (rule.mode) {
      case PredictMode::kPursuit: times.chosen = pursuit; break;
      case PredictMode::kIntercept: times.chosen = intercept; break;
      case PredictMode::kBest:  // predict()'s rule: interception only when strictly earlier
        times.chosen = intercept.result.time < pursuit.result.time ? intercept : pursuit;
        times.chosen.result.iterations = pursuit.result.iterations + intercept.result.iterations;
        break;
    }
    std::optional<RobotCatch>& best = is_ours ? out.our_best : out.their_best;
    if (better(times.chosen, best)) best = times.chosen;
    out.robots.push_back(times);
  }
}

PossessionVerdict verdictOf(const PossessionResult& r) {
  if (r.our_holder && r.their_holder) return PossessionVerdict::kContested;
  if (r.our_holder) return PossessionVerdict::kOursControlled;
  if (r.their_holder) return PossessionVerdict::kTheirsControlled;
  if (!r.our_best && !r.their_best) return PossessionVerdict::kNone;
  if (!r.their_best) return PossessionVerdict::kOurs;
  if (!r.our_best) return PossessionVerdict::kTheirs;
  const double lead = r.their_best->time - r.our_best->time;  // > 0: we are earlier
  if (std::abs(lead) < r.margin || lead == 0) return PossessionVerdict::kContested;
  return lead > 0 ? PossessionVerdict::kOurs : PossessionVerdict::kTheirs;
}

[[noreturn]] void failProfile(std::string_view label, std::string_view key, std::string_view message) {
  throw InputError(fmt::format("{}{}: {}", label, key, message));
}

// A number of the profile: positive (or >= 0), then within `range` (core/bounds.hpp).
double profileNumber(const json& object, const char* key, std::string_view label, bool positive, const Range& range,
                     std::string_view unit) {
  const auto it = object.find(key);
  if (it == object.end()) failProfile(label, key, "missing key");
  const char* rule = positive ? "a positive number" : "a number >= 0";
  if (!it->is_number()) failProfile(label, key, fmt::format("expected {}, got {}", rule, shownValue(it->dump())));
  const double v = it->get<double>();
  if (!std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0))) {
    failProfile(label, key, fmt::format("expected {}, got {}", rule, shownValue(it->dump())));
  }
  if (!range.contains(v)) failProfile(label, key, rangeMessage(v, range, unit));
  return v;
}

}  // namespace

std::string_view toString(PossessionVerdict verdict) {
  switch (verdict) {
    case PossessionVerdict::kNone: return "none";
    case PossessionVerdict::kOurs: return "ours";
    case PossessionVerdict::kTheirs: return "theirs";
    case PossessionVerdict::kContested: return "contested";
    case PossessionVerdict::kOursControlled: return "ours-controlled";
    case PossessionVerdict::kTheirsControlled: return "theirs-controlled";
  }
  return "";
}

std::vector<std::string_view> opponentProfileNames() {
  std::vector<std::string_view> names;
  for (const detail::EmbeddedProfile& p : detail::kOpponentProfiles) names.push_back(p.name);
  std::sort(names.begin(), names.end());
  return names;
}

OpponentProfile opponentProfileFromJson(const json& object, std::string name, std::string_view label) {
  if (!object.is_object()) {
    throw InputError(fmt::format("{}expected a JSON object (an opponent profile), got {}", label, shownValue(object.dump())));
  }
  for (const auto& [key, value] : object.items()) {
    if (key != "description" && key != "robot" && key != "reaction_delay" && key != "mode") {
      failProfile(label, key, "unknown key (a profile has: description, robot, reaction_delay, mode)");
    }
  }
  OpponentProfile p;
  p.name = std::move(name);
  if (const auto it = object.find("description"); it != object.end()) {
    if (!it->is_string()) failProfile(label, "description", fmt::format("expected a string, got {}", shownValue(it->dump())));
    p.description = it->get<std::string>();
  }
  const auto robot = object.find("robot");
  if (robot == object.end()) failProfile(label, "robot", "missing key");
  if (!robot->is_object()) failProfile(label, "robot", fmt::format("expected an object, got {}", shownValue(robot->dump())));
  for (const auto& [key, value] : robot->items()) {
    if (key != "v_max" && key != "a_max") failProfile(label, "robot." + key, "unknown key (robot has: v_max, a_max)");
  }
  const std::string robot_label = fmt::format("{}robot.", label);
  p.robot.v_max = profileNumber(*robot, "v_max", robot_label, true, kSpeedLimitRange_mps, "m/s");
  p.robot.a_max = profileNumber(*robot, "a_max", robot_label, true, kAccelerationRange_mps2, "m/s^2");
  p.reaction_delay = profileNumber(object, "reaction_delay", label, false, kReactionDelayRange_s, "s");
  const auto mode = object.find("mode");
  if (mode == object.end()) failProfile(label, "mode", "missing key");
  const std::string m = mode->is_string() ? mode->get<std::string>() : "";
  if (m == "best") {
    p.mode = PredictMode::kBest;
  } else if (m == "pursuit") {
    p.mode = PredictMode::kPursuit;
  } else if (m == "intercept") {
    p.mode = PredictMode::kIntercept;
  } else {
    failProfile(label, "mode", fmt::format("expected \"best\", \"pursuit\" or \"intercept\", got {}", shownValue(mode->dump())));
  }
  return p;
}

OpponentProfile loadOpponentProfile(const std::string& name_or_path) {
  for (const detail::EmbeddedProfile& p : detail::kOpponentProfiles) {
    if (p.name == name_or_path) {
      const std::string label = fmt::format("--opponent {} (data/params/opponents/{}.json): ", p.name, p.name);
      return opponentProfileFromJson(parseJsonText(p.json, label), std::string(p.name), label);
    }
  }
  const bool is_file = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.ends_with(".json"));
  if (!is_file) {
    std::string names;
    for (std::string_view n : opponentProfileNames()) names += fmt::format("{}{}", names.empty() ? "" : ", ", n);
    throw InputError(fmt::format("--opponent {}: unknown profile (built in: {}; or a profile .json file)", shownValue(name_or_path), names));
  }
  const std::string label = fmt::format("--opponent {}: ", name_or_path);
  const std::string text = readTextFile(name_or_path, label);
  std::string stem = name_or_path.substr(name_or_path.find_last_of('/') + 1);
  if (stem.ends_with(".json")) stem.resize(stem.size() - 5);
  return opponentProfileFromJson(parseJsonText(text, label), stem, label);
}

void markGoalies(WorldState& state, const GoalieIds& fallback) {
  int yellow = fallback.yellow, blue = fallback.blue;
  if (state.referee) {
    if (state.referee->yellow_goalkeeper >= 0) yellow = state.referee->yellow_goalkeeper;
    if (state.referee->blue_goalkeeper >= 0) blue = state.referee->blue_goalkeeper;
  }
  for (RobotState& r : state.robots) {
    const int goalie = r.team == TeamColor::kYellow ? yellow : blue;
    if (goalie >= 0 && r.id == goalie) r.goalie = true;
  }
}

void validatePossessionState(const WorldState& state, const FieldGeometry& field, std::string_view label) {
  if (!state.ours) {
    throw InputError(fmt::format("{}ours: missing key (which team is ours: \"blue\" or \"yellow\"; or give --team)", label));
  }
  validateWorldState(state, field, label);
}

bool holdsBall(const PossessionParams& possession, const FieldGeometry& field, const RobotState& robot,
               const BallState& ball) {
  const Vec2 to_ball = ball.pos - robot.pos;
  const double distance = to_ball.norm();
  if (distance - field.robot_radius - field.ball_radius > possession.hold_distance) return false;
  if ((ball.vel - robot.vel).norm() > possession.hold_relative_speed) return false;
  if (distance < 1e-9) return true;  // on the robot's centre: vision put it there, direction unknown
  const double bearing = std::atan2(to_ball.y(), to_ball.x());
  return std::abs(angleDifference(bearing, robot.orientation)) <= possession.hold_angle;
}

namespace {

// The robot's start velocity against the directions from it to the points of the ball's path:
// along them at most `along` [m/s], across them at least `across` [m/s]. The directions fill the
// arc between those to the path's two ends (less than a half turn, or the two ends' directions
// when the robot is on the path's line).
struct StartVelocity {
  double speed;   // |v| [m/s]
  double along;   // max over the directions e of v·e
  double across;  // min over them of |v × e|
};

StartVelocity startVelocity(const Vec2& p_robot, const Vec2& v, const Vec2& path_begin, const Vec2& path_end) {
  const auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Vec2 e0 = unitOrZero(path_begin - p_robot), e1 = unitOrZero(path_end - p_robot);
  StartVelocity out{v.norm(), std::max(v.dot(e0), v.dot(e1)), std::min(std::abs(cross(v, e0)), std::abs(cross(v, e1)))};
  if (e0.isZero() || e1.isZero()) {  // the robot is at an end of the path: every direction's near
    out.along = out.speed;
    out.across = 0;
    return out;
  }
  const double turn = cross(e0, e1);
  if (std::abs(turn) < 1e-12) return out;  // one line: the two directions are all there are
  // Inside the arc: the velocity (or its opposite, for across) points at some point of the path.
  const auto inArc = [&](const Vec2& d) { return cross(e0, d) * turn >= 0 && cross(d, e1) * turn >= 0; };
  if (inArc(v)) out.along = out.speed;
  if (inArc(v) || inArc(-v)) out.across = 0;
  return out;
}

// The least time to cover `distance` [m] in a straight line, starting at speed `along` along it
// (negative: away), within |v| ≤ v_max and |a| ≤ a_max [s]: the projection of any motion within
// those limits onto the line is no faster. A start over v_max (speed) is bounded by its reach.
double straightLineTime(const RobotParams& robot, const StartVelocity& start, double distance) {
  const double v_max = robot.v_max, a_max = robot.a_max;
  if (start.speed > v_max) {
    // A start over the speed limit: each axis brakes to its share of v_max while the other may
    // speed up to its own, so |v| stays within sqrt(u² + v_max²) (robot_motion_2d.hpp).
    return distance / std::hypot(start.speed, v_max);
  }
  double c = start.along, t = 0;
  if (c < 0) {  // first turn round: as if it started at rest c²/2a further back, −c/a earlier
    t = -c / a_max;
    distance += c * c / (2 * a_max);
    c = 0;
  }
  const double ramp = (v_max * v_max - c * c) / (2 * a_max);
  if (distance <= ramp) return t + (std::sqrt(c * c + 2 * a_max * distance) - c) / a_max;
  return t + (v_max - c) / a_max + (distance - ramp) / v_max;
}

// As straightLineTime, arriving at rest. Of the start speeds along the line up to `along`, the
// fastest is the one that just brakes to a stop over the distance, sqrt(2·a_max·distance), where
// `along` allows it: less start speed takes longer, more overshoots.
double straightLineTimeToRest(const RobotParams& robot, const StartVelocity& start, double distance) {
  const double v_max = robot.v_max, a_max = robot.a_max;
  if (start.speed > v_max) return straightLineTime(robot, start, distance);
  double c = std::min(start.along, std::sqrt(2 * a_max * distance)), t = 0;
  if (c < 0) {  // turn round first, as above
    t = -c / a_max;
    distance += c * c / (2 * a_max);
    c = 0;
  }
  // Speed up from c to a peak, brake to 0: (peak² − c²)/2a + peak²/2a = distance.
  const double peak = std::sqrt(a_max * distance + 0.5 * c * c);
  if (peak <= v_max) return t + (2 * peak - c) / a_max;
  const double ramps = (v_max * v_max - c * c) / (2 * a_max) + v_max * v_max / (2 * a_max);
  return t + (2 * v_max - c) / a_max + (distance - ramps) / v_max;
}

// Across the line the robot must come back to no displacement: from `across`, with |a| ≤ a_max,
// at least 2·across/a_max, and (1 + √2)·across/a_max to be at rest there too (brake, then rest to
// rest over across²/2a, no faster than 2·sqrt(that/a)) [s]. 0 for a start over v_max.
double acrossTime(const RobotParams& robot, const StartVelocity& start, bool to_rest) {
  if (start.speed > robot.v_max) return 0;
  return (to_rest ? 1.0 + std::sqrt(2.0) : 2.0) * start.across / robot.a_max;
}

// Bisection steps of the bound's crossing: the bracket shrinks to 2^-12 of the path, and the bound
// taken from its ends stays a bound.
constexpr int kBoundBisections = 12;

// The least over the path of max(f(s), g(s)): f the ball's time at path distance s (rising), g the
// robot's bound there, falling with the distance to the robot up to its foot point on the path and
// rising after. The least lies where they cross before the foot point, or at it.
template <class RobotBound>
double crossingBound(const detail::pursuit::BallPath& path, const Vec2& p_robot, RobotBound robotAt) {
  const double s_end = ballDistanceAt(path.phases, path.params, path.t_end);
  const auto g = [&](double s) { return robotAt((path.p0 + s * path.dir - p_robot).norm()); };
  const auto f = [&](double s) { return s <= 0 ? 0.0 : std::min(ballTimeToTravel(path.phases, path.params, s), path.t_end); };
  const double s_foot = std::clamp((p_robot - path.p0).dot(path.dir), 0.0, s_end);
  if (g(s_foot) >= f(s_foot)) return g(s_foot);
  // g(0) ≥ f(0) = 0 > g(s_foot) − f(s_foot): a crossing in [0, s_foot]. On a bracket [a, b] with
  // g(a) ≥ f(a) and g(b) < f(b), max(f, g) ≥ max(f(a), g(b)) on the bracket, and larger outside it.
  double a = 0, b = s_foot;
  for (int k = 0; k < kBoundBisections; ++k) {
    const double m = 0.5 * (a + b);
    if (g(m) >= f(m)) {
      a = m;
    } else {
      b = m;
    }
  }
  return std::max(f(a), g(b));
}

}  // namespace

double catchTimeLowerBound(const PredictParams& params, const PursuitScenario& sc, PredictMode mode) {
  // Any prediction's point is P(t) on the path, and its time is at least both the ball's time
  // there and the robot's arrival there (detour included): the later of the two (pursuit.hpp).
  // The robot's arrival is bounded along the line to the point and across it.
  const detail::pursuit::BallPath path = detail::pursuit::makeBallPath(params, sc);
  const StartVelocity start = startVelocity(sc.robot_pos, sc.robot_vel, path.positionAt(0), path.positionAt(path.t_end));
  const auto pursuit = [&]() {
    const double detour = detourCost(params.pursuit, sc.robot_pos, sc.ball_pos, sc.ball_vel);
    const double along =
        crossingBound(path, sc.robot_pos, [&](double d) { return straightLineTime(params.robot, start, d) + detour; });
    return std::max(along, acrossTime(params.robot, start, false) + detour);
  };
  const auto intercept = [&]() {
    const double along =
        crossingBound(path, sc.robot_pos, [&](double d) { return straightLineTimeToRest(params.robot, start, d); });
    return std::max(along, acrossTime(params.robot, start, true));
  };
  switch (mode) {
    case PredictMode::kPursuit: return pursuit();
    case PredictMode::kIntercept: return intercept();
    case PredictMode::kBest: return std::min(pursuit(), intercept());
  }
  SSL_DEMAND(false);
  return 0;
}

PredictParams teamPredictParams(const PredictParams& params, const RobotParams& robot) {
  PredictParams p = params;
  p.robot = robot;
  return p;
}

PossessionResult predictPossession(const PredictParams& params, const PossessionParams& possession,
                                   const OpponentProfile& opponent, const WorldState& state,
                                   const PossessionOptions& options) {
  SSL_DEMAND(state.ours.has_value());
  PossessionResult out;
  out.margin = possession.margin;
  if (!state.ball) return out;  // no ball: none
  const BallState& ball = *state.ball;
  const TeamColor our_team = *state.ours;

  // Robots with the ball at their dribbler, the nearest of each team.
  double our_hold = 0, their_hold = 0;
  for (const RobotState& r : state.robots) {
    if (!holdsBall(possession, params.field, r, ball)) continue;
    const double d = (ball.pos - r.pos).norm();
    const bool is_ours = r.team == our_team;
    std::optional<RobotRef>& holder = is_ours ? out.our_holder : out.their_holder;
    double& nearest = is_ours ? our_hold : their_hold;
    if (!holder || d < nearest) {
      holder = RobotRef{r.team, r.id};
      nearest = d;
    }
  }

  const TeamRule ours{teamPredictParams(params, params.robot), PredictMode::kBest, 0.0};
  const TeamRule theirs{teamPredictParams(params, opponent.robot), opponent.mode, opponent.reaction_delay};
  const BallState ball_theirs = ballAfter(theirs.params, ball, theirs.delay);
  if (options.all_robots) {
    predictAll(state, ours, theirs, ball, ball_theirs, options.method, out);
  } else {
    out.our_best = bestOfTeam(state, our_team, ours, ball, options.method, out.predictions);
    out.their_best = bestOfTeam(state, opponentOf(our_team), theirs, ball_theirs, options.method, out.predictions);
  }
  out.verdict = verdictOf(out);
  return out;
}

std::vector<PossessionResult> predictPossessionBatch(const PredictParams& params, const PossessionParams& possession,
                                                     const OpponentProfile& opponent,
                                                     std::span<const WorldState> states,
                                                     const PossessionOptions& options, int threads) {
  std::vector<PossessionResult> results(states.size());
  parallelFor<16>(states.size(), threads,
                  [&](std::size_t k) { results[k] = predictPossession(params, possession, opponent, states[k], options); });
  return results;
}

}  // namespace ssl
