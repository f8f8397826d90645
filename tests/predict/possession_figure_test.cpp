// Tests of the possession figures (predict/possession_figure.hpp) and of the field and timeline figures of
// plot/figure.hpp they draw with.
#include "ssltool/predict/possession_figure.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "support/files.hpp"
#include "support/png.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

using test::blue;
using test::green;
using test::Png;
using test::red;

RobotState robot(TeamColor team, int id, Vec2 pos, double orientation = 0.0) {
  RobotState r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.orientation = orientation;
  return r;
}

// The Fig. 7-like case: a ball rolling between two robots of each team, one goalie each.
WorldState figureState() {
  WorldState s;
  s.ours = TeamColor::kBlue;
  s.ball = BallState{{0.5, -1.0}, {1.0, 1.2}};
  s.robots = {robot(TeamColor::kBlue, 0, {-5.8, 0}), robot(TeamColor::kBlue, 3, {-1, -2}),
              robot(TeamColor::kBlue, 5, {3, 3}), robot(TeamColor::kYellow, 0, {5.8, 0}),
              robot(TeamColor::kYellow, 2, {3, -1.5}), robot(TeamColor::kYellow, 8, {-2, 2.5})};
  s.robots[0].goalie = true;
  s.robots[3].goalie = true;
  return s;
}

}  // namespace

TEST_CASE("the frame figure shows every robot and the ball path and both bests' paths to their catch points",
          "[io][possession_figure]") {
  const Params params = Params::defaults();
  const OpponentProfile opponent = loadOpponentProfile("default");
  const WorldState s = figureState();
  const PossessionResult r = predictPossession(params, params.possession, opponent, s);
  REQUIRE(r.our_best);
  REQUIRE(r.their_best);
  const FieldFigure f = possessionFrameFigure(params, opponent, s, r);
  CHECK_THAT(f.title, Catch::StartsWith("Possession: " + std::string(toString(r.verdict))));
  CHECK_THAT(f.subtitle, Catch::Contains(fmt::format("blue {}", r.our_best->id)));
  REQUIRE(f.robots.size() == s.robots.size());
  int highlighted = 0;
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    CAPTURE(i);
    CHECK(f.robots[i].pos == s.robots[i].pos);
    CHECK(f.robots[i].fill == teamFill(s.robots[i].team));
    highlighted += f.robots[i].highlight;
  }
  CHECK(highlighted == 2);
  CHECK(f.robots[0].label == "0 GK");
  CHECK(f.has_ball);
  // The ball's path, then each best robot's: from where it stands to its catch point.
  REQUIRE(f.paths.size() == 3);
  CHECK(f.paths[0].points.front() == s.ball->pos);
  CHECK(f.paths[0].dashed);
  for (std::size_t k = 1; k < 3; ++k) {
    const RobotCatch& c = k == 1 ? *r.our_best : *r.their_best;
    CAPTURE(k);
    CHECK((f.paths[k].points.front() - c.scenario.robot_pos).norm() < 1e-9);
    CHECK((f.paths[k].points.back() - c.result.point).norm() < 1e-9);
    CHECK(f.paths[k].end_cross);
    CHECK(f.paths[k].points.size() > 3);
  }
  // The catch point lies on the ball's path.
  const Vec2 along = f.paths[0].points.back() - f.paths[0].points.front();
  const Vec2 to_catch = r.our_best->result.point - s.ball->pos;
  CHECK(std::abs(along.x() * to_catch.y() - along.y() * to_catch.x()) < 1e-9);
}

TEST_CASE("the frame PNG has the teams' colours where the robots are and the ball's where it is",
          "[io][possession_figure]") {
  const test::TempDir tmp("possession_figure_frame");
  const fs::path& dir = tmp.path();
  const Params params = Params::defaults();
  const OpponentProfile opponent = loadOpponentProfile("default");
  const WorldState s = figureState();
  const PossessionResult r = predictPossession(params, params.possession, opponent, s);
  writePossessionFrameFigure(params, opponent, s, r, (dir / "frame.png").string());
  writePossessionFrameFigure(params, opponent, s, r, (dir / "frame.svg").string());
  const Png png(dir / "frame.png");
  REQUIRE(png.ok());
  CHECK(png.width() == kFigureWidth);
  CHECK(png.height() == kFigureHeight);
  const FieldFigure f = possessionFrameFigure(params, opponent, s, r);
  // Robot bodies: blue 0x1f5fbf and yellow 0xf2c500, sampled off-centre (the dribbler bar is in front).
  for (const RobotState& robot_state : s.robots) {
    const Vec2 p = fieldFigurePosition(f, robot_state.pos) + Vec2(-2.0, 0.0);
    const std::uint32_t px = png.pixel(p);
    CAPTURE(robot_state.id, toString(robot_state.team), px);
    if (robot_state.team == TeamColor::kBlue) {
      CHECK(blue(px) > red(px) + 80);
    } else {
      CHECK(red(px) > 200);
      CHECK(green(px) > 150);
      CHECK(blue(px) < 80);
    }
  }
  // The ball: orange 0xff7f0e.
  const std::uint32_t ball = png.pixel(fieldFigurePosition(f, s.ball->pos));
  CHECK(red(ball) > 200);
  CHECK(green(ball) > 90);
  CHECK(green(ball) < 170);
  CHECK(blue(ball) < 60);
  // The carpet far from everything: green.
  const std::uint32_t carpet = png.pixel(fieldFigurePosition(f, {-4.0, -3.5}));
  CHECK(green(carpet) > red(carpet) + 40);
  const std::string svg = test::readFile(dir / "frame.svg");
  CHECK(svg.find("<svg") != std::string::npos);
}

TEST_CASE("the frame draws the field of the parameters: a Division B field", "[io][possession_figure]") {
  const test::TempDir tmp("possession_figure_frame_b");
  const fs::path& dir = tmp.path();
  const Params params = loadParams(ParamsSource{"B", ""});
  const OpponentProfile opponent = loadOpponentProfile("default");
  WorldState s;
  s.ours = TeamColor::kBlue;
  s.ball = BallState{{0.5, -1.0}, {1.0, 1.2}};
  s.robots = {robot(TeamColor::kBlue, 1, {-1, -2}), robot(TeamColor::kYellow, 2, {2, -1.5})};
  const PossessionResult r = predictPossession(params, params.possession, opponent, s);
  const FieldFigure f = possessionFrameFigure(params, opponent, s, r);
  // The figure's field is the parameters' field, every value of it.
  const FieldGeometry& g = params.field;
  CHECK(f.field.length == g.length);
  CHECK(f.field.width == g.width);
  CHECK(f.field.goal_width == g.goal_width);
  CHECK(f.field.goal_depth == g.goal_depth);
  CHECK(f.field.defense_depth == g.defense_depth);
  CHECK(f.field.defense_width == g.defense_width);
  CHECK(f.field.boundary_width_goal == g.boundary_width_goal);
  CHECK(f.field.boundary_width_touch == g.boundary_width_touch);
  CHECK(f.field.center_circle_radius == g.center_circle_radius);
  CHECK(f.field.robot_radius == g.robot_radius);
  CHECK(f.field.ball_radius == g.ball_radius);
  writePossessionFrameFigure(params, opponent, s, r, (dir / "frame.png").string());
  const Png png(dir / "frame.png");
  REQUIRE(png.ok());
  // Division B (data/params/field-b.json): 9 m × 6 m, defense areas 1 m deep and 2 m wide, goals
  // 1 m wide. The right defense area's front line at x = 3.5 m is a white line on the carpet; its
  // inside is carpet; the right goal's back at x = 4.68 m is dark.
  const std::uint32_t line = png.pixel(fieldFigurePosition(f, {3.5, 0.5}));
  CAPTURE(line);
  CHECK(red(line) > 120);
  CHECK(blue(line) > 120);
  const std::uint32_t inside = png.pixel(fieldFigurePosition(f, {4.0, 0.5}));
  CHECK(green(inside) > red(inside) + 40);
  const std::uint32_t goal = png.pixel(fieldFigurePosition(f, {4.68, 0.25}));
  CAPTURE(goal);
  CHECK(green(goal) < 60);
  fs::remove_all(dir);
}

TEST_CASE("figure errors from a wrong extension or a missing directory leave no file", "[io][possession_figure]") {
  const test::TempDir tmp("possession_figure_errors");
  const fs::path& dir = tmp.path();
  const Params params = Params::defaults();
  const OpponentProfile opponent = loadOpponentProfile("default");
  const WorldState s = figureState();
  const PossessionResult r = predictPossession(params, params.possession, opponent, s);
  CHECK_THROWS_AS(writePossessionFrameFigure(params, opponent, s, r, (dir / "frame.jpg").string()), InputError);
  CHECK_THROWS_AS(writePossessionFrameFigure(params, opponent, s, r, (dir / "missing" / "frame.png").string()),
                  std::runtime_error);
  CHECK(fs::is_empty(dir));
  FieldFigure bad;
  bad.field = params.field;
  bad.field.length = 0;
  CHECK_THROWS_WITH(writeFieldFigure(bad, (dir / "bad.png").string()),
                    "field figure: expected a positive field length and width, got 0 x 9");
  FieldFigure nan_robot;
  nan_robot.field = params.field;
  nan_robot.robots.push_back(FieldRobot{{std::nan(""), 0}, 0, 0, "", false, false});
  CHECK_THROWS_WITH(writeFieldFigure(nan_robot, (dir / "bad.png").string()),
                    "field figure: robots[0]: expected a finite position and orientation");
  CHECK(fs::is_empty(dir));
}

TEST_CASE("the timeline figure merges equal neighbours and gives each verdict's share", "[io][possession_figure]") {
  std::vector<TimelineSample> samples;
  const PossessionVerdict verdicts[] = {PossessionVerdict::kOurs, PossessionVerdict::kOurs, PossessionVerdict::kContested,
                                        PossessionVerdict::kTheirs, PossessionVerdict::kTheirs, PossessionVerdict::kTheirs};
  for (std::size_t k = 0; k < std::size(verdicts); ++k) {
    TimelineSample s;
    s.t = 0.5 * static_cast<double>(k);
    s.verdict = verdicts[k];
    s.our_id = 1;
    s.our_time = 0.2 * static_cast<double>(k);
    s.their_id = k == 0 ? -1 : 2;
    s.their_time = k == 0 ? std::nan("") : 1.0;
    samples.push_back(s);
  }
  const TimelineStripFigure f = possessionTimelineFigure(samples);
  // ours [0, 1), contested [1, 1.5), theirs [1.5, 3): the last sample holds 0.5 s like the others.
  REQUIRE(f.intervals.size() == 3);
  CHECK(f.intervals[0].t0 == 0.0);
  CHECK(f.intervals[0].t1 == 1.0);
  CHECK(f.intervals[0].color == verdictColor(PossessionVerdict::kOurs));
  CHECK(f.intervals[2].t1 == 3.0);
  REQUIRE(f.legend.size() == 3);
  // In the order of kPossessionVerdicts: none (absent), ours, theirs, contested.
  CHECK(f.legend[0].first == "ours 33 %");
  CHECK(f.legend[1].first == "theirs 50 %");
  CHECK(f.legend[2].first == "contested 17 %");
  CHECK_THAT(f.title, Catch::Contains("1 possession changes"));
  REQUIRE(f.series.size() == 2);
  CHECK(std::isnan(f.series[1].y[0]));  // no best robot of theirs in the first frame

  const test::TempDir tmp("possession_figure_timeline");

  const fs::path& dir = tmp.path();
  writePossessionTimelineFigure(samples, (dir / "timeline.png").string());
  const Png png(dir / "timeline.png");
  REQUIRE(png.ok());
  CHECK(png.width() == kFigureWidth);
  TimelineStripFigure bad = f;
  bad.intervals[0].t1 = -1;
  CHECK_THROWS_AS(writeTimelineStripFigure(bad, (dir / "bad.png").string()), InputError);
}

TEST_CASE("verdict colours are distinct", "[io][possession_figure]") {
  for (std::size_t a = 0; a < kPossessionVerdicts.size(); ++a) {
    for (std::size_t b = a + 1; b < kPossessionVerdicts.size(); ++b) {
      CHECK(verdictColor(kPossessionVerdicts[a]) != verdictColor(kPossessionVerdicts[b]));
    }
  }
  CHECK(teamFill(TeamColor::kBlue) != teamFill(TeamColor::kYellow));
}

}  // namespace ssl
