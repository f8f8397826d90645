#include "support/run_ssltool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ssl::test {
namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

std::string freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("ssltool_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

RunResult runSsltool(const std::string& args) {
  const std::string dir = freshTempDir("run");
  const std::string out = dir + "/stdout";
  const std::string err = dir + "/stderr";
  const std::string command = std::string("'") + SSLTOOL_BINARY + "' " + args + " </dev/null >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace ssl::test
