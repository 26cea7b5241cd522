// Analysis of particle snapshots and hydro fields on one footing: structure factors
// (structure_factor.hpp), the state measures and class of each sample (classification.hpp),
// clusters and their shapes (clusters.hpp, cluster_shape.hpp; particles only), and the
// linear-theory prediction of the same measures (stability/linear.hpp along the mean-field
// cooling of the case).
#pragma once

#include <array>
#include <vector>

#include "comparisons/classification.hpp"
#include "comparisons/cluster_shape.hpp"
#include "comparisons/clusters.hpp"
#include "comparisons/run_results.hpp"
#include "comparisons/structure_factor.hpp"
#include "core/case.hpp"

namespace freecool::comparisons {

struct AnalysisOptions {
  SpectrumOptions spectrum{};          // grid: 64 (2D), 32 (3D) by default_analysis_options
  ClassificationCriteria criteria{};
  double contact_distance = 1.1;       // cluster criterion, diameters
  ClusterShapeOptions cluster_shape{};  // local packing radius, fractal fit
};
AnalysisOptions default_analysis_options(int dimension);

struct SampleAnalysis {
  double tau = 0.0, time = 0.0;
  double granular_temperature = 0.0;  // T_g = sum v^2/(D N), flow included
  StructureSpectrum spectrum;
  StateMeasures measures;
  CoolingState state = CoolingState::homogeneous;
  // Hydro only: the enhancements over their first-sample values, which decide `state`.
  GrowthFactors growth;
  // Particles only:
  std::size_t clusters = 0, largest_cluster = 0;
  ClusterSizeDistribution cluster_sizes;
  std::vector<std::size_t> cluster_size;  // per cluster label (of find_clusters)
  ClusterShapes cluster_shapes;           // per cluster label
  // Means over the first shell (|n| = 1): S(k_min), S_L(k_min), S_T(k_min).
  double density_kmin = 0.0, longitudinal_kmin = 0.0, transverse_kmin = 0.0;
};

std::vector<SampleAnalysis> analyse_particle_snapshots(const std::vector<Snapshot>& snapshots,
                                                       double packing_fraction,
                                                       const AnalysisOptions& options);

// The k_min values of a sample (density_kmin, longitudinal_kmin, transverse_kmin): the means of
// its spectrum over the first shell, |n| = 1.
void fill_first_shell(SampleAnalysis& sample);

// Hydro fields of a cells^D grid of side L. The particle content of cell c is
// nu_c h^D / V_particle, its momentum that times u_c, and T_g the total kinetic energy per
// particle (flow + thermal) times 2/D, as for the particles. States from the growth of the
// enhancements against the first sample (classification.hpp classify_growth).
std::vector<SampleAnalysis> analyse_hydro_fields(const std::vector<HydroFieldSample>& samples,
                                                 int dimension, int cells, double box_side,
                                                 double packing_fraction,
                                                 const AnalysisOptions& options);

// Linear prediction of the measured quantities. For each mode k = |n| k_min of the measured
// set, the amplitude in thermal units grows as exp(int lambda(k, C) dC) along the mean-field
// cooling (C = collisions per particle, the scaled time of stability/linear.hpp), lambda the
// shear eigenvalue (transverse modes) or the largest real part of the longitudinal ones
// (density), with psi(phi/T(C)) of the mean field. The structure factors, quadratic in the
// amplitude, start from the particles' measured values at tau = 0.
struct LinearPrediction {
  std::vector<double> tau, collisions_per_particle, granular_temperature;
  std::vector<double> shear_rate_kmin, density_rate_kmin;  // lambda at k_min per collision
  std::vector<double> density_kmin, transverse_kmin;       // predicted first-shell means
  std::vector<double> density_enhancement, shear_enhancement;  // predicted measures
};
LinearPrediction predict_linear_growth(const Case& run_case, const SeriesTable& theory_cooling,
                                       const SampleAnalysis& initial,
                                       const ClassificationCriteria& criteria);

// First tau at which a series passes `threshold` (linear interpolation in log tau between
// samples); -1 when it never does (stored as -1, never NaN).
double first_crossing(const std::vector<double>& tau, const std::vector<double>& values,
                      double threshold);

// Onset times of the two instabilities (first tau at which shear_enhancement, resp.
// density_enhancement, reaches its threshold; for hydro the growth factors, as its states;
// -1 = not within the run): predicted by the linear theory, measured on the particles and on
// the hydro fields (-1 without hydro).
struct OnsetTimes {
  static constexpr std::array<const char*, 2> kinds = {"shear", "clustering"};
  std::array<double, 2> predicted{-1.0, -1.0}, particles{-1.0, -1.0}, hydro{-1.0, -1.0};
};
OnsetTimes onset_times(const std::vector<SampleAnalysis>& particle_samples,
                       const std::vector<SampleAnalysis>& hydro_samples,
                       const LinearPrediction& prediction, const ClassificationCriteria& criteria);

}  // namespace freecool::comparisons
