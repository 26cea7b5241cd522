// HC / CL / SS / SB classification from structure factors (criteria in classification.hpp).
#include "comparisons/classification.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace freecool::comparisons {

std::string state_label(CoolingState state) {
  switch (state) {
    case CoolingState::homogeneous: return "HC";
    case CoolingState::clustering: return "CL";
    case CoolingState::strong_shear: return "SS";
    case CoolingState::shear_bands: return "SB";
  }
  return "HC";
}

CoolingState state_from_label(const std::string& label) {
  if (label == "HC") return CoolingState::homogeneous;
  if (label == "CL") return CoolingState::clustering;
  if (label == "SS") return CoolingState::strong_shear;
  if (label == "SB") return CoolingState::shear_bands;
  throw std::invalid_argument("unknown state label '" + label + "' (allowed: HC, CL, SS, SB)");
}

StateMeasures measure_state(const StructureSpectrum& spectrum, double packing_fraction,
                            const ClassificationCriteria& criteria) {
  StateMeasures measures;
  measures.homogeneous_structure_factor =
      homogeneous_structure_factor(spectrum.dimension, packing_fraction);
  int counted = 0;
  double band_sum = 0.0, band_max = 0.0, transverse_energy = 0.0;
  std::vector<const WaveVectorMode*> longest;  // directions with |n|^2 <= 2
  for (const auto& mode : spectrum.modes) {
    const auto& n = mode.harmonic;
    const int n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (n2 <= criteria.modes * criteria.modes) {
      measures.density_enhancement += mode.density;
      measures.longitudinal_enhancement += mode.longitudinal;
      measures.shear_enhancement += mode.transverse;
      transverse_energy += mode.transverse_energy;
      ++counted;
    }
    if (n2 <= 2) {
      band_sum += mode.density;
      band_max = std::max(band_max, mode.density);
      longest.push_back(&mode);
    }
  }
  if (counted == 0)
    throw std::invalid_argument("measure_state: no modes with |n| <= criteria.modes");
  measures.density_enhancement /= counted * measures.homogeneous_structure_factor;
  measures.longitudinal_enhancement /= counted;
  measures.shear_enhancement /= counted;
  measures.band_fraction = band_sum > 0.0 ? band_max / band_sum : 0.0;
  // Strongest direction over the strongest direction perpendicular to it.
  const WaveVectorMode* strongest = nullptr;
  for (const auto* mode : longest)
    if (!strongest || mode->density > strongest->density) strongest = mode;
  double perpendicular = 0.0;
  if (strongest)
    for (const auto* mode : longest) {
      const auto& a = strongest->harmonic;
      const auto& b = mode->harmonic;
      if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] == 0)
        perpendicular = std::max(perpendicular, mode->density);
    }
  measures.band_anisotropy =
      strongest ? strongest->density / std::max(perpendicular, 1e-300 + 1e-12 * strongest->density)
                : 0.0;
  measures.shear_energy_fraction =
      spectrum.kinetic_energy > 0.0 ? transverse_energy / spectrum.kinetic_energy : 0.0;
  return measures;
}

CoolingState classify(const StateMeasures& measures, const ClassificationCriteria& criteria) {
  if (measures.density_enhancement >= criteria.cluster_threshold)
    return measures.band_anisotropy >= criteria.band_threshold ? CoolingState::shear_bands
                                                             : CoolingState::clustering;
  if (measures.shear_enhancement >= criteria.shear_threshold) return CoolingState::strong_shear;
  return CoolingState::homogeneous;
}

namespace {

double growth(double value, double initial) {
  if (initial > 0.0) return value / initial;
  return value > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
}

}  // namespace

GrowthFactors growth_factors(const StateMeasures& measures, const StateMeasures& initial) {
  return {growth(measures.density_enhancement, initial.density_enhancement),
          growth(measures.longitudinal_enhancement, initial.longitudinal_enhancement),
          growth(measures.shear_enhancement, initial.shear_enhancement)};
}

CoolingState classify_growth(const GrowthFactors& growth, double band_anisotropy,
                             const ClassificationCriteria& criteria) {
  StateMeasures as_measures;
  as_measures.density_enhancement = growth.density;
  as_measures.shear_enhancement = growth.shear;
  as_measures.band_anisotropy = band_anisotropy;
  return classify(as_measures, criteria);
}

}  // namespace freecool::comparisons
