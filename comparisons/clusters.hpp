// Clusters of a particle configuration by union-find (Tarjan's disjoint sets with path
// halving and union by size). Contact criterion (documented in comparisons/README.md): two
// particles belong to one cluster when their centres are closer than `contact_distance`
// (diameters, minimum image in the periodic box); clusters are the connected components.
// Default 1.1 d: touching pairs of a dense inelastic cluster are within a few per cent of
// contact, while in the gas at nu ~ 0.06 a random pair closer than 1.1 d is rare (Luding &
// Herrmann, Chaos 9, 673 (1999) count clusters the same way). Sizes give the paper's
// cumulative cluster-size distributions (figs. CDFatt and CDFattNorm).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "comparisons/particle_state.hpp"

namespace freecool::comparisons {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t count);
  std::size_t find(std::size_t element);
  void unite(std::size_t a, std::size_t b);
  std::size_t size_of(std::size_t element) { return size_[find(element)]; }

 private:
  std::vector<std::size_t> parent_, size_;
};

// Calls visit(i, j, separation) once for every pair i < j whose centres are closer than
// `distance` (minimum image), with separation = r_j - r_i in the minimum image (D components
// used). A cell list with cells no smaller than `distance`: O(N) at fixed density. Throws
// std::invalid_argument when distance <= 0 or >= L/2.
using PairVisitor =
    std::function<void(std::size_t i, std::size_t j, const std::array<double, 3>& separation)>;
void for_each_close_pair(const ParticleConfiguration& configuration, double distance,
                         const PairVisitor& visit);

struct ClusterAnalysis {
  std::vector<std::size_t> label;  // per particle: 0..clusters-1, ordered by first particle
  std::vector<std::size_t> sizes;  // per cluster: number of particles (indexed by label)
  std::size_t largest() const;
  std::size_t count() const { return sizes.size(); }
};

// Throws std::invalid_argument when contact_distance <= 0 or >= L/2.
ClusterAnalysis find_clusters(const ParticleConfiguration& configuration,
                              double contact_distance = 1.1);

// Cumulative distribution of cluster sizes: for each distinct size n (ascending), the
// fraction of clusters of size <= n ("cluster number" CDF of the paper, fig. CDFatt); the
// normalised version divides n by the largest cluster N_max (fig. CDFattNorm).
struct ClusterSizeDistribution {
  std::vector<double> size;              // distinct sizes n
  std::vector<double> count;             // clusters of exactly that size
  std::vector<double> cumulative;        // P(size <= n)
  std::vector<double> normalised_size;   // n / N_max
};
ClusterSizeDistribution cluster_size_distribution(const std::vector<std::size_t>& sizes);

}  // namespace freecool::comparisons
