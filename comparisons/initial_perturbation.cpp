// Scaling the perturbation of the hydro's start (see initial_perturbation.hpp).
#include "comparisons/initial_perturbation.hpp"

#include <cmath>
#include <stdexcept>

namespace freecool::comparisons {

void scale_perturbation(GridFields& fields, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("scale_perturbation: scale must be a finite number > 0");
  if (scale == 1.0) return;
  const int D = fields.dimension;
  const std::size_t count = fields.cell_count();
  const double mass = fields.total_particles();
  if (!(mass > 0.0)) return;
  double thermal = 0.0;
  for (std::size_t c = 0; c < count; ++c)
    thermal += fields.particles_per_cell[c] * fields.granular_temperature[c];
  const double mean_mass = mass / double(count), mean_temperature = thermal / mass;

  std::vector<double> new_mass(count), new_temperature(count);
  double mass_sum = 0.0;
  for (std::size_t c = 0; c < count; ++c) {
    new_mass[c] = mean_mass * std::pow(fields.particles_per_cell[c] / mean_mass, scale);
    mass_sum += new_mass[c];
  }
  double thermal_sum = 0.0;
  for (std::size_t c = 0; c < count; ++c) {
    new_mass[c] *= mass / mass_sum;
    new_temperature[c] =
        mean_temperature > 0.0
            ? mean_temperature * std::pow(fields.granular_temperature[c] / mean_temperature, scale)
            : 0.0;
    thermal_sum += new_mass[c] * new_temperature[c];
  }
  const double temperature_factor = thermal_sum > 0.0 ? thermal / thermal_sum : 1.0;
  for (std::size_t c = 0; c < count; ++c) {
    const double M = new_mass[c], T = new_temperature[c] * temperature_factor;
    double u2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double u = scale * fields.velocity[c * D + d];
      fields.velocity[c * D + d] = u;
      fields.momentum[c * D + d] = M * u;
      u2 += u * u;
    }
    fields.particles_per_cell[c] = M;
    fields.granular_temperature[c] = T;
    fields.kinetic_moment[c] = M * (u2 + D * T);
    fields.packing_fraction[c] = M * fields.particle_volume / fields.cell_volume();
  }
}

}  // namespace freecool::comparisons
