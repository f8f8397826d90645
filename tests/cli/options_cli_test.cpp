// End-to-end tests of what every subcommand's options go through (cli/options.hpp, cli/main.cpp):
// one short line for every error whatever the value holds, ranges stated readably, --params and
// --division after any verb, empty and negative values refused, conflicting options refused with
// both named (issue #15, point 4).
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {

const std::string kSample = std::string(SSL_SOURCE_DIR) + "/data/logs/sample.log.gz";

// The longest error line these tests accept: a message, a value of at most 80 characters with its
// size, and a file name of a test's folder.
constexpr std::size_t kShortLine = 300;

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A usage error: exit 2, nothing on stdout, one line on stderr of at most `max_bytes`.
void checkUsageLine(const RunResult& r, std::size_t max_bytes = kShortLine) {
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(countLines(r.err) == 1);
  CHECK_THAT(r.err, Catch::EndsWith("\n"));
  CHECK(r.err.size() <= max_bytes);
}

}  // namespace

TEST_CASE("a range is stated readably, never as 309 digits", "[cli][options]") {
  const RunResult zero = runSsltool("heatmap --res 0");
  checkUsageLine(zero);
  CHECK(zero.err == "ssltool heatmap: error: --res: 0 is out of range: must be in (0, 1] m\n");
  const RunResult big = runSsltool("heatmap --res 1.5");
  CHECK(big.err == "ssltool heatmap: error: --res: 1.5 is out of range: must be in (0, 1] m\n");
  const RunResult text = runSsltool("heatmap --res fine");
  checkUsageLine(text);
  CHECK(text.err == "ssltool heatmap: error: --res: expected a finite number, got 'fine'\n");
  CHECK(runSsltool("heatmap --res nan").err == "ssltool heatmap: error: --res: expected a finite number, got 'nan'\n");
  // Every --threads takes [0, 1024], one helper for all.
  for (const char* command : {"heatmap", "predict --input x.jsonl", "possession --example", "dribbler-sim"}) {
    CAPTURE(command);
    const RunResult r = runSsltool(std::string(command) + " --threads 2000");
    checkUsageLine(r);
    CHECK_THAT(r.err, Catch::EndsWith(": error: --threads: 2000 is out of range: must be in [0, 1024]\n"));
  }
  const RunResult tolerance = runSsltool("dribbler-sim --method adaptive --tolerance 0");
  CHECK(tolerance.err == "ssltool dribbler-sim: error: --tolerance: 0 is out of range: must be > 0\n");
  const RunResult latency = runSsltool("imu-calib --imu a.csv --vision b.csv --estimate-latency --max-latency -1");
  CHECK(latency.err == "ssltool imu-calib: error: --max-latency: -1 is out of range: must be > 0 s\n");
  const RunResult robot = runSsltool("imu-calib --convert-target 1 --robot 16 --calib c.json");
  CHECK(robot.err == "ssltool imu-calib: error: --robot: 16 is out of range: must be in [0, 15]\n");
  // The ranges are in the help too.
  CHECK_THAT(runSsltool("heatmap --help").out, Catch::Contains("FLOAT:in (0, 1] m"));
  CHECK_THAT(runSsltool("predict --help").out, Catch::Contains("INT:in [0, 1024]"));
}

TEST_CASE("negative values are refused where only positive ones make sense, with no wrap", "[cli][options]") {
  const RunResult every = runSsltool("log export '" + kSample + "' --jsonl --every -1");
  checkUsageLine(every);
  CHECK(every.err == "ssltool log: error: --every: -1 is out of range: must be >= 1\n");
  const RunResult half = runSsltool("log export '" + kSample + "' --jsonl --every 1.5");
  CHECK(half.err == "ssltool log: error: --every: expected a whole number, got '1.5'\n");
  const RunResult huge = runSsltool("log export '" + kSample + "' --jsonl --every 99999999999999999999");
  CHECK(huge.err == "ssltool log: error: --every: 99999999999999999999 is out of range: must be <= 18446744073709551615\n");
  const TempDir tmp("options_negative");
  const RunResult seed = runSsltool("log generate " + tmp.string() + "/x.log --seed -1");
  checkUsageLine(seed);
  CHECK(seed.err == "ssltool log: error: --seed: -1 is out of range: must be >= 0\n");
  const RunResult imu_seed = runSsltool("imu-calib --generate-log " + tmp.string() + "/x.csv --seed -1");
  CHECK(imu_seed.err == "ssltool imu-calib: error: --seed: -1 is out of range: must be >= 0\n");
  const RunResult imu_big = runSsltool("imu-calib --generate-log " + tmp.string() + "/x.csv --seed 4294967296");
  CHECK(imu_big.err == "ssltool imu-calib: error: --seed: 4294967296 is out of range: must be <= 4294967295\n");
  CHECK(runSsltool("heatmap --threads -1").err ==
        "ssltool heatmap: error: --threads: -1 is out of range: must be in [0, 1024]\n");
  CHECK(runSsltool("log cut a.log b.log --from -1 --to 2").err ==
        "ssltool log: error: --from: -1 is out of range: must be >= 0 s\n");
  CHECK(std::filesystem::is_empty(tmp.path()));  // nothing was written
}

TEST_CASE("an empty value is refused, not read as absent or 0", "[cli][options]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"predict --input ''", "ssltool predict: error: --input: empty value\n"},
      {"predict --ball-pos ''", "ssltool predict: error: --ball-pos: empty value\n"},
      {"possession --state ''", "ssltool possession: error: --state: empty value\n"},
      {"possession --example --opponent ''", "ssltool possession: error: --opponent: empty value\n"},
      {"heatmap --res ''", "ssltool heatmap: error: --res: empty value\n"},
      {"heatmap --mode ''", "ssltool heatmap: error: --mode: empty value\n"},
      {"dribbler-sim --m ''", "ssltool dribbler-sim: error: --m: empty value\n"},
      {"imu-calib --input ''", "ssltool imu-calib: error: --input: empty value\n"},
      {"log cut a.log b.log --from '' --to 1", "ssltool log: error: --from: empty value\n"},
      {"log info ''", "ssltool log: error: FILE: empty value\n"},
      {"predict --params ''", "ssltool predict: error: --params: empty value\n"},
      {"log export x.log --jsonl --division ''", "ssltool log: error: --division: empty value\n"},
  };
  for (const auto& [args, err] : cases) {
    CAPTURE(args);
    const RunResult r = runSsltool(args);
    checkUsageLine(r);
    CHECK(r.err == err);
  }
}

TEST_CASE("a long value is cut to 80 characters with its size, in every kind of message", "[cli][options]") {
  const std::string big(100000, 'A');
  const std::string shown = std::string(80, 'A');
  // A message of ours (parseVec2).
  const RunResult vec = runSsltool("predict --ball-pos " + big);
  checkUsageLine(vec);
  CHECK(vec.err == "ssltool predict: error: --ball-pos: expected two numbers, got '" + shown + "'…(100000 bytes)\n");
  // A number option's check, and a choice's.
  const RunResult number = runSsltool("heatmap --res " + big);
  checkUsageLine(number);
  CHECK(number.err == "ssltool heatmap: error: --res: expected a finite number, got '" + shown + "'…(100000 bytes)\n");
  const RunResult digits = runSsltool("heatmap --res 0." + std::string(1000, '0'));
  CHECK(digits.err == "ssltool heatmap: error: --res: 0 is out of range: must be in (0, 1] m\n");
  checkUsageLine(runSsltool("predict --mode " + big));
  // CLI11's own messages: an argument it does not expect, as a word and as --name=value.
  const RunResult extra = runSsltool("predict " + big);
  checkUsageLine(extra);
  CHECK_THAT(extra.err, Catch::Contains(shown + "…(100000 bytes)"));
  const RunResult named = runSsltool("predict --frob=" + big);
  checkUsageLine(named);
  CHECK_THAT(named.err, Catch::Contains("…(100007 bytes)"));
  // A file name is held to the line's limit (400 characters and the marker).
  checkUsageLine(runSsltool("log info " + big), 500);
}

TEST_CASE("a long value in a file is cut too: parameters, JSON Lines, broken JSON", "[cli][options]") {
  const TempDir tmp("options_long_file");
  const std::string dir = tmp.string();
  const std::string big(1000000, 'B');
  std::ofstream(dir + "/p.json") << R"({"robot": {"v_max": ")" << big << "\"}}";
  std::ofstream(dir + "/s.jsonl") << R"({"ball_pos": ")" << big << "\"}\n";
  std::ofstream(dir + "/open.json") << R"({"robot": ")" << big;
  std::ofstream(dir + "/digits.json") << R"({"robot": 1)" << std::string(1000000, '1') << "}";

  const RunResult params = runSsltool("predict --params " + dir + "/p.json");
  checkUsageLine(params);
  CHECK_THAT(params.err, Catch::EndsWith("robot.v_max: expected a positive number, got \"" + std::string(79, 'B') +
                                         "…(1000002 bytes)\n"));
  const RunResult line = runSsltool("predict --input " + dir + "/s.jsonl");
  checkUsageLine(line);
  CHECK_THAT(line.err, Catch::Contains("line 1: ball_pos: expected [x, y], two numbers, got \"BBB"));
  const RunResult open = runSsltool("possession --state " + dir + "/open.json");
  checkUsageLine(open, 500);
  CHECK_THAT(open.err, Catch::Contains("not valid JSON: "));
  CHECK_THAT(open.err, Catch::Contains("last read: '\"BBB"));
  CHECK_THAT(open.err, Catch::EndsWith(" bytes)\n"));
  const RunResult digits = runSsltool("predict --params " + dir + "/digits.json");
  checkUsageLine(digits, 500);
  CHECK_THAT(digits.err, Catch::Contains("number overflow parsing '111"));
  // With --keep-going the message goes into the output line, cut the same way.
  const RunResult keep = runSsltool("predict --input " + dir + "/s.jsonl --keep-going --output " + dir + "/o.jsonl");
  CHECK(keep.exit_code == 0);
  std::ifstream out(dir + "/o.jsonl");
  std::string first;
  std::getline(out, first);
  CHECK(first.size() < kShortLine);
  CHECK_THAT(first, Catch::Contains("…(1000002 bytes)"));
}

TEST_CASE("control bytes and bytes that are not UTF-8 are escaped as \\xNN", "[cli][options]") {
  // printf makes the bytes: /bin/sh need not know $'...'.
  const RunResult vec = runSsltool("predict --ball-pos \"$(printf '1\\033[31m,0\\377')\"");
  checkUsageLine(vec);
  CHECK(vec.err == "ssltool predict: error: --ball-pos: expected two numbers, got '1\\x1b[31m,0\\xff'\n");
  const RunResult newline = runSsltool("heatmap --grid \"$(printf 'a\\nb')\"");
  checkUsageLine(newline);
  CHECK(newline.err == "ssltool heatmap: error: --grid: expected XMIN:XMAX:YMIN:YMAX, got 'a\\x0ab'\n");
  const RunResult extra = runSsltool("predict \"$(printf 'x\\001y')\"");
  checkUsageLine(extra);
  CHECK_THAT(extra.err, Catch::Contains("x\\x01y"));
  const RunResult choice = runSsltool("predict --mode \"$(printf '\\300\\257')\"");
  CHECK(choice.err == "ssltool predict: error: --mode: expected pursuit, intercept or best, got '\\xc0\\xaf'\n");
  CHECK(runSsltool("\"$(printf 'f\\033ly')\"").err == "ssltool: error: unknown subcommand 'f\\x1bly' (see 'ssltool --help')\n");
}

TEST_CASE("the shared --params and --division are taken after any verb, with one meaning", "[cli][options][params]") {
  const TempDir tmp("options_params");
  const std::string bad = tmp.string() + "/bad.json";
  std::ofstream(bad) << R"({"robot": {"v_max": "fast"}})";
  const std::string refused = ": error: --params " + bad + ": robot.v_max: expected a positive number, got \"fast\"\n";
  // After the verb, before it, and after the verb's own arguments: the same file, the same refusal.
  for (const std::string& args : {"log export '" + kSample + "' --jsonl --params " + bad,
                                  "log --params " + bad + " export '" + kSample + "' --jsonl",
                                  "log info '" + kSample + "' --params " + bad,
                                  "log cut a.log b.log --from 0 --to 1 --params " + bad,
                                  "log generate " + tmp.string() + "/g.log --params " + bad}) {
    CAPTURE(args);
    const RunResult r = runSsltool(args);
    checkUsageLine(r);
    CHECK(r.err == "ssltool log" + refused);
  }
  const RunResult division = runSsltool("log info '" + kSample + "' --json --division B");
  CHECK(division.exit_code == 0);
  const RunResult bad_division = runSsltool("log info '" + kSample + "' --division C");
  checkUsageLine(bad_division);
  CHECK_THAT(bad_division.err, Catch::StartsWith("ssltool log: error: --division C"));
  // Given at two levels it would have two meanings: refused, both named.
  const RunResult twice = runSsltool("log --params " + bad + " info '" + kSample + "' --params " + bad);
  checkUsageLine(twice);
  CHECK(twice.err == "ssltool log: error: --params: given twice, after log and after info: give it once\n");
  // Every verb lists them in its help.
  for (const char* verb : {"info", "cut", "index", "record", "export", "generate"}) {
    CAPTURE(verb);
    const RunResult help = runSsltool(std::string("log ") + verb + " --help");
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("--params"));
    CHECK_THAT(help.out, Catch::Contains("--division"));
  }
  CHECK(std::filesystem::exists(tmp.path() / "bad.json"));
  CHECK_FALSE(std::filesystem::exists(tmp.path() / "g.log"));  // refused before anything was written
}

TEST_CASE("conflicting options are refused with both named", "[cli][options]") {
  const TempDir tmp("options_conflicts");
  const std::string dir = tmp.string();
  // Each: the arguments and the two names its message holds (CLI11 may name them in either order).
  const std::vector<std::vector<std::string>> cases = {
      {"predict --output " + dir + "/o.jsonl", "--output", "--input"},
      {"predict --keep-going", "--keep-going", "--input"},
      {"predict --threads 2", "--threads", "--input"},
      {"predict --input " + dir + "/s.jsonl --ball-pos 1,0", "--ball-pos", "--input"},
      {"possession --example --output " + dir + "/o.jsonl", "--output", "--input or --log"},
      {"possession --example --keep-going", "--keep-going", "--input"},
      {"possession --example --goalie blue:1 --goalie blue:2", "'blue:1'", "'blue:2'"},
      {"heatmap --grid 0:1:0:1 --full-field", "--grid", "--full-field"},
      {"heatmap --grid 0:1:0:1 --backend serial --threads 2", "--threads", "--backend serial"},
      {"heatmap --grid 0:1:0:1 --ball-vel 0,1 --ball-vel 0,1.001 --out " + dir + "/h", "'0,1'", "'0,1.001'"},
      {"dribbler-sim --pivot --M 0.1", "--pivot", "--M"},
      {"dribbler-sim --pivot --k2 100", "--pivot", "--k2"},
      {"dribbler-sim --pivot --c2 10", "--pivot", "--c2"},
      {"dribbler-sim --pivot --sweep M=0.1:0.2:2", "--sweep", "--pivot"},
      {"dribbler-sim --bar-mass 0.2", "--bar-mass", "--pivot"},
      {"dribbler-sim --sweep M=0.1:0.2:2 --sweep M=0.1:0.3:3", "'M=0.1:0.2:2'", "'M=0.1:0.3:3'"},
      {"dribbler-sim --metric bounces", "--metric", "--sweep"},
      {"dribbler-sim --tolerance 1e-6", "--tolerance", "--method adaptive"},
      {"imu-calib --convert-target 1 --robot 1 --calib c.json --input x.csv", "--input", "--convert-target"},
      {"imu-calib --trackline-sim --generate-log " + dir + "/x.csv", "--trackline-sim", "--generate-log"},
      {"imu-calib --input x.csv --imu y.csv", "--input", "--imu"},
      {"imu-calib --input x.csv --seed 3", "--seed", "--generate-log"},
      {"imu-calib --input x.csv --robot 3", "--robot", "--convert-target"},
      {"imu-calib --imu a.csv --vision b.csv --estimate-latency --vision-latency 0.1", "--vision-latency",
       "--estimate-latency"},
      {"imu-calib --input x.csv --max-latency 0.1", "--max-latency", "--estimate-latency"},
      {"imu-calib --generate-log " + dir + "/x.csv --json", "--generate-log", "--json"},
      {"log record " + dir + "/r.log --no-tracker --tracker 224.5.23.2:10010", "--tracker", "--no-tracker"},
  };
  for (const std::vector<std::string>& c : cases) {
    CAPTURE(c[0]);
    const RunResult r = runSsltool(c[0]);
    checkUsageLine(r);
    CHECK_THAT(r.err, Catch::Contains(c[1]));
    CHECK_THAT(r.err, Catch::Contains(c[2]));
  }
  CHECK(std::filesystem::is_empty(tmp.path()));  // refused before anything was written
  // The rules are in the help.
  const std::string dribbler = runSsltool("dribbler-sim --help").out;
  CHECK_THAT(dribbler, Catch::Contains("Excludes:"));
  CHECK_THAT(dribbler, Catch::Contains("Needs: --pivot"));
  CHECK_THAT(runSsltool("predict --help").out, Catch::Contains("Needs: --input"));
}

TEST_CASE("options that go together still run together", "[cli][options]") {
  // The checks above refuse only what conflicts: the plain uses stay.
  CHECK(runSsltool("dribbler-sim --pivot --bar-mass 0.2 --t-end 0.05 --json").exit_code == 0);
  CHECK(runSsltool("dribbler-sim --method adaptive --tolerance 1e-8 --t-end 0.05 --json").exit_code == 0);
  CHECK(runSsltool("dribbler-sim --sweep M=0.05:0.1:2 --sweep c2=10:20:2 --metric bounces --t-end 0.05 --json").exit_code == 0);
  CHECK(runSsltool("heatmap --grid 0:0.2:0:0.2 --res 0.1 --backend omp --threads 1 --json --out " +
                   TempDir("options_heatmap").string()).exit_code == 0);
  CHECK(runSsltool("possession --example --goalie blue:0 --goalie yellow:0 --json").exit_code == 0);
  CHECK(runSsltool("predict --threads +1 --input /dev/null").exit_code == 0);
}

}  // namespace ssl::test
