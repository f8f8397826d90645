// End-to-end tests of `ssltool predict`: text, --json fields, batches, bad input.
#include <filesystem>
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

const char* kScenario = R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})";

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<json> jsonLines(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(json::parse(line));
  return out;
}
}  // namespace

TEST_CASE("predict prints a readable answer by default", "[cli][predict]") {
  const RunResult r = runSsltool("predict --ball-pos 0,0 --ball-vel 0,1.5 --robot-pos 0,-1");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("pursuit (fast): the robot gets the ball after "));
  CHECK_THAT(r.out, Catch::Contains("iterations"));
  CHECK(r.err.empty());
}

TEST_CASE("predict --json has the documented fields", "[cli][predict]") {
  const RunResult r = runSsltool("predict --json --trajectory --mode best --ball-vel 0,1.5 --robot-pos 0.5,-1");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  for (const char* key : {"time", "point", "ball_velocity", "robot_velocity", "detour_cost", "mode", "method",
                          "ball_stopped", "out_of_field", "iterations", "trajectory"}) {
    CAPTURE(key);
    CHECK(j.contains(key));
  }
  CHECK(j["point"].size() == 2);
  CHECK(j["method"] == "fast");
  CHECK((j["mode"] == "pursuit" || j["mode"] == "intercept"));
  const json& traj = j["trajectory"];
  REQUIRE(traj.size() >= 2);
  // Starts at the robot, at rest; samples every 10 ms.
  CHECK(traj[0][0].get<double>() == 0.0);
  CHECK(traj[0][1].get<double>() == Approx(0.5));
  CHECK(traj[0][2].get<double>() == Approx(-1.0));
  CHECK(traj[1][0].get<double>() == Approx(0.01));
  // Ends at the point with the arrival velocity.
  const json& last = traj.back();
  CHECK(last[1].get<double>() == Approx(j["point"][0].get<double>()).margin(1e-4));
  CHECK(last[2].get<double>() == Approx(j["point"][1].get<double>()).margin(1e-4));
  CHECK(last[3].get<double>() == Approx(j["robot_velocity"][0].get<double>()).margin(1e-4));
  CHECK(last[4].get<double>() == Approx(j["robot_velocity"][1].get<double>()).margin(1e-4));
}

TEST_CASE("predict refuses bad numbers with one line and exit 2", "[cli][predict]") {
  const RunResult nan = runSsltool("predict --ball-vel nan,0");
  CHECK(nan.exit_code == 2);
  CHECK(nan.err == "ssltool predict: error: --ball-vel: expected two numbers, got 'nan,0'\n");
  CHECK(nan.out.empty());
  const RunResult three = runSsltool("predict --robot-pos 1,2,3");
  CHECK(three.exit_code == 2);
  CHECK(three.err == "ssltool predict: error: --robot-pos: expected two numbers, got '1,2,3'\n");
  const RunResult inf = runSsltool("predict --robot-vel inf,0");
  CHECK(inf.exit_code == 2);
  const RunResult outside = runSsltool("predict --ball-pos 7,0");
  CHECK(outside.exit_code == 2);
  CHECK_THAT(outside.err, Catch::StartsWith("ssltool predict: error: --ball-pos: 7,0 is outside the field"));
  const RunResult mode = runSsltool("predict --mode chase");
  CHECK(mode.exit_code == 2);
  CHECK_THAT(mode.err, Catch::StartsWith("ssltool predict: error: --mode"));
}

TEST_CASE("predict --input runs a batch in order, the same on 1 and 2 threads", "[cli][predict]") {
  const TempDir tmp("predict_batch");
  const std::string& dir = tmp.string();
  const std::string in = dir + "/in.jsonl";
  {
    std::ofstream f(in);
    f << R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})" << "\n";
    f << R"({"ball_pos": [1, 1], "ball_vel": [0, 0], "robot_pos": [3, 1], "robot_vel": [0, 0]})" << "\n";
    f << "\n";
    f << R"({"ball_pos": [-2, 0], "ball_vel": [2, 0.5], "robot_pos": [0, 2], "robot_vel": [1, 0]})" << "\n";
  }
  const RunResult one = runSsltool("predict --input " + in + " --output " + dir + "/one.jsonl --threads 1");
  const RunResult two = runSsltool("predict --input " + in + " --output " + dir + "/two.jsonl --threads 2");
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  std::ifstream a(dir + "/one.jsonl"), b(dir + "/two.jsonl");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  CHECK(sa.str() == sb.str());
  const std::vector<json> lines = jsonLines(sa.str());
  REQUIRE(lines.size() == 3);
  // The second scenario: a ball at rest 2 m away, 2·sqrt(2/3.5) s.
  CHECK(lines[1]["time"].get<double>() == Approx(1.511858).margin(1e-5));
  CHECK(lines[1]["ball_stopped"] == true);
  // stdout when --output is left out.
  const RunResult out = runSsltool("predict --input " + in);
  CHECK(out.out == sa.str());
}

TEST_CASE("a bad input line refuses the batch and writes no file", "[cli][predict]") {
  const TempDir tmp("predict_bad");
  const std::string& dir = tmp.string();
  const std::string in = dir + "/in.jsonl";
  {
    std::ofstream f(in);
    f << R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})" << "\n";
    f << R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1]})" << "\n";
    f << R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})" << "\n";
    f << R"({"ball_pos": [0, 0 "ball_vel"})" << "\n";
  }
  const std::string out = dir + "/out.jsonl";
  const RunResult r = runSsltool("predict --input " + in + " --output " + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err == "ssltool predict: error: --input " + in + ": line 2: robot_vel: missing key\n");
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK(std::filesystem::directory_iterator(dir) != std::filesystem::directory_iterator());  // only in.jsonl

  const RunResult kept = runSsltool("predict --keep-going --input " + in + " --output " + out);
  CHECK(kept.exit_code == 0);
  std::ifstream f(out);
  std::stringstream s;
  s << f.rdbuf();
  const std::vector<json> lines = jsonLines(s.str());
  REQUIRE(lines.size() == 4);
  CHECK(lines[0].contains("time"));
  CHECK(lines[1]["line"] == 2);
  CHECK_THAT(lines[1]["error"].get<std::string>(), Catch::Contains("robot_vel: missing key"));
  CHECK(lines[2].contains("time"));
  CHECK(lines[3]["line"] == 4);
  CHECK_THAT(lines[3]["error"].get<std::string>(), Catch::Contains("not valid JSON"));
}

TEST_CASE("predict --output keeps a link a link, writes through a device and fails on a full one",
          "[cli][predict]") {
  namespace fs = std::filesystem;
  const TempDir tmp("predict_output_kinds");
  const fs::path& dir = tmp.path();
  const std::string in = (dir / "in.jsonl").string();
  {
    std::ofstream f(in);
    f << R"({"ball_pos": [0, 0], "ball_vel": [0, 1.5], "robot_pos": [0, -1], "robot_vel": [0, 0]})" << "\n";
  }
  const RunResult plain = runSsltool("predict --input " + in);
  REQUIRE(plain.exit_code == 0);

  fs::create_directory(dir / "results");
  fs::create_symlink(dir / "results" / "latest.jsonl", dir / "latest.jsonl");
  {
    std::ofstream f(dir / "results" / "latest.jsonl");
    f << "old\n";
  }
  const RunResult linked = runSsltool("predict --input " + in + " --output " + (dir / "latest.jsonl").string());
  CHECK(linked.exit_code == 0);
  CHECK(fs::is_symlink(dir / "latest.jsonl"));
  std::ifstream result(dir / "results" / "latest.jsonl");
  std::stringstream text;
  text << result.rdbuf();
  CHECK(text.str() == plain.out);

  const RunResult discarded = runSsltool("predict --input " + in + " --output /dev/null");
  CHECK(discarded.exit_code == 0);
  CHECK(fs::is_character_file("/dev/null"));
  if (fs::is_character_file("/dev/full")) {
    const RunResult full = runSsltool("predict --input " + in + " --output /dev/full");
    CHECK(full.exit_code == 1);
    CHECK_THAT(full.err, Catch::StartsWith("ssltool predict: error: /dev/full: write failed"));
  }
  const RunResult into_dir = runSsltool("predict --input " + in + " --output " + (dir / "results").string());
  CHECK(into_dir.exit_code == 1);
  CHECK_THAT(into_dir.err, Catch::Contains("not a regular file"));
  CHECK(fs::is_directory(dir / "results"));
}

TEST_CASE("predict --json rounds to the quanta and --precision full writes every digit", "[cli][predict]") {
  const RunResult rounded = runSsltool("predict --json");
  const RunResult full = runSsltool("predict --json --precision full");
  REQUIRE(rounded.exit_code == 0);
  REQUIRE(full.exit_code == 0);
  const json r = json::parse(rounded.out), f = json::parse(full.out);
  // time to 1 µs, the point to 0.1 mm, velocities to 1 mm/s (core/json_number.hpp)
  CHECK(r["time"].get<double>() == Approx(f["time"].get<double>()).margin(0.5e-6));
  CHECK(r["point"][1].get<double>() == Approx(f["point"][1].get<double>()).margin(0.5e-4));
  CHECK(r["ball_velocity"][1].get<double>() == Approx(f["ball_velocity"][1].get<double>()).margin(0.5e-3));
  CHECK(rounded.out.size() < full.out.size());
  const std::string time_text = rounded.out.substr(rounded.out.find("\"time\":") + 7);
  CHECK(time_text.find_first_of(",}") <= 8);  // "1.825609": at most 6 decimals
  CHECK(runSsltool("predict --json --precision some").exit_code == 2);
}

TEST_CASE("predict --input streams batches in order and numbers lines across them", "[cli][predict]") {
  const TempDir tmp("predict_batches");
  const std::string& dir = tmp.string();
  // 9000 scenarios (three batches of the reader's 4096 lines), the ball speed varying; line 5000 bad.
  std::string text;
  for (int i = 1; i <= 9000; ++i) {
    text += i == 5000 ? std::string("{\"ball_pos\": [0, 0]}")
                      : R"({"ball_pos": [0, 0], "ball_vel": [0, )" + std::to_string(0.5 + (i % 40) * 0.1) +
                            R"(], "robot_pos": [1, -1], "robot_vel": [0, 0]})";
    text += i % 1000 == 0 ? "\r\n\n" : "\n";  // CRLF and blank lines now and then
  }
  writeFile(dir + "/in.jsonl", text);
  const RunResult one = runSsltool("predict --keep-going --threads 1 --input " + dir + "/in.jsonl --output " + dir + "/one.jsonl");
  const RunResult two = runSsltool("predict --keep-going --threads 2 --input " + dir + "/in.jsonl --output " + dir + "/two.jsonl");
  REQUIRE(one.exit_code == 0);
  REQUIRE(two.exit_code == 0);
  CHECK(one.err == "ssltool predict: warning: 1 of 9000 lines could not be read (see their \"error\")\n");
  const std::string a = readFile(dir + "/one.jsonl");
  CHECK(a == readFile(dir + "/two.jsonl"));
  const std::vector<json> lines = jsonLines(a);
  REQUIRE(lines.size() == 9000);
  // Line 5000 of the input is the 5004th line of the file: four blank lines before it.
  CHECK(lines[4999]["line"] == 5004);
  CHECK(lines[4999]["error"] == "--input " + dir + "/in.jsonl: line 5004: ball_vel: missing key");
  // The same scenario gives the same result wherever it sits in its batch.
  CHECK(lines[0] == lines[40]);
  CHECK(lines[8959] == lines[8999]);
}

TEST_CASE("predict --input refuses a directory, an endless line and a line over 1 MiB with exit 2", "[cli][predict]") {
  const TempDir tmp("predict_refuse");
  const std::string& dir = tmp.string();
  const RunResult directory = runSsltool("predict --input " + dir);
  CHECK(directory.exit_code == 2);
  CHECK(directory.err == "ssltool predict: error: --input " + dir + ": cannot read the file: it is a directory\n");
  // /dev/zero: no newline ever; refused at the limit, not read to the end, with or without --keep-going.
  const RunResult zero = runSsltool("predict --input /dev/zero");
  CHECK(zero.exit_code == 2);
  CHECK(zero.err == "ssltool predict: error: --input /dev/zero: line 1: longer than 1048576 bytes\n");
  const RunResult zero_kept = runSsltool("predict --keep-going --input /dev/zero --output " + dir + "/z.jsonl");
  CHECK(zero_kept.exit_code == 2);
  CHECK(zero_kept.err == "ssltool predict: error: --input /dev/zero: line 1: longer than 1048576 bytes and binary (a NUL byte)\n");
  CHECK_FALSE(std::filesystem::exists(dir + "/z.jsonl"));
  CHECK(zero.peak_rss_kb < 64 * 1024);
  // A line of 2 MiB (a JSON string), then a scenario: refused at line 1, or recorded and passed.
  writeFile(dir + "/long.jsonl", "\"" + std::string(2 << 20, 'x') + "\"\n" + kScenario + "\n");
  const RunResult long_line = runSsltool("predict --input " + dir + "/long.jsonl");
  CHECK(long_line.exit_code == 2);
  CHECK(long_line.err == "ssltool predict: error: --input " + dir + "/long.jsonl: line 1: longer than 1048576 bytes\n");
  const RunResult kept = runSsltool("predict --keep-going --input " + dir + "/long.jsonl");
  REQUIRE(kept.exit_code == 0);
  const std::vector<json> lines = jsonLines(kept.out);
  REQUIRE(lines.size() == 2);
  CHECK(lines[0]["line"] == 1);
  CHECK(lines[1].contains("time"));
}

TEST_CASE("a line that is not UTF-8 is an error of that line and --keep-going goes on", "[cli][predict]") {
  const TempDir tmp("predict_utf8");
  const std::string& dir = tmp.string();
  writeFile(dir + "/in.jsonl", std::string(kScenario) + "\n{\"ball_pos\": \"\xff\"}\n" + kScenario + "\n");
  const RunResult refused = runSsltool("predict --input " + dir + "/in.jsonl");
  CHECK(refused.exit_code == 2);
  CHECK(refused.err == "ssltool predict: error: --input " + dir + "/in.jsonl: line 2: not valid UTF-8 (byte 15 of the line)\n");
  // On stdout the line before the bad one is out already.
  CHECK(jsonLines(refused.out).size() == 1);
  const RunResult kept = runSsltool("predict --keep-going --input " + dir + "/in.jsonl");
  REQUIRE(kept.exit_code == 0);
  const std::vector<json> lines = jsonLines(kept.out);  // valid JSON and UTF-8 throughout
  REQUIRE(lines.size() == 3);
  CHECK(lines[1]["line"] == 2);
  CHECK(lines[1]["error"] == "--input " + dir + "/in.jsonl: line 2: not valid UTF-8 (byte 15 of the line)");
  CHECK(lines[2] == lines[0]);
}

}  // namespace ssl::test
