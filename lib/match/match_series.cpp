#include "ssltool/match/match_series.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"

namespace ssl {

std::vector<MatchReport> playSeries(const MatchConfig& config, const SimPlacement& placement, std::uint64_t first_seed,
                                    int matches, int jobs, const TeamFactory& blue, const TeamFactory& yellow) {
  if (matches < 1 || matches > kMaxMatches) {
    throw InputError(fmt::format("--matches: expected 1 to {}, got {}", kMaxMatches, matches));
  }
  std::vector<MatchReport> reports(static_cast<std::size_t>(matches));
  parallelFor<1>(reports.size(), jobs, [&](std::size_t k) {
    MatchConfig c = config;
    c.simulation.cameras.seed = first_seed + k;
    const std::unique_ptr<TeamAi> b = blue(), y = yellow();
    reports[k] = playMatch(c, placement, *b, *y);
  });
  return reports;
}

std::array<double, 2> wilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0, 1};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SeriesSummary summariseSeries(const std::vector<MatchReport>& matches) {
  SeriesSummary s;
  for (const MatchReport& m : matches) {
    s.goals_for += m.blue.score;
    s.goals_against += m.yellow.score;
    if (m.blue.score > m.yellow.score) {
      ++s.wins;
    } else if (m.blue.score < m.yellow.score) {
      ++s.losses;
    } else {
      ++s.draws;
    }
  }
  const int n = static_cast<int>(matches.size());
  s.win_rate = n > 0 ? static_cast<double>(s.wins) / n : 0;
  s.win_rate_ci95 = wilsonInterval(s.wins, n);
  return s;
}

}  // namespace ssl
