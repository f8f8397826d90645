#include "ssltool/match/match.hpp"

#include <algorithm>
#include <chrono>
#include <map>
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

/// The ball moving this far between two observations was placed (the referee's teleport): a kick
/// in flight fails [m].
constexpr double kTeleportJump_m = 0.5;
/// A kick not resolved within this is a failed one [s].
constexpr double kKickResolveTimeout_s = 10;

/// The kicks of a match, each resolved by what happens next (match.hpp's KickCount).
class KickWatch {
 public:
  /// The orders a team gave this frame (the intent of a kick seen later is its order's).
  void ordered(TeamColor team, const std::vector<RobotOrder>& orders) {
    for (const RobotOrder& o : orders) intents_[key(team, o.id)] = o.intent;
  }

  /// After each step of the match: new kicks, touches, goals and stoppages.
  void observe(const Simulation& sim, std::vector<MatchKick>& kicks) {
    const PhysicsWorld& world = sim.world();
    const BuiltInReferee& referee = *sim.referee();
    const int blue = referee.score(TeamColor::kBlue), yellow = referee.score(TeamColor::kYellow);
    const double t = world.time();
    if (pending_) {
      MatchKick& k = kicks[*pending_];
      const int scored = k.team == TeamColor::kBlue ? blue - blue_score_ : yellow - yellow_score_;
      const std::optional<Touch> touch = world.lastTouch();
      // A stoppage that came after the kick (a kick in STOP is resolved by touches alone).
      const bool stopped = referee.command() != pending_command_ &&
                           (referee.command() == GameCommand::kStop || referee.command() == GameCommand::kHalt);
      if (scored > 0) {
        k.completed = k.intent == KickIntent::kShot;
        pending_.reset();
      } else if (touch && touch->t > pending_touch_t_ && !(touch->team == k.team && touch->id == k.id)) {
        k.completed = k.intent == KickIntent::kPass && touch->team == k.team;
        pending_.reset();
      } else if (stopped || (world.ball().p_F - ball_).norm() > kTeleportJump_m || blue != blue_score_ || yellow != yellow_score_ || t - k.t > kKickResolveTimeout_s) {
        pending_.reset();
      }
    }
    blue_score_ = blue;
    yellow_score_ = yellow;
    const Vec2 ball = world.ball().p_F;
    ball_ = ball;
    for (const SimRobot& r : world.robots()) {
      const std::uint64_t count = r.flat_kicks + r.chip_kicks;
      std::uint64_t& seen = counts_[key(r.team, r.id)];
      if (count > seen) {
        const auto intent = intents_.find(key(r.team, r.id));
        kicks.push_back({r.team, r.id, t, ball, intent == intents_.end() ? KickIntent::kShot : intent->second, false});
        pending_ = kicks.size() - 1;
        const std::optional<Touch> touch = world.lastTouch();
        pending_touch_t_ = touch ? touch->t : t;
        pending_command_ = referee.command();
      }
      seen = count;
    }
  }

 private:
  static int key(TeamColor team, int id) { return (team == TeamColor::kBlue ? 100 : 0) + id; }
  std::map<int, KickIntent> intents_;
  std::map<int, std::uint64_t> counts_;
  std::optional<std::size_t> pending_;
  double pending_touch_t_ = 0;
  GameCommand pending_command_ = GameCommand::kHalt;
  int blue_score_ = 0, yellow_score_ = 0;
  Vec2 ball_ = Vec2::Zero();  ///< at the last observation
};

/// Which team the possession prediction gives the ball in blue's view `state`: +1 blue, −1 yellow, 0 neither
/// (contested, nobody, or a state the prediction does not take).
int possessionSide(const MatchPossession& config, const OpponentProfile& opponent, WorldState state,
                   const FieldGeometry& field) {
  if (!state.ball) return 0;
  state.ours = TeamColor::kBlue;
  markGoalies(state, GoalieIds{});
  try {
    validatePossessionState(state, field, "the match state");
    const PossessionResult r = predictPossession(config.predict, config.possession, opponent, state);
    switch (r.verdict) {
      case PossessionVerdict::kOurs:
      case PossessionVerdict::kOursControlled: return 1;
      case PossessionVerdict::kTheirs:
      case PossessionVerdict::kTheirsControlled: return -1;
      default: return 0;
    }
  } catch (const InputError&) {
    return 0;  // a ball beyond the field's bounds, a robot the prediction refuses: no sample
  }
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
  KickWatch kick_watch;
  std::vector<MatchKick> kicks;
  OpponentProfile opponent;
  opponent.name = "the simulation's robots";
  opponent.robot = config.simulation.robot;
  if (config.possession && !(std::isfinite(config.possession->rate) && config.possession->rate > 0 &&
                             config.possession->rate <= config.ai_rate)) {
    throw InputError(fmt::format("possession rate: expected (0, {}] Hz, got {}", config.ai_rate, config.possession->rate));
  }
  const long possession_every =
      config.possession ? std::max(1L, std::lround(config.ai_rate / config.possession->rate)) : 0;
  int possession_blue = 0, possession_yellow = 0, possession_samples = 0;
  auto decide = [&](TeamAi& ai, TeamView& view, TeamColor team, std::vector<double>& ms) {
    if (!view.tracker.newestCaptureTime()) return;  // nothing seen yet: the robots stand
    WorldState state = view.tracker.worldState();
    state.ours = team;
    state.referee = view.referee;
    const Clock::time_point t0 = Clock::now();
    const std::vector<RobotOrder> orders = ai.decide(state);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    command(sim, team, orders);
    kick_watch.ordered(team, orders);
  };
  const double period = 1.0 / config.ai_rate;
  for (long k = 1;; ++k) {
    const double t = std::min(duration, static_cast<double>(k) * period);
    sim.advanceTo(t, sink, progress);
    kick_watch.observe(sim, kicks);
    if (t >= duration) break;
    if (possession_every > 0 && k % possession_every == 0 && blue_view.tracker.newestCaptureTime()) {
      WorldState state = blue_view.tracker.worldState();
      state.referee = blue_view.referee;
      const int side = possessionSide(*config.possession, opponent, std::move(state), config.simulation.field);
      ++possession_samples;
      possession_blue += side > 0;
      possession_yellow += side < 0;
    }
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
    for (const MatchKick& kick : kicks) {
      if (kick.team != color) continue;
      KickCount* count = kick.intent == KickIntent::kPass ? &r.passes : kick.intent == KickIntent::kShot ? &r.shots : nullptr;
      if (count == nullptr) continue;
      ++count->attempted;
      count->completed += kick.completed;
    }
    const int held = color == TeamColor::kBlue ? possession_blue : possession_yellow;
    r.possession = possession_samples > 0 ? static_cast<double>(held) / possession_samples : 0.0;
    return r;
  };
  report.blue = team(blue, TeamColor::kBlue, blue_ms);
  report.yellow = team(yellow, TeamColor::kYellow, yellow_ms);
  report.winner = report.blue.score > report.yellow.score   ? "blue"
                  : report.yellow.score > report.blue.score ? "yellow"
                                                            : "draw";
  report.stage = std::string(toString(referee.stage()));
  report.command = std::string(toString(referee.command()));
  report.kicks = std::move(kicks);
  report.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return report;
}

}  // namespace ssl
