// The units of every dataset of the result files, in freecool's reduced units (interface.md
// "Result files"): lengths in particle diameters d, masses in particle masses m, energies
// and temperatures in the initial granular temperature T0 (k_B = 1), so that time is in
// d sqrt(m/T0) and velocities in sqrt(T0/m); "1" is dimensionless (counts, packing
// fractions, tau, ratios). core/h5.cpp writes them as the `units` attribute of each new
// dataset, looked up here by the dataset's path.
#pragma once

#include <string>
#include <string_view>

namespace freecool::units {

// The units of the dataset at HDF5 path `path` ("/timeseries/time", "/fields/0003/velocity"),
// "" for a dataset freecool does not know. The most specific entry wins: the path with its
// snapshot numbers (NNNN, NN) written "#", then its last two names, then its last name.
std::string of(std::string_view path);

}  // namespace freecool::units
