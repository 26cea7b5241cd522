// The particles' energies and pressure over a run (particles.h5 /timeseries), and the
// kinetic-energy bump of the paper's dense 3D runs (fig:denseCoolingW): with wide wells the
// phase-separating gas converts potential into kinetic energy, and the kinetic energy rises
// for a while instead of decaying monotonically; the paper sees the change from monotone to
// peaked cooling at a well width omega_p ~ 2.25.
//
// The bump of a series E(tau): after the transient (tau >= after_tau), the largest ratio of
// a sample to the smallest sample before it, E(peak)/E(minimum) >= 1 (the height; 1 for a
// monotone decay). The onset is the tau of that preceding minimum, where the increase starts.
// A bump is found when the height exceeds 1 + minimum_rise, above the sample-to-sample
// fluctuation of the kinetic energy, which only potential-energy exchanges can raise. A rise
// counts only when it also gains more than minimum_energy_rise: once the gas is cold, each
// pair that falls into a well or climbs out of one moves |phi| between the potential and the
// kinetic energy, and a few such events make the small kinetic energy that is left jump by
// tens of percent. The energy series take that floor as a fraction of N |phi| (the energy of
// every particle's bond), so the bump is a rearrangement of the whole gas.
#pragma once

#include <vector>

#include "comparisons/run_results.hpp"
#include "core/case.hpp"

namespace freecool::comparisons {

struct EnergyBumpOptions {
  double after_tau = 0.1;      // samples before it are the transient of the prepared state
  double minimum_rise = 0.05;  // a bump rises by more than this fraction of its minimum
  double minimum_energy_rise = 0.0;  // and by more than this much energy (T0 units)
};

// The energy floor of a case's bump: this fraction of N |phi| (0 for hard cores).
inline constexpr double bump_bond_energy_fraction = 0.01;

struct EnergyBump {
  bool found = false;
  double height = 1.0;                       // E(peak)/E(preceding minimum), >= 1
  double onset_tau = -1.0, peak_tau = -1.0;  // of that minimum and peak; -1 when not found
};

// Throws std::invalid_argument when tau and energy differ in length.
EnergyBump detect_energy_bump(const std::vector<double>& tau, const std::vector<double>& energy,
                              const EnergyBumpOptions& options);

// The energies (of the whole system) and the virial pressure of the particles, with the
// homogeneous hard-core reference p = n T Z(nu, r) (core/kinetic.hpp) and the bump of the
// kinetic energy. Series missing from the file come back empty (no bump then).
struct EnergySeries {
  std::vector<double> tau, kinetic_energy, potential_energy, pressure, granular_temperature;
  double number_density = 0.0, hard_core_compressibility = 0.0;
  EnergyBumpOptions options;
  EnergyBump bump;
};
EnergySeries energy_series(const SeriesTable& particle_series, const Case& run_case,
                           const EnergyBumpOptions& options = {});

}  // namespace freecool::comparisons
