// The amplitude of the hydro's start: the coarse-grained particle state is the homogeneous
// state plus the particles' thermal noise, and scaling that noise tests whether the hydro's
// growth and onset depend on how large the perturbation is (they should not while it is
// linear). The scaling is multiplicative for the positive fields, so no cell turns negative:
//   nu_c -> a (nu_c / nu_mean)^s nu_mean,  T_c -> b (T_c / T_mean)^s T_mean,  u_c -> s u_c,
// with a fixing the total mass and b the total thermal energy sum_c M_c T_c (T_mean the mass-
// weighted mean). For small deviations this multiplies each Fourier amplitude by s; s = 1 is
// the identity.
#pragma once

#include "comparisons/coarse_grain.hpp"

namespace freecool::comparisons {

// Scales `fields` (its moments and derived fields stay consistent); throws
// std::invalid_argument unless scale > 0 is finite.
void scale_perturbation(GridFields& fields, double scale);

}  // namespace freecool::comparisons
