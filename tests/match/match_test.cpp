// One match on the built-in simulator (match/match.hpp): the chaser baseline scores against a team
// that stands still, the match is deterministic, the report adds up.
#include "ssltool/match/match.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/strategy/baseline_ai.hpp"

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

}  // namespace
}  // namespace ssl
