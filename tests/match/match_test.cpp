// One match on the built-in simulator (match/match.hpp): the chaser baseline scores against a team
// that stands still, the match is deterministic, the report adds up.
#include "ssltool/match/match.hpp"
#include "ssltool/match/match_series.hpp"

#include <catch2/catch.hpp>
#include <array>
#include <vector>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/strategy/baseline_ai.hpp"
#include "ssltool/strategy/skills.hpp"
#include "ssltool/strategy/ssltool_ai.hpp"

namespace ssl {
namespace {

MatchConfig matchConfig(const Params& p, double duration, std::uint64_t seed) {
  MatchConfig c;
  c.simulation.sim = p.sim;
  c.simulation.robot = p.robot;
  c.simulation.ball = p.ball;
  c.simulation.field = p.field;
  c.simulation.cameras = simCameraConfig(p.field, seed);
  c.simulation.referee = p.referee;
  c.simulation.duration = duration;
  c.tracker = p.tracker;
  return c;
}

// Blue defends −x (RefereeSetup's default, kickoffPlacement's): it attacks +x.
constexpr TeamSide kBlue{TeamColor::kBlue, 1};
constexpr TeamSide kYellow{TeamColor::kYellow, -1};

TEST_CASE("the chaser scores against a team standing still, and the match is deterministic", "[match]") {
  const Params p = Params::defaults();
  const MatchConfig config = matchConfig(p, 40, 3);
  const SimPlacement placement = kickoffPlacement(p.field, robotsPerTeam(p.field));
  auto play = [&] {
    auto blue = makeChaserAi(kBlue, p.field, p.robot);
    auto yellow = makeIdleAi(kYellow);
    return playMatch(config, placement, *blue, *yellow);
  };
  const MatchReport a = play();
  INFO("score blue " << a.blue.score << " : " << a.yellow.score << " yellow; " << a.stage << " " << a.command);
  CHECK(a.blue.score >= 1);
  CHECK(a.yellow.score == 0);
  CHECK(a.winner == "blue");
  CHECK(a.blue.name == "chaser");
  CHECK(a.yellow.name == "idle");
  CHECK(a.duration_s == 40);
  // One frame at 75 Hz from the first vision on, less the first frame or two before anything is seen.
  CHECK(a.blue.frame_ms.frames >= 2990);
  CHECK(a.blue.frame_ms.frames <= 3000);
  CHECK(a.blue.frame_ms.p50 <= a.blue.frame_ms.p99);
  CHECK(a.blue.frame_ms.p99 <= a.blue.frame_ms.max);
  const MatchReport b = play();
  CHECK(b.blue.score == a.blue.score);
  CHECK(b.blue.fouls_total == a.blue.fouls_total);
  CHECK(b.yellow.fouls_total == a.yellow.fouls_total);
}

TEST_CASE("the report counts the shots that scored and gives the possession shares", "[match]") {
  const Params p = Params::defaults();
  MatchConfig config = matchConfig(p, 40, 3);
  config.possession = MatchPossession{p, p.possession};
  const SimPlacement placement = kickoffPlacement(p.field, robotsPerTeam(p.field));
  auto blue = makeChaserAi(kBlue, p.field, p.robot);
  auto yellow = makeIdleAi(kYellow);
  const MatchReport r = playMatch(config, placement, *blue, *yellow);
  REQUIRE(r.blue.score >= 1);
  // Every goal of chaser's comes from one of its shots, each counted once.
  CHECK(r.blue.shots.completed >= 1);
  CHECK(r.blue.shots.completed <= r.blue.score);
  CHECK(r.blue.shots.attempted > r.blue.shots.completed);
  CHECK(r.blue.passes.attempted == 0);
  CHECK(r.yellow.shots.attempted == 0);
  CHECK(r.yellow.passes.attempted == 0);
  int blue_kicks = 0;
  for (std::size_t k = 0; k < r.kicks.size(); ++k) {
    CHECK(r.kicks[k].team == TeamColor::kBlue);
    if (k > 0) CHECK(r.kicks[k].t >= r.kicks[k - 1].t);
    ++blue_kicks;
  }
  CHECK(blue_kicks == r.blue.shots.attempted);
  // The chaser reaches the ball first against robots that stand.
  CHECK(r.blue.possession > 0.5);
  CHECK(r.yellow.possession < 0.5 * r.blue.possession);
  CHECK(r.blue.possession + r.yellow.possession <= 1.0);
  // Without the possession config, no shares.
  config.possession.reset();
  auto blue2 = makeChaserAi(kBlue, p.field, p.robot);
  auto yellow2 = makeIdleAi(kYellow);
  const MatchReport q = playMatch(config, placement, *blue2, *yellow2);
  CHECK(q.blue.possession == 0);
  CHECK(q.blue.shots.completed == r.blue.shots.completed);
}

/// Blue's robot 1 passes to robot 2 (which waits with its dribbler on); the rest stand.
class PassOnceAi final : public TeamAi {
 public:
  explicit PassOnceAi(const Params& p) : context_{p.field, kBlue, p.robot, p.strategy, p.pass} {}
  std::string_view name() const override { return "pass-once"; }
  std::vector<RobotOrder> decide(const WorldState& state) override {
    std::vector<RobotOrder> orders;
    const RobotState* a = nullptr;
    const RobotState* b = nullptr;
    for (const RobotState& r : state.robots) {
      if (r.team != TeamColor::kBlue) continue;
      if (r.id == 1) a = &r;
      if (r.id == 2) b = &r;
    }
    // After the referee's kick-off placement (the ball to the centre mark, about 1 s into the first STOP).
    if (!a || !b || !state.ball || state.t < 1.5) return orders;
    MotionLimits limits;
    limits.v_max = 2;
    limits.robot_clearance = context_.params.robot_clearance;
    if (!kicked_) {
      RobotOrder o = kickThrough(context_, state, *a, b->pos, 3.0, limits);
      o.intent = KickIntent::kPass;
      kicked_ = state.ball->vel.norm() > 1.0;
      orders.push_back(o);
    }
    orders.push_back(receiveBall(context_, state, *b, b->pos, limits));
    return orders;
  }

 private:
  SkillContext context_;
  bool kicked_ = false;
};

TEST_CASE("a pass completes when a team-mate is the next to touch the ball", "[match]") {
  const Params p = Params::defaults();
  MatchConfig config = matchConfig(p, 12, 5);
  SimPlacement placement;
  placement.ball_p_F = {0, 0};
  placement.robots = {{TeamColor::kBlue, 1, {-0.6, 0}, 0}, {TeamColor::kBlue, 2, {2.5, 0.05}, kPi},
                      {TeamColor::kYellow, 0, {5.5, 0}, kPi}};
  PassOnceAi blue(p);
  auto yellow = makeIdleAi(kYellow);
  const MatchReport r = playMatch(config, placement, blue, *yellow);
  REQUIRE(r.blue.passes.attempted >= 1);
  REQUIRE_FALSE(r.kicks.empty());
  CHECK(r.kicks.front().intent == KickIntent::kPass);
  CHECK(r.kicks.front().id == 1);
  CHECK(r.kicks.front().completed);
  CHECK(r.blue.passes.completed >= 1);
  CHECK(r.blue.passes.completed <= r.blue.passes.attempted);
}

TEST_CASE("a match needs the referee and a sane AI rate", "[match]") {
  const Params p = Params::defaults();
  MatchConfig config = matchConfig(p, 1, 1);
  const SimPlacement placement = kickoffPlacement(p.field, 2);
  auto blue = makeIdleAi(kBlue);
  auto yellow = makeIdleAi(kYellow);
  config.ai_rate = 0;
  CHECK_THROWS_AS(playMatch(config, placement, *blue, *yellow), InputError);
  config.ai_rate = 75;
  config.simulation.referee.reset();
  CHECK_THROWS_AS(playMatch(config, placement, *blue, *yellow), InputError);
}

TEST_CASE("the Wilson interval of 45 wins in 50 is [0.7864, 0.9565]; none without matches", "[match]") {
  // By hand: p = 0.9, z² = 3.8416, z²/n = 0.076832; centre (0.9 + 0.038416) / 1.076832 = 0.871453,
  // half 1.96 · sqrt(0.0018 + 0.00038416) / 1.076832 = 0.085065.
  const auto ci = wilsonInterval(45, 50);
  CHECK(ci[0] == Approx(0.786388).margin(1e-5));
  CHECK(ci[1] == Approx(0.956518).margin(1e-5));
  CHECK(wilsonInterval(0, 0) == std::array<double, 2>{0, 1});
  const auto none = wilsonInterval(0, 10);
  CHECK(none[0] == 0);
  CHECK(none[1] == Approx(0.2775).margin(1e-4));  // 3.8416 / 13.8416
}

TEST_CASE("a series: match k plays seed first + k, the reports do not depend on the jobs, the summary adds up", "[match]") {
  Params p = Params::defaults();
  const MatchConfig config = matchConfig(p, 8, 1);
  const SimPlacement placement = kickoffPlacement(p.field, 3);
  const TeamFactory chaser = [&] { return makeChaserAi(kBlue, p.field, p.robot); };
  const TeamFactory chaser_yellow = [&] { return makeChaserAi(kYellow, p.field, p.robot); };
  const std::vector<MatchReport> one = playSeries(config, placement, 5, 4, 1, chaser, chaser_yellow);
  const std::vector<MatchReport> two = playSeries(config, placement, 5, 4, 2, chaser, chaser_yellow);
  REQUIRE(one.size() == 4);
  for (std::size_t k = 0; k < one.size(); ++k) {
    CHECK(one[k].blue.score == two[k].blue.score);
    CHECK(one[k].yellow.score == two[k].yellow.score);
    CHECK(one[k].blue.fouls_total == two[k].blue.fouls_total);
  }
  // Match 1 of the series is the match of seed 6 alone.
  MatchConfig single = config;
  single.simulation.cameras.seed = 6;
  auto b = chaser();
  auto y = chaser_yellow();
  const MatchReport alone = playMatch(single, placement, *b, *y);
  CHECK(alone.blue.fouls_total == one[1].blue.fouls_total);
  CHECK(alone.yellow.fouls_total == one[1].yellow.fouls_total);
  const SeriesSummary s = summariseSeries(one);
  CHECK(s.wins + s.draws + s.losses == 4);
  int goals_for = 0;
  for (const MatchReport& m : one) goals_for += m.blue.score;
  CHECK(s.goals_for == goals_for);
  CHECK(s.win_rate == Approx(s.wins / 4.0));
  CHECK_THROWS_AS(playSeries(config, placement, 1, 0, 1, chaser, chaser_yellow), InputError);
}

}  // namespace
}  // namespace ssl

namespace ssl {
namespace {

TEST_CASE("the ssltool AI plays chaser on Division B: no foul of ours in STOP, at their free kicks or in our defence area", "[match]") {
  ParamsSource source;
  source.division = "B";
  const Params p = loadParams(source);
  const SimPlacement placement = kickoffPlacement(p.field, robotsPerTeam(p.field));
  for (std::uint64_t seed : {1, 2}) {
    CAPTURE(seed);
    const MatchConfig config = matchConfig(p, 60, seed);
    auto blue = makeSsltoolAi({TeamColor::kBlue, 1}, p.field, p.robot, p.strategy, p.pass);
    auto yellow = makeChaserAi({TeamColor::kYellow, -1}, p.field, p.robot);
    const MatchReport r = playMatch(config, placement, *blue, *yellow);
    CHECK(r.blue.name == "ssltool");
    CHECK(r.blue.frame_ms.frames >= 4400);
    // The rules of issue #19's point 3 that the referee counts: none broken over a whole match.
    // (Not asserted, see the note: the ball-speed fouls, 0 to 3 a match, where a kick
    // at 6 m/s leaves faster with the robot's own speed, and who wins: chaser, most matches.)
    CHECK(r.blue.fouls.count(TeamColor::kBlue, FoulKind::kStopSpeed) == 0);
    CHECK(r.blue.fouls.count(TeamColor::kBlue, FoulKind::kStopBallDistance) == 0);
    CHECK(r.blue.fouls.count(TeamColor::kBlue, FoulKind::kFreeKickDistance) == 0);
    CHECK(r.blue.fouls.count(TeamColor::kBlue, FoulKind::kDefenderInDefenseArea) == 0);
  }
}

}  // namespace
}  // namespace ssl
