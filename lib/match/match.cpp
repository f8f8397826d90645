#include "ssltool/match/match.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/world/tracker.hpp"

namespace ssl {
namespace {

using Clock = std::chrono::steady_clock;

/// One team's view: its tracker fed by every vision message, the referee's last word.
struct TeamView {
  Tracker tracker;
  std::optional<RefereeInfo> referee;
  TeamView(const TrackerParams& params, const BallParams& ball) : tracker(params, ball) {}
};

class MatchSink final : public SimulationSink {
 public:
  MatchSink(TeamView& blue, TeamView& yellow, SimulationSink* record) : blue_(blue), yellow_(yellow), record_(record) {}
  void message(const SimMessage& m) override {
    if (m.type == SimMessage::Type::kVision) {
      const std::optional<VisionPacket> packet = decodeVisionPacket(m.payload);
      if (packet && packet->detection) {
        blue_.tracker.addFrame(*packet->detection);
        yellow_.tracker.addFrame(*packet->detection);
      }
    } else if (const std::optional<RefereeMessage> r = decodeReferee(m.payload)) {
      blue_.referee = r->info;
      yellow_.referee = r->info;
    }
    if (record_ != nullptr) record_->message(m);
  }
  void truth(const SimTruth& t) override {
    if (record_ != nullptr) record_->truth(t);
  }

 private:
  TeamView& blue_;
  TeamView& yellow_;
  SimulationSink* record_;
};

FrameTimes summarise(std::vector<double>& ms) {
  FrameTimes out;
  out.frames = ms.size();
  if (ms.empty()) return out;
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * static_cast<double>(ms.size())))]; };
  out.p50 = at(0.5);
  out.p99 = at(0.99);
  out.max = ms.back();
  return out;
}

/// Gives `team`'s robots their orders (a robot without one stops).
void command(Simulation& sim, TeamColor team, const std::vector<RobotOrder>& orders) {
  for (const SimRobot& r : sim.world().robots()) {
    if (r.team != team) continue;
    RobotCommand c;
    c.frame = RobotCommand::Frame::kGlobal;
    for (const RobotOrder& o : orders) {
      if (o.id != r.id) continue;
      c.velocity = o.v_F;
      c.angular_velocity = o.omega;
      if (o.kick_speed > 0) c.kick = KickCommand{o.kick_speed, o.chip, std::nullopt};
      c.dribbler = o.dribbler;
      break;
    }
    sim.setCommand({team, r.id}, c);
  }
}

}  // namespace

MatchReport playMatch(const MatchConfig& config, const SimPlacement& placement, TeamAi& blue, TeamAi& yellow,
                      SimulationSink* record, const std::function<void(double)>& progress) {
  if (!config.simulation.referee) throw InputError("a match needs the referee");
  if (!(std::isfinite(config.ai_rate) && config.ai_rate > 0 && config.ai_rate <= 1000)) {
    throw InputError(fmt::format("ai rate: expected (0, 1000] Hz, got {}", config.ai_rate));
  }
  const double duration = config.simulation.duration;
  if (!(std::isfinite(duration) && duration > 0 && duration <= 3600)) {
    throw InputError(fmt::format("--duration: expected seconds in (0, 3600], got {}", duration));
  }
  const Clock::time_point wall_start = Clock::now();
  Simulation sim(config.simulation, placement);
  TeamView blue_view(config.tracker, config.simulation.ball), yellow_view(config.tracker, config.simulation.ball);
  MatchSink sink(blue_view, yellow_view, record);
  std::vector<double> blue_ms, yellow_ms;
  auto decide = [&](TeamAi& ai, TeamView& view, TeamColor team, std::vector<double>& ms) {
    if (!view.tracker.newestCaptureTime()) return;  // nothing seen yet: the robots stand
    WorldState state = view.tracker.worldState();
    state.ours = team;
    state.referee = view.referee;
    const Clock::time_point t0 = Clock::now();
    const std::vector<RobotOrder> orders = ai.decide(state);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    command(sim, team, orders);
  };
  const double period = 1.0 / config.ai_rate;
  for (long k = 1;; ++k) {
    const double t = std::min(duration, static_cast<double>(k) * period);
    sim.advanceTo(t, sink, progress);
    if (t >= duration) break;
    decide(blue, blue_view, TeamColor::kBlue, blue_ms);
    decide(yellow, yellow_view, TeamColor::kYellow, yellow_ms);
  }
  sim.finish(duration, sink, progress);

  MatchReport report;
  report.duration_s = duration;
  const BuiltInReferee& referee = *sim.referee();
  auto team = [&](TeamAi& ai, TeamColor color, std::vector<double>& ms) {
    TeamReport r;
    r.name = std::string(ai.name());
    r.score = referee.score(color);
    const int row = color == TeamColor::kYellow ? 0 : 1;
    r.fouls.counts[static_cast<std::size_t>(row)] = referee.fouls().counts[static_cast<std::size_t>(row)];
    r.fouls_total = referee.fouls().total(color);
    r.frame_ms = summarise(ms);
    return r;
  };
  report.blue = team(blue, TeamColor::kBlue, blue_ms);
  report.yellow = team(yellow, TeamColor::kYellow, yellow_ms);
  report.winner = report.blue.score > report.yellow.score   ? "blue"
                  : report.yellow.score > report.blue.score ? "yellow"
                                                            : "draw";
  report.stage = std::string(toString(referee.stage()));
  report.command = std::string(toString(referee.command()));
  report.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return report;
}

}  // namespace ssl
