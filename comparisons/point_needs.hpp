// A rough wall time of one sweep point's particle run, from its case alone: the collisions
// of homogeneous cooling to its stop (physics.md, Haff's law: C(tau) = (2D / (1 - r^2))
// ln(1 + tau) per particle, plus the preparation's equilibration) at 5e5 collisions/s, the
// rate measured for a dilute 2D gas (N = 4000, nu = 0.05, r = 0.995 to tau = 100: 1854
// collisions per particle as C(tau) predicts, 3.9e6 events/s of which 87% cell crossings,
// 5.2e5 collisions/s on one core). Denser gases cross fewer cells per collision and run
// faster; where the gas clusters the collisions per tau grow (by up to ~100x), so there it is
// a lower bound. run.stop_wall_seconds caps it.
#pragma once

#include "core/case.hpp"

namespace freecool::comparisons {

inline constexpr double estimated_collisions_per_second = 5.0e5;

// Collisions per particle to the run's stop in homogeneous cooling (infinite if only a
// temperature stop is given and it is never reached: not in a cooling gas).
double estimated_collisions_per_particle(const Case& c);

// Seconds of the particle run (the analysis adds a few percent).
double estimated_particle_seconds(const Case& c);

}  // namespace freecool::comparisons
