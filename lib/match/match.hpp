// One match on the built-in simulator (issue #19, point 4): the simulation with its referee
// (sim/simulation.hpp), each team's vision through a tracker of its own (world/tracker.hpp), as a
// team's software would see it, and each team's AI (strategy/team_ai.hpp) deciding at the vision
// rate; the referee's fouls and score and each AI's time per frame measured.
//
// Loop: every 1/ai_rate of simulated time (from the first frame on), each team's tracker gives the
// state at the newest capture (with the referee's last message), the team's AI decides, and its
// orders become the robots' commands until the next frame (a robot without an order stops). Time:
// the simulation's clock [s]; vision's t_capture is the same clock. Deterministic: the same config,
// teams and seed give the same match (the AIs' own times aside).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ssltool/model/ball_params.hpp"
#include "ssltool/predict/possession.hpp"
#include "ssltool/sim/simulation.hpp"
#include "ssltool/strategy/team_ai.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

/// The possession prediction the report's shares come from: blue's view of the world (its tracker)
/// every 1/rate of match time, both teams on the simulation's robot limits.
struct MatchPossession {
  PredictParams predict;
  PossessionParams possession;
  double rate = 10;  ///< samples a second [Hz], (0, ai_rate]
};

struct MatchConfig {
  SimulationConfig simulation;  ///< its referee set (a match has one); duration: the match's [s]
  TrackerParams tracker;
  double ai_rate = 75;          ///< frames a second [Hz], (0, 1000]
  std::optional<MatchPossession> possession;  ///< none: the report's possession shares are 0
};

/// Kicks of one kind, as the kicker's order named them (strategy/team_ai.hpp's KickIntent):
/// completed is a pass whose next toucher (another robot) is a team-mate, a shot that gave its team
/// a goal before anyone else touched the ball.
struct KickCount {
  int attempted = 0, completed = 0;
};

/// The time one AI took per frame [ms].
struct FrameTimes {
  double p50 = 0, p99 = 0, max = 0;
  std::uint64_t frames = 0;
};

struct TeamReport {
  std::string name;
  int score = 0;
  FoulCounts fouls;      ///< the team's row of it (the other row 0)
  int fouls_total = 0;
  FrameTimes frame_ms;
  KickCount passes, shots;
  double possession = 0;  ///< share of the possession samples the prediction gave this team, [0, 1]
};

/// One kick that left a robot's foot, for the match figure: who, where from and what for.
struct MatchKick {
  TeamColor team = TeamColor::kBlue;
  int id = 0;
  double t = 0;             ///< [s]
  Vec2 from = Vec2::Zero(); ///< the ball when the kick was seen [m]
  KickIntent intent = KickIntent::kShot;
  bool completed = false;
};

struct MatchReport {
  double duration_s = 0;
  TeamReport blue, yellow;
  std::string winner;    ///< "blue", "yellow" or "draw"
  std::string stage, command;  ///< the referee's at the end
  double wall_s = 0;
  std::vector<MatchKick> kicks;  ///< every kick in time order
};

/// Plays one match: blue and yellow in kick-off formation (or `placement`), the referee's kick-off.
/// `record` (may be null) gets every message and truth (a log writer, a truth file); `progress(t)`
/// now and then. @throws InputError for a config without a referee, an ai_rate out of range, a
/// placement the physics refuses.
MatchReport playMatch(const MatchConfig& config, const SimPlacement& placement, TeamAi& blue, TeamAi& yellow,
                      SimulationSink* record = nullptr, const std::function<void(double)>& progress = {});

}  // namespace ssl
