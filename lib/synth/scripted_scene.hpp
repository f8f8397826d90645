// A scripted scene with known truth, for the tracker's tests, its benchmark and the sample log:
// robots driving on closed-form paths, a ball kicked again and again and rolling per the two-phase
// model (model/ball_model.hpp) until it stops, robots switched off or leaving the cameras' views.
//
// Robot paths are sums of sines, so that position, velocity, orientation and angular velocity are
// exact at any time: p(t) = center + drift·t + amplitude ⊙ sin(omega ⊙ t + phase) (⊙ per axis),
// θ(t) = theta0 + spin·t + wobble·sin(wobble_omega·t). A line is amplitude 0; a circle is equal
// amplitudes and omegas with phases π/2 apart. The ball rests at `start` until the first kick; each
// kick gives it a new velocity where it is (a kick or a collision) and it follows the two-phase
// model from there. Units: m, s, rad, field frame F; truth is given as WorldStates.
// Not modelled: collisions between bodies, the ball touching robots, the field walls, chips.
#pragma once

#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"

namespace ssl {

/// A half-open time interval [begin, end) [s].
struct TimeInterval {
  double begin = 0;
  double end = 0;
  bool contains(double t) const { return t >= begin && t < end; }
};

/// One robot's motion over the scene.
struct RobotScript {
  TeamColor team = TeamColor::kYellow;
  int id = 0;                        ///< 0..15, unique per team
  Vec2 center = Vec2::Zero();        ///< [m]
  Vec2 drift = Vec2::Zero();         ///< constant velocity added [m/s]
  Vec2 amplitude = Vec2::Zero();     ///< of the sines per axis [m]
  Vec2 omega = Vec2::Zero();         ///< angular frequency per axis [rad/s]
  Vec2 phase = Vec2::Zero();         ///< per axis [rad]
  double theta0 = 0;                 ///< orientation at t = 0 [rad]
  double spin = 0;                   ///< constant angular velocity [rad/s]
  double wobble = 0;                 ///< amplitude of the orientation's sine [rad]
  double wobble_omega = 0;           ///< its angular frequency [rad/s]
  std::vector<TimeInterval> absent;  ///< switched off or taken out: not in the truth
};

/// The ball's story: at rest at `start`, then kicked (or deflected) at each kick's time.
struct BallKick {
  double t = 0;             ///< [s]
  Vec2 vel = Vec2::Zero();  ///< the velocity right after it [m/s]
};

struct BallScript {
  Vec2 start = Vec2::Zero();         ///< [m]
  std::vector<BallKick> kicks;       ///< by increasing time
  std::vector<TimeInterval> hidden;  ///< not in the truth (occluded, or off the field)
};

struct SceneScript {
  double duration = 0;  ///< [s], > 0
  std::vector<RobotScript> robots;
  BallScript ball;
};

/// Checks a script: positive finite duration, finite numbers, robot ids 0..15 unique per team,
/// intervals with begin ≤ end, kicks at increasing times within [0, duration].
/// @throws InputError naming the field (with its index) and the value.
void validateScene(const SceneScript& script);

class ScriptedScene {
 public:
  /// @throws InputError (validateScene). @pre ball_model validated.
  ScriptedScene(SceneScript script, const BallParams& ball_model);

  /// The truth at `t` [s]: robots present (sorted as the script lists them) and the ball unless
  /// hidden. WorldState::t = t.
  WorldState at(double t) const;

  /// The truth of one robot at `t` (even while absent).
  RobotState robotAt(const RobotScript& robot, double t) const;

  /// The ball's truth at `t` (even while hidden).
  BallState ballAt(double t) const;

  const SceneScript& script() const { return script_; }
  double duration() const { return script_.duration; }
  const BallParams& ballModel() const { return ball_model_; }

 private:
  SceneScript script_;
  BallParams ball_model_;
  std::vector<Vec2> kick_positions_;  // where the ball is at each kick
};

/// The scene of issue #8 on `field` (15 s, laid out for Division A; on another field positions
/// scale by s = min(length/12, width/9), kick speeds and times by √s): 11
/// robots a team on Lissajous paths crossing the camera boundaries (robot 10 of each team dodging
/// quickly: 3.6 m/s², 13.5 rad/s²); yellow 0 drives along x out of
/// every camera's view (0.6 m beyond the boundary; Division A: t ≈ 3.3–5.7 s) and back, spinning at 3 rad/s through
/// ±π; blue 0 is switched off during [5, 6.5) s; the ball is kicked at 0.5 s (4 m/s), 3.5 s, 6 s and
/// 9 s (2.2–2.9 m/s) and comes to rest at about 14.6 s.
SceneScript standardScene(const FieldGeometry& field);

}  // namespace ssl
