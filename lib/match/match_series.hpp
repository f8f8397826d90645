// A series of seeded matches (run-ai --matches N --jobs J): match k plays with the camera model's
// seed first_seed + k, J at once (core/parallel_for.hpp, one match an index: the reports do not
// depend on J), each with fresh AIs from the factories; and the series' summary from blue's side,
// its win rate with the Wilson score interval at 95 %.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "ssltool/match/match.hpp"

namespace ssl {

/// A fresh AI for one match.
using TeamFactory = std::function<std::unique_ptr<TeamAi>()>;

/// @throws InputError for matches outside 1..kMaxMatches, or what playMatch throws (the lowest match's).
std::vector<MatchReport> playSeries(const MatchConfig& config, const SimPlacement& placement, std::uint64_t first_seed,
                                    int matches, int jobs, const TeamFactory& blue, const TeamFactory& yellow);

inline constexpr int kMaxMatches = 10000;

struct SeriesSummary {
  int wins = 0, draws = 0, losses = 0;  ///< blue's
  int goals_for = 0, goals_against = 0;
  double win_rate = 0;                  ///< wins / matches
  std::array<double, 2> win_rate_ci95{0, 1};  ///< Wilson score interval, z = 1.96
};

SeriesSummary summariseSeries(const std::vector<MatchReport>& matches);

/// The Wilson score interval of `successes` in `trials` at z (1.96: 95 %); [0, 1] without trials.
std::array<double, 2> wilsonInterval(int successes, int trials, double z = 1.96);

}  // namespace ssl
