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
// hence the persistence rule of dominant_state.
#pragma once

#include <string>
#include <vector>

#include "comparisons/structure_factor.hpp"

namespace freecool::comparisons {

enum class CoolingState { homogeneous, clustering, strong_shear, shear_bands };

std::string state_label(CoolingState state);  // "HC", "CL", "SS", "SB"
CoolingState state_from_label(const std::string& label);

struct ClassificationCriteria {
  int modes = 2;                  // modes with 0 < |n| <= modes enter the enhancements
  double cluster_threshold = 4.0;
  double shear_threshold = 4.0;
  double band_threshold = 10.0;  // on band_anisotropy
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

// A summary of a time series of states, used for phase-diagram points: the most developed
// structure seen. Density structure (CL or SB, whichever has more samples; ties: the earlier)
// ranks above shear (SS), which ranks above HC: the shear mode grows first and turns into
// clusters or bands (McNamara & Young 1996; the paper's figs. 55-57), and a transient cluster
// phase (the repulsive case) is what marks such a system in the paper's phase diagram.
// SS counts only when it holds in two consecutive samples: near the shear instability the
// transverse modes of a gas that still cools homogeneously are enhanced and fluctuate, and a
// single sample can pass the threshold (the paper's 2D system at r = 0.99, above its
// r_c = 0.97, does so at one sample in 2 of 6 realizations); a developed shear state holds.
CoolingState dominant_state(const std::vector<CoolingState>& states);

}  // namespace freecool::comparisons
