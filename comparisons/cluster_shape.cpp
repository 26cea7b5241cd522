// Local packing fractions, unwrapped clusters, radii of gyration and the fractal fit
// (cluster_shape.hpp).
#include "comparisons/cluster_shape.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

namespace freecool::comparisons {

double ball_intersection_volume(int dimension, double a, double b, double s) {
  const double pi = std::numbers::pi;
  const double small = std::min(a, b);
  if (s >= a + b) return 0.0;
  if (s <= std::abs(a - b))
    return dimension == 2 ? pi * small * small : 4.0 / 3.0 * pi * small * small * small;
  if (dimension == 2) {
    // Two circular segments (the lens of two circles).
    const double alpha = std::acos(std::clamp((s * s + a * a - b * b) / (2.0 * s * a), -1.0, 1.0));
    const double beta = std::acos(std::clamp((s * s + b * b - a * a) / (2.0 * s * b), -1.0, 1.0));
    const double kite = (-s + a + b) * (s + a - b) * (s - a + b) * (s + a + b);
    return a * a * alpha + b * b * beta - 0.5 * std::sqrt(std::max(0.0, kite));
  }
  // Two spherical caps: pi (a + b - s)^2 (s^2 + 2 s (a + b) - 3 (a - b)^2) / (12 s).
  return pi * (a + b - s) * (a + b - s) * (s * s + 2.0 * s * (a + b) - 3.0 * (a - b) * (a - b)) /
         (12.0 * s);
}

std::vector<double> local_packing_fractions(const ParticleConfiguration& configuration,
                                            double inner_radius, double outer_radius) {
  configuration.check();
  if (!(inner_radius >= 0.5) || !(outer_radius > inner_radius))
    throw std::invalid_argument(
        "local_packing_fractions: the shell must have 0.5 d <= inner radius < outer radius, got " +
        std::to_string(inner_radius) + " and " + std::to_string(outer_radius));
  const int D = configuration.dimension;
  const double pi = std::numbers::pi;
  const double shell =
      D == 2 ? pi * (outer_radius * outer_radius - inner_radius * inner_radius)
             : 4.0 / 3.0 * pi * (std::pow(outer_radius, 3) - std::pow(inner_radius, 3));
  std::vector<double> covered(configuration.count(), 0.0);
  // Particle j covers |P_j & B_outer| - |P_j & B_inner| of i's shell (P: the particle's ball
  // of radius 1/2), and the same of j's shell seen from i.
  for_each_close_pair(configuration, outer_radius + 0.5,
                      [&](std::size_t i, std::size_t j, const std::array<double, 3>& separation) {
                        double r2 = 0.0;
                        for (int d = 0; d < D; ++d) r2 += separation[d] * separation[d];
                        const double s = std::sqrt(r2);
                        const double share = ball_intersection_volume(D, 0.5, outer_radius, s) -
                                             ball_intersection_volume(D, 0.5, inner_radius, s);
                        covered[i] += share;
                        covered[j] += share;
                      });
  for (double& c : covered) c /= shell;
  return covered;
}

namespace {

struct Contact {
  std::size_t other;
  std::array<double, 3> separation;  // r_other - r_self, minimum image
};

// The contact graph (the criterion of find_clusters) as adjacency lists.
std::vector<std::vector<Contact>> contact_graph(const ParticleConfiguration& configuration,
                                                double contact_distance) {
  std::vector<std::vector<Contact>> contacts(configuration.count());
  for_each_close_pair(
      configuration, contact_distance,
      [&](std::size_t i, std::size_t j, const std::array<double, 3>& separation) {
        contacts[i].push_back({j, separation});
        contacts[j].push_back({i, {-separation[0], -separation[1], -separation[2]}});
      });
  return contacts;
}

}  // namespace

UnwrappedClusters unwrap_clusters(const ParticleConfiguration& configuration,
                                  const ClusterAnalysis& clusters, double contact_distance) {
  const int D = configuration.dimension;
  const double L = configuration.box_side;
  const std::size_t N = configuration.count();
  if (clusters.label.size() != N)
    throw std::invalid_argument("unwrap_clusters: cluster labels do not match the particles");
  const auto contacts = contact_graph(configuration, contact_distance);
  UnwrappedClusters unwrapped{std::vector<double>(N * D, 0.0),
                              std::vector<char>(clusters.count(), 0)};
  std::vector<char> placed(N, 0);
  std::queue<std::size_t> frontier;
  for (std::size_t start = 0; start < N; ++start) {
    if (placed[start]) continue;
    placed[start] = 1;
    for (int d = 0; d < D; ++d)
      unwrapped.positions[start * D + d] = wrap_periodic(configuration.positions[start * D + d], L);
    frontier.push(start);
    while (!frontier.empty()) {
      const std::size_t i = frontier.front();
      frontier.pop();
      for (const auto& contact : contacts[i]) {
        const std::size_t j = contact.other;
        if (!placed[j]) {
          placed[j] = 1;
          for (int d = 0; d < D; ++d)
            unwrapped.positions[j * D + d] = unwrapped.positions[i * D + d] + contact.separation[d];
          frontier.push(j);
          continue;
        }
        // An already placed contact: its unwrapped separation differs from the minimum image
        // by a box vector when the walk went round the box to reach it.
        for (int d = 0; d < D; ++d) {
          const double mismatch = unwrapped.positions[j * D + d] - unwrapped.positions[i * D + d] -
                                  contact.separation[d];
          if (std::abs(mismatch) > 0.5 * L) unwrapped.percolating[clusters.label[i]] = 1;
        }
      }
    }
  }
  return unwrapped;
}

std::vector<double> radii_of_gyration(const UnwrappedClusters& unwrapped,
                                      const ClusterAnalysis& clusters, int dimension) {
  const std::size_t count = clusters.count();
  std::vector<std::array<double, 3>> centre(count, {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < clusters.label.size(); ++i)
    for (int d = 0; d < dimension; ++d)
      centre[clusters.label[i]][d] += unwrapped.positions[i * dimension + d];
  for (std::size_t c = 0; c < count; ++c)
    for (int d = 0; d < dimension; ++d) centre[c][d] /= double(clusters.sizes[c]);
  std::vector<double> radius(count, 0.0);
  for (std::size_t i = 0; i < clusters.label.size(); ++i) {
    const std::size_t c = clusters.label[i];
    for (int d = 0; d < dimension; ++d)
      radius[c] += std::pow(unwrapped.positions[i * dimension + d] - centre[c][d], 2);
  }
  for (std::size_t c = 0; c < count; ++c)
    radius[c] = std::sqrt(radius[c] / double(clusters.sizes[c]));
  return radius;
}

FractalFit fit_fractal_dimension(const std::vector<std::size_t>& sizes,
                                 const std::vector<double>& radii,
                                 const std::vector<char>& percolating, std::size_t minimum_size,
                                 int bins_per_decade) {
  FractalFit fit;
  struct Bin {
    double log_size = 0.0, log_radius = 0.0;
    std::size_t members = 0;
  };
  std::map<long, Bin> bins;
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c] < minimum_size || percolating[c] || !(radii[c] > 0.0)) continue;
    const double log_size = std::log10(double(sizes[c]));
    Bin& bin = bins[long(std::floor(bins_per_decade * log_size + 1e-9))];
    bin.log_size += log_size;
    bin.log_radius += std::log10(radii[c]);
    ++bin.members;
    fit.minimum_size =
        fit.clusters == 0 ? double(sizes[c]) : std::min(fit.minimum_size, double(sizes[c]));
    fit.maximum_size = std::max(fit.maximum_size, double(sizes[c]));
    ++fit.clusters;
  }
  fit.bins = bins.size();
  if (bins.size() < 3) return fit;
  double mean_x = 0.0, mean_y = 0.0;
  for (auto& [index, bin] : bins) {
    bin.log_size /= double(bin.members);
    bin.log_radius /= double(bin.members);
    mean_x += bin.log_size / double(bins.size());
    mean_y += bin.log_radius / double(bins.size());
  }
  double sxy = 0.0, sxx = 0.0;
  for (const auto& [index, bin] : bins) {
    sxy += (bin.log_size - mean_x) * (bin.log_radius - mean_y);
    sxx += (bin.log_size - mean_x) * (bin.log_size - mean_x);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  if (slope > 0.0) fit.dimension = 1.0 / slope;
  return fit;
}

ClusterShapes measure_cluster_shapes(const ParticleConfiguration& configuration,
                                     const ClusterAnalysis& clusters, double contact_distance,
                                     const ClusterShapeOptions& options) {
  ClusterShapes shapes;
  const std::size_t count = clusters.count();
  const auto unwrapped = unwrap_clusters(configuration, clusters, contact_distance);
  shapes.radius_of_gyration = radii_of_gyration(unwrapped, clusters, configuration.dimension);
  shapes.percolating = unwrapped.percolating;
  const auto local =
      local_packing_fractions(configuration, options.packing_inner_radius, options.packing_radius);
  shapes.local_packing.assign(count, 0.0);
  for (std::size_t i = 0; i < local.size(); ++i) {
    shapes.local_packing[clusters.label[i]] += local[i];
    shapes.mean_local_packing += local[i] / double(local.size());
  }
  for (std::size_t c = 0; c < count; ++c) shapes.local_packing[c] /= double(clusters.sizes[c]);
  if (!local
           .empty()) {  // nearest rank: the smallest value with >= 90% of the particles at or below
    auto sorted = local;
    const std::size_t rank = std::size_t(std::ceil(0.9 * double(sorted.size()))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(rank), sorted.end());
    shapes.local_packing_p90 = sorted[rank];
  }

  shapes.by_size.resize(count);
  std::iota(shapes.by_size.begin(), shapes.by_size.end(), std::size_t{0});
  std::stable_sort(shapes.by_size.begin(), shapes.by_size.end(), [&](std::size_t a, std::size_t b) {
    return clusters.sizes[a] > clusters.sizes[b];
  });
  double packing_sum = 0.0;
  std::size_t members = 0;
  for (std::size_t rank = 0; rank < std::min(options.largest_count, count); ++rank) {
    const std::size_t c = shapes.by_size[rank];
    if (clusters.sizes[c] < options.minimum_size) break;
    packing_sum += shapes.local_packing[c] * double(clusters.sizes[c]);
    members += clusters.sizes[c];
  }
  if (members > 0) shapes.large_clusters_local_packing = packing_sum / double(members);
  shapes.fractal =
      fit_fractal_dimension(clusters.sizes, shapes.radius_of_gyration, shapes.percolating,
                            options.minimum_size, options.fit_bins_per_decade);
  return shapes;
}

}  // namespace freecool::comparisons
