// The particles and the hydro at equal resolution: each particle snapshot is coarse-grained
// with the kernel the hydro started from (cloud-in-cell on the hydro's cells plus its Gaussian
// smoothing, coarse_grain.hpp), so at tau = 0 both fields are the same field and any later
// difference comes from the dynamics. At every sample both engines have (the same tau):
// S(k), S_L(k), S_T(k) of that field on the hydro's wave numbers, computed as the hydro's
// (structure_factor_from_grid, no window correction); at the samples nearest the chosen tau
// (e.g. 10 and 100) the density PDFs of both fields on common bins and their distances
// (density_pdf.hpp).
#pragma once

#include <vector>

#include "comparisons/analysis.hpp"
#include "comparisons/coarse_grain.hpp"
#include "comparisons/density_pdf.hpp"

namespace freecool::comparisons {

struct EqualResolutionOptions {
  CoarseGrainOptions kernel;  // the hydro's cells and start smoothing
  std::vector<double> pdf_tau = {0.0, 10.0, 100.0};
  int pdf_bins = 40;  // equal bins over [0, the densest cell of both]
  int max_harmonic = 8;
};

struct DensityPdfSample {
  double target_tau = 0.0, tau = 0.0;  // asked for; of the sample used (both engines)
  DensityHistogram particles, hydro;   // common edges
  double kolmogorov_smirnov = 0.0, l1 = 0.0;
  double particles_mean = 0.0, hydro_mean = 0.0;            // mean packing fraction over cells
  double particles_deviation = 0.0, hydro_deviation = 0.0;  // standard deviation over cells
};

struct EqualResolution {
  EqualResolutionOptions options;
  // One per particle snapshot whose tau a hydro sample shares, with `spectrum`,
  // `granular_temperature` and the first-shell means filled.
  std::vector<SampleAnalysis> particles;
  std::vector<DensityPdfSample> pdf;  // one per pdf_tau with a shared sample
};

// Whether two sample times are the same sample of the common log clock (core/clock.hpp).
bool same_sample(double tau_a, double tau_b);

// The density PDFs of two packing-fraction fields (cells of equal size) on `bins` equal bins
// over [0, the largest value of either], and their distances.
DensityPdfSample compare_density_fields(const std::vector<double>& particles,
                                        const std::vector<double>& hydro, int bins);

EqualResolution compare_at_equal_resolution(const std::vector<Snapshot>& snapshots,
                                            const std::vector<HydroFieldSample>& hydro,
                                            const EqualResolutionOptions& options);

}  // namespace freecool::comparisons
