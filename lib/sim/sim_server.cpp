#include "ssltool/sim/sim_server.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/protocol/simulator_packets.hpp"
#include "ssltool/sim/wheel_kinematics.hpp"

namespace ssl {
namespace {

using Clock = std::chrono::steady_clock;

/// The longest wait between two looks at the stop flag [wall s] (a signal that lands between two
/// system calls is noticed by then), and the longest the loop computes before it reads the sockets
/// again.
constexpr double kStopCheck_s = 0.1;
/// The simulation advances in chunks of at most this [simulated s], so that it can stop between them.
constexpr double kAdvanceChunk_s = 0.01;
/// Behind the clock by more than this [wall s] (the simulation slower than the speed asked), the
/// server drops the lag rather than never catching up.
constexpr double kMaxLag_s = 0.25;
/// The loop wakes this long after an event's time [simulated s], so that the event is due (the
/// simulation's events within 1e-9 s wait for the next call).
constexpr double kWakeMargin_s = 1e-6;
/// Datagrams taken from one socket per look, so that a flood on one port stops nothing else.
constexpr int kMaxDatagramsPerLook = 64;
/// A speed below this is a pause (simulation_speed 0 is one; 1e-300 would overflow the clock).
constexpr double kMinSpeed = 1e-3;
/// The longest a served run may last [simulated s]: a day.
constexpr double kMaxServeDuration_s = 24 * 3600.0;
/// A chip's elevation is kept this far inside (0, π/2) [rad] (grSim's kickspeedx 0 is straight up).
constexpr double kElevationMargin_rad = 1e-3;
/// grSim: a kick with kickspeedz below this is flat (its status' FLAT_KICK), at or above it a chip.
constexpr double kGrSimChipThreshold_mps = 1.0;
/// teleport_safely: robots are moved to this far beyond touching the ball's new spot [m].
constexpr double kSafeClearance_m = 0.01;

/// Simulated time as a function of the wall clock, at a speed that may change.
class SimClock {
 public:
  explicit SimClock(double speed) : speed_(speed), wall_origin_(Clock::now()) {}
  double now() const {
    return sim_origin_ + speed_ * std::chrono::duration<double>(Clock::now() - wall_origin_).count();
  }
  /// Wall seconds until simulated time reaches t (≤ 0: it has; +∞ while paused).
  double wallSecondsUntil(double t) const {
    return speed_ > 0 ? (t - now()) / speed_ : std::numeric_limits<double>::infinity();
  }
  /// From now on at `speed` (below kMinSpeed: paused).
  void setSpeed(double speed) {
    rebase(now());
    speed_ = speed < kMinSpeed ? 0.0 : speed;
  }
  /// Simulated time now is t (dropping a lag).
  void rebase(double t) {
    sim_origin_ = t;
    wall_origin_ = Clock::now();
  }
  double speed() const { return speed_; }

 private:
  double speed_;
  Clock::time_point wall_origin_;
  double sim_origin_ = 0;
};

class SendingSink final : public SimulationSink {
 public:
  SendingSink(UdpSender& vision, UdpSender* referee, SimulationSink* also, const SimClock& clock,
              SimServerStats& stats, std::function<void(const std::string&)> on_error)
      : vision_(vision), referee_(referee), also_(also), clock_(clock), stats_(stats), on_error_(std::move(on_error)) {}
  void message(const SimMessage& m) override {
    if (clock_.speed() > 0) stats_.max_late_s = std::max(stats_.max_late_s, -clock_.wallSecondsUntil(m.t_receive));
    UdpSender* to = m.type == SimMessage::Type::kVision ? &vision_ : referee_;
    if (to != nullptr) {
      try {
        to->send(m.payload);
      } catch (const std::system_error& e) {  // a network that drops us for a moment ends nothing
        ++stats_.send_errors;
        if (on_error_) on_error_(e.what());
      }
    }
    if (also_ != nullptr) also_->message(m);
  }
  void truth(const SimTruth& t) override {
    if (also_ != nullptr) also_->truth(t);
  }

 private:
  UdpSender& vision_;
  UdpSender* referee_;
  SimulationSink* also_;
  const SimClock& clock_;
  SimServerStats& stats_;
  std::function<void(const std::string&)> on_error_;
};

std::string teamName(TeamColor team) { return std::string(toString(team)); }

class Server {
 public:
  Server(const SimServerConfig& config, const SimPlacement& placement, const SimServerHooks& hooks)
      : config_(config), hooks_(hooks), simulation_(config.simulation, placement) {}

  /// Index of each receiver in receivers_.
  enum Port : std::size_t { kGrSim, kControl, kBlue, kYellow };

  SimServerStats run(const std::atomic<bool>& stop) {
    receivers_.emplace_back(config_.ports.grsim);
    receivers_.emplace_back(config_.ports.control);
    receivers_.emplace_back(config_.ports.blue);
    receivers_.emplace_back(config_.ports.yellow);
    UdpSender vision(config_.ports.vision);
    std::optional<UdpSender> referee;
    if (config_.simulation.referee) referee.emplace(config_.ports.referee);
    if (hooks_.on_ready) hooks_.on_ready();

    SimClock clock(config_.speed);
    clock_ = &clock;
    SendingSink sink(vision, referee ? &*referee : nullptr, hooks_.also, clock, stats_,
                     [this](const std::string& e) { note(fmt::format("send: {}", e)); });
    const double end = config_.duration.value_or(kMaxServeDuration_s);
    // Advances the simulation to the clock's time (at most `end`), in chunks, for kStopCheck_s of
    // wall time at most; false when it could not catch up within that.
    auto catchUp = [&] {
      const double target = std::min(clock.now(), end);
      const Clock::time_point budget =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kStopCheck_s));
      while (simulation_.time() < target && Clock::now() < budget && !stop.load()) {
        simulation_.advanceTo(std::min(target, simulation_.time() + kAdvanceChunk_s), sink);
      }
      return simulation_.time() >= target;
    };
    std::vector<bool> ready;
    Datagram datagram;
    Clock::time_point next_progress = Clock::now();
    while (!stop.load() && simulation_.time() < end) {
      bool caught_up = catchUp();
      if (!caught_up && -clock.wallSecondsUntil(simulation_.time()) > kMaxLag_s) {
        stats_.dropped_s += clock.now() - simulation_.time();
        clock.rebase(simulation_.time());
        caught_up = true;
      }
      expireCommands();
      if (hooks_.progress && Clock::now() >= next_progress) {
        hooks_.progress(simulation_.time());
        next_progress = Clock::now() + std::chrono::milliseconds(500);
      }
      // Wait for the next event (or a packet), looking at the stop flag now and then; behind, only look.
      double wait_s = 0;
      if (caught_up) {
        const double next = std::min(simulation_.nextEventTime() + kWakeMargin_s, end);
        wait_s = std::clamp(clock.wallSecondsUntil(next), 0.0, kStopCheck_s);
      }
      waitReadable(receivers_, std::chrono::nanoseconds(static_cast<std::int64_t>(std::ceil(wait_s * 1e9))), ready);
      if (std::none_of(ready.begin(), ready.end(), [](bool r) { return r; })) continue;
      // What arrives acts when it is read: the simulation first catches up to now.
      catchUp();
      for (std::size_t i = 0; i < receivers_.size(); ++i) {
        for (int n = 0; ready[i] && n < kMaxDatagramsPerLook && receivers_[i].receive(datagram, std::chrono::milliseconds(0)); ++n) {
          handle(static_cast<Port>(i), datagram);
        }
      }
    }
    simulation_.finish(simulation_.time(), sink);
    stats_.simulation = simulation_.summary();
    return stats_;
  }

 private:
  void note(const std::string& text) {
    ++stats_.notes;
    if (stats_.notes <= kMaxServerNotes && hooks_.on_note) hooks_.on_note(text);
  }

  void reply(UdpReceiver& from, const UdpEndpoint& to, const std::string& bytes) {
    try {
      from.sendTo(to, bytes);
      ++stats_.replies;
    } catch (const std::system_error& e) {
      note(fmt::format("reply to {}: {}", toString(to), e.what()));
    }
  }

  void handle(Port port, const Datagram& d) {
    switch (port) {
      case kGrSim: return handleGrSim(d);
      case kControl: return handleControl(d);
      case kBlue: return handleRobotControl(TeamColor::kBlue, d);
      case kYellow: return handleRobotControl(TeamColor::kYellow, d);
    }
  }

  bool onField(const RobotRef& robot) const {
    const std::vector<SimRobot> robots = simulation_.world().robots();
    return std::any_of(robots.begin(), robots.end(),
                       [&](const SimRobot& r) { return r.team == robot.team && r.id == robot.id; });
  }

  /// What a robot was told last over the network, and when [simulated s].
  struct Told {
    RobotRef robot;
    RobotCommand command;
    double t = 0;
    bool idle = true;  ///< no command holds (none yet, expired, or one that asks for nothing)
    std::uint64_t reported_flat_kicks = 0, reported_chip_kicks = 0;  ///< in the last grSim status
  };

  /// The entry of `robot` (one for each robot on the field at most: ids are bounded, the decoders
  /// refuse the others).
  Told& told(const RobotRef& robot) {
    for (Told& t : told_) {
      if (t.robot == robot) return t;
    }
    return told_.emplace_back(Told{robot, RobotCommand{}, 0, true, 0, 0});
  }

  /// A robot put on the field or taken off starts afresh.
  void forget(const RobotRef& robot) { std::erase_if(told_, [&](const Told& t) { return t.robot == robot; }); }

  static bool asksNothing(const RobotCommand& c) {
    return c.velocity.isZero() && c.angular_velocity == 0 && !c.kick && !c.dribbler;
  }

  /// Robots whose command is older than sim.command_timeout stop.
  void expireCommands() {
    const double timeout = config_.simulation.sim.command_timeout;
    for (Told& t : told_) {
      if (t.idle || simulation_.time() - t.t <= timeout) continue;
      t.idle = true;
      t.command = RobotCommand{};
      if (onField(t.robot)) {
        simulation_.world().setCommand(t.robot.team, t.robot.id, RobotCommand{});
        ++stats_.expired_commands;
      }
    }
  }

  /// Gives `command` to `robot`; false (and a refusal counted) when the world refuses it.
  bool command(const RobotRef& robot, const RobotCommand& c, std::string& why) {
    if (!onField(robot)) {
      why = fmt::format("there is no {} robot {} on the field", teamName(robot.team), robot.id);
      ++stats_.refused_items;
      return false;
    }
    try {
      simulation_.setCommand(robot, c);
    } catch (const InputError& e) {
      why = e.what();
      ++stats_.refused_items;
      return false;
    }
    Told& t = told(robot);
    t.command = c;
    t.t = simulation_.time();
    t.idle = asksNothing(c);
    return true;
  }

  static std::optional<KickCommand> kickOf(double horizontal_mps, double vertical_mps) {
    if (horizontal_mps <= 0 && vertical_mps <= 0) return std::nullopt;
    KickCommand k;
    if (vertical_mps > 0 && horizontal_mps >= 0) {
      k.chip = true;
      k.speed_mps = std::hypot(horizontal_mps, vertical_mps);
      k.elevation_rad = std::clamp(std::atan2(vertical_mps, horizontal_mps), kElevationMargin_rad,
                                   0.5 * kPi - kElevationMargin_rad);
    } else {
      k.speed_mps = horizontal_mps;
    }
    return k;
  }

  // -- grSim --

  void handleGrSim(const Datagram& d) {
    const std::optional<GrSimPacket> packet = decodeGrSimPacket(d.payload);
    if (!packet) {
      ++stats_.malformed_packets;
      note(fmt::format("grSim from {}: not a grSim_Packet ({} bytes)", toString(d.sender()), d.payload.size()));
      return;
    }
    ++stats_.grsim_packets;
    stats_.refused_items += packet->refused.size();
    for (const std::string& r : packet->refused) note(fmt::format("grSim from {}: {}", toString(d.sender()), r));
    if (packet->replacement) replace(*packet->replacement, d);
    if (packet->commands) {
      const TeamColor team = packet->commands->team;
      for (const GrSimRobotCommand& g : packet->commands->robots) {
        RobotCommand c;
        c.frame = RobotCommand::Frame::kLocal;
        if (g.wheel_speeds) {
          const LocalVelocity v = localVelocityOf(config_.simulation.sim, wheelSpeedsOfGrSim(config_.simulation.sim, *g.wheel_speeds));
          c.velocity = v.v_R;
          c.angular_velocity = v.omega;
        } else {
          c.velocity = g.v_R;
          c.angular_velocity = g.omega;
        }
        // grSim: a chip from kickspeedz ≥ 1 m/s on, a flat kick below (its FLAT_KICK and CHIP_KICK).
        c.kick = g.kick_chip >= kGrSimChipThreshold_mps ? kickOf(g.kick_flat, g.kick_chip) : kickOf(g.kick_flat, 0);
        c.dribbler = g.dribbler;
        std::string why;
        if (!command({team, g.id}, c, why)) note(fmt::format("grSim from {}: {}", toString(d.sender()), why));
      }
      sendGrSimStatus(team, d);
    }
  }

  void replace(const GrSimReplacement& r, const Datagram& d) {
    PhysicsWorld& world = simulation_.world();
    try {
      if (r.ball) {
        const SimBall ball = world.ball();
        const Vec2 p(r.ball->x.value_or(ball.p_F.x()), r.ball->y.value_or(ball.p_F.y()));
        const Vec2 v(r.ball->vx.value_or(ball.v_F.x()), r.ball->vy.value_or(ball.v_F.y()));
        world.teleportBall(p, v);
      }
    } catch (const InputError& e) {
      ++stats_.refused_items;
      note(fmt::format("grSim from {}: ball replacement: {}", toString(d.sender()), e.what()));
    }
    for (const GrSimRobotReplacement& rr : r.robots) {
      SimTeleportRobot t;
      t.team = rr.team;
      t.id = rr.id;
      t.x = rr.p_F.x();
      t.y = rr.p_F.y();
      t.orientation = rr.theta_F;
      t.present = rr.turn_on;  // absent: the robot stays on or off the field as it is
      std::string why;
      if (!teleportRobot(t, why)) note(fmt::format("grSim from {}: robot replacement: {}", toString(d.sender()), why));
    }
  }

  void sendGrSimStatus(TeamColor team, const Datagram& d) {
    std::vector<GrSimRobotStatus> status;
    for (const SimRobot& r : simulation_.world().robots()) {
      if (r.team != team) continue;
      Told& t = told({team, r.id});
      status.push_back({r.id, r.ball_at_dribbler, r.flat_kicks > t.reported_flat_kicks, r.chip_kicks > t.reported_chip_kicks});
      t.reported_flat_kicks = r.flat_kicks;
      t.reported_chip_kicks = r.chip_kicks;
    }
    const std::uint16_t port =
        team == TeamColor::kBlue ? config_.ports.grsim_blue_status_port : config_.ports.grsim_yellow_status_port;
    reply(receivers_[kGrSim], UdpEndpoint{d.sender_address, port, ""}, encodeRobotsStatus(status));
  }

  // -- the simulation protocol --

  void handleRobotControl(TeamColor team, const Datagram& d) {
    UdpReceiver& from = receivers_[team == TeamColor::kBlue ? kBlue : kYellow];
    const std::optional<SimRobotControl> control = decodeRobotControl(d.payload);
    if (!control) {
      ++stats_.malformed_packets;
      const std::string what = fmt::format("not a RobotControl ({} bytes)", d.payload.size());
      note(fmt::format("{} robot control from {}: {}", teamName(team), toString(d.sender()), what));
      reply(from, d.sender(), encodeRobotControlResponse({}, {{std::string(kSimErrorMalformedPacket), what, {}}}));
      return;
    }
    ++stats_.robot_control_packets;
    std::vector<SimulatorErrorInfo> errors = control->refused;
    stats_.refused_items += control->refused.size();
    for (const SimRobotCommand& rc : control->commands) {
      const RobotRef robot{team, rc.id};
      RobotCommand c = told(robot).command;
      if (rc.move) {
        if (const auto* local = std::get_if<SimLocalVelocity>(&*rc.move)) {
          c.frame = RobotCommand::Frame::kLocal;
          c.velocity = Vec2(local->forward, local->left);
          c.angular_velocity = local->angular;
        } else if (const auto* global = std::get_if<SimGlobalVelocity>(&*rc.move)) {
          c.frame = RobotCommand::Frame::kGlobal;
          c.velocity = global->v_F;
          c.angular_velocity = global->angular;
        } else {
          const auto& w = std::get<SimWheelVelocity>(*rc.move);
          const LocalVelocity v =
              localVelocityOf(config_.simulation.sim, {w.front_right, w.back_right, w.back_left, w.front_left});
          c.frame = RobotCommand::Frame::kLocal;
          c.velocity = v.v_R;
          c.angular_velocity = v.omega;
        }
      }
      const double speed = rc.kick_speed.value_or(0);
      c.kick = kickOf(speed * std::cos(rc.kick_angle), speed * std::sin(rc.kick_angle));
      c.dribbler = rc.dribbler_speed.value_or(0) > 0;
      std::string why;
      if (!command(robot, c, why)) {
        errors.push_back({std::string(kSimErrorInvalidRobotCommand), fmt::format("robot {}: {}", rc.id, why), {}});
      }
    }
    std::vector<SimRobotFeedback> feedback;
    for (const SimRobot& r : simulation_.world().robots()) {
      if (r.team == team) feedback.push_back({team, r.id, r.ball_at_dribbler});
    }
    for (const SimulatorErrorInfo& e : errors) note(fmt::format("{} robot control from {}: {}", teamName(team), toString(d.sender()), e.message));
    reply(from, d.sender(), encodeRobotControlResponse(feedback, errors));
  }

  void handleControl(const Datagram& d) {
    UdpReceiver& from = receivers_[kControl];
    const std::optional<SimulatorCommandPacket> packet = decodeSimulatorCommand(d.payload);
    if (!packet) {
      ++stats_.malformed_packets;
      const std::string what = fmt::format("not a SimulatorCommand ({} bytes)", d.payload.size());
      note(fmt::format("simulator control from {}: {}", toString(d.sender()), what));
      reply(from, d.sender(), encodeSimulatorResponse({{std::string(kSimErrorMalformedPacket), what, {}}}));
      return;
    }
    ++stats_.control_packets;
    std::vector<SimulatorErrorInfo> errors = packet->refused;
    stats_.refused_items += packet->refused.size();
    if (packet->has_config) {
      errors.push_back({std::string(kSimErrorUnsupportedConfig), "a SimulatorConfig is not taken: the simulator's "
                                                                 "parameters come from --params",
                        {}});
    }
    for (const SimTeleportRobot& t : packet->teleport_robots) {
      std::string why;
      if (!teleportRobot(t, why)) errors.push_back({std::string(kSimErrorInvalidTeleport), why, {}});
    }
    if (packet->teleport_ball) {
      std::string why;
      if (!teleportBall(*packet->teleport_ball, why)) errors.push_back({std::string(kSimErrorInvalidTeleport), why, {}});
    }
    if (packet->simulation_speed) clock_->setSpeed(*packet->simulation_speed);
    for (const SimulatorErrorInfo& e : errors) note(fmt::format("simulator control from {}: {}", toString(d.sender()), e.message));
    reply(from, d.sender(), encodeSimulatorResponse(errors));
  }

  bool teleportBall(const SimTeleportBall& t, std::string& why) {
    PhysicsWorld& world = simulation_.world();
    const SimBall ball = world.ball();
    const Vec2 p(t.x.value_or(ball.p_F.x()), t.y.value_or(ball.p_F.y()));
    const Vec2 v(t.vx.value_or(ball.v_F.x()), t.vy.value_or(ball.v_F.y()));
    try {
      if (t.teleport_safely) clearSpot(p);
      world.teleportBall(p, v, std::max(0.0, t.z.value_or(ball.z)), t.vz.value_or(ball.vz));
    } catch (const InputError& e) {
      why = fmt::format("ball: {}", e.what());
      ++stats_.refused_items;
      return false;
    }
    return true;
  }

  /// Moves every robot that would touch a ball at p out along the line from p to its centre (one
  /// the walls leave no room for stays where it is: the contacts push the ball off it).
  void clearSpot(const Vec2& p) {
    const FieldGeometry& field = config_.simulation.field;
    const double clear = field.robot_radius + field.ball_radius + kSafeClearance_m;
    for (const SimRobot& r : simulation_.world().robots()) {
      const Vec2 away = r.p_F - p;
      if (away.norm() >= clear) continue;
      const Vec2 dir = away.norm() > 0 ? Vec2(away.normalized()) : Vec2(1, 0);
      try {
        simulation_.world().teleportRobot(r.team, r.id, p + clear * dir, r.theta);
      } catch (const InputError& e) {
        note(fmt::format("teleport_safely: {} robot {} stays: {}", teamName(r.team), r.id, e.what()));
      }
    }
  }

  bool teleportRobot(const SimTeleportRobot& t, std::string& why) {
    PhysicsWorld& world = simulation_.world();
    const RobotRef robot{t.team, t.id};
    const std::string name = fmt::format("{} robot {}", teamName(t.team), t.id);
    std::optional<SimRobot> current;
    for (const SimRobot& r : world.robots()) {
      if (r.team == t.team && r.id == t.id) current = r;
    }
    try {
      if (t.present && !*t.present) {
        if (current) world.removeRobot(t.team, t.id);
        forget(robot);
        return true;
      }
      if (!current) {
        if (!t.present) {
          why = fmt::format("{} is not on the field (present: true adds it)", name);
          ++stats_.refused_items;
          return false;
        }
        if (!t.x || !t.y) {
          why = fmt::format("{}: a robot added needs x and y", name);
          ++stats_.refused_items;
          return false;
        }
        world.addRobot(t.team, t.id, Vec2(*t.x, *t.y), t.orientation.value_or(0));
        forget(robot);
        return true;
      }
      world.teleportRobot(t.team, t.id, Vec2(t.x.value_or(current->p_F.x()), t.y.value_or(current->p_F.y())),
                          t.orientation.value_or(current->theta), Vec2(t.v_x.value_or(0), t.v_y.value_or(0)),
                          t.v_angular.value_or(0));
    } catch (const InputError& e) {
      why = fmt::format("{}: {}", name, e.what());
      ++stats_.refused_items;
      return false;
    }
    return true;
  }

  const SimServerConfig& config_;
  const SimServerHooks& hooks_;
  Simulation simulation_;
  std::vector<UdpReceiver> receivers_;
  SimClock* clock_ = nullptr;
  SimServerStats stats_;
  std::vector<Told> told_;
};

}  // namespace

SimServerStats serveSimulation(const SimServerConfig& config, const SimPlacement& placement,
                               const std::atomic<bool>& stop, const SimServerHooks& hooks) {
  if (!(std::isfinite(config.speed) && config.speed >= kMinSpeed && config.speed <= kMaxSimulationSpeed)) {
    throw InputError(fmt::format("--speed: expected a factor in [{}, {}], got {}", kMinSpeed, kMaxSimulationSpeed, config.speed));
  }
  if (config.duration && !(std::isfinite(*config.duration) && *config.duration > 0 &&
                           *config.duration <= kMaxServeDuration_s)) {
    throw InputError(fmt::format("--duration: expected seconds in (0, {}] when serving, got {}", kMaxServeDuration_s,
                                 *config.duration));
  }
  Server server(config, placement, hooks);
  return server.run(stop);
}

}  // namespace ssl
