#include "ssltool/predict/possession_figure.hpp"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

namespace ssl {
namespace {

std::string bestText(const char* side, const std::optional<RobotCatch>& c) {
  if (!c) return fmt::format("{}: no robot", side);
  return fmt::format("{}: {} {} in {:.2f} s ({})", side, toString(c->team), c->id, c->time, toString(c->result.mode));
}

// The best robot's way to the ball: the coast through the reaction delay, then its planned motion
// under `params`' robot limits (its team's).
FieldPath catchPath(const PredictParams& params, const RobotCatch& c, const Vec2& start, const char* side) {
  FieldPath path;
  if (c.delay > 0) path.points.push_back(start);
  for (const TrajectorySample& s : robotTrajectory(params, c.scenario, c.result, 0.02)) path.points.emplace_back(s.x, s.y);
  path.points.push_back(c.result.point);
  path.color = teamLine(c.team);
  path.width = 2.5;
  path.end_cross = true;
  path.end_label = fmt::format("{:.2f} s", c.time);
  path.name = fmt::format("{} best", side);
  path.end_label_above_left = std::string_view(side) == "our";
  return path;
}

}  // namespace


unsigned verdictColor(PossessionVerdict verdict) {
  switch (verdict) {
    case PossessionVerdict::kNone: return 0xc7c7c7;
    case PossessionVerdict::kOurs: return 0x4daf4a;
    case PossessionVerdict::kOursControlled: return 0x1b6b18;
    case PossessionVerdict::kTheirs: return 0xe4574a;
    case PossessionVerdict::kTheirsControlled: return 0x8c1010;
    case PossessionVerdict::kContested: return 0x9467bd;
  }
  return 0x000000;
}

FieldFigure possessionFrameFigure(const PredictParams& params, const OpponentProfile& opponent, const WorldState& state,
                                  const PossessionResult& result) {
  SSL_DEMAND(state.ours.has_value());
  const TeamColor ours = *state.ours;
  FieldFigure fig;
  fig.field = params.field;
  const bool ours_side = result.verdict == PossessionVerdict::kOurs || result.verdict == PossessionVerdict::kOursControlled;
  const bool their_side =
      result.verdict == PossessionVerdict::kTheirs || result.verdict == PossessionVerdict::kTheirsControlled;
  fig.title = ours_side || their_side ? fmt::format("Possession: {} ({})", toString(result.verdict),
                                                    toString(ours_side ? ours : opponentOf(ours)))
                                      : fmt::format("Possession: {}", toString(result.verdict));
  if (result.verdict == PossessionVerdict::kOursControlled || result.verdict == PossessionVerdict::kTheirsControlled ||
      (result.our_holder && result.their_holder)) {
    std::string held;
    for (const std::optional<RobotRef>& h : {result.our_holder, result.their_holder}) {
      if (h) held += fmt::format("{}{} {}", held.empty() ? "" : " and ", toString(h->team), h->id);
    }
    fig.subtitle = fmt::format("ball at the dribbler of {}  |  {}  |  {}", held, bestText("ours", result.our_best),
                               bestText("theirs", result.their_best));
  } else if (state.ball) {
    fig.subtitle = fmt::format("{}  |  {}  |  margin {:.2f} s", bestText("ours", result.our_best),
                               bestText("theirs", result.their_best), result.margin);
  } else {
    fig.subtitle = "no ball";
  }
  fig.legend_discs.emplace_back(fmt::format("{} (ours)", toString(ours)), teamFill(ours));
  fig.legend_discs.emplace_back(fmt::format("{} (theirs, {})", toString(opponentOf(ours)), opponent.name),
                                teamFill(opponentOf(ours)));
  if (state.ball) {
    fig.has_ball = true;
    fig.ball = state.ball->pos;
    if (state.ball->vel.norm() > 1e-9) {
      const PursuitScenario sc{state.ball->pos, state.ball->vel, Vec2::Zero(), Vec2::Zero()};
      const detail::pursuit::BallPath path = detail::pursuit::makeBallPath(params, sc);
      FieldPath ball_path;
      ball_path.points = {path.positionAt(0), path.positionAt(path.t_end)};
      ball_path.color = kBallPathColour;
      ball_path.width = 2.0;
      ball_path.dashed = true;
      ball_path.arrow = true;
      ball_path.name = path.leaves_field ? "ball path (to the line)" : "ball path (to its stop)";
      fig.paths.push_back(ball_path);
    }
  }
  const auto isBest = [](const std::optional<RobotCatch>& c, const RobotState& r) {
    return c && c->team == r.team && c->id == r.id;
  };
  for (const RobotState& r : state.robots) {
    FieldRobot fr;
    fr.pos = r.pos;
    fr.orientation = r.orientation;
    fr.fill = teamFill(r.team);
    fr.label = r.goalie ? fmt::format("{} GK", r.id) : fmt::format("{}", r.id);
    fr.highlight = isBest(result.our_best, r) || isBest(result.their_best, r);
    fig.robots.push_back(fr);
  }
  const auto startOf = [&](const RobotCatch& c) {
    for (const RobotState& r : state.robots) {
      if (r.team == c.team && r.id == c.id) return r.pos;
    }
    return c.scenario.robot_pos;
  };
  PredictParams their_params = params;
  their_params.robot = opponent.robot;
  if (result.our_best) fig.paths.push_back(catchPath(params, *result.our_best, startOf(*result.our_best), "our"));
  if (result.their_best) {
    fig.paths.push_back(catchPath(their_params, *result.their_best, startOf(*result.their_best), "their"));
  }
  return fig;
}

void writePossessionFrameFigure(const PredictParams& params, const OpponentProfile& opponent, const WorldState& state,
                                const PossessionResult& result, const std::string& path) {
  writeFieldFigure(possessionFrameFigure(params, opponent, state, result), path);
}

TimelineStripFigure possessionTimelineFigure(std::span<const TimelineSample> samples) {
  const TimelineSummary summary = summarizeTimeline(samples);
  TimelineStripFigure fig;
  fig.title = fmt::format("Possession over {:.1f} s: {} possession changes", summary.duration,
                          summary.possession_changes);
  fig.strip_label = "verdict";
  fig.y_label = "best time to the ball [s]";
  for (std::size_t k = 0; k < samples.size(); ++k) {
    double t1 = samples[k].t;
    if (k + 1 < samples.size()) {
      t1 = samples[k + 1].t;
    } else if (k > 0) {
      t1 = samples[k].t + (samples[k].t - samples[k - 1].t);
    }
    const unsigned color = verdictColor(samples[k].verdict);
    if (!fig.intervals.empty() && fig.intervals.back().color == color && fig.intervals.back().t1 == samples[k].t) {
      fig.intervals.back().t1 = t1;
    } else {
      fig.intervals.push_back({samples[k].t, t1, color});
    }
  }
  for (std::size_t v = 0; v < kPossessionVerdicts.size(); ++v) {
    if (summary.time[v] > 0 || summary.share[v] > 0) {
      fig.legend.emplace_back(fmt::format("{} {:.0f} %", toString(kPossessionVerdicts[v]), 100.0 * summary.share[v]),
                              verdictColor(kPossessionVerdicts[v]));
    }
  }
  LineSeries ours{"our best", {}, {}}, theirs{"their best", {}, {}};
  for (const TimelineSample& s : samples) {
    ours.x.push_back(s.t);
    ours.y.push_back(s.our_id >= 0 ? s.our_time : std::nan(""));
    theirs.x.push_back(s.t);
    theirs.y.push_back(s.their_id >= 0 ? s.their_time : std::nan(""));
  }
  fig.series = {ours, theirs};
  return fig;
}

void writePossessionTimelineFigure(std::span<const TimelineSample> samples, const std::string& path) {
  writeTimelineStripFigure(possessionTimelineFigure(samples), path);
}

}  // namespace ssl
