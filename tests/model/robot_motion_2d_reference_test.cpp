// Issue #16, point 1: the fast 2D robot time gives the answers of the implementation before it
// (tests/support/robot_motion_2d_reference.hpp, frozen) on 1,000,000 seeded queries of
// model_bench's distribution (positions ±6 m, speeds ±3 m/s, a third of the starts above v_max).
//
// Each query agrees within 1e-6 s, or the new time is the smaller and feasible: the profile
// planMotion2D builds for it has that time, reaches the target state when sampled and when its
// acceleration is integrated forward, and stays within the limits. A new time larger by more than
// 1e-6 s is allowed only where the old answer came from a rounding accident: its search ended on a
// split where the axes do not meet but the early one can wait (so that split is the answer), and
// the common time came out 1 ulp above the slower axis's, which sent it to scan the other splits
// and find a better one. There must be at most 1 in 50,000 of those (17 in this million).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <catch2/catch.hpp>

#include "support/property.hpp"
#include "support/random_motion_queries.hpp"
#include "support/robot_motion_2d_reference.hpp"

#include "ssltool/core/vec2.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl {
namespace {

using Query = test::RobotMotionQuery;

// Whether the profile of time `t` from q's start reaches q's target within the limits: sampled at
// its end, integrated forward (midpoint acceleration, 4,000 steps), every segment's acceleration
// within its axis's share, and the combined speed within v_max at every segment end (from a start
// within v_max; the speed is piecewise linear per axis, so its maximum is at one of those).
bool feasible(const Profile2D& prof, const Query& q, double t) {
  if (!(std::abs(prof.time - t) <= 1e-12 * (1 + t))) return false;
  const double slack_m = q.robot.v_max * kSyncTolerance_s + 1e-9 * (1 + q.p0.norm() + q.pt.norm() + 4 * t);
  if ((positionAt(prof, t) - q.pt).norm() > slack_m) return false;
  if ((velocityAt(prof, t) - q.vt).norm() > 1e-9 * (1 + q.v0.norm())) return false;
  constexpr int kSteps = 4000;
  const double h = t / kSteps;
  Vec2 p = q.p0, v = q.v0;
  for (int i = 0; i < kSteps; ++i) {
    const Vec2 v_next = v + accelerationAt(prof, (i + 0.5) * h) * h;
    p += 0.5 * (v + v_next) * h;
    v = v_next;
  }
  const double v_tol = 16 * q.robot.a_max * h;  // two axes, at most four switches each
  if ((v - q.vt).norm() > v_tol + 1e-9 || (p - q.pt).norm() > v_tol * t + slack_m) return false;
  const double k_x = std::cos(prof.alpha), k_y = std::sin(prof.alpha);
  for (const auto& [axis, share] : {std::pair{&prof.x, k_x}, std::pair{&prof.y, k_y}}) {
    for (std::size_t i = 0; i < axis->count; ++i) {
      if (std::abs(axis->segments[i].acc) > q.robot.a_max * share * (1 + 1e-9) + 1e-12) return false;
    }
  }
  if (q.v0.norm() <= q.robot.v_max) {
    for (const Profile1D* axis : {&prof.x, &prof.y}) {
      for (std::size_t i = 0; i < axis->count; ++i) {
        const double end = axis->segments[i].t_start + axis->segments[i].duration;
        if (end <= t && velocityAt(prof, end * (1 - 1e-15)).norm() > q.robot.v_max + 1e-6) return false;
      }
    }
  }
  return true;
}

// Whether the old implementation took its answer from a scan of the other splits only because, at
// the split its search found, the common arrival time came out above the slower axis's time by
// rounding (by at most 1e-14 of it; mathematically the two are equal there, and then the found
// split is used as it is, as the new implementation does).
bool oldScanWasRounding(const Query& q) {
  namespace old = reference_2d::detail;
  const old::AlphaSearch found = old::searchAlpha(q.p0, q.v0, q.pt, q.vt, q.robot);
  if (!found.reachable) return false;
  if (q.v0.norm() <= q.robot.v_max && !old::keepsSpeedLimit(found.u, q.p0, q.v0, q.pt, q.vt, q.robot)) return false;
  const double slower = found.times.slower();
  const double common = old::commonArrivalTime(found.u, found.times, q.p0, q.v0, q.pt, q.vt, q.robot);
  return common > slower && common - slower <= 1e-14 * slower;
}

}  // namespace

TEST_CASE("the 2D time agrees with the implementation before issue #16 on 1,000,000 queries",
          "[model][motion2d][property][reference]") {
  std::mt19937_64 rng(test::propertySeed(20261218));
  const std::uint64_t n = test::propertyCount(1000000);
  std::uint64_t agree = 0, smaller = 0, larger_ambiguous = 0, over_speed = 0;
  double largest_gain_s = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Query q = test::randomRobotMotionQuery(rng);
    over_speed += q.v0.norm() > q.robot.v_max;
    const double t_new = predictRobotArrivalTime(q.p0, q.v0, q.pt, q.vt, q.robot);
    const double t_old = reference_2d::predictRobotArrivalTime(q.p0, q.v0, q.pt, q.vt, q.robot);
    if (std::isinf(t_new) || std::isinf(t_old)) {
      REQUIRE(t_new == t_old);
      ++agree;
      continue;
    }
    if (std::abs(t_new - t_old) <= 1e-6) {
      ++agree;
    } else if (t_new < t_old) {
      INFO("query " << i << ": new " << t_new << " s, old " << t_old << " s");
      REQUIRE(feasible(planMotion2D(q.p0, q.v0, q.pt, q.vt, q.robot), q, t_new));
      ++smaller;
      largest_gain_s = std::max(largest_gain_s, t_old - t_new);
    } else {
      INFO("query " << i << ": p0 " << q.p0.transpose() << " v0 " << q.v0.transpose() << " pt " << q.pt.transpose()
                    << " vt " << q.vt.transpose() << " v_max " << q.robot.v_max << " a_max " << q.robot.a_max
                    << ": new " << t_new << " s, old " << t_old << " s");
      REQUIRE(oldScanWasRounding(q));
      ++larger_ambiguous;
    }
  }
  WARN("agree " << agree << ", smaller " << smaller << " (by up to " << largest_gain_s << " s), larger where the old "
                << "answer is ambiguous " << larger_ambiguous << ", of " << n << " (" << over_speed
                << " starting over v_max)");
  CHECK(agree + smaller + larger_ambiguous == n);
  CHECK(larger_ambiguous * 50000 <= std::max<std::uint64_t>(n, 50000));
  CHECK(over_speed * 4 >= n);  // the distribution is the benchmark's: about a third over v_max
}

}  // namespace ssl
