#include "ssltool/dribbler/contact_model.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/dribbler/sweep.hpp"

namespace ssl {
namespace {

DribblerModel tableOne(double M) {
  const DribblerParams& p = Params::defaults().dribbler;
  return {p.m, M, p.k1, p.k2, p.c1, p.c2, p.v0, p.f};
}

// x1 at time t from recorded states, by cubic Hermite interpolation on the bracketing samples.
double x1At(const std::vector<DribblerState>& s, double t) {
  std::size_t k = 1;
  while (k + 1 < s.size() && s[k].t < t) ++k;
  const DribblerState &a = s[k - 1], &b = s[k];
  const double h = b.t - a.t;
  if (h <= 0) return b.x1;
  const double u = (t - a.t) / h;
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  return h00 * a.x1 + h10 * h * a.v1 + h01 * b.x1 + h11 * h * b.v1;
}

}  // namespace

TEST_CASE("the run settles at x1_steady = f/k2 + f/k1", "[dribbler]") {
  // Table 1: 0.13524/100 + 0.13524/4000 = 1.3524e-3 + 3.381e-5 = 1.38621e-3 m.
  for (double M : {0.05, 0.15, 0.25}) {
    DribblerRunOptions o;
    o.t_end = 4.0;
    o.record = true;
    const DribblerRun r = simulateDribbler(tableOne(M), o);
    CHECK(r.metrics.x1_steady == Approx(1.38621e-3).margin(1e-9));
    CAPTURE(M);
    CHECK(r.states.back().x1 == Approx(r.metrics.x1_steady).margin(1e-7));
    CHECK(r.states.back().contact);
    CHECK(r.metrics.settle_time > 0.1);
    CHECK(r.metrics.settle_time < 4.0);
  }
}

TEST_CASE("while separated the ball is uniformly accelerated by f/m", "[dribbler]") {
  DribblerRunOptions o;
  o.record = true;
  const DribblerModel model = tableOne(0.15);
  const DribblerRun r = simulateDribbler(model, o);
  const double a = model.f / model.m;  // 2.94 m/s²
  int checked = 0;
  for (std::size_t k = 1; k < r.states.size(); ++k) {
    const DribblerState &s0 = r.states[k - 1], &s1 = r.states[k];
    if (s0.contact || s1.t == s0.t) continue;  // a step taken in the separated mode
    const double h = s1.t - s0.t;
    // Exact for a constant acceleration: RK4 integrates it without error.
    REQUIRE(s1.v1 == Approx(s0.v1 + a * h).margin(1e-12));
    REQUIRE(s1.x1 == Approx(s0.x1 + s0.v1 * h + 0.5 * a * h * h).margin(1e-12));
    ++checked;
  }
  CHECK(checked > 100);
}

TEST_CASE("the paper's finding: a smaller M bounces less and settles sooner", "[dribbler][paper]") {
  DribblerRunOptions o;
  const DribblerMetrics small = simulateDribbler(tableOne(0.05), o).metrics;
  const DribblerMetrics mid = simulateDribbler(tableOne(0.15), o).metrics;
  const DribblerMetrics large = simulateDribbler(tableOne(0.25), o).metrics;
  CHECK(small.max_gap < mid.max_gap);
  CHECK(mid.max_gap < large.max_gap);
  CHECK(small.settle_time < mid.settle_time);
  CHECK(mid.settle_time < large.settle_time);
  CHECK(small.bounces >= 1);
}

TEST_CASE("the switch is located inside the step", "[dribbler]") {
  DribblerRunOptions o;
  o.record = true;
  const DribblerRun r = simulateDribbler(tableOne(0.15), o);
  int switches = 0;
  for (std::size_t k = 1; k < r.states.size(); ++k) {
    if (r.states[k].contact != r.states[k - 1].contact) {
      ++switches;
      // At the recorded switch the gap x1 − x2 is zero, and it lies off the step grid.
      CHECK(r.states[k].x1 == Approx(r.states[k].x2).margin(1e-12));
      CHECK(std::abs(std::remainder(r.states[k].t, 1e-4)) > 1e-9);
    }
  }
  CHECK(switches >= 2 * r.metrics.bounces - 1);
}

TEST_CASE("RK4 at 1e-4 s matches the adaptive method to 1e-6 m over 4 s", "[dribbler][integrator]") {
  for (double M : {0.05, 0.15, 0.25}) {
    DribblerRunOptions fixed;
    fixed.t_end = 4.0;
    fixed.record = true;
    DribblerRunOptions adaptive = fixed;
    adaptive.method = DribblerMethod::kAdaptive;
    adaptive.dt = 2e-4;  // largest step
    adaptive.tolerance = 1e-12;
    const DribblerRun a = simulateDribbler(tableOne(M), fixed);
    const DribblerRun b = simulateDribbler(tableOne(M), adaptive);
    double worst = 0;
    for (const DribblerState& s : a.states) worst = std::max(worst, std::abs(s.x1 - x1At(b.states, s.t)));
    CAPTURE(M, worst);
    CHECK(worst < 1e-6);
    CHECK(a.metrics.bounces == b.metrics.bounces);
  }
}

TEST_CASE("halving dt changes the metrics by less than 0.1%", "[dribbler][integrator]") {
  for (double M : {0.05, 0.15, 0.25}) {
    DribblerRunOptions o;
    const DribblerMetrics a = simulateDribbler(tableOne(M), o).metrics;
    o.dt = 5e-5;
    const DribblerMetrics b = simulateDribbler(tableOne(M), o).metrics;
    CAPTURE(M);
    CHECK(a.bounces == b.bounces);
    CHECK(std::abs(a.max_gap - b.max_gap) < 1e-3 * b.max_gap);
    CHECK(std::abs(a.x1_peak - b.x1_peak) < 1e-3 * b.x1_peak);
    CHECK(std::abs(a.settle_time - b.settle_time) < 1e-3 * b.settle_time);
  }
}

TEST_CASE("the pivot bar reduces to M = I/L^2, k2 = k_theta/L^2, c2 = c_theta/L^2", "[dribbler][pivot]") {
  // Hand case: a 0.1 kg bar, 0.06 m long, pivot 0.03 m from its centre, contact 0.04 m from it:
  // I = 0.1·0.06²/12 + 0.1·0.03² = 3e-5 + 9e-5 = 1.2e-4 kg·m²; L² = 1.6e-3 m²;
  // M = 0.075 kg, k2 = 0.16/1.6e-3 = 100 N/m, c2 = 0.032/1.6e-3 = 20 N·s/m.
  const PivotEquivalent eq = pivotEquivalent({0.1, 0.06, 0.03, 0.04, 0.16, 0.032}, "--");
  CHECK(eq.inertia == Approx(1.2e-4).margin(1e-12));
  CHECK(eq.M == Approx(0.075).margin(1e-12));
  CHECK(eq.k2 == Approx(100.0).margin(1e-9));
  CHECK(eq.c2 == Approx(20.0).margin(1e-9));
  // Moving the pivot to the bar's centre (the joint "higher", d = 0) lowers the inertia: 3e-5.
  CHECK(pivotEquivalent({0.1, 0.06, 0.0, 0.04, 0.16, 0.032}, "--").M == Approx(0.01875).margin(1e-12));
  CHECK_THROWS_WITH(pivotEquivalent({0.1, 0.06, 0.03, 0.0, 0.16, 0.032}, "--"),
                    "--contact-distance: expected a positive number, got 0");
}

TEST_CASE("bad dribbler input is refused", "[dribbler]") {
  DribblerRunOptions o;
  DribblerModel m = tableOne(0.05);
  CHECK_NOTHROW(validateDribbler(m, o, "--"));
  m.M = 0;
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--M: expected a positive number, got 0");
  m = tableOne(0.05);
  m.k1 = -3;
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--k1: expected a positive number, got -3");
  m = tableOne(0.05);
  o.dt = 0;
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--dt: expected a positive number, got 0");
}

TEST_CASE("dribbler input outside its bounds is refused, naming the bound", "[dribbler][bounds]") {
  const DribblerModel table = tableOne(0.05);
  DribblerRunOptions o;
  DribblerModel m = table;
  m.f = 1e308;  // used to run and report x1_steady = 1e306 and settle_time null
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--f: expected at most 1000 N, got 1e+308");
  m = table;
  m.M = 1e-300;
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--M: expected at least 0.0001 kg, got 1e-300");
  m = table;
  m.v0 = -21;
  CHECK_THROWS_WITH(validateDribbler(m, o, "--"), "--v0: expected at least -20 m/s, got -21");
  o.t_end = 1e5;  // used to run for tens of minutes
  CHECK_THROWS_WITH(validateDribbler(table, o, "--"), "--t-end: expected at most 86400 s, got 100000");
  o = DribblerRunOptions{};
  o.dt = 1e-8;  // 2e8 steps: used to grow past 3 GB
  CHECK_THROWS_WITH(validateDribbler(table, o, "--"),
                    "--dt: steps (t-end / dt): 2e+08, more than the cap of 1e+07 (docs/bounds.md)");
  o.dt = 2e-7;  // 1e7 steps: the cap itself
  CHECK_NOTHROW(validateDribbler(table, o, "--"));
  o.t_end = 0.2;  // 1e6 steps and the contact switches between them: the run is not refused
  CHECK(simulateDribbler(table, o).metrics.steps > 1000000);
  o = DribblerRunOptions{};
  o.tolerance = 0;
  CHECK_THROWS_WITH(validateDribbler(table, o, "--"), "--tolerance: expected a positive number, got 0");
}

TEST_CASE("an RK4 step longer than the model's fastest time scale is refused", "[dribbler][bounds]") {
  // Hand case: m = M = 1 kg, k1 = 4 N/m, no damping, k2 = 0.01 N/m (nearly free): in contact the
  // two masses oscillate against each other at omega^2 = k1 (1/m + 1/M) = 8, |lambda| = 2.828 1/s.
  const DribblerModel hand{1.0, 1.0, 4.0, 0.01, 0.0, 0.0, 1.0, 0.0};
  CHECK(dribblerFastestRate(hand) == Approx(std::sqrt(8.0 + 0.01)).margin(1e-3));
  // Table 1 at M = 0.05 kg: the contact mode's |lambda| is about 395 1/s, so dt <= 2.5 ms.
  const DribblerModel table = tableOne(0.05);
  CHECK(dribblerFastestRate(table) == Approx(394.9).margin(0.1));
  DribblerRunOptions o;
  o.dt = 0.05;  // used to report a 23 km bounce
  CHECK_THROWS_WITH(validateDribbler(table, o, "--"),
                    Catch::StartsWith("--dt: 0.05 s is longer than the model's fastest time scale, 0.00253 s"));
  o.dt = 0.0025;
  CHECK_NOTHROW(validateDribbler(table, o, "--"));
  // At the largest step taken every metric is finite and the bounce stays on the millimetre scale.
  const DribblerRun run = simulateDribbler(table, o);
  CHECK(std::isfinite(run.metrics.settle_time));
  CHECK(run.metrics.max_gap < 0.1);
  // The adaptive method controls its own steps: dt is only its largest.
  o.dt = 0.05;
  o.method = DribblerMethod::kAdaptive;
  CHECK_NOTHROW(validateDribbler(table, o, "--"));
}

TEST_CASE("sweeps are capped in runs, steps and recorded samples", "[dribbler][sweep][bounds]") {
  const DribblerModel base = tableOne(0.05);
  DribblerRunOptions o;
  CHECK_THROWS_WITH(sweepCases(base, o, {0.05}, {parseSweep("k1=1000:4000:1000000"), parseSweep("c1=1:2:1000000")}),
                    "--sweep: runs (masses x sweep values): 1e+12, more than the cap of 1e+06 (docs/bounds.md)");
  // 2 s at 1e-4 s is 2e4 steps a run: 10^4 runs are 2e8 steps.
  CHECK_THROWS_WITH(sweepCases(base, o, {0.05}, {parseSweep("k1=1000:4000:10000")}),
                    "--sweep: steps of every run together (t-end / dt each): 2e+08, more than the cap of 1e+08 "
                    "(docs/bounds.md)");
  o.record = true;
  o.dt = 1e-6;  // 2e6 samples of one run to write
  CHECK_THROWS_WITH(sweepCases(base, o, {0.05}, {}),
                    "--dt: samples to record for --csv or --plot (t-end / dt each): 2e+06, more than the cap of 1e+06 "
                    "(docs/bounds.md)");
}

TEST_CASE("the pivot's inputs and the model it gives are bounded", "[dribbler][pivot][bounds]") {
  CHECK_THROWS_WITH(pivotEquivalent({1e3, 0.06, 0.03, 0.04, 0.16, 0.032}, "--"),
                    "--bar-mass: expected at most 100 kg, got 1000");
  // I = 1.2e-4 kg m^2 (the hand case above) over L^2 = 1e-8 m^2: M = 12000 kg.
  CHECK_THROWS_WITH(pivotEquivalent({0.1, 0.06, 0.03, 1e-4, 0.16, 0.032}, "--"),
                    Catch::StartsWith("--pivot: the bar gives M = 1") &&
                        Catch::Contains(" kg: expected at most 100 kg, got 1"));
  CHECK_THROWS_WITH(pivotEquivalent({0.1, 0.06, 0.03, 1e-300, 0.16, 0.032}, "--"),
                    "--pivot: the bar gives M = inf kg: expected a finite number, got inf");
}

TEST_CASE("sweeps include both ends and refuse bad ranges", "[dribbler][sweep]") {
  const SweepAxis a = parseSweep("k1=1000:4000:4");
  CHECK(a.name == "k1");
  REQUIRE(a.values.size() == 4);
  CHECK(a.values[0] == 1000.0);
  CHECK(a.values[1] == Approx(2000.0));
  CHECK(a.values[3] == 4000.0);
  CHECK(parseSweep("M=0.1:0.1:1").values == std::vector<double>{0.1});
  CHECK_THROWS_WITH(parseSweep("k1=1:2:0"), Catch::Contains("N must be a whole number from 1"));
  CHECK_THROWS_WITH(parseSweep("k1=3:2:4"), "--sweep k1=3:2:4: START 3 is after STOP 2");
  CHECK_THROWS_WITH(parseSweep("q=1:2:3"), Catch::Contains("unknown parameter 'q'"));
  CHECK_THROWS_WITH(parseSweep("k1=1:x:3"), Catch::Contains("expected NAME=START:STOP:N"));
  // A sweep of M replaces the M list; another sweep multiplies it.
  const DribblerModel base = tableOne(0.05);
  DribblerRunOptions o;
  CHECK(sweepCases(base, o, {0.05, 0.15, 0.25}, {parseSweep("M=0.1:0.3:5")}).size() == 5);
  CHECK(sweepCases(base, o, {0.05, 0.15, 0.25}, {parseSweep("k1=1000:2000:2"), parseSweep("c1=1:2:3")}).size() == 18);
  CHECK_THROWS_AS(sweepCases(base, o, {0.05}, {parseSweep("k2=-1:1:3")}), InputError);
}

TEST_CASE("parallel sweeps give the same metrics as serial ones", "[dribbler][sweep]") {
  DribblerRunOptions o;
  o.t_end = 0.5;
  const auto cases = sweepCases(tableOne(0.05), o, {0.05}, {parseSweep("M=0.05:0.25:6"), parseSweep("c1=1:9:3")});
  const auto one = runDribblerCases(cases, 1);
  const auto two = runDribblerCases(cases, 2);
  REQUIRE(one.size() == 18);
  for (std::size_t k = 0; k < one.size(); ++k) {
    CHECK(one[k].metrics.max_gap == two[k].metrics.max_gap);
    CHECK(one[k].metrics.settle_time == two[k].metrics.settle_time);
  }
}

}  // namespace ssl
