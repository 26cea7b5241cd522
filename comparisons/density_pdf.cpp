// Density histograms and the distances between them (see density_pdf.hpp).
#include "comparisons/density_pdf.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace freecool::comparisons {

std::vector<double> uniform_edges(double low, double high, int bins) {
  if (bins < 1 || !(low < high) || !std::isfinite(low) || !std::isfinite(high))
    throw std::invalid_argument("uniform_edges: need bins >= 1 and finite low < high");
  std::vector<double> edges(std::size_t(bins) + 1);
  for (int b = 0; b <= bins; ++b) edges[b] = low + (high - low) * double(b) / double(bins);
  edges.back() = high;
  return edges;
}

DensityHistogram density_histogram(const std::vector<double>& values,
                                   const std::vector<double>& edges) {
  if (edges.size() < 2) throw std::invalid_argument("density_histogram: need >= 2 edges");
  DensityHistogram histogram;
  histogram.edges = edges;
  const std::size_t bins = edges.size() - 1;
  std::vector<std::size_t> counts(bins, 0);
  for (double v : values) {
    if (!(v >= edges.front()) || v > edges.back()) {
      ++histogram.outside;
      continue;
    }
    // First edge above v; v == edges.back() belongs to the last bin.
    const auto above = std::upper_bound(edges.begin(), edges.end(), v);
    const std::size_t bin = std::min<std::size_t>(std::size_t(above - edges.begin()) - 1, bins - 1);
    ++counts[bin];
  }
  histogram.density.assign(bins, 0.0);
  if (values.empty()) return histogram;
  for (std::size_t b = 0; b < bins; ++b)
    histogram.density[b] = double(counts[b]) / (double(values.size()) * (edges[b + 1] - edges[b]));
  return histogram;
}

double kolmogorov_smirnov_distance(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0.0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  // Walk both sorted samples; after all values <= x are taken, compare F_a(x) and F_b(x).
  std::size_t i = 0, j = 0;
  double distance = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    distance =
        std::max(distance, std::abs(double(i) / double(a.size()) - double(j) / double(b.size())));
  }
  return distance;
}

double l1_distance(const DensityHistogram& a, const DensityHistogram& b) {
  if (a.edges != b.edges) throw std::invalid_argument("l1_distance: the histograms' bins differ");
  double distance = 0.0;
  for (std::size_t k = 0; k + 1 < a.edges.size(); ++k)
    distance += std::abs(a.density[k] - b.density[k]) * (a.edges[k + 1] - a.edges[k]);
  return distance;
}

int nearest_sample(const std::vector<double>& tau, double target) {
  int best = -1;
  double best_distance = 0.0;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    double distance;
    if (target <= 0.0)
      distance = tau[i];
    else if (tau[i] > 0.0)
      distance = std::abs(std::log(tau[i] / target));
    else
      continue;
    if (best < 0 || distance < best_distance) {
      best = int(i);
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace freecool::comparisons
