// A possession timeline: one verdict per frame of a log (predict/possession.hpp), as CSV and as a
// summary (share of time per verdict, possession changes). Times in s, in the log's time base.
//
// Each sample holds from its time to the next sample's; the last one holds as long as the one before
// it (a single sample holds for no time, and the shares count samples then). Possession belongs to
// us in ours and ours-controlled, to them in theirs and theirs-controlled, to neither in contested
// and none; a possession change is a switch from one team to the other, neutral samples between
// them not counting (ours, contested, theirs is one change; ours, contested, ours is none).
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/predict/possession.hpp"

namespace ssl {

/// One frame's verdict and both best robots (id −1 and time NaN where a team has none).
struct TimelineSample {
  double t = 0;  ///< [s]
  PossessionVerdict verdict = PossessionVerdict::kNone;
  int our_id = -1;
  double our_time = 0;    ///< [s], NaN when our_id is −1
  int their_id = -1;
  double their_time = 0;  ///< [s], NaN when their_id is −1
};

/// The sample of `result`, taken at `t`.
TimelineSample timelineSample(double t, const PossessionResult& result);

struct TimelineSummary {
  std::size_t samples = 0;
  double duration = 0;                                  ///< sum of the samples' durations [s]
  std::array<double, kPossessionVerdicts.size()> time{};   ///< per verdict, in kPossessionVerdicts order [s]
  std::array<double, kPossessionVerdicts.size()> share{};  ///< time / duration, each in [0, 1]
  int possession_changes = 0;                           ///< switches between the teams
  int verdict_changes = 0;                              ///< samples whose verdict differs from the previous one
};

/// @throws InputError when a sample's time is not finite or is earlier than the one before
///         ("timeline: sample 12: t = 3.2 s is before the previous 3.3 s").
TimelineSummary summarizeTimeline(std::span<const TimelineSample> samples);

/// CSV (formats/csv_writer.hpp) with the header `t,verdict,our_id,our_time,their_id,their_time`;
/// empty id and time cells where a team has no best robot. Times with 4 decimals.
std::string timelineCsv(std::span<const TimelineSample> samples);

/// timelineCsv written atomically to `path`. @throws std::runtime_error naming the path.
void writeTimelineCsv(const std::string& path, std::span<const TimelineSample> samples);

/// {"samples", "duration", "share": {verdict: share, ...}, "time": {verdict: s, ...},
///  "possession_changes", "verdict_changes"}.
nlohmann::json toJson(const TimelineSummary& summary);

/// A few lines for people: duration, the share of each verdict, the possession changes.
std::string summaryText(const TimelineSummary& summary);

}  // namespace ssl
