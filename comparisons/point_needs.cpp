// Rough particle-run times for the sweep's --list (point_needs.hpp).
#include "comparisons/point_needs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freecool::comparisons {

double estimated_collisions_per_particle(const Case& c) {
  const double dimension = c.system.dimension, r = c.system.restitution;
  // C(tau) of homogeneous cooling, and its inverse for a temperature stop T = (1 + tau)^-2.
  auto collisions_to_tau = [&](double tau) {
    return 2.0 * dimension / (1.0 - r * r) * std::log1p(tau);
  };
  double collisions = std::numeric_limits<double>::infinity();
  if (c.run.stop_tau) collisions = std::min(collisions, collisions_to_tau(*c.run.stop_tau));
  if (c.run.stop_collisions_per_particle)
    collisions = std::min(collisions, *c.run.stop_collisions_per_particle);
  if (c.run.stop_temperature)
    collisions =
        std::min(collisions, collisions_to_tau(1.0 / std::sqrt(*c.run.stop_temperature) - 1.0));
  return collisions;
}

double estimated_particle_seconds(const Case& c) {
  const double per_particle =
      estimated_collisions_per_particle(c) + c.preparation.equilibration_collisions;
  double seconds =
      0.5 * double(c.system.particles) * per_particle / estimated_collisions_per_second;
  if (c.run.stop_wall_seconds) seconds = std::min(seconds, *c.run.stop_wall_seconds);
  return seconds;
}

}  // namespace freecool::comparisons
