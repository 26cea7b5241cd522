// SIGINT/SIGTERM during a hydro run: while a StopSignals guard is active, the signals only
// record themselves; the step loop reads the record on rank 0 after each step, broadcasts it,
// and stops with a checkpoint (the particles' convention: exit status 128 + the signal).
#pragma once

#include <csignal>
#include <string>

namespace freecool::hydro {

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

}  // namespace freecool::hydro
