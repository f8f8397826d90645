#include "ssltool/sim/sim_server.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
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
/// system calls is noticed by then).
constexpr double kStopCheck_s = 0.1;
/// The longest a served run may last [simulated s]: a day.
constexpr double kMaxServeDuration_s = 24 * 3600.0;
/// A chip's elevation is kept this far inside (0, π/2) [rad] (grSim's kickspeedx 0 is straight up).
constexpr double kElevationMargin_rad = 1e-3;
/// teleport_safely: robots are moved to this far beyond touching the ball's new spot [m].
constexpr double kSafeClearance_m = 0.01;

/// Simulated time as a function of the wall clock, at a speed that may change.
class SimClock {
 public:
  explicit SimClock(double speed) : speed_(speed), wall_origin_(Clock::now()) {}
  double now() const { return at(Clock::now()); }
  double at(Clock::time_point wall) const {
    return sim_origin_ + speed_ * std::chrono::duration<double>(wall - wall_origin_).count();
  }
  /// The wall time at which simulated time reaches t (the far future when paused).
  Clock::time_point wallAt(double t) const {
    if (speed_ <= 0) return Clock::time_point::max();
    return wall_origin_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t - sim_origin_) / speed_));
  }
  void setSpeed(double speed) {
    const Clock::time_point wall = Clock::now();
    sim_origin_ = at(wall);
    wall_origin_ = wall;
    speed_ = speed;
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
              SimServerStats& stats)
      : vision_(vision), referee_(referee), also_(also), clock_(clock), stats_(stats) {}
  void message(const SimMessage& m) override {
    if (clock_.speed() > 0) {  // paused, no message is late
      const double late = std::chrono::duration<double>(Clock::now() - clock_.wallAt(m.t_receive)).count();
      stats_.max_late_s = std::max(stats_.max_late_s, late);
    }
    if (m.type == SimMessage::Type::kVision) {
      vision_.send(m.payload);
    } else if (referee_ != nullptr) {
      referee_->send(m.payload);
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
    SendingSink sink(vision, referee ? &*referee : nullptr, hooks_.also, clock, stats_);
    const double end = config_.duration.value_or(kMaxServeDuration_s);
    std::vector<bool> ready;
    Datagram datagram;
    Clock::time_point next_progress = Clock::now();
    while (!stop.load()) {
      const double t = std::min(clock.now(), end);
      simulation_.advanceTo(t, sink);
      if (t >= end) break;
      if (hooks_.progress && Clock::now() >= next_progress) {
        hooks_.progress(simulation_.time());
        next_progress = Clock::now() + std::chrono::milliseconds(500);
      }
      // Wait for the next event (or a packet), looking at the stop flag now and then.
      const Clock::time_point limit = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                         std::chrono::duration<double>(kStopCheck_s));
      const Clock::time_point until = std::min(limit, clock.wallAt(std::min(simulation_.nextEventTime(), end)));
      waitReadable(receivers_, std::max(Clock::duration::zero(), until - Clock::now()), ready);
      if (std::none_of(ready.begin(), ready.end(), [](bool r) { return r; })) continue;
      // What arrives acts at its arrival: the simulation first catches up to now.
      simulation_.advanceTo(std::min(clock.now(), end), sink);
      for (std::size_t i = 0; i < receivers_.size(); ++i) {
        if (!ready[i]) continue;
        while (receivers_[i].receive(datagram, std::chrono::milliseconds(0))) handle(static_cast<Port>(i), datagram);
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

  RobotCommand& lastCommand(const RobotRef& robot) {
    for (auto& [ref, command] : last_commands_) {
      if (ref == robot) return command;
    }
    return last_commands_.emplace_back(robot, RobotCommand{}).second;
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
    lastCommand(robot) = c;
    return true;
  }

  static std::optional<KickCommand> kickOf(double horizontal_mps, double vertical_mps) {
    if (horizontal_mps <= 0 && vertical_mps <= 0) return std::nullopt;
    KickCommand k;
    if (vertical_mps > 0) {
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
        c.kick = kickOf(g.kick_flat, g.kick_chip);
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
      t.present = rr.turn_on.value_or(true);  // grSim's replacement puts a robot on the field unless turnon is false
      std::string why;
      if (!teleportRobot(t, why)) note(fmt::format("grSim from {}: robot replacement: {}", toString(d.sender()), why));
    }
  }

  void sendGrSimStatus(TeamColor team, const Datagram& d) {
    std::vector<GrSimRobotStatus> status;
    for (const SimRobot& r : simulation_.world().robots()) {
      if (r.team != team) continue;
      auto& reported = reportedKicks({team, r.id});
      status.push_back({r.id, r.ball_at_dribbler, r.flat_kicks > reported.first, r.chip_kicks > reported.second});
      reported = {r.flat_kicks, r.chip_kicks};
    }
    const std::uint16_t port =
        team == TeamColor::kBlue ? config_.ports.grsim_blue_status_port : config_.ports.grsim_yellow_status_port;
    reply(receivers_[kGrSim], UdpEndpoint{d.sender_address, port, ""}, encodeRobotsStatus(status));
  }

  std::pair<std::uint64_t, std::uint64_t>& reportedKicks(const RobotRef& robot) {
    for (auto& [ref, counts] : reported_kicks_) {
      if (ref == robot) return counts;
    }
    return reported_kicks_.emplace_back(robot, std::pair<std::uint64_t, std::uint64_t>{0, 0}).second;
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
      RobotCommand c = lastCommand(robot);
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

  /// Moves every robot that would touch a ball at p out along the line from p to its centre.
  void clearSpot(const Vec2& p) {
    const FieldGeometry& field = config_.simulation.field;
    const double clear = field.robot_radius + field.ball_radius + kSafeClearance_m;
    for (const SimRobot& r : simulation_.world().robots()) {
      const Vec2 away = r.p_F - p;
      if (away.norm() >= clear) continue;
      const Vec2 dir = away.norm() > 0 ? Vec2(away.normalized()) : Vec2(1, 0);
      simulation_.world().teleportRobot(r.team, r.id, p + clear * dir, r.theta);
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
        lastCommand(robot) = RobotCommand{};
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
  std::vector<std::pair<RobotRef, RobotCommand>> last_commands_;
  std::vector<std::pair<RobotRef, std::pair<std::uint64_t, std::uint64_t>>> reported_kicks_;
};

}  // namespace

SimServerStats serveSimulation(const SimServerConfig& config, const SimPlacement& placement,
                               const std::atomic<bool>& stop, const SimServerHooks& hooks) {
  if (!(std::isfinite(config.speed) && config.speed > 0 && config.speed <= kMaxSimulationSpeed)) {
    throw InputError(fmt::format("--speed: expected a factor in (0, {}], got {}", kMaxSimulationSpeed, config.speed));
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
