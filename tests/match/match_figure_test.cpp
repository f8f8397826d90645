// The match figure (match/match_figure.hpp): the paths of the simulation figure and, on top, one
// trace a pass or shot of the report, in its colour and dash, a goal's ending in a cross.
#include "ssltool/match/match_figure.hpp"

#include <catch2/catch.hpp>

#include "ssltool/plot/palette.hpp"

namespace ssl {
namespace {

WorldState stateAt(double t, const Vec2& ball) {
  WorldState s;
  s.t = t;
  s.ball = BallState{ball, Vec2::Zero()};
  RobotState r;
  r.team = TeamColor::kBlue;
  r.id = 1;
  r.pos = {-1 + 0.1 * t, 0};
  s.robots = {r};
  return s;
}

TEST_CASE("the match figure traces each pass and shot from its kick, a goal's with a cross; clearances are left out",
          "[match][figure]") {
  FieldGeometry field;
  field.length = 9;
  field.width = 6;
  field.goal_width = 1;
  std::vector<WorldState> truth;
  for (int k = 0; k <= 100; ++k) truth.push_back(stateAt(0.05 * k, {0.05 * k, 0}));  // the ball at x = t
  MatchReport report;
  report.duration_s = 5;
  report.blue.name = "ssltool";
  report.yellow.name = "chaser";
  report.blue.score = 1;
  report.kicks = {{TeamColor::kBlue, 1, 0.5, {0.5, 0}, KickIntent::kPass, true},
                  {TeamColor::kYellow, 2, 2.0, {2.0, 0}, KickIntent::kClear, false},
                  {TeamColor::kBlue, 1, 3.0, {3.0, 0}, KickIntent::kShot, true}};
  const FieldFigure fig = matchFigure(field, truth, report);
  CHECK(fig.title == "ssltool (blue) 1 : 0 chaser (yellow)");
  std::vector<const FieldPath*> traces;
  for (const FieldPath& p : fig.paths)
    if (p.arrow && p.color != kBallPathColour && p.color != teamLine(TeamColor::kYellow) &&
        (p.dashed || p.color == kShotColour))
      traces.push_back(&p);
  REQUIRE(traces.size() == 2);
  // The pass: dashed, blue, from the kick to the ball 1 s on (the clearance at 2.0 s does not cut it).
  CHECK(traces[0]->dashed);
  CHECK(traces[0]->color == teamLine(TeamColor::kBlue));
  CHECK(traces[0]->points.front().x() == Approx(0.5));
  CHECK(traces[0]->points.back().x() == Approx(1.5));
  CHECK_FALSE(traces[0]->end_cross);
  // The shot: red, a goal: the cross and its label.
  CHECK(traces[1]->color == kShotColour);
  CHECK(traces[1]->end_cross);
  CHECK(traces[1]->end_label == "goal");
  // It runs on to the goal line (x = 4.5), not only kKickTrace_s.
  CHECK(traces[1]->points.back().x() == Approx(4.5));
  CHECK(fig.subtitle.find("1 passes, 1 shots, 1 of them goals") != std::string::npos);
}

}  // namespace
}  // namespace ssl
