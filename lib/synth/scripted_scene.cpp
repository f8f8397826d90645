#include "ssltool/synth/scripted_scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"

namespace ssl {
namespace {

[[noreturn]] void fail(const std::string& field, std::string_view rule, const std::string& value) {
  throw InputError(fmt::format("scene: {}: expected {}, got {}", field, rule, value));
}

std::string show(const Vec2& v) { return fmt::format("({}, {})", v.x(), v.y()); }

void checkIntervals(const std::vector<TimeInterval>& intervals, const std::string& field) {
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const TimeInterval& in = intervals[i];
    if (!(std::isfinite(in.begin) && std::isfinite(in.end) && in.begin <= in.end)) {
      fail(fmt::format("{}[{}]", field, i), "finite begin <= end", fmt::format("[{}, {})", in.begin, in.end));
    }
  }
}

bool inAny(const std::vector<TimeInterval>& intervals, double t) {
  return std::any_of(intervals.begin(), intervals.end(), [t](const TimeInterval& in) { return in.contains(t); });
}

}  // namespace

void validateScene(const SceneScript& script) {
  if (!(std::isfinite(script.duration) && script.duration > 0)) {
    fail("duration", "a positive number", fmt::format("{}", script.duration));
  }
  for (std::size_t i = 0; i < script.robots.size(); ++i) {
    const RobotScript& r = script.robots[i];
    const std::string at = fmt::format("robots[{}]", i);
    if (r.id < 0 || r.id > kMaxRobotId) fail(at + ".id", fmt::format("0..{}", kMaxRobotId), std::to_string(r.id));
    for (std::size_t j = 0; j < i; ++j) {
      if (script.robots[j].team == r.team && script.robots[j].id == r.id) {
        fail(at + ".id", fmt::format("unique in its team (robots[{}] has it)", j), std::to_string(r.id));
      }
    }
    const std::pair<const char*, Vec2> vectors[] = {
        {"center", r.center}, {"drift", r.drift}, {"amplitude", r.amplitude}, {"omega", r.omega}, {"phase", r.phase}};
    for (const auto& [name, v] : vectors) {
      if (!allFinite(v)) fail(fmt::format("{}.{}", at, name), "finite", show(v));
    }
    const std::pair<const char*, double> scalars[] = {
        {"theta0", r.theta0}, {"spin", r.spin}, {"wobble", r.wobble}, {"wobble_omega", r.wobble_omega}};
    for (const auto& [name, v] : scalars) {
      if (!std::isfinite(v)) fail(fmt::format("{}.{}", at, name), "finite", fmt::format("{}", v));
    }
    checkIntervals(r.absent, at + ".absent");
  }
  if (!allFinite(script.ball.start)) fail("ball.start", "finite", show(script.ball.start));
  for (std::size_t i = 0; i < script.ball.kicks.size(); ++i) {
    const BallKick& k = script.ball.kicks[i];
    const std::string at = fmt::format("ball.kicks[{}]", i);
    const double t_min = i == 0 ? 0.0 : script.ball.kicks[i - 1].t;
    if (!(std::isfinite(k.t) && k.t >= t_min && k.t <= script.duration)) {
      fail(at + ".t", fmt::format("a time in [{}, duration {}]", t_min, script.duration), fmt::format("{}", k.t));
    }
    if (!allFinite(k.vel)) fail(at + ".vel", "finite", show(k.vel));
  }
  checkIntervals(script.ball.hidden, "ball.hidden");
}

ScriptedScene::ScriptedScene(SceneScript script, const BallParams& ball_model)
    : script_(std::move(script)), ball_model_(ball_model) {
  validateScene(script_);
  Vec2 p = script_.ball.start;
  for (std::size_t i = 0; i < script_.ball.kicks.size(); ++i) {
    if (i > 0) {
      const BallKick& prev = script_.ball.kicks[i - 1];
      p = predictBallPosition(ball_model_, p, prev.vel, script_.ball.kicks[i].t - prev.t);
    }
    kick_positions_.push_back(p);
  }
}

RobotState ScriptedScene::robotAt(const RobotScript& r, double t) const {
  RobotState s;
  s.team = r.team;
  s.id = r.id;
  const Vec2 arg = r.omega * t + r.phase;
  s.pos = r.center + r.drift * t + Vec2(r.amplitude.x() * std::sin(arg.x()), r.amplitude.y() * std::sin(arg.y()));
  s.vel = r.drift +
          Vec2(r.amplitude.x() * r.omega.x() * std::cos(arg.x()), r.amplitude.y() * r.omega.y() * std::cos(arg.y()));
  s.orientation = wrapAngle(r.theta0 + r.spin * t + r.wobble * std::sin(r.wobble_omega * t));
  s.angular_velocity = r.spin + r.wobble * r.wobble_omega * std::cos(r.wobble_omega * t);
  return s;
}

BallState ScriptedScene::ballAt(double t) const {
  const std::vector<BallKick>& kicks = script_.ball.kicks;
  // The last kick at or before t.
  const auto after =
      std::upper_bound(kicks.begin(), kicks.end(), t, [](double time, const BallKick& k) { return time < k.t; });
  if (after == kicks.begin()) return BallState{script_.ball.start, Vec2::Zero()};
  const auto i = static_cast<std::size_t>(after - kicks.begin()) - 1;
  const double dt = t - kicks[i].t;
  return BallState{predictBallPosition(ball_model_, kick_positions_[i], kicks[i].vel, dt),
                   predictBallVelocity(ball_model_, kicks[i].vel, dt)};
}

WorldState ScriptedScene::at(double t) const {
  WorldState w;
  w.t = t;
  for (const RobotScript& r : script_.robots) {
    if (!inAny(r.absent, t)) w.robots.push_back(robotAt(r, t));
  }
  if (!inAny(script_.ball.hidden, t)) w.ball = ballAt(t);
  return w;
}

SceneScript standardScene(const FieldGeometry& field) {
  // Laid out for Division A (12 m × 9 m); other fields scale positions by s, and kick speeds and
  // kick times by √s, which scales the ball's whole path by s (distances v·t + a·t²/2 with the
  // decelerations unchanged).
  const double s = std::min(field.length / 12.0, field.width / 9.0);
  const double sv = std::sqrt(s);
  SceneScript scene;
  scene.duration = 15.0;

  // Yellow 0: along x through the centre (the cameras' boundary at x = 0) and out beyond every
  // view (x > 6.6 m) and back, spinning through ±π.
  RobotScript crosser;
  crosser.team = TeamColor::kYellow;
  crosser.id = 0;
  crosser.center = Vec2(0.0, 1.5 * s);
  crosser.amplitude = Vec2(0.5 * field.length + field.boundary_width_goal + 0.6, 0.0);  // 0.6 m beyond
  crosser.omega = Vec2(0.35, 0.0);
  crosser.theta0 = 2.5;
  crosser.spin = 3.0;
  scene.robots.push_back(crosser);

  // Ten more yellow and eleven blue robots on Lissajous paths over a grid of centres.
  const double xs[] = {-4.5, -2.5, -0.5, 1.5, 3.5};
  const double ys[] = {-3.0, -1.0, 1.0, 3.0};
  int k = 0;
  for (TeamColor team : {TeamColor::kYellow, TeamColor::kBlue}) {
    const int first = team == TeamColor::kYellow ? 1 : 0;
    for (int id = first; id < 11; ++id, ++k) {
      RobotScript r;
      r.team = team;
      r.id = id;
      const double kd = static_cast<double>(k);
      r.center = Vec2(xs[k % 5] + (team == TeamColor::kBlue ? 1.0 : 0.0), ys[(k / 5 + k) % 4]) * s;
      r.amplitude = Vec2(1.0 + 0.1 * (k % 4), 0.8 + 0.1 * (k % 3)) * s;
      r.omega = Vec2(0.6 + 0.05 * (k % 5), 0.9 + 0.07 * (k % 4));
      r.phase = Vec2(0.7 * kd, 1.3 * kd);
      r.theta0 = wrapAngle(0.9 * kd);
      r.spin = 0.4 * static_cast<double>(k % 3 - 1);
      r.wobble = 0.8;
      r.wobble_omega = 1.2 + 0.1 * (k % 4);
      if (id == 10) {
        // A dodging robot: quick small oscillations, accelerations up to 3.6 m/s².
        r.amplitude = Vec2(0.4, 0.3) * s;
        r.omega = Vec2(3.0, 2.2);
        r.wobble = 1.5;
        r.wobble_omega = 3.0;
      }
      if (team == TeamColor::kBlue && id == 0) r.absent.push_back({5.0, 6.5});
      scene.robots.push_back(r);
    }
  }

  scene.ball.start = Vec2(-5.0, -3.2) * s;
  scene.ball.kicks = {{0.5 * sv, Vec2(3.4, 2.1) * sv},
                      {3.5 * sv, Vec2(-1.0, 2.4) * sv},
                      {6.0 * sv, Vec2(-2.6, -1.2) * sv},
                      {9.0 * sv, Vec2(2.0, -0.8) * sv}};
  return scene;
}

}  // namespace ssl
