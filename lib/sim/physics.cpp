#include "ssltool/sim/physics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <box2d/box2d.h>
#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/chip_model.hpp"

namespace ssl {
namespace {

// Thickness of the field walls, outside the boundary [m]: thick enough that no body tunnels through.
constexpr double kFieldWallThickness_m = 0.1;
// Thickness of a goal's side and back walls, outside its inner width and depth [m] (the rules' 20 mm).
constexpr double kGoalWallThickness_m = 0.02;
// Restitution applies above this normal speed of approach [m/s]; slower contacts stop dead (Box2D's
// default of 1 length unit/s, at the default scale).
constexpr double kRestitutionThreshold_mps = 0.1;
// A step runs on Box2D only where a contact may act in it: bodies closer than their travel in the
// step plus this [m] (Box2D's contacts begin when the outlines, skins included, touch).
constexpr double kContactMargin_m = 0.01;
// How far a robot's Box2D outline may reach beyond field.robot_radius [m] (the arc's vertices and
// the polygon skin: within ±0.75 mm, see kArcSegments), with room to spare.
constexpr double kOutlineExcess_m = 0.002;
// A robot's outline is the polygon of kArcSegments + 1 points on its circle, the flat front the edge
// that closes it: two fans of half the arc each (8 vertices, b2_maxPolygonVertices) and the triangle
// between them. 14 segments over the ~293° arc sag by 1.5 mm; the points sit outside the circle by
// half that, so the outline is within ±0.75 mm of the circle. Fewer fixtures make Box2D's broad phase
// cheaper (it was most of a step's time with five).
constexpr int kArcSegments = 14;
static_assert(kArcSegments % 2 == 0 && kArcSegments / 2 + 1 <= b2_maxPolygonVertices);

Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// ω × r for a planar angular velocity ω.
Vec2 crossOmega(double omega, const Vec2& r) { return {-omega * r.y(), omega * r.x()}; }

// A change limited to `limit` in magnitude.
Vec2 clampNorm(const Vec2& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec2(v * (limit / n)) : v;
}

bool finite(const Vec2& v) { return allFinite(v); }

// The two-phase model along the ball's path over one step (model/ball_model.hpp): where it gets and
// how fast, from speed `speed` in phase `sliding` (which turns to rolling at `switch_speed`).
struct GroundAdvance {
  double distance = 0;  // along the path [m]
  double speed = 0;     // at the end [m/s]
};

GroundAdvance advanceOnGround(const BallParams& ball, double speed, bool& sliding, double switch_speed, double h) {
  const BallPhases phases = ballPhasesFrom(ball, speed, sliding ? switch_speed : speed);
  sliding = sliding && phases.switch_time >= h;
  return {ballDistanceAt(phases, ball, h), ballSpeedAt(phases, ball, h)};
}

}  // namespace

struct PhysicsWorld::Impl : b2ContactListener {
  struct Robot {
    TeamColor team = TeamColor::kYellow;
    int id = 0;
    b2Body* body = nullptr;
    Vec2 p_F = Vec2::Zero();  // centre [m]: this world's state, Box2D's body a copy (see substep)
    double theta = 0;         // heading [rad], wrapped where a step runs without Box2D
    RobotCommand command;
    Vec2 v_F = Vec2::Zero();  // the drive's velocity [m/s]
    double omega = 0;         // [rad/s]
    b2Vec2 set_v;             // what this step gave Box2D (its units)
    float set_omega = 0;
    Vec2 v_mid = Vec2::Zero();  // the step's mean velocity [m/s]
    double omega_mid = 0;
    Vec2 v_next = Vec2::Zero();  // the drive's velocity at the step's end, before contacts
    double omega_next = 0;
    std::uint64_t flat_kicks = 0, chip_kicks = 0;
  };

  SimParams sim;
  RobotParams robot_limits;
  BallParams ball_model;
  FieldGeometry field;
  ChipBallDamping chip;
  double scale = 10;
  double wall_x = 0, wall_y = 0;  // the walls' inner faces [m]
  b2World world{b2Vec2(0, 0)};
  b2Body* ball_body = nullptr;
  std::vector<std::unique_ptr<Robot>> robots;
  double t = 0;
  std::vector<std::array<double, 4>> goal_boxes;  // goalBoxes(), once
  // Box2D's bodies lag behind the state while steps pass in which nothing can touch (substep).
  bool bodies_behind = false;

  // The ball's own state (Box2D's body a copy of its position).
  Vec2 ball_p = Vec2::Zero();  // centre [m]
  Vec2 ball_v = Vec2::Zero();
  double ball_z = 0, ball_vz = 0;
  bool airborne = false;
  int hops = 0;               // touchdowns since the chip
  bool sliding = false;
  double switch_speed = 0;    // sliding ends at this speed [m/s]
  Robot* holder = nullptr;
  Vec2 hold_R = Vec2::Zero(); // where the held ball sits, in the holder's frame [m]
  b2Vec2 ball_set_v;
  bool ball_contact = false;  // a contact acted on the ball in this Box2D step
  Robot* ball_toucher = nullptr;  // the robot of that contact, if any
  std::optional<Touch> last_touch;
  std::vector<RobotRef> step_ball_contacts;   // during the last step()
  std::vector<RobotContact> step_contacts_begun;

  void noteBallContact(const Robot& r) {
    const RobotRef ref{r.team, r.id};
    if (std::find(step_ball_contacts.begin(), step_ball_contacts.end(), ref) == step_ball_contacts.end()) {
      step_ball_contacts.push_back(ref);
    }
  }

  // -- units --
  b2Vec2 toB2(const Vec2& v) const { return b2Vec2(static_cast<float>(v.x() * scale), static_cast<float>(v.y() * scale)); }
  Vec2 fromB2(const b2Vec2& v) const { return Vec2(double(v.x) / scale, double(v.y) / scale); }

  Robot* robotOf(b2Body* body) const { return reinterpret_cast<Robot*>(body->GetUserData().pointer); }

  Robot* find(TeamColor team, int id) const {
    for (const auto& r : robots) {
      if (r->team == team && r->id == id) return r.get();
    }
    return nullptr;
  }
  Robot& get(TeamColor team, int id, const char* what) const {
    Robot* r = find(team, id);
    if (r == nullptr) throw InputError(fmt::format("{}: there is no {} robot {}", what, toString(team), id));
    return *r;
  }

  // -- contacts (b2ContactListener) --
  // Robot-robot contacts that begin, with the velocities Box2D holds before this step's impulses.
  void BeginContact(b2Contact* contact) override {
    Robot* a = robotOf(contact->GetFixtureA()->GetBody());
    Robot* b = robotOf(contact->GetFixtureB()->GetBody());
    if (a == nullptr || b == nullptr || a == b) return;
    const RobotRef ra{a->team, a->id}, rb{b->team, b->id};
    for (const RobotContact& c : step_contacts_begun) {
      if ((c.a == ra && c.b == rb) || (c.a == rb && c.b == ra)) return;
    }
    step_contacts_begun.push_back(RobotContact{ra, rb, fromB2(a->body->GetLinearVelocity()),
                                               fromB2(b->body->GetLinearVelocity())});
  }
  // The ball's contacts: over robots while high, not with its holder, with the sim's restitutions.
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    b2Body* a = contact->GetFixtureA()->GetBody();
    b2Body* b = contact->GetFixtureB()->GetBody();
    if (a != ball_body && b != ball_body) return;
    b2Body* other = a == ball_body ? b : a;
    Robot* r = robotOf(other);
    if (r == nullptr) {
      contact->SetRestitution(static_cast<float>(sim.ball_wall_restitution));
      return;
    }
    if (ball_z > sim.robot_height || r == holder) {
      contact->SetEnabled(false);
      return;
    }
    contact->SetRestitution(static_cast<float>(sim.ball_robot_restitution));
  }
  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override {
    b2Body* a = contact->GetFixtureA()->GetBody();
    b2Body* b = contact->GetFixtureB()->GetBody();
    if (a != ball_body && b != ball_body) return;
    bool pushed = false;
    for (int i = 0; i < impulse->count; ++i) pushed = pushed || impulse->normalImpulses[i] > 0;
    if (!pushed) return;
    ball_contact = true;
    if (Robot* r = robotOf(a == ball_body ? b : a)) {
      ball_toucher = r;
      noteBallContact(*r);
    }
  }

  // -- construction --
  void addStaticBox(double x0, double y0, double x1, double y1) {
    b2BodyDef def;
    def.type = b2_staticBody;
    def.position = toB2(Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1)));
    b2Body* body = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * (x1 - x0) * scale), static_cast<float>(0.5 * (y1 - y0) * scale));
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.friction = 0;
    fixture.restitution = 0;
    fixture.restitutionThreshold = static_cast<float>(kRestitutionThreshold_mps * scale);
    body->CreateFixture(&fixture);
  }

  // The goal walls: side walls (their front ends are the posts) and the back wall, both goals.
  std::vector<std::array<double, 4>> goalBoxes() const {
    const double gx = 0.5 * field.length, gw = 0.5 * field.goal_width, d = field.goal_depth, th = kGoalWallThickness_m;
    std::vector<std::array<double, 4>> boxes;
    for (double side : {1.0, -1.0}) {
      const double xa = side * gx, xb = side * (gx + d + th);
      const double x0 = std::min(xa, xb), x1 = std::max(xa, xb);
      boxes.push_back({x0, gw, x1, gw + th});
      boxes.push_back({x0, -gw - th, x1, -gw});
      const double ba = side * (gx + d), bb = side * (gx + d + th);
      boxes.push_back({std::min(ba, bb), -gw - th, std::max(ba, bb), gw + th});
    }
    return boxes;
  }

  void buildField() {
    const double th = kFieldWallThickness_m;
    addStaticBox(-wall_x - th, wall_y, wall_x + th, wall_y + th);
    addStaticBox(-wall_x - th, -wall_y - th, wall_x + th, -wall_y);
    addStaticBox(wall_x, -wall_y, wall_x + th, wall_y);
    addStaticBox(-wall_x - th, -wall_y, -wall_x, wall_y);
    goal_boxes = goalBoxes();
    for (const auto& b : goal_boxes) addStaticBox(b[0], b[1], b[2], b[3]);
  }

  void buildBall() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.bullet = true;  // continuous collision against the robots too, not only the walls
    def.fixedRotation = true;
    def.allowSleep = false;
    ball_body = world.CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(field.ball_radius * scale);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = 1;
    fixture.friction = 0;
    fixture.restitution = 0;
    fixture.restitutionThreshold = static_cast<float>(kRestitutionThreshold_mps * scale);
    ball_body->CreateFixture(&fixture);
    b2MassData mass;
    ball_body->GetMassData(&mass);
    mass.mass = static_cast<float>(sim.ball_mass);
    ball_body->SetMassData(&mass);
  }

  // A robot's outline in Box2D units (kArcSegments), with Box2D's polygon skin counted in, so that
  // the flat front is at sim.center_to_dribbler and the arc at field.robot_radius on average.
  void addRobotFixtures(b2Body* body) const {
    const double skin = b2_polygonRadius;  // [Box2D units]
    const double r = field.robot_radius * scale - skin;
    const double front = sim.center_to_dribbler * scale - skin;
    // The vertices' radius and the front's half angle depend on each other: a fixed point, reached
    // to rounding in a few rounds (the segment angle hardly changes with the radius).
    double radius = r, alpha = std::acos(front / radius), step = 0;
    for (int i = 0; i < 8; ++i) {
      step = (2 * kPi - 2 * alpha) / kArcSegments;
      radius = 2 * r / (1 + std::cos(0.5 * step));
      alpha = std::acos(front / radius);
    }
    std::array<b2Vec2, kArcSegments + 1> arc;
    for (int k = 0; k <= kArcSegments; ++k) {
      const double angle = alpha + step * k;
      arc[k] = b2Vec2(static_cast<float>(radius * std::cos(angle)), static_cast<float>(radius * std::sin(angle)));
    }
    b2FixtureDef fixture;
    fixture.density = 1;
    fixture.friction = 0;
    fixture.restitution = 0;
    fixture.restitutionThreshold = static_cast<float>(kRestitutionThreshold_mps * scale);
    b2PolygonShape polygon;
    fixture.shape = &polygon;
    constexpr int kHalf = kArcSegments / 2;
    polygon.Set(arc.data(), kHalf + 1);
    body->CreateFixture(&fixture);
    polygon.Set(arc.data() + kHalf, kHalf + 1);
    body->CreateFixture(&fixture);
    const std::array<b2Vec2, 3> middle = {arc[0], arc[kHalf], arc[kArcSegments]};
    polygon.Set(middle.data(), 3);
    body->CreateFixture(&fixture);
  }

  void checkInsideWalls(const Vec2& p_F, double radius, const std::string& what) const {
    if (std::abs(p_F.x()) > wall_x - radius || std::abs(p_F.y()) > wall_y - radius) {
      throw InputError(fmt::format("{}: [{}, {}] m reaches beyond the field walls (|x| <= {} m, |y| <= {} m)", what,
                                   p_F.x(), p_F.y(), wall_x - radius, wall_y - radius));
    }
  }

  // -- the step --
  Vec2 position(const Robot& r) const { return r.p_F; }
  Vec2 ballPosition() const { return ball_p; }
  // Where the ball would sit touching the front, in the robot frame [m].
  double frontContact() const { return sim.center_to_dribbler + field.ball_radius; }

  // The ball in r's frame when it is at the front (within the reach, and `half_width` sideways).
  std::optional<Vec2> ballAtFront(const Robot& r, double half_width) const {
    if (ball_z > field.ball_radius) return std::nullopt;
    const Vec2 b_R = rotated(ballPosition() - position(r), -r.theta);
    if (b_R.x() < sim.center_to_dribbler || b_R.x() > frontContact() + sim.kick_reach) return std::nullopt;
    if (std::abs(b_R.y()) > half_width) return std::nullopt;
    return b_R;
  }

  // Velocity of the point at `p_R` (robot frame) of robot r with velocity v, ω, heading theta.
  static Vec2 pointVelocity(const Vec2& v, double omega, double theta, const Vec2& p_R) {
    return v + crossOmega(omega, rotated(p_R, theta));
  }

  void startSliding() {
    sliding = true;
    switch_speed = ball_model.k_switch * ball_v.norm();
  }
  void release() {
    holder = nullptr;
    startSliding();
  }

  void drive(Robot& r, double h) {
    const RobotCommand& c = r.command;
    const double theta = r.theta;
    Vec2 target = c.frame == RobotCommand::Frame::kLocal ? rotated(c.velocity, theta) : c.velocity;
    target = clampNorm(target, robot_limits.v_max);
    const Vec2 change = target - r.v_F;
    const double limit = change.dot(r.v_F) < 0 ? sim.brake_acceleration : robot_limits.a_max;
    r.v_next = r.v_F + clampNorm(change, limit * h);
    const double w_target = std::clamp(c.angular_velocity, -sim.max_angular_speed, sim.max_angular_speed);
    const double w_step = sim.angular_acceleration * h;
    r.omega_next = r.omega + std::clamp(w_target - r.omega, -w_step, w_step);
    // The step's mean velocity: Box2D moves bodies by h × the velocity it holds, so the mean makes the
    // constant-acceleration displacement exact.
    r.v_mid = 0.5 * (r.v_F + r.v_next);
    r.omega_mid = 0.5 * (r.omega + r.omega_next);
    r.set_v = toB2(r.v_mid);
    r.set_omega = static_cast<float>(r.omega_mid);
    r.body->SetLinearVelocity(r.set_v);
    r.body->SetAngularVelocity(r.set_omega);
  }

  // True when the point p_R of robot r's frame accelerates (turning included) over this step faster
  // than a dribbler holds a ball.
  bool tooFastToHold(const Robot& r, const Vec2& p_R, double h) const {
    const double theta = r.theta;
    const Vec2 v_start = pointVelocity(r.v_F, r.omega, theta, p_R);
    const Vec2 v_end = pointVelocity(r.v_next, r.omega_next, theta + r.omega_mid * h, p_R);
    return (v_end - v_start).norm() > sim.dribbler_release_acceleration * h;
  }

  void kickAndDribble(double h) {
    for (auto& rp : robots) {
      Robot& r = *rp;
      const double theta = r.theta;
      if (r.command.kick) {
        if (ballAtFront(r, 0.5 * sim.dribbler_width)) {
          const KickCommand kick = *r.command.kick;
          r.command.kick.reset();
          const double speed = std::min(kick.speed_mps, sim.max_kick_speed);
          const Vec2 front_v = pointVelocity(r.v_F, r.omega, theta, Vec2(frontContact(), 0));
          const Vec2 dir = rotated(Vec2(1, 0), theta);
          holder = nullptr;
          if (kick.chip) {
            const double elevation = kick.elevation_rad.value_or(sim.chip_angle);
            ball_v = front_v + dir * (speed * std::cos(elevation));
            ball_vz = speed * std::sin(elevation);
            airborne = true;
            hops = 0;
            ++r.chip_kicks;
          } else {
            ball_v = front_v + dir * speed;
            ++r.flat_kicks;
          }
          startSliding();
          last_touch = Touch{r.team, r.id, t};
          continue;
        }
      }
      if (holder == &r) {
        if (!r.command.dribbler || tooFastToHold(r, hold_R, h)) {
          ball_v = pointVelocity(r.v_F, r.omega, theta, hold_R);
          release();
        }
      } else if (holder == nullptr && r.command.dribbler && !airborne) {
        const auto b_R = ballAtFront(r, 0.5 * sim.dribbler_width);
        if (b_R && std::abs(std::atan2(b_R->y(), b_R->x())) <= sim.dribbler_hold_angle) {
          const Vec2 p_R(frontContact(), b_R->y());
          const Vec2 front_v = pointVelocity(r.v_F, r.omega, theta, p_R);
          if ((ball_v - front_v).norm() <= sim.dribbler_hold_speed && !tooFastToHold(r, p_R, h)) {
            holder = &r;
            hold_R = p_R;
          }
        }
      }
    }
  }

  // The ball's mean velocity over the step (what Box2D moves it by) and its velocity at the end.
  void advanceBall(double h, Vec2& v_mean, Vec2& v_end) {
    const Vec2 p = ballPosition();
    if (holder != nullptr) {
      const Robot& r = *holder;
      const double theta_end = r.theta + r.omega_mid * h;
      const Vec2 target = position(r) + r.v_mid * h + rotated(hold_R, theta_end);
      v_mean = (target - p) / h;
      v_end = pointVelocity(r.v_next, r.omega_next, theta_end, hold_R);
      return;
    }
    if (airborne) {
      const double z_end = ball_z + ball_vz * h - 0.5 * kGravity_mps2 * h * h;
      if (z_end > 0) {
        ball_z = z_end;
        ball_vz -= kGravity_mps2 * h;
        v_mean = v_end = ball_v;
        return;
      }
      // A touchdown within the step, after tau: the hop model, then the rest of the step.
      const double tau = (ball_vz + std::sqrt(ball_vz * ball_vz + 2 * kGravity_mps2 * ball_z)) / kGravity_mps2;
      const ChipBounce bounce = chipTouchdown(chip, ball_v, ball_vz - kGravity_mps2 * tau, hops == 0);
      ++hops;
      const double rest = h - tau;
      Vec2 displacement = ball_v * tau;
      ball_v = bounce.v_F;
      if (chipApexHeight(bounce.vz) < sim.min_hop_height) {
        // The flight ends: the ball rolls on (its spin matches the ground after the first hop).
        airborne = false;
        ball_z = ball_vz = 0;
        sliding = false;
        const double speed = ball_v.norm();
        const Vec2 dir = unitOrZero(ball_v);
        const GroundAdvance g = advanceOnGround(ball_model, speed, sliding, 0, rest);
        displacement += dir * g.distance;
        ball_v = dir * g.speed;
      } else {
        displacement += ball_v * rest;
        ball_z = bounce.vz * rest - 0.5 * kGravity_mps2 * rest * rest;
        ball_vz = bounce.vz - kGravity_mps2 * rest;
      }
      v_mean = displacement / h;
      v_end = ball_v;
      return;
    }
    const double speed = ball_v.norm();
    const Vec2 dir = unitOrZero(ball_v);
    const GroundAdvance g = advanceOnGround(ball_model, speed, sliding, switch_speed, h);
    v_mean = dir * (g.distance / h);
    v_end = dir * g.speed;
  }

  // Whether a contact may act within a step of h [s] with the velocities set: two bodies (their
  // outlines' bounding circles), or a body and a wall or goal, closer than what they travel in it
  // plus kContactMargin_m. A ball above the robots' height, or held, meets no robot.
  bool mayTouch(double h, const Vec2& ball_mean) const {
    const double robot_r = field.robot_radius + kOutlineExcess_m, ball_r = field.ball_radius;
    const bool ball_meets_robots = ball_z <= sim.robot_height;
    const double ball_travel = ball_mean.norm() * h;
    const auto nearWalls = [&](const Vec2& p, double reach) {
      if (std::abs(p.x()) + reach > wall_x || std::abs(p.y()) + reach > wall_y) return true;
      for (const auto& b : goal_boxes) {
        const Vec2 nearest(std::clamp(p.x(), b[0], b[2]), std::clamp(p.y(), b[1], b[3]));
        if ((nearest - p).squaredNorm() < reach * reach) return true;
      }
      return false;
    };
    if (nearWalls(ball_p, ball_r + ball_travel + kContactMargin_m)) return true;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const Robot& a = *robots[i];
      const double travel_a = a.v_mid.norm() * h;
      if (nearWalls(a.p_F, robot_r + travel_a + kContactMargin_m)) return true;
      if (ball_meets_robots && holder != &a) {
        const double reach = robot_r + ball_r + travel_a + ball_travel + kContactMargin_m;
        if ((a.p_F - ball_p).squaredNorm() < reach * reach) return true;
      }
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const Robot& b = *robots[j];
        const double reach = 2 * robot_r + travel_a + b.v_mid.norm() * h + kContactMargin_m;
        if ((a.p_F - b.p_F).squaredNorm() < reach * reach) return true;
      }
    }
    return false;
  }

  void substep(double h) {
    for (auto& r : robots) drive(*r, h);
    kickAndDribble(h);
    Vec2 ball_mean, ball_end;
    advanceBall(h, ball_mean, ball_end);
    if (!mayTouch(h, ball_mean)) {
      // Nothing can touch: every body moves as it was set to, and Box2D's copies wait (its broad
      // phase and per-island solver were most of a step's time, for no contact).
      for (auto& rp : robots) {
        Robot& r = *rp;
        r.p_F += r.v_mid * h;
        r.theta = wrapAngle(r.theta + r.omega_mid * h);  // bounded, so that Box2D's float holds it
        r.v_F = r.v_next;
        r.omega = r.omega_next;
      }
      ball_p += ball_mean * h;
      ball_v = ball_end;
      bodies_behind = true;
      t += h;
      if (holder != nullptr) {
        last_touch = Touch{holder->team, holder->id, t};
        noteBallContact(*holder);
      }
      return;
    }
    if (bodies_behind) {
      for (auto& rp : robots) rp->body->SetTransform(toB2(rp->p_F), static_cast<float>(rp->theta));
      ball_body->SetTransform(toB2(ball_p), 0);
      bodies_behind = false;
    }
    ball_set_v = toB2(ball_mean);
    ball_body->SetLinearVelocity(ball_set_v);
    ball_contact = false;
    ball_toucher = nullptr;
    world.Step(static_cast<float>(h), static_cast<int>(sim.velocity_iterations),
               static_cast<int>(sim.position_iterations));
    t += h;
    for (auto& rp : robots) {
      rp->p_F = fromB2(rp->body->GetPosition());
      rp->theta = rp->body->GetAngle();
    }
    ball_p = fromB2(ball_body->GetPosition());
    // The contacts' change of each velocity comes on top of the drive's and the ball model's.
    for (auto& rp : robots) {
      Robot& r = *rp;
      const b2Vec2 v = r.body->GetLinearVelocity();
      r.v_F = r.v_next + fromB2(b2Vec2(v.x - r.set_v.x, v.y - r.set_v.y));
      r.omega = r.omega_next + (double(r.body->GetAngularVelocity()) - double(r.set_omega));
    }
    if (holder != nullptr) {
      ball_v = ball_end;
      last_touch = Touch{holder->team, holder->id, t};
      noteBallContact(*holder);
      return;
    }
    const b2Vec2 v = ball_body->GetLinearVelocity();
    ball_v = ball_end + fromB2(b2Vec2(v.x - ball_set_v.x, v.y - ball_set_v.y));
    if (ball_contact) startSliding();
    if (ball_toucher != nullptr) last_touch = Touch{ball_toucher->team, ball_toucher->id, t};
  }
};

PhysicsWorld::PhysicsWorld(const SimParams& sim, const RobotParams& robot, const BallParams& ball,
                           const FieldGeometry& field)
    : impl_(std::make_unique<Impl>()) {
  if (sim.center_to_dribbler >= field.robot_radius) {
    throw InputError(fmt::format("sim.center_to_dribbler: expected less than field.robot_radius ({}), got {}",
                                 showParamNumber(field.robot_radius), showParamNumber(sim.center_to_dribbler)));
  }
  const double chord = 2 * std::sqrt(field.robot_radius * field.robot_radius -
                                     sim.center_to_dribbler * sim.center_to_dribbler);
  if (sim.dribbler_width > chord) {
    throw InputError(fmt::format("sim.dribbler_width: expected at most the flat front's width ({} m), got {}",
                                 showParamNumber(chord), showParamNumber(sim.dribbler_width)));
  }
  if (sim.brake_acceleration < robot.a_max) {
    throw InputError(fmt::format("sim.brake_acceleration: expected at least robot.a_max ({}), got {}",
                                 showParamNumber(robot.a_max), showParamNumber(sim.brake_acceleration)));
  }
  Impl& w = *impl_;
  w.sim = sim;
  w.sim.substeps = std::floor(sim.substeps);
  w.sim.velocity_iterations = std::floor(sim.velocity_iterations);
  w.sim.position_iterations = std::floor(sim.position_iterations);
  w.robot_limits = robot;
  w.ball_model = ball;
  w.field = field;
  w.chip = sim.chipDamping();
  w.scale = sim.world_scale;
  w.wall_x = 0.5 * field.length + field.boundary_width_goal;
  w.wall_y = 0.5 * field.width + field.boundary_width_touch;
  w.world.SetAllowSleeping(false);
  w.world.SetContactListener(&w);
  w.buildField();
  w.buildBall();
}

PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

void PhysicsWorld::addRobot(TeamColor team, int id, const Vec2& p_F, double theta) {
  Impl& w = *impl_;
  const std::string what = fmt::format("{} robot {}", toString(team), id);
  if (id < 0 || id > kMaxRobotId) throw InputError(fmt::format("{}: expected an id in 0..{}", what, kMaxRobotId));
  if (!finite(p_F) || !std::isfinite(theta)) throw InputError(what + ": position and orientation must be finite");
  if (w.find(team, id) != nullptr) throw InputError(what + ": already on the field");
  const double r = w.field.robot_radius;
  w.checkInsideWalls(p_F, r, what);
  for (const auto& other : w.robots) {
    const double d = (w.position(*other) - p_F).norm();
    if (d < 2 * r) {
      throw InputError(fmt::format("{}: overlaps {} robot {} ({} m apart, less than 2 x {} m)", what,
                                   toString(other->team), other->id, d, r));
    }
  }
  for (const auto& b : w.goalBoxes()) {
    const Vec2 nearest(std::clamp(p_F.x(), b[0], b[2]), std::clamp(p_F.y(), b[1], b[3]));
    if ((nearest - p_F).norm() < r) throw InputError(what + ": overlaps a goal's wall");
  }
  auto robot = std::make_unique<Impl::Robot>();
  robot->team = team;
  robot->id = id;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.allowSleep = false;
  def.bullet = true;  // continuous collision with other robots: at 6 m/s closing they would overlap by 3 cm
  def.position = w.toB2(p_F);
  def.angle = static_cast<float>(theta);
  def.userData.pointer = reinterpret_cast<std::uintptr_t>(robot.get());
  robot->body = w.world.CreateBody(&def);
  robot->p_F = p_F;
  robot->theta = theta;
  w.addRobotFixtures(robot->body);
  // The mass centre at the robot's centre (Box2D's velocities are the mass centre's), the mass the sim's.
  b2MassData mass;
  robot->body->GetMassData(&mass);
  mass.center = b2Vec2(0, 0);
  const float ratio = static_cast<float>(w.sim.robot_mass) / mass.mass;
  mass.mass *= ratio;
  mass.I *= ratio;
  robot->body->SetMassData(&mass);
  w.robots.push_back(std::move(robot));
}

void PhysicsWorld::removeRobot(TeamColor team, int id) {
  Impl& w = *impl_;
  Impl::Robot& r = w.get(team, id, "removeRobot");
  if (w.holder == &r) w.release();
  w.world.DestroyBody(r.body);
  std::erase_if(w.robots, [&](const auto& p) { return p.get() == &r; });
}

void PhysicsWorld::teleportRobot(TeamColor team, int id, const Vec2& p_F, double theta, const Vec2& v_F, double omega) {
  Impl& w = *impl_;
  Impl::Robot& r = w.get(team, id, "teleportRobot");
  const std::string what = fmt::format("{} robot {}", toString(team), id);
  if (!finite(p_F) || !std::isfinite(theta) || !finite(v_F) || !std::isfinite(omega)) {
    throw InputError(what + ": position, orientation and velocities must be finite");
  }
  w.checkInsideWalls(p_F, w.field.robot_radius, what);
  r.body->SetTransform(w.toB2(p_F), static_cast<float>(theta));
  r.p_F = p_F;
  r.theta = theta;
  r.v_F = v_F;
  r.omega = omega;
  r.body->SetLinearVelocity(w.toB2(v_F));
  r.body->SetAngularVelocity(static_cast<float>(omega));
}

void PhysicsWorld::teleportBall(const Vec2& p_F, const Vec2& v_F, double z, double vz) {
  Impl& w = *impl_;
  if (!finite(p_F) || !finite(v_F) || !std::isfinite(z) || !std::isfinite(vz)) {
    throw InputError("ball: position and velocities must be finite");
  }
  if (z < 0) throw InputError(fmt::format("ball: z must be >= 0, got {}", z));
  w.checkInsideWalls(p_F, w.field.ball_radius, "ball");
  w.ball_body->SetTransform(w.toB2(p_F), 0);
  w.ball_p = p_F;
  w.ball_body->SetLinearVelocity(w.toB2(v_F));
  w.holder = nullptr;
  w.ball_v = v_F;
  w.ball_z = z;
  w.ball_vz = vz;
  w.airborne = z > 0 || vz > 0;
  w.hops = 0;
  w.startSliding();
}

void PhysicsWorld::setCommand(TeamColor team, int id, const RobotCommand& command) {
  Impl& w = *impl_;
  Impl::Robot& r = w.get(team, id, "setCommand");
  const std::string what = fmt::format("{} robot {}", toString(team), id);
  if (!finite(command.velocity) || !std::isfinite(command.angular_velocity)) {
    throw InputError(what + ": the command's velocities must be finite");
  }
  if (command.kick && !(std::isfinite(command.kick->speed_mps) && command.kick->speed_mps >= 0)) {
    throw InputError(fmt::format("{}: kick speed must be a finite number >= 0, got {}", what, command.kick->speed_mps));
  }
  if (command.kick && command.kick->elevation_rad &&
      !(*command.kick->elevation_rad > 0 && *command.kick->elevation_rad < 0.5 * kPi)) {
    throw InputError(fmt::format("{}: a chip's elevation must be in (0, pi/2) rad, got {}", what,
                                 *command.kick->elevation_rad));
  }
  r.command = command;
}

void PhysicsWorld::step(double dt_s) {
  SSL_DEMAND(std::isfinite(dt_s) && dt_s >= 0);
  if (dt_s == 0) return;
  Impl& w = *impl_;
  // Equal steps of at most sim.step; a ratio within rounding of a whole number is that number.
  const double ratio = dt_s / w.sim.step;
  const double steps = std::max(1.0, std::ceil(ratio - 1e-9));
  const int substeps = static_cast<int>(w.sim.substeps);
  const double h = dt_s / steps / substeps;
  const long long n = static_cast<long long>(steps) * substeps;
  w.step_ball_contacts.clear();
  w.step_contacts_begun.clear();
  for (long long i = 0; i < n; ++i) w.substep(h);
}

double PhysicsWorld::time() const { return impl_->t; }

SimBall PhysicsWorld::ball() const {
  const Impl& w = *impl_;
  return SimBall{w.ballPosition(), w.ball_v, w.ball_z, w.ball_vz};
}

std::vector<SimRobot> PhysicsWorld::robots() const {
  const Impl& w = *impl_;
  std::vector<SimRobot> out;
  out.reserve(w.robots.size());
  for (const auto& r : w.robots) {
    const bool holds = w.holder == r.get();
    const bool at_dribbler = holds || w.ballAtFront(*r, 0.5 * w.sim.dribbler_width).has_value();
    out.push_back(SimRobot{r->team, r->id, w.position(*r), r->v_F, wrapAngle(r->theta), r->omega, holds, at_dribbler,
                           r->flat_kicks, r->chip_kicks});
  }
  return out;
}

std::optional<Touch> PhysicsWorld::lastTouch() const { return impl_->last_touch; }
std::vector<RobotRef> PhysicsWorld::ballContacts() const { return impl_->step_ball_contacts; }
std::vector<RobotContact> PhysicsWorld::contactsBegun() const { return impl_->step_contacts_begun; }

WorldState PhysicsWorld::truth() const {
  const Impl& w = *impl_;
  WorldState state;
  state.t = w.t;
  state.ball = BallState{w.ballPosition(), w.ball_v};
  for (const SimRobot& r : robots()) {
    RobotState s;
    s.team = r.team;
    s.id = r.id;
    s.pos = r.p_F;
    s.vel = r.v_F;
    s.orientation = r.theta;
    s.angular_velocity = r.omega;
    state.robots.push_back(s);
  }
  return state;
}

}  // namespace ssl
