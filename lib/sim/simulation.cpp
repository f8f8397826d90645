#include "ssltool/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"

namespace ssl {
namespace {

/// Events within this of each other are at the same time [s] (the loop's sums of steps).
constexpr double kTimeTolerance_s = 1e-9;
/// Division A's field is 12 m long, B's 9 m: a field longer than this is A's [m].
constexpr double kDivisionALength_m = 10.5;
/// Kick-off formation: the goalkeeper this far inside its goal line, the two rows of field players
/// this far from the half-way line [m], the rows across this share of the field's width.
constexpr double kKeeperInset_m = 0.3;
constexpr double kFrontRow_m = 1.0;
constexpr double kBackRow_m = 2.5;
constexpr double kRowWidthShare = 0.8;

struct Pending {
  SimMessage message;
  std::size_t sequence = 0;
};

bool before(const Pending& a, const Pending& b) {
  const int oa = a.message.type == SimMessage::Type::kReferee ? 0 : 1;
  const int ob = b.message.type == SimMessage::Type::kReferee ? 0 : 1;
  return std::tie(a.message.t_receive, oa, a.sequence) < std::tie(b.message.t_receive, ob, b.sequence);
}

}  // namespace

int robotsPerTeam(const FieldGeometry& field) { return field.length > kDivisionALength_m ? 11 : 6; }

SimPlacement kickoffPlacement(const FieldGeometry& field, int per_team) {
  SSL_DEMAND(per_team >= 1 && per_team <= 11);
  SimPlacement p;
  for (TeamColor team : {TeamColor::kYellow, TeamColor::kBlue}) {
    const double side = team == TeamColor::kYellow ? 1.0 : -1.0;  // the half it defends
    const double facing = team == TeamColor::kYellow ? kPi : 0.0;
    p.robots.push_back({team, 0, Vec2(side * (0.5 * field.length - kKeeperInset_m), 0), facing});
    const int others = per_team - 1;
    const int front = others / 2, back = others - front;
    int id = 1;
    for (auto [count, x] : {std::pair{front, kFrontRow_m}, std::pair{back, kBackRow_m}}) {
      for (int i = 0; i < count; ++i) {
        const double y = count == 1 ? 0.0
                                    : kRowWidthShare * field.width * (static_cast<double>(i) / (count - 1) - 0.5);
        p.robots.push_back({team, id++, Vec2(side * x, y), facing});
      }
    }
  }
  return p;
}

CameraModelConfig simCameraConfig(const FieldGeometry& field, std::uint64_t seed) {
  CameraModelConfig config;
  config.cameras = cameraGrid(field, 2, 2, kSimCameraOverlap, kSimFrameRate);
  config.seed = seed;
  return config;
}

struct Simulation::Impl {
  Impl(const SimulationConfig& c, const SimPlacement& placement)
      : config(c), world(c.sim, c.robot, c.ball, c.field), cameras((place(placement), c.cameras)) {
    SSL_DEMAND(config.referee_step > 0 && config.referee_step <= kMaxRefereeStep);
    if (config.referee) {
      RefereeSetup setup = config.referee_setup;
      setup.start_epoch_us = static_cast<std::uint64_t>(kSimEpoch_ns / 1000);
      referee.emplace(*config.referee, config.field, setup);
    }
    geometry.field = config.field;
    geometry.ball_model = config.ball;
    geometry.chip_model = config.sim.chipDamping();
    for (const CameraView& cam : config.cameras.cameras) {
      geometry.calibrated_camera_ids.push_back(static_cast<std::uint32_t>(cam.id));
    }
    summary.referee = referee.has_value();
  }

  /// Puts the placement into the world (before the cameras are made: the member initialiser's order).
  void place(const SimPlacement& placement) {
    for (std::size_t i = 0; i < placement.robots.size(); ++i) {
      const SimPlacement::Robot& r = placement.robots[i];
      try {
        world.addRobot(r.team, r.id, r.p_F, r.theta);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}robots[{}]: {}", placement.source, i, e.what()));
      }
    }
    try {
      world.teleportBall(placement.ball_p_F, placement.ball_v_F);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}ball: {}", placement.source, e.what()));
    }
  }

  SimulationConfig config;
  PhysicsWorld world;
  CameraModel cameras;
  std::optional<BuiltInReferee> referee;
  VisionGeometry geometry;
  SimulationSummary summary;

  std::vector<Pending> pending;
  std::size_t sequence = 0;
  // The contacts of the physics' steps since the referee's last update (each step() reports its own).
  std::vector<RobotRef> ball_contacts;
  std::vector<RobotContact> contacts;
  long referee_updates = 0;   // the next update is at referee_updates × referee_step
  long referee_messages = 0;  // the next periodic message at referee_messages × kSimRefereePeriod
  std::optional<std::uint32_t> last_counter;
  double next_geometry_t = 0;

  double refereeTime() const { return static_cast<double>(referee_updates) * config.referee_step; }

  /// The next capture or referee update.
  double nextStepEvent() const {
    double t = cameras.nextCaptureTime();
    if (referee) t = std::min(t, refereeTime());
    return t;
  }

  void push(SimMessage m) { pending.push_back({std::move(m), sequence++}); }

  void flush(double t_before, bool all, SimulationSink& sink) {
    std::sort(pending.begin(), pending.end(), before);
    std::size_t n = 0;
    while (n < pending.size() && (all || pending[n].message.t_receive < t_before)) {
      const SimMessage& m = pending[n].message;
      if (m.type == SimMessage::Type::kReferee) {
        ++summary.referee_messages;
      } else {
        ++summary.vision_messages;
        if (m.has_geometry) ++summary.geometry_packets;
      }
      sink.message(m);
      ++n;
    }
    pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(n));
  }

  void stepTo(double t_s) {
    world.step(std::max(0.0, t_s - world.time()));
    if (!referee) return;
    for (const RobotRef& r : world.ballContacts()) {
      if (std::find(ball_contacts.begin(), ball_contacts.end(), r) == ball_contacts.end()) ball_contacts.push_back(r);
    }
    for (const RobotContact& c : world.contactsBegun()) contacts.push_back(c);
  }

  /// The events before t_limit (within kTimeTolerance_s of it: only when `inclusive`), each at its
  /// time: the referee first, then the capture.
  void runEvents(double t_limit, bool inclusive, SimulationSink& sink, const std::function<void(double)>& progress) {
    for (;;) {
      double t = nextStepEvent();
      if (inclusive ? t > t_limit + kTimeTolerance_s : t >= t_limit - kTimeTolerance_s) break;
      t = std::max(t, world.time());
      stepTo(t);
      flush(t, false, sink);
      if (referee && refereeTime() <= t + kTimeTolerance_s) updateReferee(t);
      if (cameras.nextCaptureTime() <= t + kTimeTolerance_s) capture(sink, progress);
    }
    stepTo(std::max(t_limit, world.time()));
    flush(t_limit, false, sink);
  }

  void updateReferee(double t) {
    ++referee_updates;
    RefereeObservation o;
    o.t = t;
    const SimBall ball = world.ball();
    o.ball_p_F = ball.p_F;
    o.ball_v_F = ball.v_F;
    o.ball_z = ball.z;
    o.ball_vz = ball.vz;
    for (const SimRobot& r : world.robots()) o.robots.push_back({r.team, r.id, r.p_F, r.v_F});
    if (const std::optional<Touch> touch = world.lastTouch()) o.last_touch = RobotRef{touch->team, touch->id};
    // A robot taken off the field since a contact (a server's teleport) is no longer the referee's.
    auto on_field = [&](const RobotRef& r) {
      return std::any_of(o.robots.begin(), o.robots.end(),
                         [&](const RefereeObservation::Robot& x) { return x.team == r.team && x.id == r.id; });
    };
    std::erase_if(ball_contacts, [&](const RobotRef& r) { return !on_field(r); });
    std::erase_if(contacts, [&](const RobotContact& c) { return !on_field(c.a) || !on_field(c.b); });
    o.ball_contacts = std::move(ball_contacts);
    o.contacts = std::move(contacts);
    ball_contacts.clear();
    contacts.clear();
    const RefereeAction action = referee->update(o);
    if (action.place_ball) world.teleportBall(*action.place_ball, Vec2::Zero());
    const bool periodic = static_cast<double>(referee_messages) * kSimRefereePeriod <= t + kTimeTolerance_s;
    if (periodic) {
      while (static_cast<double>(referee_messages) * kSimRefereePeriod <= t + kTimeTolerance_s) ++referee_messages;
    }
    if (periodic || last_counter != referee->commandCounter()) {
      last_counter = referee->commandCounter();
      push({SimMessage::Type::kReferee, t, false, encodeReferee(referee->message())});
    }
  }

  void capture(SimulationSink& sink, const std::function<void(double)>& progress) {
    SimTruth truth;
    truth.state = world.truth();
    truth.state.t = cameras.nextCaptureTime();
    truth.ball = world.ball();
    if (referee) {
      truth.state.referee = referee->message().info;
      for (RobotState& r : truth.state.robots) {
        r.goalie = r.id == (r.team == TeamColor::kYellow ? truth.state.referee->yellow_goalkeeper
                                                         : truth.state.referee->blue_goalkeeper);
      }
    }
    std::optional<ReceivedFrame> frame = cameras.captureNext(truth.state);
    ++summary.captures;
    if (frame) {
      for (BallDetection& b : frame->frame.balls) {
        if ((b.pos - truth.ball.p_F).norm() <= kAirborneMatchDistance) b.z = truth.ball.z;
      }
      bool with_geometry = false;
      if (frame->frame.camera_id == 0 && frame->frame.t_capture >= next_geometry_t) {
        with_geometry = true;
        while (next_geometry_t <= frame->frame.t_capture) next_geometry_t += kSimGeometryPeriod;
      }
      push({SimMessage::Type::kVision, frame->t_receive, with_geometry,
            encodeVisionPacket(frame->frame, with_geometry ? &geometry : nullptr)});
      if (progress && frame->frame.camera_id == 0) progress(frame->frame.t_capture);
    }
    sink.truth(truth);
  }
};

Simulation::Simulation(const SimulationConfig& config, const SimPlacement& placement)
    : impl_(std::make_unique<Impl>(config, placement)) {}
Simulation::~Simulation() = default;

void Simulation::advanceTo(double t_s, SimulationSink& sink, const std::function<void(double)>& progress) {
  SSL_DEMAND(std::isfinite(t_s));
  impl_->runEvents(t_s, false, sink, progress);
}

void Simulation::finish(double t_s, SimulationSink& sink, const std::function<void(double)>& progress) {
  SSL_DEMAND(std::isfinite(t_s));
  impl_->runEvents(t_s, true, sink, progress);
  impl_->flush(0, true, sink);
}

double Simulation::nextEventTime() const {
  double t = impl_->nextStepEvent();
  for (const Pending& p : impl_->pending) t = std::min(t, p.message.t_receive);
  return t;
}

double Simulation::time() const { return impl_->world.time(); }

void Simulation::setCommand(const RobotRef& robot, const RobotCommand& command) {
  impl_->world.setCommand(robot.team, robot.id, command);
  ++impl_->summary.commands;
}

PhysicsWorld& Simulation::world() { return impl_->world; }
const PhysicsWorld& Simulation::world() const { return impl_->world; }
const BuiltInReferee* Simulation::referee() const { return impl_->referee ? &*impl_->referee : nullptr; }

SimulationSummary Simulation::summary() const {
  SimulationSummary s = impl_->summary;
  s.duration = time();
  if (const BuiltInReferee* r = referee()) {
    s.yellow_score = r->score(TeamColor::kYellow);
    s.blue_score = r->score(TeamColor::kBlue);
    s.yellow_fouls = r->fouls().total(TeamColor::kYellow);
    s.blue_fouls = r->fouls().total(TeamColor::kBlue);
    s.stage = std::string(toString(r->stage()));
    s.command = std::string(toString(r->command()));
  }
  return s;
}

SimulationSummary runSimulation(const SimulationConfig& config, const SimPlacement& placement,
                                std::span<const TimedCommand> commands, SimulationSink& sink,
                                const std::function<void(double)>& progress) {
  if (!(std::isfinite(config.duration) && config.duration > 0 && config.duration <= 3600)) {
    throw InputError(fmt::format("--duration: expected seconds in (0, 3600], got {}", config.duration));
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const TimedCommand& c = commands[i];
    if (!std::isfinite(c.t) || c.t < 0) throw InputError(fmt::format("{}t: expected a time ≥ 0 s, got {}", c.source, c.t));
    if (i > 0 && c.t < commands[i - 1].t) {
      throw InputError(fmt::format("{}t: {} s is before the previous command's {} s (times must not decrease)",
                                   c.source, c.t, commands[i - 1].t));
    }
    const bool known = std::any_of(placement.robots.begin(), placement.robots.end(), [&](const SimPlacement::Robot& r) {
      return r.team == c.robot.team && r.id == c.robot.id;
    });
    if (!known) {
      throw InputError(fmt::format("{}there is no {} robot {} on the field", c.source, toString(c.robot.team), c.robot.id));
    }
  }

  Simulation simulation(config, placement);
  const double end = config.duration;
  for (std::size_t next = 0; next < commands.size() && commands[next].t <= end + kTimeTolerance_s;) {
    const double t = commands[next].t;
    simulation.advanceTo(t, sink, progress);
    // The commands within the tolerance of this one's time come with it, as at one time.
    while (next < commands.size() && commands[next].t <= t + kTimeTolerance_s) {
      const TimedCommand& c = commands[next++];
      try {
        simulation.setCommand(c.robot, c.command);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}{}", c.source, e.what()));
      }
    }
  }
  simulation.finish(end, sink, progress);
  SimulationSummary summary = simulation.summary();
  summary.duration = config.duration;
  return summary;
}

}  // namespace ssl
