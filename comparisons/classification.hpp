// State classification of a freely cooling gas into the paper's classes (its phase-diagram
// figure): homogeneous cooling (HC), clustering (CL), strong shear (SS), shear bands (SB),
// decided per sample from measured structure factors (structure_factor.hpp).
//
// Measured numbers (all stored beside each decision in comparison.h5 /classification):
//   density_enhancement  = mean of S(k)/S_hom over the modes 0 < |n| <= criteria.modes,
//                          S_hom = homogeneous_structure_factor(D, nu) (hard-core fluid);
//   shear_enhancement    = mean of S_T(k) over the same modes (1 for uncorrelated velocities);
//   longitudinal_enhancement = mean of S_L(k) over the same modes;
//   band_fraction        = max S(k) / sum S(k) over the longest-wavelength directions
//                          (|n|^2 <= 2: 4 directions in 2D, 9 in 3D); 1/directions when
//                          isotropic, -> 1 when one plane wave (a band) dominates (stored);
//   band_anisotropy      = S(n*) / max S(n_perp): the strongest of those directions n* over
//                          the strongest direction perpendicular to it. A band (a density
//                          plane wave) is homogeneous along itself, so its perpendicular modes
//                          stay at the thermal level (ratio 10-1000); clusters are localised
//                          and modulate every direction (ratio ~1-3);
//   shear_energy_fraction = flow energy in the transverse modes above / total kinetic energy.
// Decision (criteria documented in comparisons/README.md):
//   density_enhancement >= cluster_threshold  ->  SB if band_anisotropy >= band_threshold, else CL
//   else shear_enhancement >= shear_threshold ->  SS
//   else                                      ->  HC
// Thresholds: for a homogeneous gas each S is exponentially distributed with mean 1 (a sum of
// many random phases), so the mean over the 6 (2D) or 18+ (3D) modes exceeds 4 with
// probability < 1e-5; a developed cluster or shear mode gives 10-1000. Near the shear
// instability the transverse modes of a homogeneous gas are enhanced (the mean reaches 2-5),
// hence the persistence rule over a run's samples (state_history.hpp).
//
// Hydro fields have no thermal-noise level (nothing replenishes fluctuations, so a stable mode
// decays below its start and S/S_hom is no reference): their state is decided by the same rule
// on the growth factors of each enhancement against its own value at the first sample (the
// initial perturbation, the coarse-grained particle state): density_growth >= cluster_threshold
// -> SB if band_anisotropy >= band_threshold (a ratio within one field, noise-free) else CL;
// else shear_growth >= shear_threshold -> SS; else HC. For the particles the enhancements are
// growth over the thermal level, which is also their value at tau = 0 (comparisons/README.md).
#pragma once

#include <string>
#include <vector>

#include "comparisons/structure_factor.hpp"

namespace freecool::comparisons {

enum class CoolingState { homogeneous, clustering, strong_shear, shear_bands };

std::string state_label(CoolingState state);  // "HC", "CL", "SS", "SB"
CoolingState state_from_label(const std::string& label);

// The span of tau, in decades, over which a state must hold to count (state_history.hpp).
inline constexpr double default_persistence_decades = 0.25;

struct ClassificationCriteria {
  int modes = 2;                  // modes with 0 < |n| <= modes enter the enhancements
  double cluster_threshold = 4.0;
  double shear_threshold = 4.0;
  double band_threshold = 10.0;  // on band_anisotropy
  double persistence_decades = default_persistence_decades;
};

struct StateMeasures {
  double density_enhancement = 0.0;
  double longitudinal_enhancement = 0.0;
  double shear_enhancement = 0.0;
  double band_fraction = 0.0;
  double band_anisotropy = 0.0;
  double shear_energy_fraction = 0.0;
  double homogeneous_structure_factor = 1.0;
};

StateMeasures measure_state(const StructureSpectrum& spectrum, double packing_fraction,
                            const ClassificationCriteria& criteria = {});
CoolingState classify(const StateMeasures& measures, const ClassificationCriteria& criteria = {});

// Hydro: each enhancement over its value at the first sample (initial <= 0: infinity if the
// value grew from zero, else 1).
struct GrowthFactors {
  double density = 1.0, longitudinal = 1.0, shear = 1.0;
};
GrowthFactors growth_factors(const StateMeasures& measures, const StateMeasures& initial);
CoolingState classify_growth(const GrowthFactors& growth, double band_anisotropy,
                             const ClassificationCriteria& criteria = {});

}  // namespace freecool::comparisons
