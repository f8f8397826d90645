#include "ssltool/compute/pass_planner.hpp"

#include <catch2/catch.hpp>

#include "pass/pass_support.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

PassFrame frameWith(const std::vector<Vec2>& theirs, int carrier = 0) {
  WorldState s = test::passState(Vec2(-2.0, 0.0), {Vec2(1.0, 2.5), Vec2(0.5, -2.5), Vec2(2.5, 0.5)}, theirs);
  return makePassFrame(makePassContext(test::defaultPassSetup(), s, carrier, "test: "), 2);
}

TEST_CASE("the planner holds its pass point through small changes and drops it when a lane closes") {
  PassPlanner planner(makeGrid(-5.9, 5.9, -4.4, 4.4, 0.2, "test"), Backend::kOmp, 2);
  const std::vector<Vec2> theirs = {Vec2(3.5, -3.0), Vec2(-4.0, 3.5)};
  const PassPlan first = planner.update(0.0, frameWith(theirs));
  REQUIRE(first.point);
  CHECK(first.reason == "first");
  CHECK(first.recomputed);
  const Vec2 held = first.point->pos;

  // The opponents move a little; 0.15 s later the periodic call (10 Hz) runs again, the point stays.
  const PassPlan small = planner.update(0.15, frameWith({Vec2(3.4, -2.9), Vec2(-3.9, 3.4)}));
  CHECK(small.recomputed);
  CHECK(small.reason.empty());
  REQUIRE(small.point);
  CHECK(small.point->pos == held);
  // Between periodic calls nothing is recomputed.
  CHECK_FALSE(planner.update(0.2, frameWith(theirs)).recomputed);

  // An opponent steps onto the middle of the lane: the point is dropped and another chosen.
  const Vec2 lane = 0.5 * (Vec2(-2.0, 0.0) + held);
  const PassPlan closed = planner.update(0.22, frameWith({lane, Vec2(-4.0, 3.5)}));
  CHECK(closed.reason == "infeasible");
  if (closed.point) CHECK(closed.point->pos != held);
}

TEST_CASE("the planner drops its point when the ball changes hands and after the hold time") {
  PassPlanner planner(makeGrid(-5.9, 5.9, -4.4, 4.4, 0.2, "test"), Backend::kOmp, 2);
  const std::vector<Vec2> theirs = {Vec2(3.5, -3.0)};
  REQUIRE(planner.update(0.0, frameWith(theirs)).point);
  CHECK(planner.update(4.9, frameWith(theirs)).reason.empty());
  // 5 s after it was chosen (pass.hold_time): chosen again.
  const PassPlan expired = planner.update(5.0, frameWith(theirs));
  CHECK(expired.reason == "expired");
  CHECK(expired.chosen_at == 5.0);
  // Another carrier (robot 1 of ours) has the ball.
  CHECK(planner.update(5.1, frameWith(theirs, 1)).reason == "ball changed hands");
}

}  // namespace
}  // namespace ssl
