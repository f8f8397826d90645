#include "cli/stop_signal.hpp"

namespace ssl::cli {
namespace {

// The one process-wide flag of ssltool: a signal handler can only reach a global.
std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int) { g_stop.store(true); }

}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &previous_int_);
  ::sigaction(SIGTERM, &action, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  ::sigaction(SIGINT, &previous_int_, nullptr);
  ::sigaction(SIGTERM, &previous_term_, nullptr);
}

const std::atomic<bool>& StopOnSignal::flag() const { return g_stop; }

}  // namespace ssl::cli
