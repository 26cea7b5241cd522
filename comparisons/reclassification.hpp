// A finished comparison classified again with other criteria, without rerunning it: each
// particle sample's measures recomputed (classification.hpp measure_state) from the spectra its
// comparison.h5 stores (/structure_factor/particles: the harmonics and S, S_L, S_T of every
// mode of every sample), and its state decided by the given criteria. With the criteria of the
// run it gives the stored measures and states bit for bit (the same numbers, in the same order,
// through the same code). shear_energy_fraction is not recomputed (0): it needs the flow
// energies, which are not stored, and no decision uses it.
#pragma once

#include <filesystem>
#include <vector>

#include "comparisons/classification.hpp"

namespace freecool::comparisons {

struct Reclassification {
  std::vector<double> tau, granular_temperature;  // /classification's
  std::vector<StateMeasures> measures;
  std::vector<CoolingState> states;
};

// InputError when criteria.modes exceeds the harmonics the file stores (naming both); a
// runtime_error when the file lacks a dataset it needs or its series disagree in length.
Reclassification reclassify_particles(const std::filesystem::path& comparison_file,
                                      const ClassificationCriteria& criteria);

}  // namespace freecool::comparisons
