// Close pairs on a cell list, union-find clusters over them (contact criterion in
// clusters.hpp) and the cumulative cluster-size distribution.
#include "comparisons/clusters.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace freecool::comparisons {

DisjointSets::DisjointSets(std::size_t count) : parent_(count), size_(count, 1) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
}

std::size_t DisjointSets::find(std::size_t element) {
  while (parent_[element] != element) {
    parent_[element] = parent_[parent_[element]];  // path halving
    element = parent_[element];
  }
  return element;
}

void DisjointSets::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
}

std::size_t ClusterAnalysis::largest() const {
  return sizes.empty() ? 0 : *std::max_element(sizes.begin(), sizes.end());
}

namespace {

// Particles binned into side^D cells of side >= the search distance (linked lists).
struct CellList {
  int dimension = 2, side = 0;
  std::vector<std::size_t> head, next;     // first particle of a cell; next in its cell
  std::vector<std::array<int, 3>> cell_of;  // each particle's cell

  std::size_t flat(const std::array<int, 3>& c) const {
    std::size_t index = 0;
    for (int d = dimension - 1; d >= 0; --d)
      index = index * std::size_t(side) + std::size_t(c[d]);
    return index;
  }
};

CellList bin_particles(const std::vector<double>& wrapped, int dimension, double box_side,
                       int side) {
  CellList cells{dimension, side, {}, {}, {}};
  const std::size_t N = wrapped.size() / std::size_t(dimension);
  std::size_t cell_count = 1;
  for (int d = 0; d < dimension; ++d) cell_count *= std::size_t(side);
  cells.head.assign(cell_count, N);
  cells.next.assign(N, N);
  cells.cell_of.resize(N);
  const double cell_size = box_side / side;
  for (std::size_t i = 0; i < N; ++i) {
    std::array<int, 3> c{};
    for (int d = 0; d < dimension; ++d)
      c[d] = std::min(side - 1, int(wrapped[i * dimension + d] / cell_size));
    cells.cell_of[i] = c;
    const std::size_t f = cells.flat(c);
    cells.next[i] = cells.head[f];
    cells.head[f] = i;
  }
  return cells;
}

}  // namespace

void for_each_close_pair(const ParticleConfiguration& configuration, double distance,
                         const PairVisitor& visit) {
  configuration.check();
  const double L = configuration.box_side;
  if (!(distance > 0.0) || !(distance < 0.5 * L))
    throw std::invalid_argument("for_each_close_pair: distance must be in (0, L/2), got " +
                                std::to_string(distance));
  const int D = configuration.dimension;
  const std::size_t N = configuration.count();
  std::vector<double> wrapped(configuration.positions.size());
  for (std::size_t i = 0; i < wrapped.size(); ++i)
    wrapped[i] = wrap_periodic(configuration.positions[i], L);

  const double reach2 = distance * distance;
  auto try_pair = [&](std::size_t i, std::size_t j) {
    std::array<double, 3> separation{};
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      separation[d] = minimum_image(wrapped[j * D + d] - wrapped[i * D + d], L);
      r2 += separation[d] * separation[d];
    }
    if (r2 < reach2) visit(i, j, separation);
  };

  // With fewer than 3 cells per side the neighbour stencil would visit cells twice, so fall
  // back to all pairs.
  const int side = int(std::floor(L / distance));
  if (side < 3) {
    for (std::size_t i = 0; i < N; ++i)
      for (std::size_t j = i + 1; j < N; ++j) try_pair(i, j);
    return;
  }
  const CellList cells = bin_particles(wrapped, D, L, side);
  const int dz_range = D == 3 ? 1 : 0;
  for (std::size_t i = 0; i < N; ++i)
    for (int dz = -dz_range; dz <= dz_range; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          std::array<int, 3> c = cells.cell_of[i];
          const std::array<int, 3> shift = {dx, dy, dz};
          for (int d = 0; d < D; ++d) c[d] = (c[d] + shift[d] + side) % side;
          for (std::size_t j = cells.head[cells.flat(c)]; j != N; j = cells.next[j])
            if (j > i) try_pair(i, j);
        }
}

ClusterAnalysis find_clusters(const ParticleConfiguration& configuration,
                              double contact_distance) {
  configuration.check();
  const double L = configuration.box_side;
  if (!(contact_distance > 0.0) || !(contact_distance < 0.5 * L))
    throw std::invalid_argument("find_clusters: contact_distance must be in (0, L/2), got " +
                                std::to_string(contact_distance));
  const std::size_t N = configuration.count();
  DisjointSets sets(N);
  for_each_close_pair(configuration, contact_distance,
                      [&](std::size_t i, std::size_t j, const std::array<double, 3>&) {
                        sets.unite(i, j);
                      });

  ClusterAnalysis analysis;
  analysis.label.assign(N, 0);
  std::vector<std::size_t> label_of_root(N, N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t root = sets.find(i);
    if (label_of_root[root] == N) {
      label_of_root[root] = analysis.sizes.size();
      analysis.sizes.push_back(0);
    }
    analysis.label[i] = label_of_root[root];
    ++analysis.sizes[analysis.label[i]];
  }
  return analysis;
}

ClusterSizeDistribution cluster_size_distribution(const std::vector<std::size_t>& sizes) {
  ClusterSizeDistribution distribution;
  if (sizes.empty()) return distribution;
  std::map<std::size_t, std::size_t> histogram;
  for (std::size_t s : sizes) ++histogram[s];
  const double largest = double(histogram.rbegin()->first);
  double running = 0.0;
  for (const auto& [size, count] : histogram) {
    running += double(count);
    distribution.size.push_back(double(size));
    distribution.count.push_back(double(count));
    distribution.cumulative.push_back(running / double(sizes.size()));
    distribution.normalised_size.push_back(double(size) / largest);
  }
  return distribution;
}

}  // namespace freecool::comparisons
