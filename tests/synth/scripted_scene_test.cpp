// Tests of the scripted scene (lib/synth/scripted_scene.hpp): the ball follows the two-phase model
// from kick to kick, robots' velocities are the derivatives of their positions, absences hide
// robots, the standard scene stays where the cameras see it, and scripts are validated.
#include "ssltool/params/params.hpp"
#include "ssltool/synth/scripted_scene.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

const Params& defaults() {
  static const Params p = Params::defaults();
  return p;
}

}  // namespace

TEST_CASE("the scripted ball rests and then follows the two-phase model from each kick", "[sim][scene]") {
  SceneScript script;
  script.duration = 10;
  script.ball.start = Vec2(-1.0, 0.5);
  script.ball.kicks = {{1.0, Vec2(2.0, 0.0)}, {4.0, Vec2(0.0, -1.5)}};
  const ScriptedScene scene(script, defaults().ball);
  CHECK(scene.ballAt(0.5).pos == Vec2(-1.0, 0.5));
  CHECK(scene.ballAt(0.5).vel == Vec2::Zero());
  // 0.24 s after a 2 m/s kick: the end of sliding (ball_model_test's hand computation), 0.3936 m.
  CHECK(scene.ballAt(1.24).pos.x() == approx(-1.0 + 0.3936, 1e-9));
  CHECK(scene.ballAt(1.24).vel.x() == approx(1.28, 1e-9));
  // The second kick starts where the first left the ball, and the ball keeps moving continuously.
  const Vec2 at_kick = predictBallPosition(defaults().ball, Vec2(-1.0, 0.5), Vec2(2.0, 0.0), 3.0);
  CHECK((scene.ballAt(4.0).pos - at_kick).norm() <= 1e-12);
  CHECK((scene.ballAt(4.0 - 1e-9).pos - at_kick).norm() <= 1e-8);
  CHECK(scene.ballAt(4.0).vel == Vec2(0.0, -1.5));
  // 1.5 m/s stops after 0.16 + 0.96/0.26 = 3.85 s, at the model's stop point.
  const Vec2 stop = ballStopPoint(defaults().ball, at_kick, Vec2(0.0, -1.5));
  CHECK((scene.ballAt(9.0).pos - stop).norm() <= 1e-12);
  CHECK(scene.ballAt(9.0).vel.norm() == 0.0);
}

TEST_CASE("scripted robot velocities are the derivatives of their poses", "[sim][scene]") {
  const ScriptedScene scene(standardScene(defaults().field), defaults().ball);
  const double h = 1e-5;  // central differences: error ~ h²·|p'''|/6 ≪ 1e-6
  for (const RobotScript& r : scene.script().robots) {
    for (double t = 0.3; t < scene.duration(); t += 1.7) {
      CAPTURE(toString(r.team), r.id, t);
      const RobotState s = scene.robotAt(r, t);
      const Vec2 dp = (scene.robotAt(r, t + h).pos - scene.robotAt(r, t - h).pos) / (2 * h);
      const double dtheta =
          angleDifference(scene.robotAt(r, t + h).orientation, scene.robotAt(r, t - h).orientation) / (2 * h);
      CHECK((dp - s.vel).norm() <= 1e-6);
      CHECK(dtheta == approx(s.angular_velocity, 1e-5));
      CHECK(s.orientation > -kPi);
      CHECK(s.orientation <= kPi);
    }
  }
}

TEST_CASE("the standard scene has absences and views and a ball that stops", "[sim][scene]") {
  for (const char* division : {"A", "B"}) {
    CAPTURE(division);
    const Params params = loadParams({division, ""});
    const ScriptedScene scene(standardScene(params.field), params.ball);
    REQUIRE(scene.script().robots.size() == 22);
    auto has = [](const WorldState& w, TeamColor team, int id) {
      for (const RobotState& r : w.robots) {
        if (r.team == team && r.id == id) return true;
      }
      return false;
    };
    CHECK(has(scene.at(4.9), TeamColor::kBlue, 0));
    CHECK(!has(scene.at(5.0), TeamColor::kBlue, 0));  // switched off during [5, 6.5)
    CHECK(!has(scene.at(6.4), TeamColor::kBlue, 0));
    CHECK(has(scene.at(6.5), TeamColor::kBlue, 0));
    double max_rolling_speed = 0;
    bool crosser_out = false, crosser_back = false;
    for (double t = 0; t <= scene.duration(); t += 0.01) {
      const WorldState w = scene.at(t);
      REQUIRE(w.ball);
      CHECK(isInsideBoundary(params.field, w.ball->pos));  // where the cameras see it
      if (t > 1.0) max_rolling_speed = std::max(max_rolling_speed, w.ball->vel.norm());
      for (const RobotState& r : w.robots) {
        const bool inside = isInsideBoundary(params.field, r.pos);
        if (r.team == TeamColor::kYellow && r.id == 0) {
          crosser_out = crosser_out || !inside;
          crosser_back = crosser_back || (crosser_out && inside);
        } else {
          CHECK(inside);
        }
      }
    }
    CHECK(crosser_out);   // yellow 0 leaves every camera's view...
    CHECK(crosser_back);  // ...and comes back
    CHECK(max_rolling_speed >= 2.0);
    CHECK(max_rolling_speed <= 4.0);
    CHECK(scene.ballAt(scene.duration()).vel.norm() == 0.0);  // at rest at the end
  }
}

TEST_CASE("invalid scene scripts are refused naming the field", "[sim][scene]") {
  SceneScript script = standardScene(defaults().field);
  CHECK_NOTHROW(validateScene(script));
  SceneScript twice = script;
  twice.robots[3].id = twice.robots[2].id;
  CHECK_THROWS_WITH(validateScene(twice), Catch::StartsWith("scene: robots[3].id: expected unique in its team"));
  SceneScript late = script;
  late.ball.kicks[1].t = 0.1;
  CHECK_THROWS_WITH(validateScene(late), "scene: ball.kicks[1].t: expected a time in [0.5, duration 15], got 0.1");
  SceneScript backwards = script;
  backwards.robots[0].absent = {{2.0, 1.0}};
  CHECK_THROWS_WITH(ScriptedScene(backwards, defaults().ball),
                    "scene: robots[0].absent[0]: expected finite begin <= end, got [2, 1)");
  SceneScript endless = script;
  endless.duration = 0;
  CHECK_THROWS_AS(validateScene(endless), InputError);
}

}  // namespace ssl
