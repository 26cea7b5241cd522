// The sampling clock of a hydro run (see sample_clock.hpp).
#include "hydro/sample_clock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/clock.hpp"
#include "core/kinetic.hpp"

namespace freecool::hydro {

namespace {

std::vector<Target> dissipative_clock(const Case& run_case, const std::vector<double>& extra_taus) {
  const auto& output = run_case.output;
  const int dimension = run_case.system.dimension;
  const double nu = run_case.system.packing_fraction;
  const double r = run_case.system.restitution;
  const double stop_tau = run_case.run.stop_tau.value_or(1e12);
  std::set<double> taus;
  for (double tau : LogClock(output.first_tau, output.samples_per_decade).until(stop_tau))
    taus.insert(tau);
  for (double tau : output.snapshots_tau)
    if (tau > 0.0 && tau <= stop_tau) taus.insert(tau);
  for (double tau : extra_taus)
    if (tau > 0.0 && tau <= stop_tau) taus.insert(tau);
  const std::set<double> snapshot_taus(output.snapshots_tau.begin(), output.snapshots_tau.end());
  std::vector<Target> targets;
  for (double tau : taus) {
    Target target{kinetic::time_from_tau(tau, dimension, nu, r), tau, false};
    if (tau == 0.0 || tau == stop_tau) target.snapshot = true;
    if (snapshot_taus.empty()) {
      // Default snapshots: every decade of the log clock.
      const double decades = std::log10(tau / output.first_tau);
      if (tau > 0.0 && std::abs(decades - std::round(decades)) < 1e-9) target.snapshot = true;
    } else if (snapshot_taus.count(tau)) {
      target.snapshot = true;
    }
    if (!targets.empty() && target.time <= targets.back().time) continue;
    targets.push_back(target);
  }
  return targets;
}

// Elastic: tau stays 0; sample evenly in time, one Enskog time per collision per particle.
std::vector<Target> elastic_clock(const Case& run_case) {
  const auto& run = run_case.run;
  const double t_E = run_case.enskog_time();
  const int samples = std::max(1, run_case.output.elastic_samples);
  const double t_stop = run.stop_collisions_per_particle
                            ? *run.stop_collisions_per_particle * t_E
                            : std::numeric_limits<double>::infinity();
  const double spacing = std::isfinite(t_stop) ? t_stop / samples : t_E;
  const int count = std::isfinite(t_stop) ? samples : 100000000;
  std::vector<Target> targets;
  for (int k = 0; k <= count; ++k) targets.push_back({k * spacing, 0.0, k == 0 || k == count});
  return targets;
}

}  // namespace

std::vector<Target> sample_clock(const Case& run_case, const std::vector<double>& extra_taus) {
  return run_case.dissipative() ? dissipative_clock(run_case, extra_taus)
                                : elastic_clock(run_case);
}

double tau_of(const Case& run_case, double time) {
  return run_case.dissipative()
             ? kinetic::tau_from_time(time, run_case.system.dimension,
                                      run_case.system.packing_fraction,
                                      run_case.system.restitution)
             : 0.0;
}

}  // namespace freecool::hydro
