// End-to-end tests of the ssltool binary: exit codes, the one-line errors, help and version.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
const char* const kSubcommands[] = {"predict", "heatmap", "possession", "dribbler-sim", "imu-calib", "run-ai", "flash"};

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST_CASE("ssltool --help lists every subcommand", "[cli]") {
  const RunResult r = runSsltool("--help");
  CHECK(r.exit_code == 0);
  for (const char* name : kSubcommands) {
    CAPTURE(name);
    CHECK_THAT(r.out, Catch::Contains(std::string("\n  ") + name + " "));
  }
}

TEST_CASE("every subcommand has --help", "[cli]") {
  for (const char* name : kSubcommands) {
    CAPTURE(name);
    const RunResult r = runSsltool(std::string(name) + " --help");
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("--params"));
    CHECK_THAT(r.out, Catch::Contains("--division"));
    CHECK(r.err.empty());
  }
}

TEST_CASE("ssltool --version names the backends", "[cli]") {
  const RunResult r = runSsltool("--version");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("ssltool "));
  CHECK_THAT(r.out, Catch::Contains("OpenMP"));
  CHECK_THAT(r.out, Catch::Contains("threads"));
  CHECK_THAT(r.out, Catch::Contains("cuda"));
}

TEST_CASE("usage errors exit 2 with one line on stderr", "[cli]") {
  const RunResult unknown = runSsltool("fly");
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err == "ssltool: error: unknown subcommand 'fly' (see 'ssltool --help')\n");
  CHECK(unknown.out.empty());

  const RunResult option = runSsltool("predict --no-such-option");
  CHECK(option.exit_code == 2);
  CHECK_THAT(option.err, Catch::StartsWith("ssltool predict: error: "));
  CHECK_THAT(option.err, Catch::Contains("--no-such-option"));
  CHECK(countLines(option.err) == 1);

  const RunResult nothing = runSsltool("");
  CHECK(nothing.exit_code == 2);
  CHECK_THAT(nothing.err, Catch::EndsWith("ssltool: error: no subcommand given\n"));
}

TEST_CASE("a bad --params file is refused the same way by every subcommand", "[cli][params]") {
  const TempDir tmp("cli_params");
  const std::string& dir = tmp.string();
  const std::string file = dir + "/p.json";
  std::ofstream(file) << R"({"robot": {"v_max": "fast"}})";
  for (const char* name : kSubcommands) {
    CAPTURE(name);
    const RunResult r = runSsltool(std::string(name) + " --params " + file);
    CHECK(r.exit_code == 2);
    CHECK(r.err == std::string("ssltool ") + name + ": error: --params " + file +
                       ": robot.v_max: expected a positive number, got \"fast\"\n");
  }
  const RunResult missing = runSsltool("heatmap --params " + dir + "/absent.json");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err == "ssltool heatmap: error: --params " + dir + "/absent.json: cannot read the file: No such file or directory\n");
  const RunResult division = runSsltool("possession --division C");
  CHECK(division.exit_code == 2);
  CHECK_THAT(division.err, Catch::StartsWith("ssltool possession: error: --division C"));
}

TEST_CASE("a subcommand that has not landed says so and exits 1", "[cli]") {
  // Only the subcommands whose issues are still open; a landed one produces real output instead.
  for (const char* name : {"flash"}) {
    CAPTURE(name);
    const RunResult r = runSsltool(name);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::StartsWith(std::string("ssltool ") + name + ": error: '" + name + "' has not landed yet"));
    CHECK(countLines(r.err) == 1);
  }
}

TEST_CASE("output that does not reach stdout (a full disk) is exit 1 with one line", "[cli]") {
  if (!std::filesystem::is_character_file("/dev/full")) return;  // no full device to write to here
  const TempDir tmp("stdout_full");
  const std::string err = tmp.string() + "/stderr";
  const std::string command = std::string("'") + SSLTOOL_BINARY +
                              "' predict --json --ball-pos 0,0 --ball-vel 0,1.5 --robot-pos 0,-1 </dev/null >/dev/full 2>'" +
                              err + "'";
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK(readFile(err) == "ssltool predict: error: stdout: write failed: No space left on device\n");
}

}  // namespace ssl::test
