#include "ssltool/predict/possession_timeline.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/formats/csv_writer.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// +1 us, −1 them, 0 neither.
int side(PossessionVerdict v) {
  switch (v) {
    case PossessionVerdict::kOurs:
    case PossessionVerdict::kOursControlled: return 1;
    case PossessionVerdict::kTheirs:
    case PossessionVerdict::kTheirsControlled: return -1;
    case PossessionVerdict::kNone:
    case PossessionVerdict::kContested: return 0;
  }
  return 0;
}

std::size_t slot(PossessionVerdict v) { return static_cast<std::size_t>(v); }

}  // namespace

TimelineSample timelineSample(double t, const PossessionResult& result) {
  TimelineSample s;
  s.t = t;
  s.verdict = result.verdict;
  s.our_id = result.our_best ? result.our_best->id : -1;
  s.our_time = result.our_best ? result.our_best->time : kNaN;
  s.their_id = result.their_best ? result.their_best->id : -1;
  s.their_time = result.their_best ? result.their_best->time : kNaN;
  return s;
}

TimelineSummary summarizeTimeline(std::span<const TimelineSample> samples) {
  static_assert(static_cast<std::size_t>(PossessionVerdict::kTheirsControlled) + 1 == kPossessionVerdicts.size());
  TimelineSummary out;
  out.samples = samples.size();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!std::isfinite(samples[k].t)) {
      throw InputError(fmt::format("timeline: sample {}: t = {} is not a finite time", k, samples[k].t));
    }
    if (k > 0 && samples[k].t < samples[k - 1].t) {
      throw InputError(fmt::format("timeline: sample {}: t = {} s is before the previous {} s", k, samples[k].t,
                                   samples[k - 1].t));
    }
  }
  int last_side = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    double held = 0;
    if (k + 1 < samples.size()) {
      held = samples[k + 1].t - samples[k].t;
    } else if (k > 0) {
      held = samples[k].t - samples[k - 1].t;
    }
    out.time[slot(samples[k].verdict)] += held;
    out.duration += held;
    if (k > 0 && samples[k].verdict != samples[k - 1].verdict) ++out.verdict_changes;
    const int s = side(samples[k].verdict);
    if (s != 0) {
      if (last_side != 0 && s != last_side) ++out.possession_changes;
      last_side = s;
    }
  }
  if (out.duration > 0) {
    for (std::size_t v = 0; v < out.share.size(); ++v) out.share[v] = out.time[v] / out.duration;
  } else if (!samples.empty()) {
    for (const TimelineSample& s : samples) out.share[slot(s.verdict)] += 1.0 / static_cast<double>(samples.size());
  }
  return out;
}

namespace {
// One row a sample; a team without a best robot gets two empty cells.
void writeTimelineRows(CsvWriter& csv, std::span<const TimelineSample> samples) {
  const auto id = [](int robot) { return robot < 0 ? std::nullopt : std::optional<int>(robot); };
  const auto time = [](int robot, double t) { return robot < 0 ? std::nullopt : std::optional<double>(t); };
  for (const TimelineSample& s : samples) {
    csv.row(s.t, toString(s.verdict), id(s.our_id), time(s.our_id, s.our_time), id(s.their_id),
            time(s.their_id, s.their_time));
  }
}

CsvWriter timelineCsvWriter(TextOutput out) {
  return CsvWriter(std::move(out), {{"t", "{:.4f}"}, {"verdict"}, {"our_id"}, {"our_time", "{:.4f}"}, {"their_id"},
                                    {"their_time", "{:.4f}"}});
}
}  // namespace

std::string timelineCsv(std::span<const TimelineSample> samples) {
  CsvWriter csv = timelineCsvWriter(TextOutput::memory());
  writeTimelineRows(csv, samples);
  return csv.output().text();
}

void writeTimelineCsv(const std::string& path, std::span<const TimelineSample> samples) {
  CsvWriter csv = timelineCsvWriter(TextOutput::file(path));
  writeTimelineRows(csv, samples);
  csv.commit();
}

nlohmann::json toJson(const TimelineSummary& summary) {
  nlohmann::json share = nlohmann::json::object(), time = nlohmann::json::object();
  for (PossessionVerdict v : kPossessionVerdicts) {
    share[std::string(toString(v))] = summary.share[slot(v)];
    time[std::string(toString(v))] = summary.time[slot(v)];
  }
  return nlohmann::json{{"samples", summary.samples},
                        {"duration", summary.duration},
                        {"share", share},
                        {"time", time},
                        {"possession_changes", summary.possession_changes},
                        {"verdict_changes", summary.verdict_changes}};
}

std::string summaryText(const TimelineSummary& summary) {
  std::string text = fmt::format("{} frames over {:.2f} s\n", summary.samples, summary.duration);
  for (PossessionVerdict v : kPossessionVerdicts) {
    text += fmt::format("  {:<18} {:5.1f} %  {:8.2f} s\n", toString(v), 100.0 * summary.share[slot(v)],
                        summary.time[slot(v)]);
  }
  text += fmt::format("  possession changes {}\n", summary.possession_changes);
  return text;
}

}  // namespace ssl
