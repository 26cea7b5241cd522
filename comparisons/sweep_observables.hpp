// The figure observables of a sweep, collected into sweep.h5 beside the classification
// (sweep_collect.hpp) from the points' comparison.h5 files:
//  - per point, the kinetic-energy bump (energy_bump.hpp): /points/{bump_found, bump_height,
//    bump_onset_tau, bump_peak_tau}, to read the width omega_p at which it appears;
//  - per family of points that differ only in phi (same sign, r, width, nu, N, D, seed; at
//    least two finished), the collapse of their speed-kurtosis curves against 1/Gamma
//    (kurtosis_collapse.hpp): /kurtosis_collapse/...
// Names listed in comparisons/README.md "sweep.h5".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "comparisons/sweep_spec.hpp"
#include "core/h5.hpp"

namespace freecool::comparisons {

// The points grouped into families that differ only in phi (phi = 0 has no 1/Gamma and
// belongs to none); each family lists point indices by ascending |phi|, families with at
// least two points only, in the order of their first point.
std::vector<std::vector<std::size_t>> phi_families(const std::vector<SweepPoint>& points);

// Writes the datasets above into `file` (its /points group must exist).
void write_sweep_observables(h5::File& file, const SweepSpec& spec,
                             const std::filesystem::path& points_dir);

}  // namespace freecool::comparisons
