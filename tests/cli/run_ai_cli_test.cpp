// ssltool run-ai end to end (issue #19): a match's report on stdout and in its file, the record that
// `log info` reads, the Lua plays, and the refusals.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
using nlohmann::json;

TEST_CASE("run-ai: the chaser beats a team standing still; the report, its file and the record agree", "[cli][run-ai]") {
  const TempDir tmp("run_ai");
  const std::string dir = tmp.string();
  const RunResult r = runSsltool("run-ai --blue chaser --yellow idle --duration 30 --seed 2 --json --division B --record " +
                                 dir + "/match.log.gz --report " + dir + "/report.json");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["score"]["blue"].get<int>() >= 1);
  CHECK(j["score"]["yellow"] == 0);
  CHECK(j["winner"] == "blue");
  CHECK(j["teams"]["blue"] == "chaser");
  CHECK(j["teams"]["yellow"] == "idle");
  CHECK(j["duration_s"] == 30.0);
  CHECK(j["seed"] == 2);
  CHECK(j["fouls"]["yellow"]["total"].is_number_integer());
  CHECK(j["frame_ms"]["blue"]["frames"].get<int>() >= 2240);  // 75 Hz over 30 s, from the first frame seen
  CHECK(j["frame_ms"]["blue"]["p50"].get<double>() <= j["frame_ms"]["blue"]["p99"].get<double>());
  // Possession, passes and shots: the chaser's every kick is a shot; its goals are among them.
  CHECK(j["possession"]["blue"].get<double>() > j["possession"]["yellow"].get<double>());
  CHECK(j["possession"]["blue"].get<double>() <= 1.0);
  CHECK(j["shots"]["blue"]["completed"].get<int>() >= 1);
  CHECK(j["shots"]["blue"]["completed"].get<int>() <= j["score"]["blue"].get<int>());
  CHECK(j["shots"]["blue"]["attempted"].get<int>() >= j["shots"]["blue"]["completed"].get<int>());
  CHECK(j["passes"]["blue"]["attempted"] == 0);
  CHECK(j["shots"]["yellow"]["attempted"] == 0);
  REQUIRE(j["kicks"].is_array());
  CHECK(j["kicks"].size() == j["shots"]["blue"]["attempted"].get<std::size_t>());
  for (const json& k : j["kicks"]) {
    CHECK(k["team"] == "blue");
    CHECK(k["intent"] == "shot");
    CHECK(k["from"].size() == 2);
  }
  json file = json::parse(readFile(dir + "/report.json"));
  CHECK(file["score"] == j["score"]);
  CHECK(file["fouls"] == j["fouls"]);
  CHECK(file["shots"] == j["shots"]);
  // The record: vision (4 cameras at 75 Hz) and the referee's messages, as a team's receiver logs them.
  const json info = json::parse(runSsltool("log info --json " + dir + "/match.log.gz").out);
  CHECK(info["messages"].get<int>() > 30 * 4 * 70);
}

TEST_CASE("run-ai --plot draws the match: a PNG and an SVG with the paths and the shots", "[cli][run-ai]") {
  const TempDir tmp("run_ai_plot");
  const std::string dir = tmp.string();
  RunResult r = runSsltool("run-ai --blue chaser --yellow idle --duration 20 --seed 2 --division B --plot " + dir +
                           "/match.png");
  REQUIRE(r.exit_code == 0);
  const std::string png = readFile(dir + "/match.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");
  r = runSsltool("run-ai --blue chaser --yellow idle --duration 20 --seed 2 --division B --plot " + dir + "/match.svg");
  REQUIRE(r.exit_code == 0);
  const std::string svg = readFile(dir + "/match.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  // Refused: another format, or with --matches.
  r = runSsltool("run-ai --duration 5 --plot " + dir + "/match.jpg");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--plot") != std::string::npos);
  r = runSsltool("run-ai --duration 5 --matches 2 --plot " + dir + "/m.png");
  CHECK(r.exit_code == 2);
}

TEST_CASE("run-ai --matches: a report a match, seeds counted up, the summary of blue's results", "[cli][run-ai]") {
  const TempDir tmp("run_ai_series");
  const std::string dir = tmp.string();
  const RunResult r = runSsltool("run-ai --blue chaser --yellow idle --duration 15 --division B --seed 7 --matches 3 "
                                 "--jobs 2 --json --report " + dir + "/series.json");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  REQUIRE(j["matches"].size() == 3);
  int wins = 0, draws = 0, goals = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(j["matches"][k]["seed"] == 7 + k);
    const int b = j["matches"][k]["score"]["blue"], y = j["matches"][k]["score"]["yellow"];
    goals += b;
    wins += b > y ? 1 : 0;
    draws += b == y ? 1 : 0;
  }
  CHECK(j["summary"]["wins"] == wins);
  CHECK(j["summary"]["draws"] == draws);
  CHECK(j["summary"]["goals_for"] == goals);
  CHECK(j["summary"]["win_rate"].get<double>() == Approx(wins / 3.0));
  CHECK(j["summary"]["win_rate_ci95"].size() == 2);
  CHECK(json::parse(readFile(dir + "/series.json"))["summary"] == j["summary"]);
  // The same series on one job: the same matches.
  const json one = json::parse(
      runSsltool("run-ai --blue chaser --yellow idle --duration 15 --division B --seed 7 --matches 3 --jobs 1 --json").out);
  for (std::size_t k = 0; k < 3; ++k) CHECK(one["matches"][k]["score"] == j["matches"][k]["score"]);
  const RunResult record = runSsltool("run-ai --blue chaser --matches 2 --record " + dir + "/x.log");
  CHECK(record.exit_code == 2);
}

TEST_CASE("run-ai refuses bad teams and durations with exit 2", "[cli][run-ai]") {
  const RunResult nosuch = runSsltool("run-ai --blue nosuch");
  CHECK(nosuch.exit_code == 2);
  CHECK(nosuch.err == "ssltool run-ai: error: --blue: expected ssltool, chaser, idle or a FILE.lua, got 'nosuch'\n");
  const RunResult zero = runSsltool("run-ai --blue chaser --duration 0");
  CHECK(zero.exit_code == 2);
  CHECK(zero.err.find("--duration") != std::string::npos);
  const RunResult lua = runSsltool("run-ai --blue team.lua");
  CHECK(lua.exit_code == 2);
  CHECK(lua.err == "ssltool run-ai: error: --blue: team.lua: cannot read the file: No such file or directory\n");
}

TEST_CASE("run-ai plays the ssltool AI by default (blue, against chaser)", "[cli][run-ai]") {
  const RunResult r = runSsltool("run-ai --duration 10 --division B --json");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("\"ssltool\"") != std::string::npos);
  CHECK(r.out.find("\"chaser\"") != std::string::npos);
}

TEST_CASE("run-ai plays a Lua play: data/plays/pass.lua against chaser, then as yellow", "[cli][run-ai][lua]") {
  const RunResult r = runSsltool(std::string("run-ai --blue ") + SSL_SOURCE_DIR + "/data/plays/pass.lua --duration 5 --json");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["teams"]["blue"] == "pass");  // the file's stem
  CHECK(j["teams"]["yellow"] == "chaser");
  CHECK(j["duration_s"] == 5.0);
  CHECK(j["frame_ms"]["blue"]["frames"].get<int>() >= 370);  // 75 Hz over 5 s, from the first frame seen
  CHECK(j["fouls"]["blue"]["total"].is_number_integer());
  const RunResult text = runSsltool(std::string("run-ai --blue idle --yellow ") + SSL_SOURCE_DIR +
                                    "/data/plays/pass.lua --duration 5 --division B");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("idle (blue) ") == 0);
  CHECK(text.out.find(" pass (yellow) after 5 s") != std::string::npos);
}

TEST_CASE("run-ai: a Lua play that does not compile exits 2 with its file and line; an error in play() exits 1",
          "[cli][run-ai][lua]") {
  const TempDir tmp("run_ai_lua");
  const std::string dir = tmp.string();
  {
    std::ofstream(dir + "/bad.lua") << "function play(world)\n  ssl.stop(1\nend\n";
    std::ofstream(dir + "/noplay.lua") << "local x = 1\n";
    std::ofstream(dir + "/fails.lua") << "function play(world)\n  if world.t > 0.5 then error('no idea') end\nend\n";
  }
  const RunResult bad = runSsltool("run-ai --blue " + dir + "/bad.lua --duration 5");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err == "ssltool run-ai: error: --blue: " + dir + "/bad.lua:3: ')' expected (to close '(' at line 2) near 'end'\n");
  CHECK(bad.out.empty());
  const RunResult yellow = runSsltool("run-ai --yellow " + dir + "/noplay.lua --duration 5");
  CHECK(yellow.exit_code == 2);
  CHECK(yellow.err == "ssltool run-ai: error: --yellow: " + dir + "/noplay.lua: defines no global function play(world)\n");
  const RunResult fails = runSsltool("run-ai --blue " + dir + "/fails.lua --duration 5");
  CHECK(fails.exit_code == 1);
  CHECK(fails.err.find("ssltool run-ai: error: " + dir + "/fails.lua:2: no idea (play() at t = ") == 0);
  const RunResult help = runSsltool("run-ai --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("ssl.stop") == std::string::npos);  // the footer names the skills without the table
  CHECK(help.out.find("kick_to(id, x, y, speed)") != std::string::npos);
}

}  // namespace
}  // namespace ssl::test
