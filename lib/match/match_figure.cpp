#include "ssltool/match/match_figure.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/plot/palette.hpp"
#include "ssltool/sim/sim_figure.hpp"

namespace ssl {

FieldFigure matchFigure(const FieldGeometry& field, const std::vector<WorldState>& truth, const MatchReport& report) {
  SSL_DEMAND(!truth.empty());
  FieldFigure fig = simPathsFigure(field, truth,
                                   fmt::format("{} (blue) {} : {} {} (yellow)", report.blue.name, report.blue.score,
                                               report.yellow.score, report.yellow.name));
  int passes = 0, shots = 0, goals = 0;
  for (std::size_t k = 0; k < report.kicks.size(); ++k) {
    const MatchKick& kick = report.kicks[k];
    if (kick.intent == KickIntent::kClear) continue;
    // A goal's shot runs to the goal line; the others kKickTrace_s on, or to the next kick.
    const bool goal = kick.intent == KickIntent::kShot && kick.completed;
    const double span = goal ? kGoalTraceLimit_s : kKickTrace_s;
    const double end = std::min(kick.t + span, k + 1 < report.kicks.size() ? report.kicks[k + 1].t : kick.t + span);
    FieldPath trace;
    trace.points.push_back(kick.from);
    const auto first = std::lower_bound(truth.begin(), truth.end(), kick.t,
                                        [](const WorldState& s, double t) { return s.t < t; });
    for (auto it = first; it != truth.end() && it->t <= end; ++it) {
      if (!it->ball) continue;
      if ((it->ball->pos - trace.points.back()).norm() > kTraceJump_m) break;  // the referee placed it
      trace.points.push_back(it->ball->pos);
      if (goal && std::abs(it->ball->pos.x()) >= 0.5 * field.length) break;
    }
    trace.arrow = true;
    if (kick.intent == KickIntent::kPass) {
      trace.color = teamLine(kick.team);
      trace.dashed = true;
      trace.width = 1.5;
      if (passes++ == 0) trace.name = "passes (the kicker's colour)";
    } else {
      trace.color = kShotColour;
      trace.width = 2.0;
      if (shots++ == 0) trace.name = "shots";
      if (kick.completed) {
        trace.end_cross = true;
        trace.end_label = "goal";
        trace.end_label_above_left = trace.points.back().x() > 0;  // inside the figure at either goal
        ++goals;
      }
    }
    fig.paths.push_back(std::move(trace));
  }
  fig.subtitle = fmt::format("{:.0f} s: the paths of the ball and the robots; {} passes, {} shots, {} of them goals",
                             report.duration_s, passes, shots, goals);
  return fig;
}

void writeMatchFigure(const FieldGeometry& field, const std::vector<WorldState>& truth, const MatchReport& report,
                      const std::string& path) {
  writeFieldFigure(matchFigure(field, truth, report), path);
}

}  // namespace ssl
