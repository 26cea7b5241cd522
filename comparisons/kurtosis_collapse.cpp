// Spread of a family of curves on a common logarithmic grid (kurtosis_collapse.hpp).
#include "comparisons/kurtosis_collapse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace freecool::comparisons {

namespace {

// The curve's samples with x > 0 as (log x, y), sorted by x.
std::vector<std::pair<double, double>> log_samples(const Curve& curve) {
  std::vector<std::pair<double, double>> samples;
  for (std::size_t i = 0; i < curve.x.size() && i < curve.y.size(); ++i)
    if (curve.x[i] > 0.0 && std::isfinite(curve.y[i]))
      samples.emplace_back(std::log(curve.x[i]), curve.y[i]);
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return samples;
}

// Linear interpolation in log x, inside the samples' range.
double interpolate(const std::vector<std::pair<double, double>>& samples, double log_x) {
  auto upper = std::upper_bound(samples.begin(), samples.end(), log_x,
                                [](double v, const auto& s) { return v < s.first; });
  if (upper == samples.begin()) return samples.front().second;
  if (upper == samples.end()) return samples.back().second;
  const auto& [x1, y1] = *upper;
  const auto& [x0, y0] = *(upper - 1);
  return x1 > x0 ? y0 + (y1 - y0) * (log_x - x0) / (x1 - x0) : y1;
}

}  // namespace

CurveSpread curve_spread(const std::vector<Curve>& curves, std::size_t grid_points) {
  CurveSpread result;
  std::vector<std::vector<std::pair<double, double>>> samples;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  for (const auto& curve : curves) {
    auto s = log_samples(curve);
    if (s.size() < 2) continue;
    low = std::max(low, s.front().first);
    high = std::min(high, s.back().first);
    samples.push_back(std::move(s));
  }
  result.curves = samples.size();
  if (samples.size() < 2 || !(high > low) || grid_points < 2) return result;
  result.low = std::exp(low);
  result.high = std::exp(high);
  double variance_sum = 0.0;
  for (std::size_t g = 0; g < grid_points; ++g) {
    const double log_x = low + (high - low) * double(g) / double(grid_points - 1);
    std::vector<double> values;
    for (const auto& s : samples) values.push_back(interpolate(s, log_x));
    const double mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    double variance = 0.0;
    for (double v : values) variance += (v - mean) * (v - mean);
    variance_sum += variance / double(values.size());
  }
  result.spread = std::sqrt(variance_sum / double(grid_points));
  return result;
}

KurtosisCollapse kurtosis_collapse(const std::vector<Curve>& against_inverse_gamma,
                                   const std::vector<Curve>& against_tau, std::size_t grid_points) {
  KurtosisCollapse collapse;
  collapse.inverse_gamma = curve_spread(against_inverse_gamma, grid_points);
  collapse.tau = curve_spread(against_tau, grid_points);
  if (collapse.inverse_gamma.spread >= 0.0 && collapse.tau.spread > 0.0)
    collapse.ratio = collapse.inverse_gamma.spread / collapse.tau.spread;
  return collapse;
}

}  // namespace freecool::comparisons
