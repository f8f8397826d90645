#include "ssltool/predict/possession.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "support/property.hpp"
#include "support/random_scenarios.hpp"
#include "support/random_world_states.hpp"
#include "support/robot_state.hpp"

namespace ssl {
namespace {

using test::approx;

using test::robot;

WorldState stateWith(Vec2 ball_pos, Vec2 ball_vel, std::vector<RobotState> robots, TeamColor ours = TeamColor::kBlue) {
  WorldState s;
  s.ours = ours;
  s.ball = BallState{ball_pos, ball_vel};
  s.robots = std::move(robots);
  return s;
}

const OpponentProfile& defaultProfile() {
  static const OpponentProfile p = loadOpponentProfile("default");
  return p;
}

// Rest-to-rest time over `d` metres in a straight line with the default limits (v_max 3 m/s,
// a_max 3.5 m/s²): a triangle 2·sqrt(d/a) below d = v²/a = 2.571 m, else a trapezoid d/v + v/a.
double restToRest(double d) {
  const double v = 3.0, a = 3.5;
  return d <= v * v / a ? 2.0 * std::sqrt(d / a) : d / v + v / a;
}

TeamColor swapped(TeamColor t) { return opponentOf(t); }

WorldState swapTeams(WorldState s) {
  s.ours = swapped(*s.ours);
  for (RobotState& r : s.robots) r.team = swapped(r.team);
  return s;
}

int propertyCount(int fallback) { return static_cast<int>(test::propertyCount(static_cast<std::uint64_t>(fallback))); }

}  // namespace

TEST_CASE("our robot alone near a resting ball is ours with the hand-derived times", "[predict][possession]") {
  const Params params = Params::defaults();
  // Ball at rest at (1, 0); our robot 0.5 m from it, theirs 5.831 m away on a diagonal, both at rest.
  const WorldState s = stateWith({1, 0}, {0, 0},
                                 {robot(TeamColor::kBlue, 3, {0.5, 0}), robot(TeamColor::kYellow, 5, {-4, 3})});
  const PossessionResult r = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(r.verdict == PossessionVerdict::kOurs);
  REQUIRE(r.our_best);
  REQUIRE(r.their_best);
  CHECK(r.our_best->id == 3);
  CHECK(r.their_best->id == 5);
  // A ball at rest is got at rest: 2·sqrt(0.5/3.5) = 0.75593 s.
  CHECK(r.our_best->time == approx(restToRest(0.5), 1e-6));
  // The diagonal √(5² + 3²) = 5.83095 m is one straight 1D motion when both axes share the limits
  // in proportion: 5.83095/3 + 3/3.5 = 2.80079 s.
  CHECK(r.their_best->time == approx(restToRest(std::hypot(5.0, 3.0)), 1e-6));
  CHECK(r.margin == params.possession.margin);
  CHECK_FALSE(r.our_holder);
  CHECK_FALSE(r.their_holder);
}

TEST_CASE("swapping the teams' colours keeps the verdict and swapping only ours flips it", "[predict][possession]") {
  const Params params = Params::defaults();
  const WorldState s = stateWith({0.5, -1}, {1.2, 0.4},
                                 {robot(TeamColor::kBlue, 1, {-1, -1.5}, {0.5, 0}), robot(TeamColor::kBlue, 2, {3, 2}),
                                  robot(TeamColor::kYellow, 1, {2.5, 0.5}), robot(TeamColor::kYellow, 4, {-3, 3})});
  const PossessionResult a = predictPossession(params, params.possession, defaultProfile(), s);
  const PossessionResult b = predictPossession(params, params.possession, defaultProfile(), swapTeams(s));
  REQUIRE(a.our_best);
  REQUIRE(a.their_best);
  CHECK(a.verdict == b.verdict);
  CHECK(a.verdict != PossessionVerdict::kContested);
  CHECK(b.our_best->id == a.our_best->id);
  CHECK(b.our_best->team == TeamColor::kYellow);
  CHECK(b.our_best->time == a.our_best->time);
  CHECK(b.their_best->time == a.their_best->time);

  WorldState other_side = s;
  other_side.ours = TeamColor::kYellow;
  const PossessionResult c = predictPossession(params, params.possession, defaultProfile(), other_side);
  // The default profile plays as we do, so the other side's view is the mirror of ours.
  CHECK(c.verdict == (a.verdict == PossessionVerdict::kOurs ? PossessionVerdict::kTheirs : PossessionVerdict::kOurs));
  CHECK(c.our_best->time == a.their_best->time);
  CHECK(c.their_best->time == a.our_best->time);
}

TEST_CASE("a mirror-symmetric state is contested", "[predict][possession]") {
  const Params params = Params::defaults();
  // Ball on the y axis rolling along it; one robot of each team at mirrored points x = ±1.
  const WorldState s =
      stateWith({0, 0}, {0, 1.0},
                {robot(TeamColor::kBlue, 2, {-1, 0.3}, {0.2, 0.1}), robot(TeamColor::kYellow, 7, {1, 0.3}, {-0.2, 0.1})});
  const PossessionResult r = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(r.verdict == PossessionVerdict::kContested);
  REQUIRE(r.our_best);
  REQUIRE(r.their_best);
  CHECK(r.our_best->time == approx(r.their_best->time, 1e-9));
  CHECK(r.our_best->result.point.x() == approx(0.0, 1e-9));
  // Mirrored by the x axis: the catch points are mirror images.
  CHECK(r.our_best->result.point.x() == approx(-r.their_best->result.point.x(), 1e-9));

  SECTION("outside the margin it is not contested") {
    WorldState nearer = s;
    nearer.robots[0].pos = {-0.6, 0.3};  // ours 0.4 m nearer
    const PossessionResult n = predictPossession(params, params.possession, defaultProfile(), nearer);
    REQUIRE(n.their_best->time - n.our_best->time > params.possession.margin);
    CHECK(n.verdict == PossessionVerdict::kOurs);
  }
  SECTION("a zero margin still calls an exact tie contested") {
    Params zero = params;
    zero.possession.margin = 0;
    CHECK(predictPossession(zero, zero.possession, defaultProfile(), s).verdict == PossessionVerdict::kContested);
  }
}

TEST_CASE("our goalie nearest the ball is ignored", "[predict][possession]") {
  const Params params = Params::defaults();
  // Our goalie 0.3 m behind the ball, facing away (so not holding it); our field robot 3 m away;
  // their robot 1.5 m away.
  WorldState s = stateWith({-4, 0}, {0, 0},
                           {robot(TeamColor::kBlue, 0, {-4.3, 0}, {0, 0}, 3.14159),
                            robot(TeamColor::kBlue, 4, {-1, 0}), robot(TeamColor::kYellow, 9, {-4, 1.5})});
  const PossessionResult with_goalie = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(with_goalie.verdict == PossessionVerdict::kOurs);
  CHECK(with_goalie.our_best->id == 0);

  s.robots[0].goalie = true;
  const PossessionResult r = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(r.verdict == PossessionVerdict::kTheirs);
  REQUIRE(r.our_best);
  CHECK(r.our_best->id == 4);
  CHECK(r.our_best->time == approx(restToRest(3.0), 1e-6));
  CHECK(r.their_best->time == approx(restToRest(1.5), 1e-6));

  SECTION("a team with only its goalie has no best robot") {
    WorldState only = s;
    only.robots.erase(only.robots.begin() + 1);
    const PossessionResult o = predictPossession(params, params.possession, defaultProfile(), only);
    CHECK_FALSE(o.our_best);
    CHECK(o.verdict == PossessionVerdict::kTheirs);
  }
}

TEST_CASE("the ball resting at an opponent's dribbler is theirs-controlled", "[predict][possession]") {
  const Params params = Params::defaults();
  // Their robot at (2, 0) facing −x; the ball 5 mm in front of its front (radius 0.09 + ball 0.0215).
  const double gap = 0.005;
  const Vec2 ball(2 - 0.09 - 0.0215 - gap, 0);
  WorldState s = stateWith(ball, {0, 0},
                           {robot(TeamColor::kYellow, 6, {2, 0}, {0, 0}, 3.14159265),
                            robot(TeamColor::kBlue, 1, {ball.x() - 0.17, 0.0}, {0, 0}, 0.0)});
  // Our robot faces the ball 0.17 m away: its front is 0.0585 m short, past hold_distance (0.04).
  const PossessionResult r = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(r.verdict == PossessionVerdict::kTheirsControlled);
  REQUIRE(r.their_holder);
  CHECK(r.their_holder->id == 6);
  CHECK_FALSE(r.our_holder);
  REQUIRE(r.their_best);
  CHECK(r.their_best->id == 6);

  SECTION("beside the robot, past hold_angle, it is free") {
    WorldState side = s;
    side.robots[0].orientation = 3.14159265 - (params.possession.hold_angle + 0.05);
    CHECK(predictPossession(params, params.possession, defaultProfile(), side).verdict != PossessionVerdict::kTheirsControlled);
  }
  SECTION("a ball kicked off the dribbler is free") {
    WorldState kicked = s;
    kicked.ball->vel = {-(params.possession.hold_relative_speed + 0.5), 0};
    CHECK(predictPossession(params, params.possession, defaultProfile(), kicked).verdict != PossessionVerdict::kTheirsControlled);
  }
  SECTION("the same at our dribbler is ours-controlled, at both contested") {
    WorldState ours = s;
    ours.ours = TeamColor::kYellow;  // the holder's team is ours now
    CHECK(predictPossession(params, params.possession, defaultProfile(), ours).verdict == PossessionVerdict::kOursControlled);
    CHECK(predictPossession(params, params.possession, defaultProfile(), swapTeams(s)).verdict == PossessionVerdict::kTheirsControlled);
    WorldState both = s;
    both.robots[1] = robot(TeamColor::kBlue, 1, {ball.x() - 0.09 - 0.0215 - gap, 0}, {0, 0}, 0.0);
    CHECK(predictPossession(params, params.possession, defaultProfile(), both).verdict == PossessionVerdict::kContested);
  }
}

TEST_CASE("holdsBall checks distance and angle and relative speed", "[predict][possession]") {
  const Params params = Params::defaults();
  const PossessionParams& p = params.possession;
  const RobotState r = robot(TeamColor::kBlue, 0, {0, 0}, {1, 0}, 0.0);
  const double front = params.field.robot_radius + params.field.ball_radius;  // ball centre touching the front
  CHECK(holdsBall(p, params.field, r, BallState{{front, 0}, {1, 0}}));
  CHECK(holdsBall(p, params.field, r, BallState{{front + p.hold_distance - 1e-6, 0}, {1, 0}}));
  CHECK_FALSE(holdsBall(p, params.field, r, BallState{{front + p.hold_distance + 1e-6, 0}, {1, 0}}));
  const double inside = p.hold_angle - 0.01, outside = p.hold_angle + 0.01;
  CHECK(holdsBall(p, params.field, r, BallState{front * Vec2(std::cos(inside), std::sin(inside)), {1, 0}}));
  CHECK_FALSE(holdsBall(p, params.field, r, BallState{front * Vec2(std::cos(outside), std::sin(outside)), {1, 0}}));
  CHECK_FALSE(holdsBall(p, params.field, r, BallState{{-front, 0}, {1, 0}}));  // behind it
  CHECK(holdsBall(p, params.field, r, BallState{{front, 0}, {1 + p.hold_relative_speed - 1e-6, 0}}));
  CHECK_FALSE(holdsBall(p, params.field, r, BallState{{front, 0}, {1 + p.hold_relative_speed + 1e-6, 0}}));
}

TEST_CASE("no ball or no robots is none", "[predict][possession]") {
  const Params params = Params::defaults();
  WorldState s = stateWith({0, 0}, {0, 0}, {robot(TeamColor::kBlue, 1, {1, 1})});
  s.ball.reset();
  const PossessionResult no_ball = predictPossession(params, params.possession, defaultProfile(), s);
  CHECK(no_ball.verdict == PossessionVerdict::kNone);
  CHECK_FALSE(no_ball.our_best);
  WorldState empty = stateWith({0, 0}, {1, 0}, {});
  CHECK(predictPossession(params, params.possession, defaultProfile(), empty).verdict == PossessionVerdict::kNone);
  WorldState only_theirs = stateWith({0, 0}, {1, 0}, {robot(TeamColor::kYellow, 2, {3, 3})});
  CHECK(predictPossession(params, params.possession, defaultProfile(), only_theirs).verdict == PossessionVerdict::kTheirs);
}

TEST_CASE("an opponent profile's delay and limits and method count", "[predict][possession]") {
  const Params params = Params::defaults();
  const WorldState s = stateWith({0, 0}, {0, 0}, {robot(TeamColor::kBlue, 1, {-3, 0}), robot(TeamColor::kYellow, 2, {2, 0})});
  OpponentProfile p = defaultProfile();
  const double t0 = predictPossession(params, params.possession, p, s).their_best->time;
  CHECK(t0 == approx(restToRest(2.0), 1e-6));
  // A ball at rest and a robot at rest: the delay adds to the time, nothing else changes.
  p.reaction_delay = 0.25;
  const PossessionResult delayed = predictPossession(params, params.possession, p, s);
  CHECK(delayed.their_best->time == approx(t0 + 0.25, 1e-9));
  CHECK(delayed.their_best->delay == 0.25);
  // Half the acceleration: the triangle 2·sqrt(2/1.75) = 2.13809 s.
  p.reaction_delay = 0;
  p.robot.a_max = 1.75;
  CHECK(predictPossession(params, params.possession, p, s).their_best->time == approx(2.0 * std::sqrt(2.0 / 1.75), 1e-6));
  // An intercept-only team reports interception.
  const OpponentProfile slow = loadOpponentProfile("slow-intercept");
  CHECK(slow.mode == PredictMode::kIntercept);
  const WorldState moving = stateWith({0, 0}, {0, 1.5}, {robot(TeamColor::kBlue, 1, {-3, 0}), robot(TeamColor::kYellow, 2, {0, -1})});
  CHECK(predictPossession(params, params.possession, slow, moving).their_best->result.mode == PredictMode::kIntercept);

  SECTION("during the delay a moving robot coasts and the ball rolls on") {
    OpponentProfile d = defaultProfile();
    d.reaction_delay = 0.2;
    WorldState m = moving;
    m.robots[1].vel = {0.5, 0};
    const PossessionResult r = predictPossession(params, params.possession, d, m);
    REQUIRE(r.their_best);
    CHECK(r.their_best->scenario.robot_pos.x() == approx(0.1, 1e-12));
    CHECK(r.their_best->scenario.ball_pos.y() == approx(predictBallPosition(params.ball, {0, 0}, {0, 1.5}, 0.2).y(), 1e-12));
    CHECK(r.their_best->time == approx(0.2 + r.their_best->result.time, 1e-12));
  }
}

TEST_CASE("the built-in opponent profiles load and bad profiles are refused", "[predict][possession]") {
  const std::vector<std::string_view> names = opponentProfileNames();
  REQUIRE(names.size() >= 3);
  CHECK(std::find(names.begin(), names.end(), "default") != names.end());
  for (std::string_view name : names) {
    const OpponentProfile p = loadOpponentProfile(std::string(name));
    CHECK(p.name == name);
    CHECK(p.robot.v_max > 0);
    CHECK_FALSE(p.description.empty());
  }
  const OpponentProfile d = loadOpponentProfile("default");
  const Params params = Params::defaults();
  CHECK(d.robot.v_max == params.robot.v_max);  // as good as we are
  CHECK(d.robot.a_max == params.robot.a_max);
  CHECK(d.reaction_delay == 0);
  CHECK(d.mode == PredictMode::kBest);

  const auto error = [](const char* text) {
    try {
      opponentProfileFromJson(nlohmann::json::parse(text), "x", "p.json: ");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 3}, "reaction_delay": -1, "mode": "best"})") ==
        "p.json: reaction_delay: expected a number >= 0, got -1");
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 3}, "reaction_delay": 0, "mode": "chase"})") ==
        "p.json: mode: expected \"best\", \"pursuit\" or \"intercept\", got \"chase\"");
  CHECK(error(R"({"robot": {"v_max": 0, "a_max": 3}, "reaction_delay": 0, "mode": "best"})") ==
        "p.json: robot.v_max: expected a positive number, got 0");
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 3}, "mode": "best"})") == "p.json: reaction_delay: missing key");
  // The bounds of core/bounds.hpp: limits near 0 made every time infinite (an SSL_DEMAND).
  CHECK(error(R"({"robot": {"v_max": 1e-300, "a_max": 1e-300}, "reaction_delay": 0, "mode": "best"})") ==
        "p.json: robot.v_max: expected at least 0.01 m/s, got 1e-300");
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 1e-300}, "reaction_delay": 0, "mode": "best"})") ==
        "p.json: robot.a_max: expected at least 0.01 m/s^2, got 1e-300");
  CHECK(error(R"({"robot": {"v_max": 21, "a_max": 3}, "reaction_delay": 0, "mode": "best"})") ==
        "p.json: robot.v_max: expected at most 20 m/s, got 21");
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 3}, "reaction_delay": 11, "mode": "best"})") ==
        "p.json: reaction_delay: expected at most 10 s, got 11");
  CHECK(error(R"({"robot": {"v_max": 3, "a_max": 3}, "reaction_delay": 0, "mode": "best", "speed": 1})") ==
        "p.json: speed: unknown key (a profile has: description, robot, reaction_delay, mode)");
  CHECK_THROWS_WITH(loadOpponentProfile("nobody"),
                    Catch::StartsWith("--opponent nobody: unknown profile (built in: default, fast, slow-intercept"));
  CHECK_THROWS_WITH(loadOpponentProfile("/nonexistent/p.json"),
                    "--opponent /nonexistent/p.json: cannot read the file: No such file or directory");
}

TEST_CASE("goalies come from the referee else from the fallback", "[predict][possession]") {
  WorldState s = stateWith({0, 0}, {0, 0},
                           {robot(TeamColor::kBlue, 0, {-5, 0}), robot(TeamColor::kBlue, 1, {-4, 0}),
                            robot(TeamColor::kYellow, 0, {5, 0}), robot(TeamColor::kYellow, 3, {4, 0})});
  WorldState fallback_only = s;
  markGoalies(fallback_only, GoalieIds{3, 1});
  CHECK_FALSE(fallback_only.robots[0].goalie);
  CHECK(fallback_only.robots[1].goalie);
  CHECK(fallback_only.robots[3].goalie);
  s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "NORMAL_START", 0, -1};  // yellow's goalkeeper 0, blue unknown
  markGoalies(s, GoalieIds{3, 1});
  CHECK(s.robots[2].goalie);        // yellow 0, from the referee
  CHECK_FALSE(s.robots[3].goalie);  // not yellow 3, the fallback
  CHECK(s.robots[1].goalie);        // blue 1, the fallback where the referee knows none
}

TEST_CASE("validatePossessionState refuses what possession cannot read", "[predict][possession]") {
  const FieldGeometry field = Params::defaults().field;
  WorldState s = stateWith({0, 0}, {0, 0}, {robot(TeamColor::kBlue, 1, {0, 1}), robot(TeamColor::kBlue, 1, {1, 1})});
  CHECK_THROWS_WITH(validatePossessionState(s, field, "s: "), "s: robots[1]: blue robot 1 appears twice (also robots[0])");
  s.robots[1].team = TeamColor::kYellow;
  CHECK_NOTHROW(validatePossessionState(s, field, "s: "));
  s.robots[1].id = 16;
  CHECK_THROWS_WITH(validatePossessionState(s, field, "s: "), "s: robots[1].id: expected an integer in 0..15, got 16");
  s.robots[1].id = 2;
  s.robots[1].vel.x() = std::nan("");
  CHECK_THROWS_WITH(validatePossessionState(s, field, "s: "), "s: robots[1].vel: expected finite numbers, got nan,0");
  s.robots[1].vel.x() = 0;
  // Checked against the field as predict is, with the world state's 10 x the field: a robot at
  // 1e308 m used to give "theirs" at a -nan time.
  s.robots[1].pos = {1e308, 0};
  CHECK_THROWS_WITH(validatePossessionState(s, field, "s: "), Catch::StartsWith("s: robots[1].pos: 1e+308,0 m is outside"));
  s.robots[1].pos = {1, 1};
  s.ours.reset();
  CHECK_THROWS_WITH(validatePossessionState(s, field, "s: "), Catch::StartsWith("s: ours: missing key"));
}

TEST_CASE("possession at the corners of the bounds is finite", "[predict][possession][bounds]") {
  // Robots at the far corners of 10 x the field, at 20 m/s, an opponent at the slowest limits and
  // the longest delay: every time finite.
  const Params params = Params::defaults();
  OpponentProfile slow = loadOpponentProfile("default");
  slow.robot = RobotParams{kSpeedLimitRange_mps.lo, kAccelerationRange_mps2.lo};
  slow.reaction_delay = 10;
  const WorldState s = stateWith({6.5, 4.7}, {-12, 16},
                                 {RobotState{TeamColor::kBlue, 1, {-66, -48}, {20, 0}, 0, 1000, false},
                                  RobotState{TeamColor::kBlue, 2, {66, 48}, {0, -20}, 0, 0, false},
                                  RobotState{TeamColor::kYellow, 1, {-66, 48}, {-20, 0}, 0, 0, false},
                                  RobotState{TeamColor::kYellow, 2, {0, 0}, {0, 20}, 0, 0, false}});
  REQUIRE_NOTHROW(validatePossessionState(s, params.field, ""));
  for (bool all : {false, true}) {
    PossessionOptions options;
    options.all_robots = all;
    const PossessionResult r = predictPossession(params, params.possession, slow, s, options);
    REQUIRE(r.our_best);
    REQUIRE(r.their_best);
    CHECK(std::isfinite(r.our_best->time));
    CHECK(std::isfinite(r.their_best->time));
    CHECK(allFinite(r.their_best->result.point));
  }
}

TEST_CASE("the lower bound never exceeds a prediction (seeded sweep)", "[predict][possession][property]") {
  const Params params = Params::defaults();
  std::mt19937_64 rng(test::propertySeed(909));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const PredictParams base = params;
  const int n = propertyCount(3000);
  for (int i = 0; i < n; ++i) {
    PursuitScenario sc = test::randomScenario(rng);
    PredictParams pp = base;
    if (i % 3 == 1) sc.robot_vel *= 2.0;  // up to 4 m/s: starts over v_max
    if (i % 5 == 2) sc.ball_vel = Vec2::Zero();
    if (i % 7 == 3) {  // other limits, as an opponent profile gives
      pp.robot.v_max = 1.0 + 3.0 * unit(rng);
      pp.robot.a_max = 1.0 + 4.0 * unit(rng);
    }
    for (PredictMode mode : {PredictMode::kPursuit, PredictMode::kIntercept, PredictMode::kBest}) {
      const double bound = catchTimeLowerBound(pp, sc, mode);
      for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kScan}) {
        if (method == SearchMethod::kScan && i % 10 != 0) continue;  // the scan is slow: a tenth
        const double t = predict(pp, sc, mode, method).time;
        CAPTURE(i, toString(mode), toString(method), sc.ball_pos, sc.ball_vel, sc.robot_pos, sc.robot_vel);
        CHECK(std::isfinite(bound));
        CHECK(bound >= 0);
        CHECK(bound <= t + 1e-9);
      }
    }
  }
}

TEST_CASE("pruned predictions give the same verdict and best robots as predicting every robot (seeded sweep)",
          "[predict][possession][property]") {
  const Params params = Params::defaults();
  const std::vector<WorldState> states =
      test::randomWorldStates(static_cast<std::size_t>(propertyCount(400)), test::propertySeed(31));
  for (const OpponentProfile& opponent : {loadOpponentProfile("default"), loadOpponentProfile("slow-intercept"),
                                          loadOpponentProfile("fast")}) {
    int pruned_work = 0, full_work = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const PossessionResult fast = predictPossession(params, params.possession, opponent, states[i]);
      const PossessionResult all = predictPossession(params, params.possession, opponent, states[i], PossessionOptions{true, SearchMethod::kFast});
      CAPTURE(opponent.name, i);
      CHECK(fast.verdict == all.verdict);
      REQUIRE(fast.our_best);
      REQUIRE(all.our_best);
      REQUIRE(fast.their_best);
      REQUIRE(all.their_best);
      CHECK(fast.our_best->id == all.our_best->id);
      CHECK(fast.our_best->time == all.our_best->time);
      CHECK(fast.our_best->result.mode == all.our_best->result.mode);
      CHECK(fast.their_best->id == all.their_best->id);
      CHECK(fast.their_best->time == all.their_best->time);
      CHECK(all.robots.size() == 20);  // 11 a side, goalies left out
      pruned_work += fast.predictions;
      full_work += all.predictions;
    }
    // The point of pruning: far fewer predictions than two per robot.
    CHECK(pruned_work < full_work / 2);
  }
}

TEST_CASE("a batch gives each state's result in order and the same on 1 and 2 threads", "[predict][possession]") {
  const Params params = Params::defaults();
  const std::vector<WorldState> states = test::randomWorldStates(200, 5);
  const auto one = predictPossessionBatch(params, params.possession, defaultProfile(), states, {}, 1);
  const auto two = predictPossessionBatch(params, params.possession, defaultProfile(), states, {}, 2);
  REQUIRE(one.size() == states.size());
  REQUIRE(two.size() == states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    CAPTURE(i);
    const PossessionResult single = predictPossession(params, params.possession, defaultProfile(), states[i]);
    CHECK(one[i].verdict == single.verdict);
    CHECK(two[i].verdict == single.verdict);
    CHECK(two[i].our_best->time == single.our_best->time);
    CHECK(two[i].their_best->id == single.their_best->id);
  }
}

TEST_CASE("verdict names", "[predict][possession]") {
  CHECK(toString(PossessionVerdict::kNone) == "none");
  CHECK(toString(PossessionVerdict::kOurs) == "ours");
  CHECK(toString(PossessionVerdict::kTheirs) == "theirs");
  CHECK(toString(PossessionVerdict::kContested) == "contested");
  CHECK(toString(PossessionVerdict::kOursControlled) == "ours-controlled");
  CHECK(toString(PossessionVerdict::kTheirsControlled) == "theirs-controlled");
}

}  // namespace ssl
