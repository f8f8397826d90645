// End-to-end tests of `ssltool sim`: the summary, the log that `log info` reads, the truth lines,
// bad input (exit 2, one line naming the problem, no file written).
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
using nlohmann::json;

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::size_t lineCount(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

constexpr const char* kPlace = R"({"ball": {"pos": [0.3, 0]},
  "robots": [{"team": "blue", "id": 0, "pos": [0, 0], "orientation": 0},
             {"team": "yellow", "id": 1, "pos": [2, 1], "orientation": 3.14}]})";
constexpr const char* kCommands =
    "{\"t\": 0.2, \"team\": \"blue\", \"id\": 0, \"vel_local\": [1, 0, 0], \"kick\": {\"speed\": 3, \"chip\": true}}\n"
    "{\"t\": 0.6, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0]}\n";
}  // namespace

TEST_CASE("sim writes a log that log info reads and a truth file of world states with z", "[cli][sim]") {
  const TempDir tmp("sim_cli");
  const std::string dir = tmp.string();
  writeFile(dir + "/place.json", kPlace);
  writeFile(dir + "/cmd.jsonl", kCommands);
  const RunResult r = runSsltool("sim --place " + dir + "/place.json --commands " + dir + "/cmd.jsonl --duration 2 --json --log " +
                                 dir + "/out.log.gz --truth " + dir + "/truth.jsonl --referee on");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  const json summary = json::parse(r.out);
  CHECK(summary["duration"] == 2.0);
  CHECK(summary["referee"] == true);
  CHECK(summary["commands"] == 2);
  // 4 cameras at 75 Hz over [0, 2] s: 151 + 150 × 3 captures (first captures at k/300 s).
  CHECK(summary["captures"] == 601);
  CHECK(summary["referee_messages"].get<int>() >= 21);  // every 0.1 s from 0 to 2 s, and each change
  CHECK(summary["score"]["yellow"] == 0);

  const RunResult info = runSsltool("log info --json " + dir + "/out.log.gz");
  REQUIRE(info.exit_code == 0);
  const json j = json::parse(info.out);
  CHECK(j.dump().find("referee") != std::string::npos);

  const std::string truth = readFile(dir + "/truth.jsonl");
  CHECK(lineCount(truth) == 601);
  std::istringstream in(truth);
  std::string line;
  double max_z = 0;
  while (std::getline(in, line)) {
    const json state = json::parse(line);
    REQUIRE(state.contains("robots"));
    CHECK(state["robots"].size() == 2);
    max_z = std::max(max_z, state["ball"]["z"].get<double>());
    CHECK(state["referee"].contains("command"));
  }
  // The referee moves the ball to the centre at 1 s; the chip at 0.2 s left the ground before.
  CHECK(max_z > 0.05);

  // log export tracks it: a state with both robots and the referee's command.
  const RunResult exported = runSsltool("log export --jsonl " + dir + "/out.log.gz --output " + dir + "/states.jsonl");
  REQUIRE(exported.exit_code == 0);
  std::istringstream states(readFile(dir + "/states.jsonl"));
  std::string last, state_line;
  while (std::getline(states, state_line)) last = state_line;
  const json last_state = json::parse(last);
  CHECK(last_state["robots"].size() == 2);
  CHECK(last_state["referee"]["stage"] == "NORMAL_FIRST_HALF_PRE");  // the kick-off's STOP lasts 4 s

  // The same run again: the same bytes.
  const RunResult again = runSsltool("sim --place " + dir + "/place.json --commands " + dir + "/cmd.jsonl --duration 2 --log " +
                                     dir + "/again.log.gz --truth " + dir + "/again.jsonl --referee on");
  REQUIRE(again.exit_code == 0);
  CHECK(readFile(dir + "/again.log.gz") == readFile(dir + "/out.log.gz"));
  CHECK(readFile(dir + "/again.jsonl") == truth);
  CHECK_THAT(again.out, Catch::Contains("referee:"));
}

TEST_CASE("sim --plot draws the paths on the field", "[cli][sim]") {
  const TempDir tmp("sim_cli_plot");
  const std::string png = tmp.string() + "/paths.png";
  const RunResult r = runSsltool("sim --duration 0.5 --plot " + png);
  REQUIRE(r.exit_code == 0);
  CHECK(readFile(png).substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(runSsltool("sim --duration 0.5 --plot " + tmp.string() + "/paths.gif").exit_code == 2);
}

TEST_CASE("sim without a placement puts both teams in kick-off formation", "[cli][sim]") {
  const RunResult r = runSsltool("sim --duration 0.1 --json");
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out)["referee"] == false);
  const TempDir tmp("sim_cli_b");
  const RunResult b = runSsltool("sim --division B --duration 0.05 --truth " + tmp.string() + "/t.jsonl");
  REQUIRE(b.exit_code == 0);
  std::istringstream in(readFile(tmp.string() + "/t.jsonl"));
  std::string line;
  std::getline(in, line);
  CHECK(json::parse(line)["robots"].size() == 12);  // 6 a team in Division B
}

TEST_CASE("sim refuses bad input with exit 2 and one line, writing nothing", "[cli][sim]") {
  const TempDir tmp("sim_cli_bad");
  const std::string dir = tmp.string();
  writeFile(dir + "/overlap.json", R"({"robots": [{"team": "blue", "id": 0, "pos": [0, 0]},
                                                 {"team": "blue", "id": 1, "pos": [0.1, 0]}]})");
  const RunResult r = runSsltool("sim --place " + dir + "/overlap.json --log " + dir + "/out.log --truth " + dir + "/t.jsonl");
  CHECK(r.exit_code == 2);
  CHECK(lineCount(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("overlap.json: robots[1]"));
  CHECK(!std::filesystem::exists(dir + "/out.log"));
  CHECK(!std::filesystem::exists(dir + "/t.jsonl"));

  writeFile(dir + "/bad.jsonl", "{\"t\": 0, \"team\": \"blue\", \"id\": 0, \"vel_local\": [0, 0, 0]}\n{\"t\": 1, \"colour\": 2}\n");
  const RunResult c = runSsltool("sim --commands " + dir + "/bad.jsonl");
  CHECK(c.exit_code == 2);
  CHECK(lineCount(c.err) == 1);
  CHECK_THAT(c.err, Catch::Contains("bad.jsonl: line 2: colour: unknown key"));

  CHECK(runSsltool("sim --duration 0").exit_code == 2);
  CHECK(runSsltool("sim --referee maybe").exit_code == 2);
  CHECK(runSsltool("sim --place " + dir + "/missing.json").exit_code == 2);
}

TEST_CASE("sim fails with exit 1 when an output cannot be written", "[cli][sim]") {
  const TempDir tmp("sim_cli_fail");
  const RunResult r = runSsltool("sim --duration 0.1 --log " + tmp.string() + "/missing/out.log");
  CHECK(r.exit_code == 1);
  CHECK(lineCount(r.err) == 1);
}

TEST_CASE("SIGINT during sim leaves neither the log nor the truth file", "[cli][sim][signal]") {
  using namespace std::chrono_literals;
  const TempDir tmp("sim_cli_signal");
  const std::filesystem::path out = tmp.path() / "out";
  std::filesystem::create_directory(out);
  // An hour of 22 robots: minutes, unless signalled.
  BackgroundSsltool run({"sim", "--duration", "3600", "--log", (out / "s.log.gz").string(), "--truth",
                         (out / "t.jsonl").string()});
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  std::size_t temporaries = 0;
  while (temporaries < 2 && std::chrono::steady_clock::now() < deadline) {
    temporaries = 0;
    for (const auto& e : std::filesystem::directory_iterator(out)) {
      temporaries += e.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
    }
    std::this_thread::sleep_for(1ms);
  }
  REQUIRE(temporaries == 2);
  std::this_thread::sleep_for(100ms);  // writing
  run.signal(SIGINT);
  CHECK(run.wait(20s) == 128 + SIGINT);
  CHECK(std::filesystem::is_empty(out));
}

}  // namespace ssl::test
