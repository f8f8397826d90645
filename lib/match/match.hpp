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
#include <string>

#include "ssltool/model/ball_params.hpp"
#include "ssltool/sim/simulation.hpp"
#include "ssltool/strategy/team_ai.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

struct MatchConfig {
  SimulationConfig simulation;  ///< its referee set (a match has one); duration: the match's [s]
  TrackerParams tracker;
  double ai_rate = 75;          ///< frames a second [Hz], (0, 1000]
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
};

struct MatchReport {
  double duration_s = 0;
  TeamReport blue, yellow;
  std::string winner;    ///< "blue", "yellow" or "draw"
  std::string stage, command;  ///< the referee's at the end
  double wall_s = 0;
};

/// Plays one match: blue and yellow in kick-off formation (or `placement`), the referee's kick-off.
/// `record` (may be null) gets every message and truth (a log writer, a truth file); `progress(t)`
/// now and then. @throws InputError for a config without a referee, an ai_rate out of range, a
/// placement the physics refuses.
MatchReport playMatch(const MatchConfig& config, const SimPlacement& placement, TeamAi& blue, TeamAi& yellow,
                      SimulationSink* record = nullptr, const std::function<void(double)>& progress = {});

}  // namespace ssl
