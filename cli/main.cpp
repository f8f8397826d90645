// ssltool: registers the subcommands, parses, loads the parameters, runs, and decides the exit code.
//
// Exit codes are decided here alone: 0 success (and --help, --version); 2 a usage or input error
// (CLI11's parse errors, ssl::InputError); 1 a failure while running (anything else). Every error
// is printed once, as `ssltool <cmd>: error: <message>`. A signal that ends the process (SIGINT,
// SIGTERM, SIGHUP, SIGQUIT, SIGPIPE) first removes the temporaries of the files being written.
#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.hpp"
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

void printError(std::string_view command, std::string_view message) {
  std::fprintf(stderr, "ssltool%s%s: error: %.*s\n", command.empty() ? "" : " ",
               std::string(command).c_str(), static_cast<int>(message.size()), message.data());
}

// Signals (issue #15, point 1): the live temporaries are unlinked (core/atomic_file.hpp), then the
// signal, its handler reset to the default, kills the process once the handler returns, so a shell
// sees what it would without the handler (exit status 128 + N, 130 for Ctrl-C). `log record`
// installs its own SIGINT/SIGTERM handler while it records (it stops and closes the log).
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
  for (const ssl::cli::Command& command : ssl::cli::commands()) {
    CLI::App* sub = app.add_subcommand(std::string(command.name), std::string(command.summary));
    sub->add_option("--params", source.params_file,
                    "JSON file overlaid on the default parameters (only the keys it names change)");
    sub->add_option("--division", source.division, "Field of Division A or B, or a field geometry JSON file")
        ->capture_default_str();
    registered.push_back({sub, command.attach(*sub)});
  }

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
    std::string message = e.what();
    const std::string name = parsedName();
    if (name.empty() && argc > 1 && argv[1][0] != '-' && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
      message = fmt::format("unknown subcommand '{}' (see 'ssltool --help')", argv[1]);
    }
    printError(name, message);
    return 2;
  }

  for (const Registered& r : registered) {
    if (!r.app->parsed()) continue;
    const std::string name = r.app->get_name();
    try {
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
