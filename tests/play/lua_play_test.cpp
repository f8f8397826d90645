// The Lua plays (play/lua_play.hpp): data/plays/pass.lua passes on the simulator, the world table, the
// skills against the C++ skills on the same state, the rules the binding keeps, the errors (a file
// that does not compile, an error in play(), an endless loop, a memory bomb) and the sandbox.
#include "ssltool/play/lua_play.hpp"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "ssltool/core/error.hpp"
#include "ssltool/match/match.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/sim/simulation.hpp"
#include "ssltool/strategy/baseline_ai.hpp"
#include "ssltool/strategy/motion.hpp"
#include "ssltool/strategy/skills.hpp"
#include "support/input_error.hpp"
#include "support/robot_state.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

using test::TempDir;

constexpr TeamSide kBlue{TeamColor::kBlue, 1};

/// Writes `text` to `name` in `dir`: its path.
std::string writePlay(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir.path() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::unique_ptr<TeamAi> loadPlay(const std::string& path, const Params& p, const LuaPlayLimits& limits = {}) {
  return makeLuaPlayAi(path, kBlue, p.field, p.robot, p.strategy, p.pass, limits);
}

using test::robot;

/// Blue's goalie 0 and players 1, 2, yellow's 0 and 3; the ball 0.3 m ahead of blue 1 (no referee: play).
WorldState handMadeState() {
  WorldState s;
  s.t = 12.5;
  s.ours = TeamColor::kBlue;
  s.ball = BallState{{-0.7, 0.2}, {0.4, -0.1}};
  s.robots = {robot(TeamColor::kBlue, 2, {1.5, 1.2}, {0.1, 0.2}, 0.5), robot(TeamColor::kBlue, 0, {-5.7, 0}),
              robot(TeamColor::kBlue, 1, {-1.0, 0.2}, {0, 0}, 0.1), robot(TeamColor::kYellow, 3, {2.0, -1.0}),
              robot(TeamColor::kYellow, 0, {5.7, 0.1})};
  s.robots[1].goalie = true;
  s.robots[4].goalie = true;
  return s;
}

/// The order for robot `id` in `orders`, if any.
std::optional<RobotOrder> orderOf(const std::vector<RobotOrder>& orders, int id) {
  for (const RobotOrder& o : orders)
    if (o.id == id) return o;
  return std::nullopt;
}

/// Same order, field by field (the binding calls the same C++ code: exact).
void checkSame(const std::optional<RobotOrder>& got, const RobotOrder& expected) {
  REQUIRE(got);
  CHECK(got->id == expected.id);
  CHECK(got->v_F.x() == expected.v_F.x());
  CHECK(got->v_F.y() == expected.v_F.y());
  CHECK(got->omega == expected.omega);
  CHECK(got->kick_speed == expected.kick_speed);
  CHECK(got->chip == expected.chip);
  CHECK(got->dribbler == expected.dribbler);
}

/// `order` with the C++ AI's kick cap (skills.hpp's kickSpeedWithin), which the binding applies too.
RobotOrder kickCapped(RobotOrder order, const RobotState& self, const Params& p) {
  const SkillContext context{p.field, kBlue, p.robot, p.strategy, p.pass};
  if (order.kick_speed > 0) order.kick_speed = kickSpeedWithin(context, self, order, order.kick_speed);
  return order;
}

/// The limits the binding documents for normal play.
MotionLimits playLimits(const Params& p, bool goalie) {
  MotionLimits limits;
  limits.v_max = p.robot.v_max;
  limits.robot_clearance = p.strategy.robot_clearance;
  limits.avoid_defense_area = !goalie;
  return limits;
}

class NoSink final : public SimulationSink {
 public:
  void message(const SimMessage&) override {}
  void truth(const SimTruth&) override {}
};

TEST_CASE("data/plays/pass.lua: robot A passes, robot B receives the ball, then shoots, on the simulator",
          "[play][lua]") {
  const Params p = Params::defaults();
  SimulationConfig config;
  config.sim = p.sim;
  config.robot = p.robot;
  config.ball = p.ball;
  config.field = p.field;
  config.cameras = simCameraConfig(p.field, 1);
  // Blue attacks +x: its goalie 0 at its goal, A = 1 nearest the ball, B = 2 ahead (2.1 m from the
  // ball); a yellow robot standing far off.
  SimPlacement placement;
  placement.ball_p_F = {-0.75, 0};
  placement.robots = {{TeamColor::kBlue, 0, {-5.8, 0}, 0},
                      {TeamColor::kBlue, 1, {-1.2, 0.1}, 0},
                      {TeamColor::kBlue, 2, {1.0, 1.2}, 0},
                      {TeamColor::kYellow, 0, {4.0, -2.5}, std::numbers::pi}};
  Simulation sim(config, placement);
  auto ai = loadPlay(SSL_SOURCE_DIR "/data/plays/pass.lua", p);
  CHECK(ai->name() == "pass");
  NoSink sink;
  std::optional<double> a_kicked, b_touched, b_kicked;
  std::vector<int> touchers;  // who touched the ball last, in turn: blue's ids, yellow's 100 + id
  for (int k = 1; k <= 75 * 10 && !b_kicked; ++k) {
    const double t = k / kSimFrameRate;
    sim.advanceTo(t, sink);
    if (const std::optional<Touch> touch = sim.world().lastTouch()) {
      const int toucher = touch->team == TeamColor::kBlue ? touch->id : 100 + touch->id;
      if (touchers.empty() || touchers.back() != toucher) touchers.push_back(toucher);
      if (a_kicked && touch->team == TeamColor::kBlue && touch->id == 2 && touch->t > *a_kicked && !b_touched)
        b_touched = touch->t;
    }
    for (const SimRobot& r : sim.world().robots()) {
      if (r.team == TeamColor::kBlue && r.id == 1 && r.flat_kicks > 0 && !a_kicked) a_kicked = t;
      if (r.team == TeamColor::kBlue && r.id == 2 && r.flat_kicks > 0 && b_touched) b_kicked = t;
    }
    WorldState state = sim.world().truth();
    for (RobotState& r : state.robots) r.goalie = r.team == TeamColor::kBlue && r.id == 0;
    const std::vector<RobotOrder> orders = ai->decide(state);
    for (const SimRobot& r : sim.world().robots()) {
      if (r.team != TeamColor::kBlue) continue;
      RobotCommand c;
      c.frame = RobotCommand::Frame::kGlobal;
      if (const std::optional<RobotOrder> o = orderOf(orders, r.id)) {
        c.velocity = o->v_F;
        c.angular_velocity = o->omega;
        if (o->kick_speed > 0) c.kick = KickCommand{o->kick_speed, o->chip, std::nullopt};
        c.dribbler = o->dribbler;
      }
      sim.setCommand({TeamColor::kBlue, r.id}, c);
    }
  }
  INFO("A kicked at " << a_kicked.value_or(-1) << " s, B touched at " << b_touched.value_or(-1) << " s, B kicked at "
                      << b_kicked.value_or(-1) << " s");
  REQUIRE(a_kicked);
  REQUIRE(b_touched);
  CHECK(*b_touched - *a_kicked < 3.0);  // a 2 m pass at >= 2.5 m/s, slowing
  CHECK(b_kicked);
  // The ball went from A to B with no one between: the last touchers 1 then 2 (the goalie never).
  REQUIRE(touchers.size() >= 2);
  CHECK(touchers[0] == 1);
  CHECK(touchers[1] == 2);
}

TEST_CASE("data/plays/pass.lua in a match against idle: it scores, no foul of ours, the same match twice", "[play][lua]") {
  const Params p = loadParams({"B", ""});
  MatchConfig config;
  config.simulation.sim = p.sim;
  config.simulation.robot = p.robot;
  config.simulation.ball = p.ball;
  config.simulation.field = p.field;
  config.simulation.cameras = simCameraConfig(p.field, 1);
  config.simulation.referee = p.referee;
  config.simulation.duration = 60;
  config.tracker = p.tracker;
  const SimPlacement placement = kickoffPlacement(p.field, robotsPerTeam(p.field));
  auto play = [&] {
    auto blue = loadPlay(SSL_SOURCE_DIR "/data/plays/pass.lua", p);
    auto yellow = makeIdleAi(TeamSide{TeamColor::kYellow, -1});
    return playMatch(config, placement, *blue, *yellow);
  };
  const MatchReport a = play();
  INFO("score " << a.blue.score << " : " << a.yellow.score << ", our fouls " << a.blue.fouls_total);
  CHECK(a.blue.name == "pass");
  CHECK(a.blue.score >= 1);  // 3 here; 1 to 3 over seeds 1 to 4 (README, run-ai)
  // The rules the binding keeps (the ball-speed foul too: its kick cap), over the whole match.
  for (int k = 0; k < kFoulKindCount; ++k) CHECK(a.blue.fouls.count(TeamColor::kBlue, static_cast<FoulKind>(k)) == 0);
  const MatchReport b = play();
  CHECK(b.blue.score == a.blue.score);
  CHECK(b.blue.fouls_total == a.blue.fouls_total);
  CHECK(b.blue.frame_ms.frames == a.blue.frame_ms.frames);
}

TEST_CASE("the world table: time, phase, ball, both teams by id, the goals and the field", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_world");
  const std::string path = writePlay(dir, "world.lua", R"(
local function near(a, b) return math.abs(a - b) < 1e-12 end
function play(world)
  assert(near(world.t, 12.5), "t")
  assert(world.phase == "stop", "phase " .. world.phase)
  assert(world.command == "STOP", "command")
  assert(world.color == "blue", "color")
  local b = world.ball
  assert(near(b.x, -0.7) and near(b.y, 0.2) and near(b.vx, 0.4) and near(b.vy, -0.1), "ball")
  assert(#world.us == 3 and #world.them == 2, "team sizes")
  local ids = {}
  for i, r in ipairs(world.us) do ids[i] = r.id end
  assert(ids[1] == 0 and ids[2] == 1 and ids[3] == 2, "by id")
  local r = world.us[3]
  assert(near(r.x, 1.5) and near(r.y, 1.2) and near(r.vx, 0.1) and near(r.vy, 0.2) and near(r.theta, 0.5), "robot 2")
  assert(world.us[1].goalie and not world.us[2].goalie and not world.us[3].goalie, "our goalie: the referee's 0")
  assert(world.them[1].id == 0 and world.them[1].goalie and world.them[2].id == 3, "their robots")
  assert(math.type(world.us[1].id) == "integer", "ids are integers")
  assert(near(world.goal_ours.x, -world.field.length / 2) and near(world.goal_ours.y, 0), "our goal")
  assert(near(world.goal_theirs.x, world.field.length / 2), "their goal")
  local f = world.field
  assert(near(f.length, 12) and near(f.width, 9) and f.goal_width > 0 and f.goal_depth > 0 and f.defense_depth > 0
         and f.defense_width > 0 and f.center_circle_radius > 0 and f.robot_radius > 0 and f.ball_radius > 0, "field")
  assert(ssl.max_kick_speed == )" + std::to_string(p.strategy.max_kick_speed) + R"(, "max kick")
  ssl.stop(2)
end
)");
  auto ai = loadPlay(path, p);
  WorldState s = handMadeState();
  s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "STOP", 0, 0};
  const std::vector<RobotOrder> orders = ai->decide(s);
  const std::optional<RobotOrder> stop = orderOf(orders, 2);  // the asserts held, and the play got to its order
  REQUIRE(stop);
  CHECK(stop->v_F == Vec2::Zero());
  // Without a ball, world.ball is nil.
  const std::string nil_path = writePlay(dir, "noball.lua", "function play(w) if w.ball == nil then ssl.stop(1) end end");
  s.ball.reset();
  CHECK(loadPlay(nil_path, p)->decide(s).size() == 1);
}

TEST_CASE("the skills give the C++ skills' orders on the same state", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_skills");
  const WorldState s = handMadeState();
  const SkillContext context{p.field, kBlue, p.robot, p.strategy, p.pass};
  const RobotState& goalie = s.robots[1];
  const RobotState& a = s.robots[2];
  const RobotState& b = s.robots[0];
  auto ordersOf = [&](const std::string& body) {
    auto ai = loadPlay(writePlay(dir, "skill.lua", "function play(world) " + body + " end"), p);
    return ai->decide(s);
  };
  const Vec2 ball = s.ball->pos;
  SECTION("move_to: moveTo, facing the ball or the heading given") {
    checkSame(orderOf(ordersOf("ssl.move_to(2, 0.5, -1.0)"), 2),
              moveTo(s, b, {0.5, -1.0}, std::atan2(ball.y() - b.pos.y(), ball.x() - b.pos.x()), p.field, kBlue, p.robot,
                     p.strategy, playLimits(p, false)));
    checkSame(orderOf(ordersOf("ssl.move_to(2, 0.5, -1.0, 1.25)"), 2),
              moveTo(s, b, {0.5, -1.0}, 1.25, p.field, kBlue, p.robot, p.strategy, playLimits(p, false)));
    // Into our defence area: a non-goalie is kept out of it, the goalie not.
    checkSame(orderOf(ordersOf("ssl.move_to(1, -5.5, 0.3, 0)"), 1),
              moveTo(s, a, {-5.5, 0.3}, 0, p.field, kBlue, p.robot, p.strategy, playLimits(p, false)));
    checkSame(orderOf(ordersOf("ssl.move_to(0, -5.5, 0.3, 0)"), 0),
              moveTo(s, goalie, {-5.5, 0.3}, 0, p.field, kBlue, p.robot, p.strategy, playLimits(p, true)));
  }
  SECTION("kick_to: kickThrough at the speed given, capped so that the ball leaves at max_kick_speed at most") {
    checkSame(orderOf(ordersOf("ssl.kick_to(1, 3, 1, 2)"), 1), kickThrough(context, s, a, {3, 1}, 2, playLimits(p, false)));
    const std::optional<RobotOrder> capped = orderOf(ordersOf("ssl.kick_to(1, 3, 0.2, 100)"), 1);
    const RobotOrder cpp = kickThrough(context, s, a, {3, 0.2}, p.strategy.max_kick_speed, playLimits(p, false));
    checkSame(capped, kickCapped(cpp, a, p));
    // A stands behind the ball on that line: it pushes through at push_speed, kicking; kick and push
    // make max_kick_speed at most.
    CHECK(cpp.kick_speed == p.strategy.max_kick_speed);
    CHECK(capped->kick_speed <= p.strategy.max_kick_speed - p.strategy.push_speed + 1e-9);
    CHECK(capped->kick_speed > 0);
  }
  SECTION("pass: kickThrough at the receiver, the pass speed for its length") {
    const double length = (b.pos - ball).norm();
    const double speed = std::min(p.strategy.max_kick_speed, p.strategy.min_pass_kick_speed + p.strategy.pass_kick_speed * length);
    checkSame(orderOf(ordersOf("ssl.pass(1, 2)"), 1), kickCapped(kickThrough(context, s, a, b.pos, speed, playLimits(p, false)), a, p));
  }
  SECTION("shoot: kickThrough at bestShot, max_kick_speed") {
    const Vec2 aim = bestShot(s, TeamColor::kBlue, ball, p.field, kBlue).first;
    checkSame(orderOf(ordersOf("ssl.shoot(1)"), 1),
              kickCapped(kickThrough(context, s, a, aim, p.strategy.max_kick_speed, playLimits(p, false)), a, p));
  }
  SECTION("receive: receiveBall where the robot stands, or at the spot given") {
    checkSame(orderOf(ordersOf("ssl.receive(2)"), 2), receiveBall(context, s, b, b.pos, playLimits(p, false)));
    checkSame(orderOf(ordersOf("ssl.receive(2, 2, 0.5)"), 2), receiveBall(context, s, b, {2, 0.5}, playLimits(p, false)));
  }
  SECTION("goalie: to goalieSpot facing the ball") {
    const Vec2 spot = goalieSpot(s.ball, p.field, kBlue);
    checkSame(orderOf(ordersOf("ssl.goalie(0)"), 0),
              moveTo(s, goalie, spot, std::atan2(ball.y() - goalie.pos.y(), ball.x() - goalie.pos.x()), p.field, kBlue,
                     p.robot, p.strategy, playLimits(p, true)));
  }
  SECTION("stop, the last call for an id winning, no order for the others or for robots not seen") {
    const std::vector<RobotOrder> orders =
        ordersOf("ssl.move_to(1, 3, 3); ssl.stop(1); assert(ssl.stop(2) == true); assert(ssl.stop(7) == false); "
                 "assert(ssl.move_to(3, 0, 0) == false)");
    REQUIRE(orders.size() == 2);
    checkSame(orderOf(orders, 1), RobotOrder{1});
    checkSame(orderOf(orders, 2), RobotOrder{2});
  }
}

TEST_CASE("the rules hold whatever the play asks: STOP, their restart, HALT, our defence area", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_rules");
  // Everyone at the ball, kicking it as hard as can be; the goalie too.
  const std::string path = writePlay(dir, "foul.lua", R"(
function play(world)
  for _, r in ipairs(world.us) do
    if r.id == 2 then ssl.move_to(r.id, world.ball.x, world.ball.y) else ssl.kick_to(r.id, 6, 0, 100) end
  end
end
)");
  WorldState s = handMadeState();
  const Vec2 ball = s.ball->pos;
  const double clearance = p.strategy.stop_ball_clearance + p.field.robot_radius;
  SECTION("STOP: slow, no kick, away from the ball") {
    auto ai = loadPlay(path, p);
    s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "STOP", 0, 0};
    const std::vector<RobotOrder> orders = ai->decide(s);
    REQUIRE(orders.size() == 3);
    for (const RobotOrder& o : orders) {
      CHECK(o.v_F.norm() <= p.strategy.stop_speed + 1e-9);
      CHECK(o.kick_speed == 0);
    }
    // Robot 1, 0.3 m behind the ball, backs off; robot 2 goes no nearer than the clearance.
    CHECK(orderOf(orders, 1)->v_F.x() < 0);
    MotionLimits limits = playLimits(p, false);
    limits.v_max = p.strategy.stop_speed;
    limits.ball_clearance = clearance;
    const Vec2 target = legalTarget(ball, p.field, kBlue, limits, s.ball, p.strategy.defense_margin);
    CHECK((target - ball).norm() >= clearance - 1e-9);
    checkSame(orderOf(orders, 2), moveTo(s, s.robots[0], ball, std::atan2(ball.y() - 1.2, ball.x() - 1.5), p.field, kBlue,
                                         p.robot, p.strategy, limits));
  }
  SECTION("STOP: a robot the play leaves without an order gets out of the ball's clearance") {
    auto ai = loadPlay(writePlay(dir, "idle.lua", "function play(world) end"), p);
    s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "STOP", 0, 0};
    const std::vector<RobotOrder> orders = ai->decide(s);
    REQUIRE(orders.size() == 3);
    CHECK(orderOf(orders, 1)->v_F.x() < 0);           // 0.3 m behind the ball: backs off
    CHECK(orderOf(orders, 2)->v_F == Vec2::Zero());   // 2.4 m off: stands
    s.referee->command = "FORCE_START";
    CHECK(ai->decide(s).empty());                     // in play it stands
  }
  SECTION("their free kick: no kick, the ball's clearance") {
    auto ai = loadPlay(path, p);
    s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "DIRECT_FREE_YELLOW", 0, 0};
    const std::vector<RobotOrder> orders = ai->decide(s);
    REQUIRE(orders.size() == 3);
    for (const RobotOrder& o : orders) CHECK(o.kick_speed == 0);
    CHECK(orderOf(orders, 1)->v_F.x() < 0);  // out of the ball's disc
  }
  SECTION("HALT: no orders") {
    auto ai = loadPlay(path, p);
    s.referee = RefereeInfo{"NORMAL_FIRST_HALF", "HALT", 0, 0};
    CHECK(ai->decide(s).empty());
  }
  SECTION("the ball in our defence area: a non-goalie does not go for it, the goalie does") {
    auto ai = loadPlay(path, p);
    s.ball = BallState{{-5.4, 0.3}, Vec2::Zero()};
    s.robots[2].pos = {-3.7, 0.3};
    const SkillContext context{p.field, kBlue, p.robot, p.strategy, p.pass};
    checkSame(orderOf(ai->decide(s), 0),
              kickCapped(kickThrough(context, s, s.robots[1], {6, 0}, p.strategy.max_kick_speed, playLimits(p, true)),
                         s.robots[1], p));
    // Robot 1 driven by its orders for 2 s (the goalie held still): it never enters the area, nor kicks.
    for (int frame = 0; frame < 150; ++frame) {
      s.t += 1 / 75.0;
      const std::optional<RobotOrder> player = orderOf(ai->decide(s), 1);
      REQUIRE(player);
      CHECK(player->kick_speed == 0);
      s.robots[2].pos += player->v_F / 75.0;
      CHECK_FALSE(inDefenseArea(s.robots[2].pos, p.field, kBlue, true, p.field.robot_radius));
    }
  }
}

TEST_CASE("a file that cannot be read, does not compile or defines no play: InputError with the file and line",
          "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_load");
  const std::string syntax = writePlay(dir, "syntax.lua", "function play(world)\n  local a = 1\n  x x\nend\n");
  CHECK(test::inputErrorOf([&] { loadPlay(syntax, p); }) == syntax + ":3: syntax error near 'x'");
  const std::string equals = writePlay(dir, "equals.lua", "\n\nlocal x 1\n");
  CHECK(test::inputErrorOf([&] { loadPlay(equals, p); }) == equals + ":3: unexpected symbol near '1'");
  const std::string missing = (dir.path() / "nosuch.lua").string();
  CHECK(test::inputErrorOf([&] { loadPlay(missing, p); }) ==
        missing + ": cannot read the file: No such file or directory");
  const std::string none = writePlay(dir, "none.lua", "local function play(world) end\n");
  CHECK(test::inputErrorOf([&] { loadPlay(none, p); }) == none + ": defines no global function play(world)");
  const std::string chunk = writePlay(dir, "chunk.lua", "function play(world) end\nlocal t = nil\nprint(t.x)\n");
  CHECK(test::inputErrorOf([&] { loadPlay(chunk, p); }) == chunk + ":3: attempt to index a nil value (local 't')");
  const std::string skill = writePlay(dir, "skill.lua", "function play(world) end\nssl.stop(1)\n");
  CHECK(test::inputErrorOf([&] { loadPlay(skill, p); }) ==
        skill + ":2: the ssl skills give orders only within play(world)");
  // A #! line is skipped as Lua's own loader does; line numbers stay.
  const std::string shebang = writePlay(dir, "shebang.lua", "#!/usr/bin/lua\nfunction play(world) ssl.stop(1) end\n");
  CHECK(loadPlay(shebang, p)->decide(handMadeState()).size() == 1);
}

TEST_CASE("an error in play() is a PlayError with the file, the line and the time", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_runtime");
  const std::string path = writePlay(dir, "runtime.lua", "function play(world)\n  local r = world.nobody\n  return r.x\nend\n");
  auto ai = loadPlay(path, p);
  CHECK_THROWS_MATCHES(ai->decide(handMadeState()), PlayError,
                       Catch::Message(path + ":3: attempt to index a nil value (local 'r') (play() at t = 12.50 s)"));
  const std::string bad_arg = writePlay(dir, "badarg.lua", "function play(world)\n  ssl.move_to(1, 'far', 0)\nend\n");
  CHECK_THROWS_MATCHES(loadPlay(bad_arg, p)->decide(handMadeState()), PlayError,
                       Catch::Message(bad_arg + ":2: bad argument #2 to 'move_to' (number expected, got string) "
                                                "(play() at t = 12.50 s)"));
  const std::string bad_id = writePlay(dir, "badid.lua", "function play(world)\n  ssl.stop(16)\nend\n");
  CHECK_THROWS_MATCHES(loadPlay(bad_id, p)->decide(handMadeState()), PlayError,
                       Catch::Message(bad_id + ":2: bad argument #1 to 'stop' (a robot id in 0..15 expected) "
                                               "(play() at t = 12.50 s)"));
  const std::string table = writePlay(dir, "table.lua", "function play(world) error({}) end\n");
  CHECK_THROWS_MATCHES(loadPlay(table, p)->decide(handMadeState()), PlayError,
                       Catch::Message(table + ": (an error object that is a table value) (play() at t = 12.50 s)"));
  const std::string gone = writePlay(dir, "gone.lua", "function play(world) play = 42 end\n");
  auto once = loadPlay(gone, p);
  CHECK(once->decide(handMadeState()).empty());
  CHECK_THROWS_MATCHES(once->decide(handMadeState()), PlayError,
                       Catch::Message(gone + ": the global play is no longer a function (play() at t = 12.50 s)"));
  // Not an InputError: the CLI's exit 1.
  CHECK_THROWS_AS(loadPlay(path, p)->decide(handMadeState()), PlayError);
  try {
    loadPlay(path, p)->decide(handMadeState());
  } catch (const InputError&) {
    FAIL("a PlayError is no InputError");
  } catch (const std::exception&) {
  }
}

TEST_CASE("an endless loop ends with an error, in play() and in the chunk, caught by pcall or not", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_loop");
  const std::string loop = writePlay(dir, "loop.lua", "function play(world)\n  while true do end\nend\n");
  CHECK_THROWS_MATCHES(loadPlay(loop, p)->decide(handMadeState()), PlayError,
                       Catch::Message(loop + ":2: more than 10000000 instructions while playing (play() at t = 12.50 s)"));
  // A pcall cannot swallow the budget: the hook raises again and again.
  const std::string swallow = writePlay(
      dir, "swallow.lua", "function play(world)\n  while true do pcall(function() while true do end end) end\nend\n");
  CHECK_THROWS_AS(loadPlay(swallow, p)->decide(handMadeState()), PlayError);
  const std::string once = writePlay(
      dir, "once.lua", "function play(world)\n  pcall(function() while true do end end)\n  ssl.stop(1)\nend\n");
  CHECK_THROWS_AS(loadPlay(once, p)->decide(handMadeState()), PlayError);
  const std::string chunk = writePlay(dir, "chunk.lua", "function play(world) end\nwhile true do end\n");
  CHECK(test::inputErrorOf([&] { loadPlay(chunk, p); }) == chunk + ":2: more than 10000000 instructions while running its chunk");
  // A chunk of load() runs under the same count; the budget is per call: a play within it runs on.
  const std::string loaded = writePlay(dir, "loaded.lua", "function play(world) load('while true do end')() end\n");
  CHECK_THROWS_AS(loadPlay(loaded, p)->decide(handMadeState()), PlayError);
  const std::string busy = writePlay(dir, "busy.lua", "function play(world) for i = 1, 100000 do end ssl.stop(1) end\n");
  auto ai = loadPlay(busy, p, LuaPlayLimits{1'000'000, 64u << 20});
  for (int frame = 0; frame < 20; ++frame) CHECK(ai->decide(handMadeState()).size() == 1);
}

TEST_CASE("a memory bomb ends with an error at the state's cap", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_memory");
  const std::string strings = writePlay(dir, "strings.lua", "function play(world)\n  local s = 'x'\n  while true do s = s .. s end\nend\n");
  CHECK_THROWS_MATCHES(loadPlay(strings, p)->decide(handMadeState()), PlayError,
                       Catch::Message(strings + ": more than 64 MiB of memory while playing (play() at t = 12.50 s)"));
  const std::string rep = writePlay(dir, "rep.lua", "function play(world) return string.rep('x', 1 << 30) end\n");
  CHECK_THROWS_AS(loadPlay(rep, p)->decide(handMadeState()), PlayError);
  // Tables kept from frame to frame: the cap holds over frames.
  const std::string tables = writePlay(dir, "tables.lua", R"(
local kept = {}
function play(world)
  for i = 1, 200000 do kept[#kept + 1] = {i} end
end
)");
  auto ai = loadPlay(tables, p);
  CHECK_THROWS_AS([&] { for (int frame = 0; frame < 100; ++frame) ai->decide(handMadeState()); }(), PlayError);
  const std::string chunk = writePlay(dir, "chunk.lua", "local s = ('x'):rep(1 << 27)\nfunction play(world) end\n");
  CHECK(test::inputErrorOf([&] { loadPlay(chunk, p); }) == chunk + ": more than 64 MiB of memory while running its chunk");
}

TEST_CASE("the sandbox: base, math, string and table only; no files, no binary chunks, no patterns", "[play][lua]") {
  const Params p = Params::defaults();
  const TempDir dir("lua_sandbox");
  const std::string path = writePlay(dir, "sandbox.lua", R"(
function play(world)
  assert(io == nil and os == nil and package == nil and debug == nil and require == nil, "io, os, package, debug")
  assert(coroutine == nil and utf8 == nil, "coroutine, utf8")
  assert(dofile == nil and loadfile == nil, "dofile, loadfile")
  assert(string.dump == nil and string.find == nil and string.match == nil and string.gmatch == nil
         and string.gsub == nil and ("x").find == nil, "string's dump and patterns")
  assert(load("return 1 + 1")() == 2, "load of text")
  local f, err = load("\27Lua\84\0", "binary", "b")
  assert(f == nil and err ~= nil, "load of a binary chunk")
  assert(math.floor(2.5) == 2 and string.format("%d", 3) == "3" and table.concat({"a", "b"}) == "ab", "math, string, table")
  ssl.stop(1)
end
)");
  CHECK(loadPlay(path, p)->decide(handMadeState()).size() == 1);
  // math.random is seeded alike in every play: the same numbers.
  const std::string random = writePlay(dir, "random.lua", "function play(world) ssl.move_to(1, math.random(), 0) end\n");
  const std::vector<RobotOrder> a = loadPlay(random, p)->decide(handMadeState());
  const std::vector<RobotOrder> b = loadPlay(random, p)->decide(handMadeState());
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a[0].v_F == b[0].v_F);
}

}  // namespace
}  // namespace ssl
