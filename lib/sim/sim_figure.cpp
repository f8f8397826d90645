#include "ssltool/sim/sim_figure.hpp"

#include <map>
#include <utility>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/plot/palette.hpp"

namespace ssl {
namespace {

/// A ball moving further than this between two states was teleported (the referee's placement):
/// the path breaks there [m].
constexpr double kTeleportJump_m = 0.5;

}  // namespace

FieldFigure simPathsFigure(const FieldGeometry& field, const std::vector<WorldState>& states, std::string title) {
  SSL_DEMAND(!states.empty());
  FieldFigure fig;
  fig.field = field;
  fig.title = std::move(title);
  fig.subtitle = fmt::format("{:.2f} s to {:.2f} s: paths of the ball and the robots, robots where they end",
                             states.front().t, states.back().t);
  // The ball's path, in pieces between teleports.
  FieldPath ball;
  ball.color = kBallPathColour;
  ball.width = 2.5;
  bool named = false;
  const auto flushBall = [&] {
    if (ball.points.size() >= 2) {
      if (!named) ball.name = "ball";
      named = true;
      fig.paths.push_back(ball);
    }
    ball.points.clear();
    ball.name.clear();
  };
  std::map<std::pair<int, int>, FieldPath> robots;  // (team, id) in a fixed order
  for (const WorldState& s : states) {
    if (s.ball) {
      if (!ball.points.empty() && (s.ball->pos - ball.points.back()).norm() > kTeleportJump_m) flushBall();
      ball.points.push_back(s.ball->pos);
    }
    for (const RobotState& r : s.robots) {
      FieldPath& p = robots[{r.team == TeamColor::kYellow ? 0 : 1, r.id}];
      p.color = teamLine(r.team);
      p.points.push_back(r.pos);
    }
  }
  ball.arrow = true;
  flushBall();
  for (auto& [key, p] : robots) {
    if (p.points.size() >= 2 && (p.points.back() - p.points.front()).norm() > 0.01) {
      p.arrow = true;
      fig.paths.insert(fig.paths.begin(), p);
    }
  }
  for (const RobotState& r : states.back().robots) {
    FieldRobot fr;
    fr.pos = r.pos;
    fr.orientation = r.orientation;
    fr.fill = teamFill(r.team);
    fr.label = fmt::format("{}", r.id);
    fig.robots.push_back(fr);
  }
  if (states.back().ball) {
    fig.has_ball = true;
    fig.ball = states.back().ball->pos;
  }
  fig.legend_discs.emplace_back("yellow", teamFill(TeamColor::kYellow));
  fig.legend_discs.emplace_back("blue", teamFill(TeamColor::kBlue));
  return fig;
}

void writeSimPathsFigure(const FieldGeometry& field, const std::vector<WorldState>& states, std::string title,
                         const std::string& path) {
  writeFieldFigure(simPathsFigure(field, states, std::move(title)), path);
}

}  // namespace ssl
