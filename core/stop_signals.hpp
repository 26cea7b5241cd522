// SIGINT/SIGTERM during a run (particles and hydro): while a StopSignals guard is active, the
// signals only record themselves; the run reads the record between its steps (the hydro on
// rank 0, broadcast) and stops with a checkpoint (exit status 128 + the signal).
#pragma once

#include <csignal>
#include <stdexcept>
#include <string>

namespace freecool {

// Installs the handlers (when `active`) and restores the previous ones when destroyed.
class StopSignals {
 public:
  explicit StopSignals(bool active);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  bool active_;
  struct sigaction old_int_ {}, old_term_ {};
};

// The last SIGINT or SIGTERM received since the guard was made, or 0.
int pending_stop_signal();

// True for the stop reasons "SIGINT" and "SIGTERM".
bool is_signal_stop(const std::string& stop_reason);

// A command stopped by SIGINT/SIGTERM once the child processes it forwarded the signal to
// (which checkpoint) have ended; the program exits with 128 + signal.
struct Interrupted : std::runtime_error {
  Interrupted(int signal_number, const std::string& what)
      : std::runtime_error(what), signal(signal_number) {}
  int signal;
};

}  // namespace freecool
