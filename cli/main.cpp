// ssltool: registers the subcommands, parses, loads the parameters, runs, and decides the exit code.
//
// Exit codes are decided here alone: 0 success (and --help, --version); 2 a usage or input error
// (CLI11's parse errors, ssl::InputError); 1 a failure while running (anything else). Every error
// is printed once, as `ssltool <cmd>: error: <message>`, and always as one short line: the values
// in the library's messages are cut and escaped where they are formatted (ssl::quotedValue), the
// arguments CLI11's own messages repeat are cut and escaped here, and the whole line is held to
// kMaxMessageChars with its control and non-UTF-8 bytes escaped.
//
// A signal that ends the process (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE) first removes the
// temporaries of the files being written.
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "ssltool/compute/backends.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"

namespace {

// The OpenMP version of the _OPENMP date macro.
std::string openmpVersion(int date) {
  switch (date) {
    case 201307: return "4.0";
    case 201511: return "4.5";
    case 201811: return "5.0";
    case 202011: return "5.1";
    case 202111: return "5.2";
    default: return fmt::format("({})", date);
  }
}

std::string versionText() {
  const ssl::BackendInfo info = ssl::backendInfo();
  std::string text = fmt::format("ssltool {}\n", info.version);
  text += "backends: serial, omp";
  text += fmt::format(" (OpenMP {}, {} threads)", openmpVersion(info.openmp_version), info.openmp_max_threads);
  if (info.cuda_compiled) {
    text += fmt::format(", cuda (compiled; {} device{}: {})", info.cuda_devices,
                        info.cuda_devices == 1 ? "" : "s", info.cuda_status);
  } else {
    text += ", cuda: no (" + info.cuda_status + ")";
  }
  return text;
}

// The most characters of an error message, whatever it holds (file names included).
constexpr std::size_t kMaxMessageChars = 400;

void printError(std::string_view command, std::string_view message) {
  const std::string line = ssl::shownValue(message, kMaxMessageChars);
  std::fprintf(stderr, "ssltool%s%s: error: %s\n", command.empty() ? "" : " ", std::string(command).c_str(),
               line.c_str());
}

// CLI11's message with every argument it repeats that is long or holds bytes a terminal should not
// get (and the value of a --name=value) shown as ssl::shownValue shows it.
std::string shownParseMessage(std::string message, int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    args.push_back(arg);
    const std::size_t equals = arg.find('=');
    if (arg.rfind("-", 0) == 0 && equals != std::string::npos) args.push_back(arg.substr(equals + 1));
  }
  std::sort(args.begin(), args.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& arg : args) {
    const std::string shown = ssl::shownValue(arg);
    if (arg.empty() || shown == arg) continue;
    for (std::size_t at = message.find(arg); at != std::string::npos; at = message.find(arg, at + shown.size())) {
      message.replace(at, arg.size(), shown);
    }
  }
  return message;
}

// One of the options every subcommand takes, as registered on one (sub)command.
struct SharedOption {
  const CLI::App* app;
  const CLI::Option* option;
};

// --params and --division, which every subcommand takes, on `sub` and on each of its subcommands
// (the verbs of `log`), at any depth, all bound to `source`: after whichever word they come, they
// mean the same.
void addSharedOptions(CLI::App& sub, ssl::ParamsSource& source, std::vector<SharedOption>& shared) {
  shared.push_back({&sub, sub.add_option("--params", source.params_file,
                                         "JSON file overlaid on the default parameters (only the keys it names change)")});
  shared.push_back({&sub, sub.add_option("--division", source.division,
                                         "Field of Division A or B, or a field geometry JSON file")
                              ->capture_default_str()});
  for (CLI::App* verb : sub.get_subcommands({})) addSharedOptions(*verb, source, shared);
}

// @throws InputError "--params: given twice, after log and after export" for a shared option given
// at two levels (CLI11 refuses it twice at one).
void refuseGivenTwice(const std::vector<SharedOption>& shared) {
  for (const SharedOption& a : shared) {
    for (const SharedOption& b : shared) {
      if (&a == &b || a.option->get_name() != b.option->get_name()) continue;
      if (a.option->count() > 0 && b.option->count() > 0) {
        throw ssl::InputError(fmt::format("{}: given twice, after {} and after {}: give it once",
                                          a.option->get_name(), a.app->get_name(), b.app->get_name()));
      }
    }
  }
}

// Signals (issue #15, point 1): the live temporaries are unlinked (core/atomic_file.hpp), then the
// signal, its handler reset to the default, kills the process once the handler returns, so a shell
// sees what it would without the handler (exit status 128 + N, 130 for Ctrl-C). `log record` and
// `sim --serve` stop on SIGINT/SIGTERM instead while they run (cli/stop_signal.hpp).
extern "C" void removeTemporariesThenDie(int signal_number) {
  ssl::removeLiveTemporaries();
  ::raise(signal_number);  // blocked until the handler returns, then the default action
}

void installSignalCleanup() {
  struct sigaction action {};
  action.sa_handler = removeTemporariesThenDie;
  action.sa_flags = SA_RESETHAND;  // the default action from the first signal on
  sigemptyset(&action.sa_mask);
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
    struct sigaction previous {};
    // A signal ignored by whoever started us (nohup, a shell's background job) stays ignored.
    if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    ::sigaction(signal_number, &action, nullptr);
  }
}

struct Registered {
  CLI::App* app;
  ssl::cli::Runner run;
};

}  // namespace

int main(int argc, char** argv) {
  installSignalCleanup();
  CLI::App app{"ssltool: prediction, simulation and calibration tools for RoboCup SSL teams", "ssltool"};
  app.set_version_flag("--version", versionText, "Print the version and the compute backends, then exit");
  app.footer("Run 'ssltool <subcommand> --help' for a subcommand's options.");
  app.require_subcommand(0, 1);

  ssl::ParamsSource source;
  std::vector<Registered> registered;
  std::vector<SharedOption> shared;
  for (const ssl::cli::Command& command : ssl::cli::commands()) {
    CLI::App* sub = app.add_subcommand(std::string(command.name), std::string(command.summary));
    registered.push_back({sub, command.attach(*sub)});
    addSharedOptions(*sub, source, shared);
  }
  ssl::cli::refuseEmptyValues(app);

  auto parsedName = [&]() -> std::string {
    for (const Registered& r : registered) {
      if (r.app->parsed()) return r.app->get_name();
    }
    return "";
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      return app.exit(e);  // --help, --help-all, --version
    }
    std::string message = shownParseMessage(e.what(), argc, argv);
    const std::string name = parsedName();
    if (name.empty() && argc > 1 && argv[1][0] != '-' && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
      message = fmt::format("unknown subcommand {} (see 'ssltool --help')", ssl::quotedValue(argv[1]));
    }
    printError(name, message);
    return 2;
  }

  for (const Registered& r : registered) {
    if (!r.app->parsed()) continue;
    const std::string name = r.app->get_name();
    try {
      refuseGivenTwice(shared);
      const ssl::Params params = ssl::loadParams(source);
      r.run(ssl::cli::Context{params, name});
      // Whatever a subcommand printed must have reached stdout: a full disk or a closed pipe is a
      // failure, not a silent loss (issue #15, point 1).
      if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
        printError(name, fmt::format("stdout: write failed: {}", std::strerror(errno)));
        return 1;
      }
      return 0;
    } catch (const ssl::InputError& e) {
      printError(name, e.what());
      return 2;
    } catch (const std::exception& e) {
      printError(name, e.what());
      return 1;
    }
  }

  std::fputs(app.help().c_str(), stderr);
  printError("", "no subcommand given");
  return 2;
}
