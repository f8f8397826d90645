// Parameter sweeps of the dribbler model: named parameters, grids of values, parallel runs.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ssltool/dribbler/contact_model.hpp"

namespace ssl {

/// One swept parameter: NAME=START:STOP:N, N values from START to STOP, both ends included.
struct SweepAxis {
  std::string name;  ///< m, M, k1, k2, c1, c2, v0, f or dt
  std::vector<double> values;
};

/// Parses "NAME=START:STOP:N". @throws InputError "--sweep k1=...: ..." on an unknown name, a
/// malformed or non-finite number, N < 1, or START after STOP.
SweepAxis parseSweep(const std::string& text);

/// Sets the parameter `name` of a run. @pre name is one parseSweep accepts.
void setDribblerParameter(DribblerModel& model, DribblerRunOptions& options, std::string_view name, double value);

/// The value of parameter `name`.
double dribblerParameter(const DribblerModel& model, const DribblerRunOptions& options, std::string_view name);

struct DribblerCase {
  DribblerModel model;
  DribblerRunOptions options;
};

/// Every combination of `axes` applied to `base` (the first axis varies slowest), once per mass of
/// `masses` unless an axis sweeps M. @throws InputError when a combination fails validateDribbler,
/// or past a cap of core/bounds.hpp: kMaxRuns runs, kMaxTotalSimulationSteps steps of them all, and
/// kMaxRecordedSamples samples with options.record.
std::vector<DribblerCase> sweepCases(const DribblerModel& base, const DribblerRunOptions& options,
                                     const std::vector<double>& masses, const std::vector<SweepAxis>& axes);

/// Runs every case on `threads` OpenMP threads (0: all); the same results whatever the count.
std::vector<DribblerRun> runDribblerCases(const std::vector<DribblerCase>& cases, int threads);

}  // namespace ssl
