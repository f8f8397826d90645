// End-to-end tests of `ssltool possession`: text, --json fields, batches, timelines, figures, bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/world_state_json.hpp"
#include "support/files.hpp"
#include "support/random_world_states.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
using nlohmann::json;
namespace fs = std::filesystem;

std::vector<json> jsonLines(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(json::parse(line));
  return out;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string robotJson(const char* team, int id, double x, double y, double orientation = 0.0, bool goalie = false) {
  return json{{"team", team}, {"id", id}, {"pos", {x, y}}, {"vel", {0.0, 0.0}}, {"orientation", orientation},
              {"goalie", goalie}}
      .dump();
}

// A ball at rest at (1, 0): our robot 0.5 m from it, theirs 3 m.
std::string nearState(const char* ours = "\"blue\"") {
  return std::string(R"({"ours": )") + ours + R"(, "ball": {"pos": [1, 0], "vel": [0, 0]}, "robots": [)" +
         robotJson("blue", 3, 0.5, 0) + ", " + robotJson("yellow", 5, 4, 0) + "]}";
}

// A pass from our robot at (−2, 0) to their robot at (2, 0): the ball starts at our dribbler and rolls
// to theirs at 2.5 m/s, 20 states 0.1 s apart, the ball's position from the two-phase model is not
// needed: each state gives the ball as the test places it.
std::string passSequence() {
  std::string text;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.1 * k;
    // The ball leaves our dribbler at t = 0.2 and sits at theirs from t = 1.5 on.
    double x = -2.0 + 0.0915 + 0.005;
    double vx = 0.0;
    if (t >= 1.5) {
      x = 2.0 - 0.0915 - 0.005;
    } else if (t >= 0.2) {
      x = -1.9 + 3.8 * (t - 0.2) / 1.3;
      vx = 3.0;
    }
    json s{{"t", t},
           {"ours", "blue"},
           {"ball", {{"pos", {x, 0.0}}, {"vel", {vx, 0.0}}}},
           {"robots",
            {json::parse(robotJson("blue", 1, -2, 0, 0.0)), json::parse(robotJson("yellow", 2, 2, 0, 3.14159265)),
             json::parse(robotJson("blue", 0, -5.8, 0, 0.0, true)), json::parse(robotJson("yellow", 0, 5.8, 0, 3.14, true))}}};
    text += s.dump() + "\n";
  }
  return text;
}

}  // namespace

TEST_CASE("possession --state prints the verdict and both best robots", "[cli][possession]") {
  const TempDir tmp("possession_state");
  const std::string& dir = tmp.string();
  writeFile(dir + "/s.json", nearState());
  const RunResult r = runSsltool("possession --state " + dir + "/s.json");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("possession: ours (ours: blue, theirs: yellow as profile 'default')\n"));
  // Rest to rest: 0.5 m in 2·sqrt(0.5/3.5) = 0.756 s, 3 m in 3/3 + 3/3.5 = 1.857 s.
  CHECK_THAT(r.out, Catch::Contains("our best    blue 3: 0.756 s"));
  CHECK_THAT(r.out, Catch::Contains("their best  yellow 5: 1.857 s"));
  CHECK_THAT(r.out, Catch::Contains("margin      0.100 s"));
  CHECK(r.err.empty());
}

TEST_CASE("possession --json has the documented fields", "[cli][possession]") {
  const TempDir tmp("possession_json");
  const std::string& dir = tmp.string();
  writeFile(dir + "/s.json", nearState());
  const RunResult r = runSsltool("possession --json --all-robots --state " + dir + "/s.json");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  for (const char* key : {"possession", "t", "our_best", "their_best", "holders", "margin", "robots", "opponent"}) {
    CAPTURE(key);
    CHECK(j.contains(key));
  }
  CHECK(j["possession"] == "ours");
  CHECK(j["opponent"] == "default");
  CHECK(j["margin"].get<double>() == 0.1);
  for (const char* key : {"team", "id", "time", "method", "point", "reaction_delay"}) {
    CAPTURE(key);
    CHECK(j["our_best"].contains(key));
  }
  CHECK(j["our_best"]["id"] == 3);
  CHECK(j["our_best"]["time"].get<double>() == Approx(2.0 * std::sqrt(0.5 / 3.5)).margin(1e-6));
  CHECK(j["their_best"]["team"] == "yellow");
  REQUIRE(j["robots"].size() == 2);
  CHECK(j["robots"][0].contains("pursuit"));
  CHECK(j["robots"][1]["intercept"].contains("time"));
  // Without --all-robots there is no robots list.
  CHECK_FALSE(json::parse(runSsltool("possession --json --state " + dir + "/s.json").out).contains("robots"));
}

TEST_CASE("possession --team and --goalie and --opponent change what counts", "[cli][possession]") {
  const TempDir tmp("possession_options");
  const std::string& dir = tmp.string();
  writeFile(dir + "/s.json", nearState());
  // --team yellow: the same state seen from the other side.
  const json other = json::parse(runSsltool("possession --json --team yellow --state " + dir + "/s.json").out);
  CHECK(other["possession"] == "theirs");
  // Our only robot as goalie: it is left out, so they get the ball.
  const json goalie = json::parse(runSsltool("possession --json --goalie blue:3 --state " + dir + "/s.json").out);
  CHECK(goalie["possession"] == "theirs");
  CHECK(goalie["our_best"].is_null());
  // A slow intercept-only opponent, 0.15 s late.
  const json slow = json::parse(runSsltool("possession --json --opponent slow-intercept --state " + dir + "/s.json").out);
  CHECK(slow["opponent"] == "slow-intercept");
  CHECK(slow["their_best"]["method"] == "intercept");
  CHECK(slow["their_best"]["reaction_delay"].get<double>() == 0.15);
  // A profile file.
  writeFile(dir + "/p.json", R"({"robot": {"v_max": 1.0, "a_max": 1.0}, "reaction_delay": 0.5, "mode": "pursuit"})");
  const json file = json::parse(runSsltool("possession --json --opponent " + dir + "/p.json --state " + dir + "/s.json").out);
  CHECK(file["opponent"] == "p");
  CHECK(file["their_best"]["method"] == "pursuit");
}

TEST_CASE("possession refuses bad states with one line and exit 2", "[cli][possession]") {
  const TempDir tmp("possession_bad");
  const std::string& dir = tmp.string();
  const auto run = [&](const std::string& state) {
    writeFile(dir + "/s.json", state);
    return runSsltool("possession --state " + dir + "/s.json");
  };
  const std::string label = "ssltool possession: error: --state " + dir + "/s.json: ";
  const RunResult malformed = run("{\"ours\": \"blue\", ");
  CHECK(malformed.exit_code == 2);
  CHECK_THAT(malformed.err, Catch::StartsWith(label + "not valid JSON"));
  CHECK(malformed.out.empty());
  const RunResult no_team = run(R"({"ours": "blue", "robots": [{"id": 1, "pos": [0, 0], "vel": [0, 0], "orientation": 0}]})");
  CHECK(no_team.exit_code == 2);
  CHECK(no_team.err == label + "robots[0].team: missing key\n");
  const RunResult twice = run(R"({"ours": "blue", "robots": [)" + robotJson("blue", 1, 0, 0) + ", " +
                              robotJson("blue", 1, 1, 0) + "]}");
  CHECK(twice.exit_code == 2);
  CHECK(twice.err == label + "robots[1]: blue robot 1 appears twice (also robots[0])\n");
  const RunResult no_ours = run(R"({"ball": {"pos": [0, 0]}, "robots": []})");
  CHECK(no_ours.exit_code == 2);
  CHECK_THAT(no_ours.err, Catch::StartsWith(label + "ours: missing key"));
  // Options.
  writeFile(dir + "/s.json", nearState());
  const RunResult goalie = runSsltool("possession --goalie green:1 --state " + dir + "/s.json");
  CHECK(goalie.exit_code == 2);
  CHECK(goalie.err ==
        "ssltool possession: error: --goalie: expected TEAM:ID with TEAM blue or yellow and ID 0..15, got 'green:1'\n");
  const RunResult opponent = runSsltool("possession --opponent nobody --state " + dir + "/s.json");
  CHECK(opponent.exit_code == 2);
  CHECK_THAT(opponent.err, Catch::StartsWith("ssltool possession: error: --opponent nobody: unknown profile"));
  const RunResult none = runSsltool("possession");
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Catch::Contains("expected exactly one input"));
  const RunResult timeline = runSsltool("possession --timeline " + dir + "/t.csv --state " + dir + "/s.json");
  CHECK(timeline.exit_code == 2);
  CHECK_FALSE(fs::exists(dir + "/t.csv"));
}

TEST_CASE("possession --input runs a batch in order and the same on 1 and 2 threads", "[cli][possession]") {
  const TempDir tmp("possession_batch");
  const std::string& dir = tmp.string();
  writeFile(dir + "/in.jsonl", nearState() + "\n\n" + nearState("\"yellow\"") + "\n" + passSequence());
  const RunResult one = runSsltool("possession --input " + dir + "/in.jsonl --output " + dir + "/one.jsonl --threads 1");
  const RunResult two = runSsltool("possession --input " + dir + "/in.jsonl --output " + dir + "/two.jsonl --threads 2");
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  CHECK(one.out.empty());
  const std::string a = readFile(dir + "/one.jsonl");
  CHECK(a == readFile(dir + "/two.jsonl"));
  const std::vector<json> lines = jsonLines(a);
  REQUIRE(lines.size() == 22);
  CHECK(lines[0]["possession"] == "ours");
  CHECK(lines[1]["possession"] == "theirs");  // the same state, yellow ours
  CHECK(lines[2]["possession"] == "ours-controlled");
  CHECK(lines[2]["holders"][0]["id"] == 1);
  CHECK(lines[21]["possession"] == "theirs-controlled");
  CHECK(lines[21]["t"].get<double>() == Approx(1.9));
  // stdout when --output is left out.
  CHECK(runSsltool("possession --input " + dir + "/in.jsonl").out == a);
}

TEST_CASE("a bad line refuses the batch with its line number and writes no file but --keep-going goes on",
          "[cli][possession]") {
  const TempDir tmp("possession_keep");
  const std::string& dir = tmp.string();
  writeFile(dir + "/in.jsonl", nearState() + "\n" + R"({"ours": "blue", "robots": [{"team": "red"}]})" + "\n" +
                                   nearState() + "\n" + "{oops\n");
  const std::string out = dir + "/out.jsonl";
  const RunResult r = runSsltool("possession --input " + dir + "/in.jsonl --output " + out + " --frame-plot 0 " + dir +
                                 "/f.png --timeline " + dir + "/t.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "ssltool possession: error: --input " + dir + "/in.jsonl: line 2: robots[0].team: expected \"blue\" or "
                 "\"yellow\", got \"red\"\n");
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(dir + "/f.png"));
  CHECK_FALSE(fs::exists(dir + "/t.csv"));
  const RunResult kept = runSsltool("possession --keep-going --input " + dir + "/in.jsonl --output " + out);
  CHECK(kept.exit_code == 0);
  CHECK_THAT(kept.err, Catch::Contains("warning: 2 of 4 lines could not be read"));
  const std::vector<json> lines = jsonLines(readFile(out));
  REQUIRE(lines.size() == 4);
  CHECK(lines[0]["possession"] == "ours");
  CHECK(lines[1]["line"] == 2);
  CHECK(lines[2]["possession"] == "ours");
  CHECK(lines[3]["line"] == 4);
  CHECK_THAT(lines[3]["error"].get<std::string>(), Catch::Contains("not valid JSON"));
}

TEST_CASE("a pass from us to them gives a timeline with one possession change", "[cli][possession]") {
  const TempDir tmp("possession_timeline");
  const std::string& dir = tmp.string();
  writeFile(dir + "/pass.jsonl", passSequence());
  const RunResult r = runSsltool("possession --input " + dir + "/pass.jsonl --output " + dir + "/v.jsonl --timeline " +
                                 dir + "/t.csv --timeline-plot " + dir + "/t.png --frame-plot 1.0 " + dir + "/f.svg --json");
  REQUIRE(r.exit_code == 0);
  // The summary on stdout (the verdicts went to a file).
  const json summary = json::parse(r.out);
  CHECK(summary["samples"] == 20);
  CHECK(summary["duration"].get<double>() == Approx(2.0).margin(1e-9));
  CHECK(summary["possession_changes"] == 1);
  // At our dribbler for t < 0.2 (2 frames): 0.2 s; at theirs from t = 1.5 (5 frames): 0.5 s.
  CHECK(summary["share"]["ours-controlled"].get<double>() == Approx(0.1).margin(1e-9));
  CHECK(summary["share"]["theirs-controlled"].get<double>() == Approx(0.25).margin(1e-9));
  const std::string csv = readFile(dir + "/t.csv");
  CHECK_THAT(csv, Catch::StartsWith("t,verdict,our_id,our_time,their_id,their_time\n0.0000,ours-controlled,1,"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 21);
  CHECK(fs::file_size(dir + "/t.png") > 1000);
  CHECK_THAT(readFile(dir + "/f.svg"), Catch::Contains("<svg"));
  // With the verdicts on stdout the summary goes to stderr, as text.
  const RunResult text = runSsltool("possession --input " + dir + "/pass.jsonl --timeline " + dir + "/t2.csv");
  REQUIRE(text.exit_code == 0);
  CHECK(jsonLines(text.out).size() == 20);
  CHECK_THAT(text.err, Catch::StartsWith("20 frames over 2.00 s\n"));
  CHECK_THAT(text.err, Catch::Contains("possession changes 1"));
}

TEST_CASE("possession --frame-plot writes the figure and a bad extension leaves nothing", "[cli][possession]") {
  const TempDir tmp("possession_plot");
  const std::string& dir = tmp.string();
  const RunResult r = runSsltool("possession --example --frame-plot 0 " + dir + "/frame.png");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("possession: "));
  const std::string png = readFile(dir + "/frame.png");
  REQUIRE(png.size() > 8);
  CHECK(png.substr(1, 3) == "PNG");
  const RunResult bad = runSsltool("possession --example --frame-plot 0 " + dir + "/frame.jpg");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err == "ssltool possession: error: --frame-plot " + dir + "/frame.jpg: expected a .png or .svg file\n");
  CHECK(bad.out.empty());  // refused before anything is printed
  CHECK_FALSE(fs::exists(dir + "/frame.jpg"));
  const RunResult t = runSsltool("possession --example --frame-plot soon " + dir + "/f.png");
  CHECK(t.exit_code == 2);
  CHECK_THAT(t.err, Catch::Contains("--frame-plot: expected a time T [s]"));
}

TEST_CASE("a generated log through log export and possession --input gives a verdict per state",
          "[cli][possession]") {
  const TempDir tmp("possession_log");
  const std::string& dir = tmp.string();
  REQUIRE(runSsltool("log generate --duration 4 " + dir + "/g.log.gz").exit_code == 0);
  REQUIRE(runSsltool("log export --jsonl --precision full " + dir + "/g.log.gz --output " + dir + "/states.jsonl")
              .exit_code == 0);
  const std::size_t states = jsonLines(readFile(dir + "/states.jsonl")).size();
  REQUIRE(states > 100);  // 4 s at 75 Hz, less what the tracker drops
  const RunResult r = runSsltool("possession --json --team blue --input " + dir + "/states.jsonl --output " + dir +
                                 "/v.jsonl --timeline " + dir + "/t.csv --timeline-plot " + dir + "/t.png");
  REQUIRE(r.exit_code == 0);
  const std::vector<json> verdicts = jsonLines(readFile(dir + "/v.jsonl"));
  CHECK(verdicts.size() == states);
  const json summary = json::parse(r.out);
  CHECK(summary["samples"] == states);
  double shares = 0;
  for (const auto& [verdict, share] : summary["share"].items()) shares += share.get<double>();
  CHECK(shares == Approx(1.0).margin(1e-9));
  // The scene kicks the ball at 0.5 and 3.5 s with robots of both teams around: someone gets it.
  CHECK(summary["share"]["none"].get<double>() < 0.5);
  // The referee's goalkeepers (yellow 1, blue 2) are never anyone's best robot once it is known.
  for (const json& v : verdicts) {
    if (!v["our_best"].is_null() && v["t"].get<double>() > 0.5) CHECK(v["our_best"]["id"] != 2);
  }
}

TEST_CASE("possession --log tracks the log and gives the verdicts of its exported states", "[cli][possession]") {
  const TempDir tmp("possession_log_direct");
  const std::string& dir = tmp.string();
  REQUIRE(runSsltool("log generate --duration 3 " + dir + "/g.log.gz").exit_code == 0);
  REQUIRE(runSsltool("log export --jsonl --precision full " + dir + "/g.log.gz --output " + dir + "/states.jsonl")
              .exit_code == 0);
  REQUIRE(runSsltool("possession --json --team yellow --input " + dir + "/states.jsonl --output " + dir +
                     "/via_export.jsonl").exit_code == 0);
  const RunResult r = runSsltool("possession --json --team yellow --log " + dir + "/g.log.gz --output " + dir +
                                 "/via_log.jsonl --timeline " + dir + "/t.csv --frame-plot 2 " + dir + "/f.png");
  REQUIRE(r.exit_code == 0);
  // The same tracker states either way (log export --precision full writes doubles exactly): the
  // same verdicts.
  const std::string via_log = readFile(dir + "/via_log.jsonl");
  CHECK(jsonLines(via_log).size() > 100);
  CHECK(via_log == readFile(dir + "/via_export.jsonl"));
  CHECK(fs::file_size(dir + "/t.csv") > 0);
  CHECK(fs::file_size(dir + "/f.png") > 0);

  const RunResult no_team = runSsltool("possession --log " + dir + "/g.log.gz");
  CHECK(no_team.exit_code == 2);
  CHECK_THAT(no_team.err, Catch::Contains("--team"));
  std::ofstream(dir + "/not.log") << "no log here";
  const RunResult not_log = runSsltool("possession --team blue --log " + dir + "/not.log");
  CHECK(not_log.exit_code == 2);
  CHECK_THAT(not_log.err, Catch::Contains("not an SSL log file"));
  // A log cut short: the verdicts before the damage, then exit 1.
  fs::copy_file(dir + "/g.log.gz", dir + "/cut.log.gz");
  fs::resize_file(dir + "/cut.log.gz", fs::file_size(dir + "/g.log.gz") / 2);
  const RunResult cut = runSsltool("possession --json --team yellow --log " + dir + "/cut.log.gz --output " + dir +
                                   "/cut.jsonl");
  CHECK(cut.exit_code == 1);
  const std::vector<json> before = jsonLines(readFile(dir + "/cut.jsonl"));
  CHECK(before.size() > 10);
  CHECK(before.size() < jsonLines(via_log).size());
}

TEST_CASE("possession --input streams a 10-minute match in bounded memory", "[cli][possession]") {
  const TempDir tmp("possession_stream");
  const std::string& dir = tmp.string();
  // A 10-minute match at 60 Hz, 11 v 11, in the schema log export writes: 36,000 states, over 100 MB.
  // The ball is out of play (null), so that the test times reading and writing, not the predictions
  // (tests/bench/batch_bench.cpp runs a match with the ball in play); a batch holds the same either way.
  // Written a state at a time: this process stays small, and so does the child it forks (whose
  // peak RSS counts what it inherits).
  constexpr std::size_t kStates = 36000;
  {
    std::mt19937_64 rng(11);
    std::ofstream out(dir + "/match.jsonl", std::ios::binary);
    for (std::size_t i = 0; i < kStates; ++i) {
      WorldState state = randomWorldState(rng);
      state.t = static_cast<double>(i) / 60.0;
      state.ball.reset();
      out << ssl::toJson(state).dump() << "\n";
    }
  }
  const auto input_bytes = fs::file_size(dir + "/match.jsonl");
  REQUIRE(input_bytes > 100'000'000);
  const RunResult r = runSsltool("possession --input " + dir + "/match.jsonl --output " + dir + "/v.jsonl --timeline " +
                                 dir + "/t.csv --json");
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out)["samples"] == kStates);
  const std::string verdicts = readFile(dir + "/v.jsonl");
  CHECK(std::count(verdicts.begin(), verdicts.end(), '\n') == static_cast<long>(kStates));
  CHECK_THAT(verdicts, Catch::EndsWith("\"possession\":\"none\",\"t\":599.983333,\"their_best\":null}\n"));
  // The whole input read at once (as before issue #15) would have taken more than its 100 MB.
  INFO("input " << input_bytes / 1000000 << " MB, peak RSS " << r.peak_rss_kb / 1024 << " MiB");
  CHECK(r.peak_rss_kb < 100 * 1024);
}

TEST_CASE("possession --input: a line that is not UTF-8 is that line's error, a directory is refused",
          "[cli][possession]") {
  const TempDir tmp("possession_stream_errors");
  const std::string& dir = tmp.string();
  writeFile(dir + "/in.jsonl", nearState() + "\n" + R"({"ours": "blue", "robots": [{"team": "bl)" "\xe9" R"("}]})" + "\n" + nearState() + "\n");
  const RunResult refused = runSsltool("possession --input " + dir + "/in.jsonl");
  CHECK(refused.exit_code == 2);
  CHECK(refused.err == "ssltool possession: error: --input " + dir + "/in.jsonl: line 2: not valid UTF-8 (byte 41 of the line)\n");
  REQUIRE(jsonLines(refused.out).size() == 1);  // the verdict before it is on stdout already
  CHECK(jsonLines(refused.out)[0]["possession"] == "ours");
  const RunResult kept = runSsltool("possession --keep-going --input " + dir + "/in.jsonl");
  CHECK(kept.exit_code == 0);
  CHECK_THAT(kept.err, Catch::Contains("warning: 1 of 3 lines could not be read"));
  const std::vector<json> lines = jsonLines(kept.out);
  REQUIRE(lines.size() == 3);
  CHECK(lines[1]["line"] == 2);
  CHECK(lines[2]["possession"] == "ours");
  const RunResult directory = runSsltool("possession --input " + dir);
  CHECK(directory.exit_code == 2);
  CHECK(directory.err == "ssltool possession: error: --input " + dir + ": cannot read the file: it is a directory\n");
  CHECK(runSsltool("possession --input /dev/zero").exit_code == 2);
}

TEST_CASE("possession --precision full writes the state's time and the best times in full", "[cli][possession]") {
  const TempDir tmp("possession_precision");
  const std::string& dir = tmp.string();
  writeFile(dir + "/s.json", R"({"t": 0.1234567891, )" + nearState().substr(1));
  const json rounded = json::parse(runSsltool("possession --json --state " + dir + "/s.json").out);
  const json full = json::parse(runSsltool("possession --json --precision full --state " + dir + "/s.json").out);
  CHECK(rounded["t"].get<double>() == 0.123457);
  CHECK(full["t"].get<double>() == 0.1234567891);
  // Rest to rest over 0.5 m: 2·sqrt(0.5/3.5) s = 0.755928946... s.
  CHECK(rounded["our_best"]["time"].get<double>() == 0.755929);
  CHECK(full["our_best"]["time"].get<double>() == Approx(2.0 * std::sqrt(0.5 / 3.5)).epsilon(1e-15));
}

}  // namespace ssl::test
