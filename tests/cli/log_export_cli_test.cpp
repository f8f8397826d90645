// ssltool log export and log generate end to end, on the committed sample log
// (data/logs/sample.log.gz) and on logs generated here.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

#include "ssltool/params/params.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/pipeline/log_world.hpp"
#include "ssltool/synth/sample_log.hpp"

namespace ssl {
namespace {

using nlohmann::json;

const std::string kSample = std::string(SSL_SOURCE_DIR) + "/data/logs/sample.log.gz";

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}


// The full tracked export of the sample log, run once.
const std::vector<std::string>& sampleLines() {
  static const std::vector<std::string> lines = [] {
    const test::RunResult r = test::runSsltool("log export '" + kSample + "' --jsonl");
    REQUIRE(r.exit_code == 0);
    return linesOf(r.out);
  }();
  return lines;
}

TEST_CASE("log export of the sample log writes world states that possession reads") {
  const std::vector<std::string>& lines = sampleLines();
  REQUIRE(lines.size() > 4300);  // one a frame: ~4 cameras × 75 Hz × 15 s
  double last_t = -1;
  int with_ball = 0, goalies = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const WorldState w = parseWorldState(lines[i], "line " + std::to_string(i + 1) + ": ");
    REQUIRE(w.t > last_t);
    last_t = w.t;
    REQUIRE(w.referee);
    REQUIRE(w.robots.size() <= 22);
    with_ball += w.ball ? 1 : 0;
    for (const RobotState& r : w.robots) goalies += r.goalie ? 1 : 0;
  }
  CHECK(last_t > 14.9);
  CHECK(last_t <= 15.0);
  CHECK(with_ball > static_cast<int>(lines.size()) * 9 / 10);
  CHECK(goalies > static_cast<int>(lines.size()));  // both keepers in nearly every state
  const json last = json::parse(lines.back());
  CHECK(last["referee"]["command"] == "HALT");
  CHECK(last["referee"]["yellow_goalkeeper"] == kSampleYellowGoalkeeper);
}

TEST_CASE("log export --every --from and --to select lines of the full export") {
  const std::vector<std::string>& all = sampleLines();
  const test::RunResult every = test::runSsltool("log export '" + kSample + "' --jsonl --every 10");
  REQUIRE(every.exit_code == 0);
  const std::vector<std::string> thinned = linesOf(every.out);
  REQUIRE(thinned.size() == (all.size() + 9) / 10);
  for (std::size_t i = 0; i < thinned.size(); ++i) REQUIRE(thinned[i] == all[10 * i]);

  const test::RunResult window = test::runSsltool("log export '" + kSample + "' --jsonl --from 5 --to 6.5");
  REQUIRE(window.exit_code == 0);
  const std::vector<std::string> part = linesOf(window.out);
  REQUIRE(part.size() > 400);  // 1.5 s at 300 frames/s
  REQUIRE(part.size() < 460);
  std::size_t first = 0;
  while (first < all.size() && all[first] != part.front()) ++first;
  REQUIRE(first + part.size() <= all.size());
  for (std::size_t i = 0; i < part.size(); ++i) REQUIRE(part[i] == all[first + i]);
  const double t0 = json::parse(part.front())["t"].get<double>();
  CHECK(t0 > 4.98);
  CHECK(t0 < 5.0);

  CHECK(test::runSsltool("log export '" + kSample + "' --jsonl --every 0").exit_code == 2);
  CHECK(test::runSsltool("log export '" + kSample + "' --jsonl --from 3 --to 2").exit_code == 2);
  CHECK(test::runSsltool("log export '" + kSample + "'").exit_code == 2);  // --jsonl is required
}

TEST_CASE("log export output feeds possession --input line for line") {
  const test::TempDir tmp("log_export_possession");
  const std::string& dir = tmp.string();
  REQUIRE(test::runSsltool("log export '" + kSample + "' --jsonl --from 4 --to 4.5 --output " + dir + "/w.jsonl").exit_code == 0);
  const std::vector<std::string> states = linesOf(test::readFile(dir + "/w.jsonl"));
  REQUIRE(states.size() > 100);
  // --precision full: each verdict's t is its state's, every digit (rounded, it would be to 1 µs).
  const test::RunResult r = test::runSsltool("possession --input " + dir + "/w.jsonl --team blue --precision full");
  CHECK(r.exit_code == 0);
  const std::vector<std::string> verdicts = linesOf(r.out);
  REQUIRE(verdicts.size() == states.size());
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const json v = json::parse(verdicts[i]);
    REQUIRE_FALSE(v.contains("error"));
    REQUIRE(v["t"] == json::parse(states[i])["t"]);
  }
}

TEST_CASE("log export rounds to the quanta; --precision full writes the tracker's doubles") {
  const std::string window = " --jsonl --from 4 --to 5";
  const test::RunResult full = test::runSsltool("log export '" + kSample + "'" + window + " --precision full");
  const test::RunResult rounded = test::runSsltool("log export '" + kSample + "'" + window);
  REQUIRE(full.exit_code == 0);
  REQUIRE(rounded.exit_code == 0);
  const std::vector<std::string> full_lines = linesOf(full.out), rounded_lines = linesOf(rounded.out);
  // In full, each line is toJson of the state the pipeline makes in this process: the same keys in
  // the same order (ordered_json compares them in order) and the same doubles.
  LogWorldOptions options;
  options.from_s = 4;
  options.to_s = 5;
  std::vector<std::string> expected;
  const Params params = Params::defaults();
  forEachWorldState(kSample, params.tracker, params.ball, options,
                    [&](const WorldState& w) { expected.push_back(toJson(w).dump()); });
  REQUIRE(full_lines.size() == expected.size());
  REQUIRE(rounded_lines.size() == expected.size());
  REQUIRE(expected.size() > 200);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CAPTURE(i);
    REQUIRE(nlohmann::ordered_json::parse(full_lines[i]) == nlohmann::ordered_json::parse(expected[i]));
    // Rounded: 0.1 mm, 1 mm/s, 1 mrad, 1 us, each within half its quantum of the full value.
    const WorldState f = parseWorldState(full_lines[i], ""), r = parseWorldState(rounded_lines[i], "");
    REQUIRE(std::abs(r.t - f.t) <= 0.5e-6 + 1e-12);
    REQUIRE(r.robots.size() == f.robots.size());
    for (std::size_t k = 0; k < f.robots.size(); ++k) {
      REQUIRE((r.robots[k].pos - f.robots[k].pos).cwiseAbs().maxCoeff() <= 0.5e-4 + 1e-12);
      REQUIRE((r.robots[k].vel - f.robots[k].vel).cwiseAbs().maxCoeff() <= 0.5e-3 + 1e-12);
      REQUIRE(std::abs(r.robots[k].orientation - f.robots[k].orientation) <= 0.5e-3 + 1e-12);
    }
  }
  CHECK(rounded.out.size() < full.out.size() * 2 / 3);  // the point of rounding: a smaller file
  CHECK(test::runSsltool("log export '" + kSample + "' --jsonl --precision most").exit_code == 2);
}

TEST_CASE("log export --raw writes each detection frame in metres") {
  const test::RunResult r = test::runSsltool("log export '" + kSample + "' --jsonl --raw");
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> lines = linesOf(r.out);
  const test::RunResult info = test::runSsltool("log info --json '" + kSample + "'");
  REQUIRE(info.exit_code == 0);
  std::uint64_t frames = 0;
  const json summary = json::parse(info.out);
  for (const json& c : summary["cameras"]) frames += c["frames"].get<std::uint64_t>();
  REQUIRE(lines.size() == frames);
  int with_orientation = 0, robots = 0;
  for (const std::string& line : lines) {
    const json f = json::parse(line);
    REQUIRE(f["camera_id"].get<int>() >= 0);
    REQUIRE(f["camera_id"].get<int>() <= 3);
    REQUIRE(f["frame_number"].is_number_unsigned());
    REQUIRE(f["t_sent"].get<double>() > f["t_capture"].get<double>());
    REQUIRE(f["t_receive"].get<double>() > 1.72e9);
    for (const json& b : f["balls"]) {
      REQUIRE(std::abs(b["pos"][0].get<double>()) < 6.7);  // metres: the field is 12 m × 9 m
      REQUIRE(std::abs(b["pos"][1].get<double>()) < 5.2);
      REQUIRE(b["z"].get<double>() == 0);
      REQUIRE(b["confidence"].get<double>() <= 1);
    }
    for (const json& rb : f["robots"]) {
      REQUIRE((rb["team"] == "yellow" || rb["team"] == "blue"));
      REQUIRE(rb["id"].get<int>() <= 10);
      REQUIRE(std::abs(rb["pos"][0].get<double>()) < 6.7);
      REQUIRE(std::abs(rb["pos"][1].get<double>()) < 5.2);
      with_orientation += rb["orientation"].is_number() ? 1 : 0;
      ++robots;
    }
  }
  CHECK(robots > 20 * static_cast<int>(lines.size()) / 4);
  CHECK(with_orientation == robots);  // the sample's camera model always gives the heading

  const test::RunResult every = test::runSsltool("log export '" + kSample + "' --jsonl --raw --every 3 --to 1");
  REQUIRE(every.exit_code == 0);
  const std::vector<std::string> some = linesOf(every.out);
  REQUIRE(some.size() > 90);
  REQUIRE(some.size() < 110);  // 300 frames in the first second, one in 3
  for (std::size_t i = 0; i < some.size(); ++i) REQUIRE(some[i] == lines[3 * i]);
}

TEST_CASE("log export --output writes the file atomically and exits 2 for a file that is not a log") {
  const test::TempDir tmp("log_export_output");
  const std::string& dir = tmp.string();
  const test::RunResult r = test::runSsltool("log export '" + kSample + "' --jsonl --every 50 --output '" + dir + "/states.jsonl'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.empty());
  CHECK(r.err.find("states written") != std::string::npos);
  const std::vector<std::string> lines = linesOf(test::readFile(dir + "/states.jsonl"));
  REQUIRE(lines.size() == (sampleLines().size() + 49) / 50);
  CHECK(lines[1] == sampleLines()[50]);

  std::ofstream(dir + "/notes.txt") << "these are not the packets you are looking for\n";
  const test::RunResult bad = test::runSsltool("log export '" + dir + "/notes.txt' --jsonl --output '" + dir + "/bad.jsonl'");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("notes.txt") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.jsonl"));
  CHECK(test::runSsltool("log export '" + dir + "/missing.log' --jsonl").exit_code == 2);
}

TEST_CASE("log export of a cut log writes the states before the damage and exits 1") {
  const test::TempDir tmp("log_export_damage");
  const std::string& dir = tmp.string();
  const std::string whole = dir + "/whole.log";
  REQUIRE(test::runSsltool("log generate '" + whole + "' --duration 3").exit_code == 0);
  const std::string bytes = test::readFile(whole);
  std::ofstream(dir + "/cut.log", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * 6 / 10));

  const test::RunResult full = test::runSsltool("log export '" + whole + "' --jsonl");
  REQUIRE(full.exit_code == 0);
  const std::vector<std::string> all = linesOf(full.out);
  const test::RunResult cut = test::runSsltool("log export '" + dir + "/cut.log' --jsonl --output '" + dir + "/cut.jsonl'");
  CHECK(cut.exit_code == 1);
  CHECK(cut.err.find("cut short") != std::string::npos);
  const std::vector<std::string> before = linesOf(test::readFile(dir + "/cut.jsonl"));
  REQUIRE(before.size() > all.size() / 2);
  REQUIRE(before.size() < all.size());
  for (std::size_t i = 0; i < before.size(); ++i) REQUIRE(before[i] == all[i]);
  // On stdout too.
  const test::RunResult piped = test::runSsltool("log export '" + dir + "/cut.log' --jsonl");
  CHECK(piped.exit_code == 1);
  CHECK(linesOf(piped.out) == before);
}

TEST_CASE("log generate is deterministic and makes the committed sample log") {
  const test::TempDir tmp("log_generate");
  const std::string& dir = tmp.string();
  REQUIRE(test::runSsltool("log generate '" + dir + "/a.log.gz' --duration 2 --seed 7").exit_code == 0);
  REQUIRE(test::runSsltool("log generate '" + dir + "/b.log.gz' --duration 2 --seed 7").exit_code == 0);
  REQUIRE(test::runSsltool("log generate '" + dir + "/c.log.gz' --duration 2 --seed 8").exit_code == 0);
  CHECK(test::readFile(dir + "/a.log.gz") == test::readFile(dir + "/b.log.gz"));
  CHECK(test::readFile(dir + "/a.log.gz") != test::readFile(dir + "/c.log.gz"));
  CHECK(test::runSsltool("log generate '" + dir + "/d.log' --duration 0").exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/d.log"));

  const test::RunResult info = test::runSsltool("log info --json '" + dir + "/a.log.gz'");
  REQUIRE(info.exit_code == 0);
  const json s = json::parse(info.out);
  CHECK(s["compressed"] == true);
  CHECK(s["cameras"].size() == 4);
  CHECK(s["duration_s"].get<double>() > 1.99);
  CHECK(s["robots"]["yellow"].size() == 11);
  CHECK(s["robots"]["blue"].size() == 11);
  CHECK(s["commands"].contains("NORMAL_START"));
  CHECK(s["geometry"]["ball_model"]["acc_roll"].get<double>() == Approx(Params::defaults().ball.acc_roll).epsilon(1e-6));

  // The committed sample is `log generate` with the defaults, message for message (regenerate it
  // with scripts/make-sample-log when the camera model or the scene changes).
  REQUIRE(test::runSsltool("log generate '" + dir + "/sample.log.gz'").exit_code == 0);
  LogReader fresh(dir + "/sample.log.gz");
  LogReader committed(kSample);
  LogMessage a, b;
  std::uint64_t n = 0;
  while (fresh.next(a)) {
    REQUIRE(committed.next(b));
    REQUIRE(a.timestamp_ns == b.timestamp_ns);
    REQUIRE(a.type == b.type);
    REQUIRE(a.payload == b.payload);
    ++n;
  }
  CHECK_FALSE(committed.next(b));
  CHECK(n > 4000);
  CHECK(std::filesystem::file_size(kSample) < 2'000'000);
}

TEST_CASE("log export shows a progress line on a terminal only") {
  const test::TempDir tmp("log_export_progress");
  const std::string& dir = tmp.string();
  const std::string args = "log export '" + kSample + "' --jsonl --output " + dir + "/states.jsonl";
  // `script` gives the command a terminal; its output is what the terminal showed.
  const std::string log = dir + "/tty.log";
  const std::string command = std::string("script -qec \"'") + SSLTOOL_BINARY + "' " + args + "\" " + log +
                              " >/dev/null 2>&1 </dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  const std::string shown = test::readFile(log);
  CHECK(shown.find("\rlog export: 512 states, t ") != std::string::npos);
  // Not a terminal: the summary line alone.
  const test::RunResult piped = test::runSsltool(args);
  REQUIRE(piped.exit_code == 0);
  CHECK(piped.err.find('\r') == std::string::npos);
  CHECK(linesOf(piped.err).size() == 1);
}

TEST_CASE("log export --help documents every field it writes") {
  const test::RunResult r = test::runSsltool("log export --help");
  REQUIRE(r.exit_code == 0);
  for (const char* field : {"t ", "ball", "pos", "vel", "orientation", "angular_velocity", "goalie", "referee",
                            "stage", "command", "yellow_goalkeeper", "camera_id", "frame_number", "t_capture",
                            "t_sent", "t_receive", "confidence", "z:", "Exit codes"}) {
    INFO(field);
    CHECK(r.out.find(field) != std::string::npos);
  }
}

}  // namespace
}  // namespace ssl
