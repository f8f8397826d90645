#include "ssltool/predict/possession_timeline.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

using V = PossessionVerdict;

std::vector<TimelineSample> samples(std::initializer_list<std::pair<double, V>> list) {
  std::vector<TimelineSample> out;
  for (const auto& [t, v] : list) {
    TimelineSample s;
    s.t = t;
    s.verdict = v;
    s.our_id = 1;
    s.our_time = 0.5;
    s.their_id = -1;
    s.their_time = std::nan("");
    out.push_back(s);
  }
  return out;
}

double shareOf(const TimelineSummary& s, V v) { return s.share[static_cast<std::size_t>(v)]; }

}  // namespace

TEST_CASE("shares of time per verdict: each sample holds until the next", "[io][timeline]") {
  // 0.0-0.1 ours, 0.1-0.3 contested (two samples), 0.3-0.4 theirs; the last, at 0.4, holds as long
  // as the one before it (0.1 s): theirs 0.2 s of 0.5 s.
  const auto s = samples({{0.0, V::kOurs}, {0.1, V::kContested}, {0.2, V::kContested}, {0.3, V::kTheirs},
                          {0.4, V::kTheirs}});
  const TimelineSummary sum = summarizeTimeline(s);
  CHECK(sum.samples == 5);
  CHECK(sum.duration == Approx(0.5).margin(1e-12));
  CHECK(shareOf(sum, V::kOurs) == Approx(0.2).margin(1e-12));
  CHECK(shareOf(sum, V::kContested) == Approx(0.4).margin(1e-12));
  CHECK(shareOf(sum, V::kTheirs) == Approx(0.4).margin(1e-12));
  CHECK(shareOf(sum, V::kNone) == 0.0);
  CHECK(sum.time[static_cast<std::size_t>(V::kTheirs)] == Approx(0.2).margin(1e-12));
  // ours → (contested) → theirs is one change of possession; the verdict changed twice.
  CHECK(sum.possession_changes == 1);
  CHECK(sum.verdict_changes == 2);
}

TEST_CASE("possession changes count team switches and not the neutral samples between them", "[io][timeline]") {
  // ours, none, ours: no change; ours-controlled → theirs → ours → theirs-controlled: three.
  const auto s = samples({{0, V::kOurs}, {1, V::kNone}, {2, V::kOurs}, {3, V::kOursControlled}, {4, V::kTheirs},
                          {5, V::kContested}, {6, V::kOurs}, {7, V::kTheirsControlled}});
  const TimelineSummary sum = summarizeTimeline(s);
  CHECK(sum.possession_changes == 3);
  CHECK(sum.verdict_changes == 7);
  // Uneven sampling: durations follow the times, not the counts (a 3 s gap counts 3 s).
  const auto gap = samples({{0, V::kOurs}, {3, V::kTheirs}, {3.5, V::kTheirs}});
  const TimelineSummary g = summarizeTimeline(gap);
  CHECK(g.duration == Approx(4.0).margin(1e-12));
  CHECK(shareOf(g, V::kOurs) == Approx(0.75).margin(1e-12));
}

TEST_CASE("one sample or none", "[io][timeline]") {
  const TimelineSummary empty = summarizeTimeline({});
  CHECK(empty.samples == 0);
  CHECK(empty.duration == 0.0);
  CHECK(shareOf(empty, V::kOurs) == 0.0);
  const auto one = samples({{2.0, V::kContested}});
  const TimelineSummary single = summarizeTimeline(one);
  CHECK(single.duration == 0.0);
  CHECK(shareOf(single, V::kContested) == 1.0);  // no time: the shares count samples
  CHECK(single.possession_changes == 0);
}

TEST_CASE("a timeline going back in time is refused", "[io][timeline]") {
  const auto s = samples({{1.0, V::kOurs}, {0.5, V::kOurs}});
  CHECK_THROWS_AS(summarizeTimeline(s), InputError);
  CHECK_THROWS_WITH(summarizeTimeline(s), "timeline: sample 1: t = 0.5 s is before the previous 1 s");
}

TEST_CASE("timeline CSV has the header and both bests and empty cells for a missing one", "[io][timeline]") {
  auto s = samples({{0.0, V::kOurs}, {0.0135, V::kTheirsControlled}});
  s[1].their_id = 7;
  s[1].their_time = 0.25;
  CHECK(timelineCsv(s) ==
        "t,verdict,our_id,our_time,their_id,their_time\n"
        "0.0000,ours,1,0.5000,,\n"
        "0.0135,theirs-controlled,1,0.5000,7,0.2500\n");
}

TEST_CASE("timeline summary JSON and text name every verdict", "[io][timeline]") {
  const auto s = samples({{0.0, V::kOurs}, {0.5, V::kTheirs}, {1.0, V::kTheirs}});
  const TimelineSummary sum = summarizeTimeline(s);
  const nlohmann::json j = toJson(sum);
  CHECK(j["samples"] == 3);
  CHECK(j["possession_changes"] == 1);
  CHECK(j["share"].size() == kPossessionVerdicts.size());
  CHECK(j["share"]["theirs"].get<double>() == Approx(2.0 / 3.0).margin(1e-12));
  CHECK(j["time"]["ours"].get<double>() == Approx(0.5).margin(1e-12));
  const std::string text = summaryText(sum);
  CHECK_THAT(text, Catch::StartsWith("3 frames over 1.50 s\n"));
  CHECK_THAT(text, Catch::Contains("theirs-controlled"));
  CHECK_THAT(text, Catch::Contains("possession changes 1"));
}

TEST_CASE("timelineSample takes the verdict and both bests", "[io][timeline]") {
  PossessionResult r;
  r.verdict = V::kContested;
  r.our_best = RobotCatch{};
  r.our_best->id = 4;
  r.our_best->time = 1.25;
  const TimelineSample s = timelineSample(3.5, r);
  CHECK(s.t == 3.5);
  CHECK(s.verdict == V::kContested);
  CHECK(s.our_id == 4);
  CHECK(s.our_time == 1.25);
  CHECK(s.their_id == -1);
  CHECK(std::isnan(s.their_time));
}

}  // namespace ssl
