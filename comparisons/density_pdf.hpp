// The density PDF of a grid field: the histogram of the packing fraction over its cells,
// normalised to a probability density in nu, and two distances between such distributions:
// the two-sample Kolmogorov-Smirnov statistic sup |F_a(nu) - F_b(nu)| of the cells' values
// (exact, no binning; Kolmogorov 1933, Smirnov 1948) and the L1 distance int |p_a - p_b| dnu of
// two histograms on the same bins (0: equal, 2: disjoint supports).
#pragma once

#include <cstddef>
#include <vector>

namespace freecool::comparisons {

struct DensityHistogram {
  std::vector<double> edges;    // bins + 1 increasing bin edges in nu
  std::vector<double> density;  // per bin: fraction of cells in it / bin width
  std::size_t outside = 0;      // cells outside [edges.front(), edges.back()] (not counted)
};

// `bins` equal bins over [low, high]; throws std::invalid_argument unless bins >= 1 and
// low < high.
std::vector<double> uniform_edges(double low, double high, int bins);

// Histogram of `values` on `edges` (a value on an inner edge falls in the upper bin, the last
// edge is included in the last bin). The density integrates to the fraction of values inside.
DensityHistogram density_histogram(const std::vector<double>& values,
                                   const std::vector<double>& edges);

// sup over nu of |F_a(nu) - F_b(nu)|, F the empirical distribution functions; 0 when either
// is empty.
double kolmogorov_smirnov_distance(std::vector<double> a, std::vector<double> b);

// int |p_a - p_b| dnu over the common bins; throws std::invalid_argument when the edges differ.
double l1_distance(const DensityHistogram& a, const DensityHistogram& b);

// The index of the sample nearest to `target` in log tau (for target = 0: the first sample at
// the smallest tau); samples with tau = 0 are used only for target = 0. -1 when `tau` is empty.
int nearest_sample(const std::vector<double>& tau, double target);

}  // namespace freecool::comparisons
