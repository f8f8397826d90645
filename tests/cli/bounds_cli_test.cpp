// End-to-end tests of the bounds on every input (docs/bounds.md, issue #15 point 2): each command
// the issue found aborting, crashing, running without limit or accepting nonsense now exits 2 with
// one line on stderr that names the option and the bound, and writes nothing.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {

using nlohmann::json;

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Exit 2 with exactly one line, "ssltool CMD: error: MESSAGE" (not a signal: a SIGABRT is 134, a
// segfault 139 through the shell), and nothing on stdout.
void checkRefused(const RunResult& r, const std::string& command, const std::string& message) {
  CHECK(r.exit_code == 2);
  CHECK(r.err == "ssltool " + command + ": error: " + message + "\n");
  CHECK(r.out.empty());
}

const char* kScenario = R"({"ball_pos": [0, 0], "ball_vel": [1, 0], "robot_pos": [1, 1], "robot_vel": [0, 0]})";

std::string stateWithRobotAt(double x) {
  return json{{"t", 0},
              {"ours", "blue"},
              {"ball", {{"pos", {0, 0}}, {"vel", {1, 0}}}},
              {"robots",
               {{{"team", "blue"}, {"id", 1}, {"pos", {x, 0}}, {"vel", {0, 0}}, {"orientation", 0}},
                {{"team", "yellow"}, {"id", 1}, {"pos", {1, 0}}, {"vel", {0, 0}}, {"orientation", 0}}}}}
      .dump();
}

}  // namespace

TEST_CASE("predict refuses speeds beyond the bound where it aborted or crashed", "[cli][bounds][predict]") {
  checkRefused(runSsltool("predict --ball-vel 1e200,0"), "predict",
               "--ball-vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  checkRefused(runSsltool("predict --robot-vel 1e160,0"), "predict",
               "--robot-vel: 1e+160,0 m/s is faster than 20 m/s (docs/bounds.md)");
  // Segfaulted, and at 1000 m/s wrote 440 MB of trajectory.
  checkRefused(runSsltool("predict --robot-vel 1e10,0 --trajectory"), "predict",
               "--robot-vel: 10000000000,0 m/s is faster than 20 m/s (docs/bounds.md)");
  checkRefused(runSsltool("predict --robot-vel 1000,0 --trajectory"), "predict",
               "--robot-vel: 1000,0 m/s is faster than 20 m/s (docs/bounds.md)");
  // At the bound itself the answer is given, its trajectory within the sample cap.
  const RunResult fast = runSsltool("predict --json --trajectory --robot-vel 20,0");
  REQUIRE(fast.exit_code == 0);
  CHECK(json::parse(fast.out)["trajectory"].size() < 100000);
}

TEST_CASE("predict --input refuses a line beyond the bounds; --keep-going goes on", "[cli][bounds][predict]") {
  const TempDir tmp("bounds_predict_input");
  const std::filesystem::path in = tmp.path() / "in.jsonl";
  writeFile(in, R"({"ball_pos": [0, 0], "ball_vel": [1e200, 0], "robot_pos": [1, 1], "robot_vel": [0, 0]})" +
                    std::string("\n") + kScenario + "\n");
  checkRefused(runSsltool("predict --input " + in.string()), "predict",
               "--input " + in.string() + ": line 1: ball_vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  // The whole batch used to die with the first line's SIGABRT.
  const RunResult kept = runSsltool("predict --keep-going --input " + in.string());
  CHECK(kept.exit_code == 0);
  std::istringstream lines(kept.out);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK(json::parse(first)["error"] ==
        "--input " + in.string() + ": line 1: ball_vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  CHECK(json::parse(second).contains("time"));
}

TEST_CASE("heatmap refuses a ball speed beyond the bound before it writes a file", "[cli][bounds][heatmap]") {
  const TempDir tmp("bounds_heatmap");
  const std::filesystem::path out = tmp.path() / "maps";
  checkRefused(runSsltool("heatmap --ball-vel 1e200,0 --out " + out.string()), "heatmap",
               "--ball-vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("possession refuses a robot at 1e308 m and a profile at 1e-300 m/s", "[cli][bounds][possession]") {
  const TempDir tmp("bounds_possession");
  const std::string dir = tmp.path().string();
  writeFile(tmp.path() / "s.json", stateWithRobotAt(1e308));
  writeFile(tmp.path() / "s.jsonl", stateWithRobotAt(1e308) + "\n" + stateWithRobotAt(-1) + "\n");
  const std::string outside =
      "robots[0].pos: 1e+308,0 m is outside 10 x the field and its boundary (|x| <= 66, |y| <= 48 m; docs/bounds.md)";
  // It answered "theirs" with a -nan time and exit 0.
  checkRefused(runSsltool("possession --state " + dir + "/s.json"), "possession",
               "--state " + dir + "/s.json: " + outside);
  checkRefused(runSsltool("possession --input " + dir + "/s.jsonl"), "possession",
               "--input " + dir + "/s.jsonl: line 1: " + outside);
  const RunResult kept = runSsltool("possession --keep-going --input " + dir + "/s.jsonl");
  CHECK(kept.exit_code == 0);
  CHECK_THAT(kept.out, Catch::StartsWith("{\"error\":\"--input " + dir + "/s.jsonl: line 1: " + outside + "\",\"line\":1}\n"));
  CHECK(kept.out.find("nan") == std::string::npos);
  writeFile(tmp.path() / "p.json", R"({"robot": {"v_max": 1e-300, "a_max": 1e-300}, "reaction_delay": 0, "mode": "best"})");
  checkRefused(runSsltool("possession --example --opponent " + dir + "/p.json"), "possession",
               "--opponent " + dir + "/p.json: robot.v_max: expected at least 0.01 m/s, got 1e-300");
}

TEST_CASE("every JSON reader refuses 100,000 nested brackets without printing them", "[cli][bounds][json]") {
  const TempDir tmp("bounds_nested");
  const std::string file = (tmp.path() / "nested.json").string();
  writeFile(file, std::string(100000, '[') + std::string(100000, ']') + "\n");
  const std::string deep = "JSON nested deeper than 64 levels (line 1, column 65)";
  // Each used to overflow the stack (exit 139).
  checkRefused(runSsltool("predict --params " + file), "predict", "--params " + file + ": " + deep);
  checkRefused(runSsltool("predict --division " + file), "predict",
               "--division " + file + " (expected A, B or a field JSON file): " + deep);
  checkRefused(runSsltool("predict --input " + file), "predict", "--input " + file + ": line 1: " + deep);
  checkRefused(runSsltool("possession --example --opponent " + file), "possession", "--opponent " + file + ": " + deep);
  checkRefused(runSsltool("possession --state " + file), "possession", "--state " + file + ": " + deep);
  checkRefused(runSsltool("possession --input " + file), "possession", "--input " + file + ": line 1: " + deep);
}

TEST_CASE("a whole-text input stops at its cap, and a directory is refused", "[cli][bounds][input]") {
  // /dev/zero used to be read without limit (2 GB in 8 s): now a whole-text read stops at 256 MiB,
  // and a JSON Lines input, which streams, at its first line's 1 MiB (formats/json_lines.hpp).
  checkRefused(runSsltool("possession --state /dev/zero"), "possession",
               "--state /dev/zero: larger than the cap of 256 MiB on a whole-text input (docs/bounds.md)");
  checkRefused(runSsltool("predict --input /dev/zero"), "predict", "--input /dev/zero: line 1: longer than 1048576 bytes");
  const TempDir tmp("bounds_input_dir");
  const std::string dir = tmp.path().string();
  checkRefused(runSsltool("possession --state " + dir), "possession",
               "--state " + dir + ": cannot read the file: it is a directory");
  checkRefused(runSsltool("predict --params " + dir), "predict",
               "--params " + dir + ": cannot read the file: it is a directory");
}

TEST_CASE("parameters beyond their bounds are refused before anything runs", "[cli][bounds][params]") {
  const TempDir tmp("bounds_params");
  const std::string file = (tmp.path() / "p.json").string();
  writeFile(file, R"({"pursuit": {"dt": 1e-17}})");  // ran for tens of minutes
  checkRefused(runSsltool("predict --params " + file), "predict",
               "--params " + file + ": pursuit.dt: expected at least 1e-09 s, got 1e-17");
  writeFile(file, R"({"tracker": {"ball_accel_noise": 1e200}})");  // gave "pos": [null, null]
  checkRefused(runSsltool("predict --params " + file), "predict",
               "--params " + file + ": tracker.ball_accel_noise: expected at most 1000 m/s^1.5, got 1e+200");
}

TEST_CASE("imu-calib refuses time stamps beyond the bound where it aborted", "[cli][bounds][imu]") {
  const TempDir tmp("bounds_imu");
  const std::string dir = tmp.path().string();
  writeFile(tmp.path() / "imu.csv", "t,robot_id,imu_yaw\n-1e308,1,0\n1e308,1,0\n");
  writeFile(tmp.path() / "vision.csv", "t,robot_id,vision_yaw\n0,1,0\n1,1,0\n");
  writeFile(tmp.path() / "log.csv", "t,robot_id,imu_yaw,vision_yaw\n-1e308,1,0,0\n1e308,1,0,0\n");
  checkRefused(runSsltool("imu-calib --imu " + dir + "/imu.csv --vision " + dir + "/vision.csv"), "imu-calib",
               "--imu " + dir + "/imu.csv: line 2: t: expected at least -1e+10 s, got -1e+308");
  checkRefused(runSsltool("imu-calib --input " + dir + "/log.csv"), "imu-calib",
               "--input " + dir + "/log.csv: line 2: t: expected at least -1e+10 s, got -1e+308");
  // Their sum overflowed into wrapAngle's SSL_DEMAND.
  writeFile(tmp.path() / "calib.json", R"({"robots": [{"robot_id": 1, "offset_rad": 1e308}]})");
  checkRefused(runSsltool("imu-calib --convert-target 1e308 --robot 1 --calib " + dir + "/calib.json"), "imu-calib",
               "--convert-target: expected at most 1e+06 rad, got 1e+308");
  checkRefused(runSsltool("imu-calib --convert-target 1 --robot 1 --calib " + dir + "/calib.json"), "imu-calib",
               "--calib " + dir + "/calib.json: robot 1: offset_rad: expected at most 1e+06 rad, got 1e+308");
}

TEST_CASE("dribbler-sim refuses nonsense and runs that would not end", "[cli][bounds][dribbler]") {
  // --dt 0.05 reported a 23 km bounce and a null settle_time; --f 1e308 a null too; --dt 1e-8 grew
  // past 3 GB; --t-end 1e5 ran for tens of minutes.
  const RunResult coarse = runSsltool("dribbler-sim --dt 0.05");
  CHECK(coarse.exit_code == 2);
  CHECK_THAT(coarse.err, Catch::StartsWith("ssltool dribbler-sim: error: --dt: 0.05 s is longer than the model's "
                                           "fastest time scale, 0.00253 s"));
  checkRefused(runSsltool("dribbler-sim --f 1e308"), "dribbler-sim", "--f: expected at most 1000 N, got 1e+308");
  checkRefused(runSsltool("dribbler-sim --dt 1e-8"), "dribbler-sim",
               "--dt: steps (t-end / dt): 2e+08, more than the cap of 1e+07 (docs/bounds.md)");
  checkRefused(runSsltool("dribbler-sim --t-end 1e5"), "dribbler-sim", "--t-end: expected at most 86400 s, got 100000");
  // What a run reports is finite: no null in its JSON.
  const RunResult ok = runSsltool("dribbler-sim --json --dt 0.002");
  REQUIRE(ok.exit_code == 0);
  CHECK(ok.out.find("null") == std::string::npos);
}

TEST_CASE("the subcommands' --help point to the bounds", "[cli][bounds]") {
  for (const char* command : {"predict", "heatmap", "possession", "dribbler-sim", "imu-calib"}) {
    CAPTURE(command);
    const RunResult r = runSsltool(std::string(command) + " --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("Bounds (docs/bounds.md): speeds <= 20 m/s"));
  }
}

}  // namespace ssl::test
