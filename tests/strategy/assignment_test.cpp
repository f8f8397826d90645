// The Hungarian method (strategy/assignment.hpp) against brute force on small random matrices
// (square and rectangular, with forbidden pairs), and a hand-solved case; the role matching
// (strategy/role_assignment.hpp): priority by priority, and its hysteresis.
#include "ssltool/strategy/assignment.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "ssltool/core/error.hpp"
#include "ssltool/strategy/role_assignment.hpp"

namespace ssl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSumTolerance = 1e-9;  // sums of a few costs of order 1

// The most pairs of finite cost, and the least total among assignments with that many: every
// injective map of the shorter side into the longer one, tried.
struct Best {
  std::size_t pairs = 0;
  double total = kInf;
};
Best bruteForce(const CostMatrix& c) {
  const bool transpose = c.rows > c.columns;
  const std::size_t n = transpose ? c.columns : c.rows, m = transpose ? c.rows : c.columns;
  std::vector<std::size_t> cols(m);
  std::iota(cols.begin(), cols.end(), 0);
  Best best;
  do {  // the first n of each permutation of the columns (repeats are harmless)
    std::size_t pairs = 0;
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = transpose ? c(cols[i], i) : c(i, cols[i]);
      if (std::isfinite(v)) {
        ++pairs;
        total += v;
      }
    }
    if (pairs > best.pairs || (pairs == best.pairs && total < best.total)) best = {pairs, total};
  } while (std::next_permutation(cols.begin(), cols.end()));
  if (best.pairs == 0) best.total = 0;
  return best;
}

TEST_CASE("a hand-solved 3 x 3: the least total is 5 (rows to columns 1, 0, 2)", "[strategy][assignment]") {
  // Rows' cheapest columns collide (row 0 and row 1 both want column 1 at cost 1): 0→1 (1), 1→0 (2),
  // 2→2 (2) = 5 beats every other of the six permutations (by hand: 1+2+2, 4+1+2 = 7, ...).
  CostMatrix c(3, 3);
  c.values = {4, 1, 3, 2, 1, 5, 3, 2, 2};
  const Assignment a = minCostAssignment(c);
  CHECK(a.column_of_row == std::vector<int>{1, 0, 2});
  CHECK(a.total == Approx(5));
  CHECK(a.pairs == 3);
}

TEST_CASE("the Hungarian method finds brute force's optimum on 2,000 random matrices up to 6 x 6", "[strategy][assignment][property]") {
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<std::size_t> size(0, 6);
  std::uniform_real_distribution<double> value(-2, 10);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    CostMatrix c(size(rng), size(rng));
    const double forbidden_share = trial % 3 == 0 ? 0.4 : 0.0;
    for (double& v : c.values) v = unit(rng) < forbidden_share ? kInf : value(rng);
    INFO("trial " << trial << ": " << c.rows << " x " << c.columns);
    const Assignment a = minCostAssignment(c);
    const Best b = bruteForce(c);
    CHECK(a.pairs == b.pairs);
    CHECK(a.total == Approx(b.total).margin(kSumTolerance));
    // A valid assignment: each column once at most, every pair made of finite cost, the total its sum.
    std::vector<int> taken(c.columns, 0);
    double sum = 0;
    for (std::size_t r = 0; r < c.rows; ++r) {
      const int col = a.column_of_row[r];
      if (col < 0) continue;
      CHECK(++taken[static_cast<std::size_t>(col)] == 1);
      CHECK(std::isfinite(c(r, static_cast<std::size_t>(col))));
      sum += c(r, static_cast<std::size_t>(col));
    }
    CHECK(sum == Approx(a.total).margin(kSumTolerance));
  }
}

TEST_CASE("bad cost matrices are input errors", "[strategy][assignment]") {
  CostMatrix c(2, 2);
  c.values = {1, std::nan(""), 2, 3};
  CHECK_THROWS_AS(minCostAssignment(c), InputError);
  c.values = {1, -kInf, 2, 3};
  CHECK_THROWS_AS(minCostAssignment(c), InputError);
  c.values = {1, 2, 3};
  CHECK_THROWS_AS(minCostAssignment(c), InputError);
}

TEST_CASE("roles are matched priority by priority: the keeper's slot first, whatever the total", "[strategy][roles]") {
  // Robot 0 is the best for both the keeper (priority 2) and the attacker (priority 1); the total
  // would be least with robot 0 attacking (0.5 + 1.0 = 1.5 against 0.4 + 3.0 = 3.4), but the keeper
  // is filled first: robot 0 keeps goal, robot 1 attacks.
  RoleMatching m;
  m.slots = {{/*attacker*/ 1, 1}, {/*keeper*/ 0, 2}};
  m.cost = CostMatrix(2, 2);
  m.cost.values = {0.5, 0.4,   // robot 0: attacker, keeper
                   3.0, 1.0};  // robot 1
  CHECK(matchRoles(m) == std::vector<int>{1, 0});
  // With one priority, the least total: robot 0 attacks, robot 1 keeps goal.
  m.slots[1].priority = 1;
  CHECK(matchRoles(m) == std::vector<int>{0, 1});
  // More robots than slots: the third stays free; a forbidden pair is never made.
  m.cost = CostMatrix(3, 2);
  m.cost.values = {0.5, kInf, 3.0, 1.0, 0.2, 2.0};
  CHECK(matchRoles(m) == std::vector<int>{-1, 1, 0});
}

TEST_CASE("hysteresis: a robot keeps its role unless another matching is better by more than the margin", "[strategy][roles]") {
  // Two supporters' spots; robots 0 and 1 held spots A and B. Now swapping them is better by 0.1 s
  // in all; keeping counts the margin less for each of the two robots, 2 × margin in all.
  RoleMatching m;
  m.slots = {{10, 1}, {11, 1}};
  m.cost = CostMatrix(2, 2);
  m.cost.values = {1.0, 0.95,   // robot 0: A, B
                   0.95, 1.0};  // robot 1: swapping gains 0.1 s in all
  m.previous_role = {10, 11};
  m.keep_margin = 0.2;
  CHECK(matchRoles(m) == std::vector<int>{0, 1});  // kept: 0.1 s < 2 × 0.2 s
  m.keep_margin = 0.06;
  CHECK(matchRoles(m) == std::vector<int>{0, 1});  // kept: 0.1 s < 2 × 0.06 s
  m.keep_margin = 0.04;
  CHECK(matchRoles(m) == std::vector<int>{1, 0});  // switched: 0.1 s > 2 × 0.04 s
  m.keep_margin = 0.02;
  CHECK(matchRoles(m) == std::vector<int>{1, 0});  // switched: 0.1 s > 2 × 0.02 s
  m.keep_margin = 0;
  CHECK(matchRoles(m) == std::vector<int>{1, 0});
  m.keep_margin = -1;
  CHECK_THROWS_AS(matchRoles(m), InputError);
}

}  // namespace
}  // namespace ssl
