#include "ssltool/dribbler/sweep.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"

namespace ssl {
namespace {

constexpr std::array<std::string_view, 9> kNames = {"m", "M", "k1", "k2", "c1", "c2", "v0", "f", "dt"};

double* parameterSlot(DribblerModel& model, DribblerRunOptions& options, std::string_view name) {
  if (name == "m") return &model.m;
  if (name == "M") return &model.M;
  if (name == "k1") return &model.k1;
  if (name == "k2") return &model.k2;
  if (name == "c1") return &model.c1;
  if (name == "c2") return &model.c2;
  if (name == "v0") return &model.v0;
  if (name == "f") return &model.f;
  if (name == "dt") return &options.dt;
  return nullptr;
}

bool parseNumber(std::string_view text, double& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

SweepAxis parseSweep(const std::string& text) {
  const std::string label = fmt::format("--sweep {}", shownValue(text));
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw InputError(fmt::format("{}: expected NAME=START:STOP:N", label));
  SweepAxis axis;
  axis.name = text.substr(0, eq);
  bool known = false;
  for (std::string_view n : kNames) known = known || n == axis.name;
  if (!known) {
    throw InputError(fmt::format("{}: unknown parameter {} (expected m, M, k1, k2, c1, c2, v0, f or dt)", label,
                                 quotedValue(axis.name)));
  }
  const std::string_view rest = std::string_view(text).substr(eq + 1);
  const std::size_t c1 = rest.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : rest.find(':', c1 + 1);
  double start = 0, stop = 0, count = 0;
  if (c2 == std::string_view::npos || rest.find(':', c2 + 1) != std::string_view::npos ||
      !parseNumber(rest.substr(0, c1), start) || !parseNumber(rest.substr(c1 + 1, c2 - c1 - 1), stop) ||
      !parseNumber(rest.substr(c2 + 1), count)) {
    throw InputError(fmt::format("{}: expected NAME=START:STOP:N with numbers", label));
  }
  if (count < 1 || count != std::floor(count) || count > 1e6) {
    throw InputError(fmt::format("{}: N must be a whole number from 1 to 10^6, got {}", label, count));
  }
  if (start > stop) throw InputError(fmt::format("{}: START {} is after STOP {}", label, start, stop));
  const auto n = static_cast<std::size_t>(count);
  for (std::size_t i = 0; i < n; ++i) {
    axis.values.push_back(n == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1));
  }
  return axis;
}

void setDribblerParameter(DribblerModel& model, DribblerRunOptions& options, std::string_view name, double value) {
  double* slot = parameterSlot(model, options, name);
  SSL_DEMAND(slot != nullptr);
  *slot = value;
}

double dribblerParameter(const DribblerModel& model, const DribblerRunOptions& options, std::string_view name) {
  DribblerModel m = model;
  DribblerRunOptions o = options;
  double* slot = parameterSlot(m, o, name);
  SSL_DEMAND(slot != nullptr);
  return *slot;
}

std::vector<DribblerCase> sweepCases(const DribblerModel& base, const DribblerRunOptions& options,
                                     const std::vector<double>& masses, const std::vector<SweepAxis>& axes) {
  std::vector<DribblerCase> cases = {{base, options}};
  bool sweeps_mass = false;
  for (const SweepAxis& axis : axes) sweeps_mass = sweeps_mass || axis.name == "M";
  double count = sweeps_mass ? 1.0 : static_cast<double>(masses.size());
  for (const SweepAxis& axis : axes) count *= static_cast<double>(axis.values.size());
  checkCap(count, kMaxRuns, "--sweep: ", "runs (masses x sweep values)");
  if (!sweeps_mass) {
    cases.clear();
    for (double M : masses) {
      DribblerCase c{base, options};
      c.model.M = M;
      cases.push_back(c);
    }
  }
  for (const SweepAxis& axis : axes) {
    std::vector<DribblerCase> next;
    next.reserve(cases.size() * axis.values.size());
    for (const DribblerCase& c : cases) {
      for (double v : axis.values) {
        DribblerCase d = c;
        setDribblerParameter(d.model, d.options, axis.name, v);
        next.push_back(d);
      }
    }
    cases = std::move(next);
  }
  double steps = 0;  // fixed-step counts; an adaptive run takes at least as many
  for (const DribblerCase& c : cases) {
    validateDribbler(c.model, c.options, "--sweep: ");
    steps += c.options.t_end / c.options.dt;
  }
  checkCap(steps, kMaxTotalSimulationSteps, "--sweep: ", "steps of every run together (t-end / dt each)");
  if (options.record) checkCap(steps, kMaxRecordedSamples, "--dt: ", "samples to record for --csv or --plot (t-end / dt each)");
  return cases;
}

std::vector<DribblerRun> runDribblerCases(const std::vector<DribblerCase>& cases, int threads) {
  std::vector<DribblerRun> runs(cases.size());
  parallelFor<4>(cases.size(), threads,
                 [&](std::size_t k) { runs[k] = simulateDribbler(cases[k].model, cases[k].options); });
  return runs;
}

}  // namespace ssl
