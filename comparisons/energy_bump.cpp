// The bump of the kinetic energy and the particles' energy series (energy_bump.hpp).
#include "comparisons/energy_bump.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "comparisons/cooling_comparison.hpp"
#include "core/kinetic.hpp"

namespace freecool::comparisons {

EnergyBump detect_energy_bump(const std::vector<double>& tau, const std::vector<double>& energy,
                              const EnergyBumpOptions& options) {
  if (tau.size() != energy.size())
    throw std::invalid_argument("detect_energy_bump: tau and energy differ in length");
  EnergyBump bump;
  std::size_t minimum = tau.size(), best_minimum = 0, best_peak = 0;
  for (std::size_t j = 0; j < tau.size(); ++j) {
    if (tau[j] < options.after_tau || !(energy[j] > 0.0)) continue;
    if (minimum == tau.size() || energy[j] < energy[minimum]) {
      minimum = j;
      continue;
    }
    const double ratio = energy[j] / energy[minimum];
    const bool gains = energy[j] - energy[minimum] > options.minimum_energy_rise;
    if (gains && ratio > bump.height) {
      bump.height = ratio;
      best_minimum = minimum;
      best_peak = j;
    }
  }
  bump.found = bump.height > 1.0 + options.minimum_rise;
  if (bump.found) {
    bump.onset_tau = tau[best_minimum];
    bump.peak_tau = tau[best_peak];
  }
  return bump;
}

EnergySeries energy_series(const SeriesTable& particle_series, const Case& run_case,
                           const EnergyBumpOptions& options) {
  EnergySeries e;
  e.tau = series(particle_series, "tau");
  e.kinetic_energy = series(particle_series, "kinetic_energy");
  e.potential_energy = series(particle_series, "potential_energy");
  e.pressure = series(particle_series, "pressure");
  e.granular_temperature = series(particle_series, "granular_temperature");
  const int D = run_case.system.dimension;
  const double nu = run_case.system.packing_fraction;
  e.number_density = kinetic::number_density(D, nu);
  e.hard_core_compressibility = kinetic::compressibility(D, nu, run_case.system.restitution);
  e.options = options;
  e.options.minimum_energy_rise = std::max(
      options.minimum_energy_rise, bump_bond_energy_fraction * double(run_case.system.particles) *
                                       std::abs(run_case.potential.phi));
  if (e.kinetic_energy.size() == e.tau.size())
    e.bump = detect_energy_bump(e.tau, e.kinetic_energy, e.options);
  return e;
}

}  // namespace freecool::comparisons
