// SIGINT/SIGTERM during a run (particles and hydro): while a StopSignals guard is active, the
// signals only record themselves; the run reads the record between its steps (the hydro on
// rank 0, broadcast) and stops with a checkpoint (exit status 128 + the signal).
#pragma once

#include <csignal>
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

}  // namespace freecool
