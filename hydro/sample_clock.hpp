// The sampling clock of a hydro run: for a dissipative gas the log clock in tau
// (output.first_tau, output.samples_per_decade) up to run.stop_tau plus output.snapshots_tau
// and extra taus; for an elastic gas (r = 1) evenly in time up to stop_collisions_per_particle.
#pragma once

#include <vector>

#include "core/case.hpp"

namespace freecool::hydro {

// One sample of the clock: a time, its tau, and whether fields are stored there.
struct Target {
  double time = 0.0, tau = 0.0;
  bool snapshot = false;
};

// The samples in increasing time, the first at t = 0. Snapshots: output.snapshots_tau, or by
// default tau = 0, every decade of the log clock and the end.
std::vector<Target> sample_clock(const Case& run_case, const std::vector<double>& extra_taus);

// Haff's scaled time of `time` (0 for an elastic gas).
double tau_of(const Case& run_case, double time);

}  // namespace freecool::hydro
