// A rough wall time of one sweep point's particle run, from its case alone: the collisions
// of homogeneous cooling to its stop (physics.md section on Haff's law:
// C(tau) = (2D / (1 - r^2)) ln(1 + tau) per particle, plus the preparation's equilibration)
// at the particle engine's measured rate (docs/benchmarks.md: 3.3e6 events/s for the paper's
// 2D system on one core, taken as 2e6 collisions/s to leave room for the crossings of a
// step). It is a lower bound where the gas clusters (collisions per tau grow there, by up to
// ~100x), and run.stop_wall_seconds caps it.
#pragma once

#include "core/case.hpp"

namespace freecool::comparisons {

inline constexpr double estimated_collisions_per_second = 2.0e6;

// Collisions per particle to the run's stop in homogeneous cooling (infinite if only a
// temperature stop is given and it is never reached: not in a cooling gas).
double estimated_collisions_per_particle(const Case& c);

// Seconds of the particle run (the analysis adds a few percent).
double estimated_particle_seconds(const Case& c);

}  // namespace freecool::comparisons
