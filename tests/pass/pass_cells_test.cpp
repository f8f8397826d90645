#include "ssltool/pass/pass_cells.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "pass/pass_support.hpp"
#include "support/property.hpp"

#include "ssltool/core/angles.hpp"

namespace ssl {
namespace {

using test::approx;
using test::defaultPassSetup;
using test::frameOf;
using test::passState;

// Closed-form expectations are evaluated to rounding.
constexpr double kClosedForm = 1e-9;

// The value of one option with weight_shot = 0: (w_m·clamp(margin/margin_full) + w_t·(1 − t/time_full))
// / (w_m + w_t), defaults 0.5, 1 s, 0.2, 3 s.
double optionValue(double margin, double ball_time) {
  return (0.5 * std::min(1.0, margin / 1.0) + 0.2 * (1.0 - std::min(1.0, ball_time / 3.0))) / 0.7;
}

TEST_CASE("an empty field: the pass score depends only on the distance and the receiver") {
  PassSetup setup = defaultPassSetup();
  setup.pass.weight_shot = 0;
  // The receiver at rest on the receive point (its time 0), 2 m from the ball, in several directions.
  // Flat: sliding at arrival, v0 = √(3² + 2·3·2) = √21 = 4.5826 m/s, t = (√21 − 3)/3 = 0.52753 s.
  // Chip at 45°: v = √(2·9.81) = 4.4294 m/s, t = 2 / (v·cos 45°) = 0.63855 s, the better value with
  // no opponent (its margin, t − 0, is larger): score = optionValue(0.63855, 0.63855) = 0.68101.
  const double t_flat = (std::sqrt(21.0) - 3.0) / 3.0;
  const double t_chip = 2.0 / (std::sqrt(2.0 * kGravity_mps2) * std::cos(0.7854));
  const double expected = std::max(optionValue(t_flat, t_flat), optionValue(t_chip, t_chip));
  CHECK(expected == approx(0.68101, 1e-5));
  const Vec2 ball(-1.0, 0.5);
  for (double phi : {0.0, 0.7, 1.9, 3.0, -1.2, -2.4}) {
    const Vec2 p = ball + 2.0 * Vec2(std::cos(phi), std::sin(phi));
    const PassFrame frame = frameOf(setup, passState(ball, {p}, {}));
    const PassCellResult cell = passCell(frame.context(), p);
    CAPTURE(phi);
    CHECK(cell.score == approx(expected, kClosedForm));
    CHECK(cell.parts[pass_part::kChip] == 1.0);
    CHECK(cell.parts[pass_part::kBallTime] == approx(t_chip, kClosedForm));
    CHECK(cell.parts[pass_part::kReceiverTime] == approx(0.0, kClosedForm));
    CHECK(std::isinf(cell.parts[pass_part::kInterceptionMargin]));
  }
  // The same distance and receiver offset elsewhere on the field: the same score.
  for (const Vec2& b : {Vec2(2.0, -2.0), Vec2(-3.0, 1.0)}) {
    const Vec2 p = b + Vec2(0.0, 2.0);
    const PassFrame frame = frameOf(setup, passState(b, {p}, {}));
    CHECK(passCell(frame.context(), p).score == approx(expected, kClosedForm));
  }
}

TEST_CASE("an opponent standing on the pass line makes the flat lane infeasible") {
  const PassSetup setup = defaultPassSetup();
  const Vec2 ball(-2.0, 0.0), receive(1.0, 0.0);
  const PassFrame open = frameOf(setup, passState(ball, {receive}, {Vec2(-0.5, 2.5)}));
  const PassFrame blocked = frameOf(setup, passState(ball, {receive}, {Vec2(-0.5, 0.0)}));
  // Flat kick to 3 m: sliding at arrival, √(9 + 18) = 5.196 m/s (under 6).
  const double v0 = std::sqrt(27.0);
  const BallPhases phases = ballPhases(blocked.context().ball, v0);
  const Vec2 u(1.0, 0.0);
  // The blocker stands on the path: the ball reaches it 1.5 m out while it is already there.
  CHECK(detail::pass_cells::flatInterceptionMargin(blocked.context(), ball, u, 3.0, phases) < 0);
  // 2.5 m off the line it needs at least (2.5 − 0.23 m reach and slack) at 3.5 m/s² and 3 m/s:
  // 9/7 m at a_max takes 0.857 s, then 0.98 m at 3 m/s: 1.18 s; the ball passes in 0.33 s.
  CHECK(detail::pass_cells::flatInterceptionMargin(open.context(), ball, u, 3.0, phases) > 0.5);
  CHECK(passCell(open.context(), receive).score > 0);
  // Blocked: at most the chip (it flies over the blocker, 0.75 m high there, but the blocker may
  // still reach the touchdown first).
  const PassCellResult blocked_cell = passCell(blocked.context(), receive);
  CHECK((blocked_cell.score == 0.0 || blocked_cell.parts[pass_part::kChip] == 1.0));
  // Without a chip that reaches (max_chip_speed 1 m/s), the lane is infeasible: score 0.
  PassSetup no_chip = setup;
  no_chip.pass.max_chip_speed = 1.0;
  const PassFrame blocked_flat = frameOf(no_chip, passState(ball, {receive}, {Vec2(-0.5, 0.0)}));
  const PassCellResult flat_only = passCell(blocked_flat.context(), receive);
  CHECK(flat_only.score == 0.0);
  CHECK(flat_only.parts[pass_part::kChip] == 0.0);
  CHECK(flat_only.parts[pass_part::kMargin] < 0);
}

TEST_CASE("the chip wins over a single opponent close to the passer") {
  const PassSetup setup = defaultPassSetup();
  const Vec2 ball(-2.0, 0.0), receive(1.0, 0.0);
  // 0.5 m out, where the 3 m chip at 45° is s·(1 − s/3) = 0.42 m high; it is under 0.15 m only for
  // s < 0.158 m (reached in 0.04 s, while the opponent is ≥ 0.23 m from it) and s > 2.84 m.
  const PassFrame frame = frameOf(setup, passState(ball, {receive}, {Vec2(-1.5, 0.0)}));
  const PassCellResult cell = passCell(frame.context(), receive);
  CHECK(cell.score > 0);
  CHECK(cell.parts[pass_part::kChip] == 1.0);
  // v = √(3·9.81) = 5.4249 m/s, flight 3 / (v·cos 45°) = 0.78206 s.
  CHECK(cell.parts[pass_part::kKickSpeed] == approx(std::sqrt(3.0 * kGravity_mps2), kClosedForm));
  CHECK(cell.parts[pass_part::kBallTime] == approx(0.78206, 1e-5));
}

TEST_CASE("the shot angle on the goal's axis with no goalie is the whole goal") {
  const PassSetup setup = defaultPassSetup();
  // The goal less a ball radius at each post (the ball's centre must pass inside): half width
  // 0.9 − 0.0215 = 0.8785 m; from (x, 0), 2·atan(0.8785 / (6 − x)).
  for (double x : {1.0, 2.5, 3.5}) {
    const PassFrame frame = frameOf(setup, passState(Vec2(-2.0, 0.0), {}, {Vec2(-4.0, 3.0)}));
    const PassCellResult cell = shootCell(frame.context(), Vec2(x, 0.0));
    CAPTURE(x);
    const double expected = 2.0 * std::atan(0.8785 / (6.0 - x));
    CHECK(cell.parts[shoot_part::kOpenAngle] == approx(expected, kClosedForm));
    CHECK(cell.parts[shoot_part::kGoalAngle] == approx(expected, kClosedForm));
    CHECK(cell.parts[shoot_part::kDirection] == approx(0.0, kClosedForm));
    CHECK(cell.score == approx(std::min(1.0, expected / 0.35), kClosedForm));
  }
  // A goalie on the goal line's centre leaves two gaps, each narrower than half the goal.
  const PassFrame guarded = frameOf(setup, passState(Vec2(-2.0, 0.0), {}, {Vec2(5.9, 0.0)}));
  const PassCellResult cell = shootCell(guarded.context(), Vec2(3.0, 0.0));
  CHECK(cell.parts[shoot_part::kOpenAngle] < 0.5 * cell.parts[shoot_part::kGoalAngle]);
}

TEST_CASE("cells outside the field, in a defense area, near the ball or an opponent score 0") {
  const PassSetup setup = defaultPassSetup();
  const PassFrame frame = frameOf(setup, passState(Vec2(-2.0, 0.0), {Vec2(2.0, 2.0)}, {Vec2(1.0, -1.0)}));
  for (PassFunction f : {PassFunction::kPass, PassFunction::kShoot, PassFunction::kDribble}) {
    for (const Vec2& p : {Vec2(6.2, 0.0), Vec2(0.0, 4.6), Vec2(5.0, 0.5), Vec2(-5.5, -1.0), Vec2(-1.9, 0.05),
                          Vec2(1.1, -1.1)}) {
      CAPTURE(static_cast<int>(f), p.x(), p.y());
      const PassCellResult cell = passFieldCell(f, frame.context(), p);
      CHECK(cell.score == 0.0);
      CHECK(std::isnan(cell.parts[0]));
    }
  }
}

TEST_CASE("a context needs a ball within the field and its boundary, and a carrier that exists") {
  const PassSetup setup = defaultPassSetup();
  CHECK_THROWS_WITH(makePassContext(setup, passState(Vec2(7.0, 0.0), {}, {}), 0, "s.json: "),
                    "s.json: ball.pos: 7,0 m is outside the field and its boundary: nothing to pass from");
  CHECK_THROWS_WITH(makePassContext(setup, passState(Vec2(0.0, 0.0), {}, {}), 9, "s.json: "),
                    "s.json: --carrier 9: no robot of ours has that id in the state");
}

TEST_CASE("the dribble field: reachable with the ball before any opponent, within the dribbling distance") {
  const PassSetup setup = defaultPassSetup();
  const PassFrame frame = frameOf(setup, passState(Vec2(0.0, 0.0), {}, {Vec2(0.0, -3.0)}));
  const PassContext& ctx = frame.context();
  // Away from the opponent, 0.8 m: the carrier at rest, rest to rest at 1 m/s, 1.5 m/s²: 0.8 m
  // > 1/1.5 m, so 0.8/1 + 1/1.5 = 1.4667 s.
  const PassCellResult away = dribbleCell(ctx, Vec2(0.0, 0.8));
  CHECK(away.parts[dribble_part::kCarrierTime] == approx(0.8 + 1.0 / 1.5, kClosedForm));
  CHECK(away.score > 0);
  // The opponent's bound there (its node is the point): 3.8 m less reach and slack, 0.09 + 0.0215 +
  // 0.1·√0.5 + 0.05 m; 9/7 m accelerating at 3.5 m/s² in 6/7 s, the rest at 3 m/s: 1.6178 s.
  const double r = 3.8 - (0.09 + 0.0215 + 0.1 * std::sqrt(0.5) + 0.05);
  CHECK(away.parts[dribble_part::kOpponentTime] == approx(6.0 / 7.0 + (r - 9.0 / 7.0) / 3.0, kClosedForm));
  // With the profile's reaction delay (0.15 s, the opponent at rest stays put meanwhile): 0.15 s later.
  PassSetup slow = setup;
  slow.their_reaction_delay = 0.15;
  const PassFrame delayed = frameOf(slow, passState(Vec2(0.0, 0.0), {}, {Vec2(0.0, -3.0)}));
  CHECK(dribbleCell(delayed.context(), Vec2(0.0, 0.8)).parts[dribble_part::kOpponentTime] ==
        approx(0.15 + 6.0 / 7.0 + (r - 9.0 / 7.0) / 3.0, kClosedForm));
  // Towards the opponent, it gets there first.
  const PassCellResult towards = dribbleCell(ctx, Vec2(0.0, -0.8));
  CHECK(towards.score == 0.0);
  CHECK(towards.parts[dribble_part::kMargin] < 0);
  // Beyond the dribbling distance: excluded.
  CHECK(std::isnan(dribbleCell(ctx, Vec2(1.2, 0.0)).parts[0]));
}

// Mirror a state by (sx, sy) = (±1, ±1): x → sx·x (the attack turns with it), y → sy·y.
WorldState mirrored(const WorldState& s, double sx, double sy) {
  WorldState m = s;
  const auto flip = [&](const Vec2& v) { return Vec2(sx * v.x(), sy * v.y()); };
  m.ball->pos = flip(s.ball->pos);
  m.ball->vel = flip(s.ball->vel);
  for (RobotState& r : m.robots) {
    r.pos = flip(r.pos);
    r.vel = flip(r.vel);
  }
  return m;
}

TEST_CASE("mirroring the state mirrors the fields") {
  const double sx = GENERATE(1.0, -1.0);
  const double sy = GENERATE(-1.0, 1.0);
  if (sx == 1.0 && sy == 1.0) return;  // the identity
  PassSetup setup = defaultPassSetup();
  const WorldState state = test::elevenVersusEleven();
  const PassFrame frame = makePassFrame(makePassContext(setup, state, 6, "test: "), 1);
  setup.attack_sign = sx;
  const PassFrame mirror = makePassFrame(makePassContext(setup, mirrored(state, sx, sy), 6, "test: "), 1);
  CAPTURE(sx, sy);
  int compared = 0, feasible = 0;
  for (double x = -5.93; x < 6.0; x += 0.37) {
    for (double y = -4.41; y < 4.5; y += 0.31) {
      for (PassFunction f : {PassFunction::kPass, PassFunction::kShoot, PassFunction::kDribble}) {
        const PassCellResult a = passFieldCell(f, frame.context(), Vec2(x, y));
        const PassCellResult b = passFieldCell(f, mirror.context(), Vec2(sx * x, sy * y));
        CAPTURE(static_cast<int>(f), x, y);
        CHECK(b.score == approx(a.score, 1e-9));
        ++compared;
        feasible += a.score > 0 ? 1 : 0;
      }
    }
  }
  CHECK(compared > 2000);
  CHECK(feasible > 50);
}

}  // namespace
}  // namespace ssl
