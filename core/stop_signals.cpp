// SIGINT/SIGTERM handling of a run (see stop_signals.hpp).
#include "core/stop_signals.hpp"

namespace freecool {
namespace {

volatile std::sig_atomic_t pending_signal = 0;
extern "C" void freecool_on_stop_signal(int signal) { pending_signal = signal; }

}  // namespace

StopSignals::StopSignals(bool active) : active_(active) {
  pending_signal = 0;
  if (!active_) return;
  struct sigaction action {};
  action.sa_handler = freecool_on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int_);
  sigaction(SIGTERM, &action, &old_term_);
}

StopSignals::~StopSignals() {
  if (!active_) return;
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int pending_stop_signal() { return pending_signal; }

bool is_signal_stop(const std::string& stop_reason) {
  return stop_reason == "SIGINT" || stop_reason == "SIGTERM";
}

}  // namespace freecool
