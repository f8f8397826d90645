#include "ssltool/dribbler/contact_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

using Y = std::array<double, 4>;  // x1, v1, x2, v2

// The adaptive method's per-step error bound [m, m/s]: above the rounding of millimetre positions,
// at most 1.
constexpr Range kToleranceRange{1e-15, 1.0};
// A fixed step may be at most this times the model's fastest time scale (validateDribbler).
constexpr double kMaxStepRate = 1.0;

Y derivative(const DribblerModel& mdl, const Y& y, bool contact) {
  const double spring2 = -mdl.k2 * y[2] - mdl.c2 * y[3];
  if (!contact) {
    // Eq. (1): separated. The ball is pushed by f alone; the bar returns on its suspension.
    return {y[1], mdl.f / mdl.m, y[3], spring2 / mdl.M};
  }
  // Eq. (2): in contact. The contact spring-damper acts on both, in opposite directions.
  const double contact_force = mdl.k1 * (y[0] - y[2]) + mdl.c1 * (y[1] - y[3]);
  return {y[1], (mdl.f - contact_force) / mdl.m, y[3], (spring2 + contact_force) / mdl.M};
}

Y axpy(const Y& y, double h, const Y& k) { return {y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2], y[3] + h * k[3]}; }

// Case: one classical Runge–Kutta step of length h in a fixed contact mode.
Y stepRk4(const DribblerModel& mdl, const Y& y, double h, bool contact) {
  const Y k1 = derivative(mdl, y, contact);
  const Y k2 = derivative(mdl, axpy(y, 0.5 * h, k1), contact);
  const Y k3 = derivative(mdl, axpy(y, 0.5 * h, k2), contact);
  const Y k4 = derivative(mdl, axpy(y, h, k3), contact);
  Y out;
  for (int i = 0; i < 4; ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

// Case: one Dormand–Prince 5(4) step of length h; `error` gets the largest component difference
// between the 5th- and 4th-order solutions.
Y stepDormandPrince(const DribblerModel& mdl, const Y& y, double h, bool contact, double& error) {
  constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  auto combo = [&](std::initializer_list<std::pair<double, const Y*>> terms) {
    Y out = y;
    for (const auto& [c, k] : terms)
      for (int i = 0; i < 4; ++i) out[i] += h * c * (*k)[i];
    return out;
  };
  const Y k1 = derivative(mdl, y, contact);
  const Y k2 = derivative(mdl, combo({{a21, &k1}}), contact);
  const Y k3 = derivative(mdl, combo({{a31, &k1}, {a32, &k2}}), contact);
  const Y k4 = derivative(mdl, combo({{a41, &k1}, {a42, &k2}, {a43, &k3}}), contact);
  const Y k5 = derivative(mdl, combo({{a51, &k1}, {a52, &k2}, {a53, &k3}, {a54, &k4}}), contact);
  const Y k6 = derivative(mdl, combo({{a61, &k1}, {a62, &k2}, {a63, &k3}, {a64, &k4}, {a65, &k5}}), contact);
  const Y y5 = combo({{b1, &k1}, {b3, &k3}, {b4, &k4}, {b5, &k5}, {b6, &k6}});
  const Y k7 = derivative(mdl, y5, contact);
  error = 0;
  for (int i = 0; i < 4; ++i) {
    const double e = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
    error = std::max(error, std::abs(e));
  }
  return y5;
}

// A quantity of the model or the pivot bar: positive (or >= 0), then within `range`.
void checkQuantity(double v, bool positive, const Range& range, std::string_view unit, std::string_view label,
                   std::string_view name) {
  if (!std::isfinite(v) || (positive ? !(v > 0) : !(v >= 0))) {
    throw InputError(
        fmt::format("{}{}: expected {}, got {}", label, name, positive ? "a positive number" : "a number >= 0", v));
  }
  checkRange(v, range, unit, label, name);
}

double gap(const Y& y) { return y[0] - y[2]; }  // x1 − x2: ≥ 0 in contact

// The metrics, updated at every sample (step ends and switch instants).
struct MetricsTracker {
  DribblerMetrics m;
  double prev_t = 0, prev_dev = 0;
  bool prev_outside = false;

  void sample(double t, const Y& y, bool contact) {
    m.x1_peak = std::max(m.x1_peak, y[0]);
    if (!contact) m.max_gap = std::max(m.max_gap, y[2] - y[0]);
    const double dev = std::abs(y[0] - m.x1_steady);
    const bool outside = dev > kSettleBand_m;
    if (outside) {
      m.settle_time = t;
    } else if (prev_outside) {
      // Left the band between the samples: interpolate the crossing.
      m.settle_time = prev_t + (t - prev_t) * (prev_dev - kSettleBand_m) / (prev_dev - dev);
    }
    prev_t = t;
    prev_dev = dev;
    prev_outside = outside;
  }
};

}  // namespace

void dribblerAccelerations(const DribblerModel& model, const DribblerState& s, bool contact, double& a1, double& a2) {
  const Y d = derivative(model, {s.x1, s.v1, s.x2, s.v2}, contact);
  a1 = d[1];
  a2 = d[3];
}

DribblerRun simulateDribbler(const DribblerModel& model, const DribblerRunOptions& options) {
  SSL_DEMAND(model.m > 0 && model.M > 0 && options.dt > 0 && options.t_end > 0);
  DribblerRun run;
  MetricsTracker tracker;
  tracker.m.x1_steady = model.f / model.k2 + model.f / model.k1;
  Y y = {0.0, model.v0, 0.0, 0.0};
  bool contact = true;  // x1 − x2 = 0 ≥ 0 at t = 0
  double t = 0;
  auto record = [&](double time) {
    if (options.record) run.states.push_back({time, y[0], y[1], y[2], y[3], contact});
  };
  tracker.sample(0.0, y, contact);
  record(0.0);

  const bool rk4 = options.method == DribblerMethod::kRk4;
  double h_adaptive = std::min(options.dt, 1e-5);
  double attempts = 0;  // steps tried, the rejected ones too
  while (t < options.t_end - 1e-15) {
    // The fixed-step count is checked before the run (validateDribbler); the adaptive one only here.
    if (!rk4 && ++attempts > kMaxSimulationSteps) {
      throw InputError(fmt::format("--tolerance: the adaptive run takes more than {:g} steps, the cap "
                                   "(docs/bounds.md): a larger --tolerance or --dt",
                                   kMaxSimulationSteps));
    }
    if (static_cast<double>(run.states.size()) > kMaxRecordedSamples) {
      throw InputError(fmt::format("--dt: the run records more than {:g} samples, the cap on --csv and --plot "
                                   "(docs/bounds.md): a larger --dt or a shorter --t-end",
                                   kMaxRecordedSamples));
    }
    double h = rk4 ? std::min(options.dt, options.t_end - t) : std::min({h_adaptive, options.dt, options.t_end - t});
    Y next;
    if (rk4) {
      next = stepRk4(model, y, h, contact);
    } else {
      double err = 0;
      next = stepDormandPrince(model, y, h, contact, err);
      const double ratio = err / options.tolerance;
      if (ratio > 1.0) {  // reject and shrink
        h_adaptive = h * std::clamp(0.9 * std::pow(ratio, -0.2), 0.1, 0.5);
        continue;
      }
      h_adaptive = h * std::clamp(0.9 * std::pow(std::max(ratio, 1e-12), -0.2), 1.0, 5.0);
    }
    ++tracker.m.steps;
    const bool next_contact = gap(next) >= 0;
    if (next_contact != contact) {
      // The switch lies inside the step: find τ with gap(step(τ)) = 0 by regula falsi (Illinois),
      // integrate to it in the old mode, switch, and leave the rest of the step to the next pass.
      auto stepTo = [&](double tau) {
        double unused = 0;
        return rk4 ? stepRk4(model, y, tau, contact) : stepDormandPrince(model, y, tau, contact, unused);
      };
      double a = 0, ga = gap(y), b = h, gb = gap(next);
      if (ga == 0) ga = contact ? 1e-300 : -1e-300;  // just switched here: the old side's sign
      int side = 0;
      for (int it = 0; it < 100 && b - a > 1e-14 * h; ++it) {
        double c = (a * gb - b * ga) / (gb - ga);
        c = std::clamp(c, a + 0.01 * (b - a), b - 0.01 * (b - a));
        const double gc = gap(stepTo(c));
        if ((gc >= 0) == contact) {
          a = c;
          ga = gc;
          if (side == 1) gb *= 0.5;
          side = 1;
        } else {
          b = c;
          gb = gc;
          if (side == -1) ga *= 0.5;
          side = -1;
        }
      }
      y = stepTo(b);
      t += b;
      y[2] = y[0];  // exactly at the switch, against the bracket's last 1e-14
      if (contact) ++tracker.m.bounces;
      tracker.sample(t, y, contact);
      contact = !contact;
      tracker.sample(t, y, contact);
      record(t);
      continue;
    }
    y = next;
    t += h;
    tracker.sample(t, y, contact);
    record(t);
  }
  run.metrics = tracker.m;
  const DribblerMetrics& r = run.metrics;
  for (const auto& [name, value] : {std::pair{"max_gap", r.max_gap}, {"x1_peak", r.x1_peak},
                                    {"x1_steady", r.x1_steady}, {"settle_time", r.settle_time}}) {
    // Within validateDribbler's bounds this does not happen; if it does, no null is reported.
    if (!std::isfinite(value)) {
      throw InputError(fmt::format("the run with M = {} kg, dt = {} s diverged ({} is {}): a smaller --dt", model.M,
                                   options.dt, name, value));
    }
  }
  return run;
}

double dribblerFastestRate(const DribblerModel& model) {
  // The linear system y' = A·y of each mode, y = (x1, v1, x2, v2) (eqs. (1)-(2) without f, which
  // only shifts the equilibrium): the largest |eigenvalue| of either.
  const auto largest = [](const Eigen::Matrix4d& a) {
    return Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues().cwiseAbs().maxCoeff();
  };
  const double m = model.m, M = model.M;
  Eigen::Matrix4d contact;
  contact << 0, 1, 0, 0,                                                    //
      -model.k1 / m, -model.c1 / m, model.k1 / m, model.c1 / m,             //
      0, 0, 0, 1,                                                           //
      model.k1 / M, model.c1 / M, -(model.k1 + model.k2) / M, -(model.c1 + model.c2) / M;
  Eigen::Matrix4d separated = Eigen::Matrix4d::Zero();
  separated(0, 1) = 1;
  separated(2, 3) = 1;
  separated(3, 2) = -model.k2 / M;
  separated(3, 3) = -model.c2 / M;
  return std::max(largest(contact), largest(separated));
}

void validateDribbler(const DribblerModel& m, const DribblerRunOptions& o, std::string_view label) {
  const auto check = [&](const char* name, double v, const Range& range, bool positive, std::string_view unit) {
    checkQuantity(v, positive, range, unit, label, name);
  };
  check("m", m.m, kMassRange_kg, true, "kg");
  check("M", m.M, kMassRange_kg, true, "kg");
  check("k1", m.k1, kStiffnessRange_Npm, true, "N/m");
  check("k2", m.k2, kStiffnessRange_Npm, true, "N/m");
  check("c1", m.c1, kDampingRange_Nspm, false, "N*s/m");
  check("c2", m.c2, kDampingRange_Nspm, false, "N*s/m");
  checkRange(m.v0, kVelocityRange_mps, "m/s", label, "v0");
  check("f", m.f, kForceRange_N, false, "N");
  check("dt", o.dt, kTimeStepRange_s, true, "s");
  check("t-end", o.t_end, kDurationRange_s, true, "s");
  check("tolerance", o.tolerance, kToleranceRange, true, "");
  checkCap(o.t_end / o.dt, kMaxSimulationSteps, fmt::format("{}dt: ", label), "steps (t-end / dt)");
  if (o.method == DribblerMethod::kRk4) {
    // Case: fixed steps. Classical RK4 is stable only for h·|λ| within about 2.8; a step longer
    // than the model's fastest time scale 1/|λ| also misses the contact's oscillation. Beyond it
    // the run diverges (a bounce of kilometres), so it is refused.
    const double rate = dribblerFastestRate(m);
    if (o.dt * rate > kMaxStepRate) {
      throw InputError(fmt::format("{}dt: {} s is longer than the model's fastest time scale, {:.3g} s (1 over the "
                                   "largest |eigenvalue| of eqs. (1)-(2), {:.4g} 1/s): RK4 diverges beyond it",
                                   label, o.dt, kMaxStepRate / rate, rate));
    }
  }
}

PivotEquivalent pivotEquivalent(const PivotBar& bar, std::string_view label) {
  auto check = [&](const char* name, double v, bool allow_zero, const Range& range, std::string_view unit) {
    checkQuantity(v, !allow_zero, range, unit, label, name);
  };
  check("bar-mass", bar.bar_mass, false, kMassRange_kg, "kg");
  check("bar-length", bar.bar_length, false, kLengthRange_m, "m");
  check("pivot-offset", bar.pivot_offset, true, kLengthRange_m, "m");
  check("contact-distance", bar.contact_distance, false, kLengthRange_m, "m");
  check("k-theta", bar.k_theta, false, kStiffnessRange_Npm, "N*m/rad");
  check("c-theta", bar.c_theta, true, kDampingRange_Nspm, "N*m*s/rad");
  PivotEquivalent eq;
  // Slender bar about its centre, moved to the pivot (parallel axes).
  eq.inertia = bar.bar_mass * bar.bar_length * bar.bar_length / 12.0 + bar.bar_mass * bar.pivot_offset * bar.pivot_offset;
  const double l2 = bar.contact_distance * bar.contact_distance;
  eq.M = eq.inertia / l2;
  eq.k2 = bar.k_theta / l2;
  eq.c2 = bar.c_theta / l2;
  // The 1-DOF model's own bounds (validateDribbler), named after what gave them.
  for (const auto& [name, value, range, unit] :
       {std::tuple{"M", eq.M, kMassRange_kg, "kg"}, {"k2", eq.k2, kStiffnessRange_Npm, "N/m"},
        {"c2", eq.c2, kDampingRange_Nspm, "N*s/m"}}) {
    if (!range.contains(value)) {
      throw InputError(fmt::format("{}pivot: the bar gives {} = {} {}: {}", label, name, value, unit,
                                   rangeMessage(value, range, unit)));
    }
  }
  return eq;
}

}  // namespace ssl
