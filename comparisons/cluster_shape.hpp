// Density and compactness of the clusters of a particle configuration (clusters.hpp), the
// observables behind the paper's three-potentials figure (fig:3clusters: attractive clusters
// denser than hard-core ones, repulsive ones more dilute):
//  - local packing fraction of a particle: the fraction of the shell 1.5 d <= |x - r_i| <= R
//    around its centre covered by the other particles (exact ball-ball intersection
//    volumes). The shell leaves out the particle and its depletion layer (no other centre
//    within 1 d, so the space within 1.5 d is less covered than the gas around), so that a
//    dilute gas reads nu (independent positions: exactly nu (N-1)/N on average; hard cores:
//    nu up to their pair correlations) and a particle inside a hexagonal (fcc) packing reads
//    its packing fraction 0.9069 (0.7405) to 0.06% (0.3%) at R = 3.5 d;
//  - radius of gyration of each cluster from its centres, unwrapped through its contact graph
//    (clusters cross the periodic boundary); a cluster joined to its own periodic image
//    (a band, a percolating network) has no unwrapping and is flagged;
//  - the fractal dimension d_f of R_g ~ n^(1/d_f) over clusters of n >= a minimum size.
// Definitions and choices: comparisons/README.md "Cluster density and compactness".
#pragma once

#include <cstddef>
#include <vector>

#include "comparisons/clusters.hpp"
#include "comparisons/particle_state.hpp"

namespace freecool::comparisons {

struct ClusterShapeOptions {
  double packing_inner_radius = 1.5;  // the shell of the local packing fraction, diameters
  double packing_radius = 3.5;        // its outer radius R
  std::size_t minimum_size = 10;      // smallest cluster in the fit and the "large" clusters
  std::size_t largest_count = 5;      // how many of the largest clusters are averaged
  int fit_bins_per_decade = 5;        // logarithmic size bins of the fractal fit
};

// Volume (2D: area) of the intersection of two balls of radii a and b whose centres are
// `separation` apart (lens formulas; the smaller ball when one lies inside the other).
double ball_intersection_volume(int dimension, double radius_a, double radius_b, double separation);

// Local packing fraction of every particle (definition above) in the shell between the two
// radii; throws std::invalid_argument unless 0.5 <= inner_radius < outer_radius.
std::vector<double> local_packing_fractions(const ParticleConfiguration& configuration,
                                            double inner_radius, double outer_radius);

// Positions (N x D) made continuous within each cluster: a breadth-first walk of the contact
// graph from each cluster's first particle adds the minimum-image separation of every contact
// it crosses. `percolating[label]` when a contact closes a loop around the periodic box.
struct UnwrappedClusters {
  std::vector<double> positions;
  std::vector<char> percolating;  // per cluster label: 1 when joined to its own image
};
UnwrappedClusters unwrap_clusters(const ParticleConfiguration& configuration,
                                  const ClusterAnalysis& clusters, double contact_distance);

// R_g^2 = (1/n) sum |r_i - r_cm|^2 over each cluster's unwrapped centres, per label.
std::vector<double> radii_of_gyration(const UnwrappedClusters& unwrapped,
                                      const ClusterAnalysis& clusters, int dimension);

// Least-squares fit of log R_g = c + log(n) / d_f over the clusters of n >= minimum_size
// (percolating ones and R_g = 0 left out), each logarithmic size bin one point (its mean
// log n and mean log R_g), so that the many small clusters do not outweigh the few large.
// dimension = -1 when fewer than 3 bins are filled or the slope is not positive.
struct FractalFit {
  double dimension = -1.0;
  double minimum_size = 0.0, maximum_size = 0.0;  // sizes of the clusters fitted
  std::size_t clusters = 0, bins = 0;
};
FractalFit fit_fractal_dimension(const std::vector<std::size_t>& sizes,
                                 const std::vector<double>& radii,
                                 const std::vector<char>& percolating, std::size_t minimum_size,
                                 int bins_per_decade);

struct ClusterShapes {
  std::vector<double> radius_of_gyration;  // per cluster label
  std::vector<double> local_packing;       // per cluster label: mean over its particles
  std::vector<char> percolating;           // per cluster label
  std::vector<std::size_t> by_size;        // labels, largest first (ties: lower label)
  double mean_local_packing = 0.0;         // over all particles
  // Exceeded by 10% of the particles: the packing inside the densest regions, whether or
  // not their particles touch (dilute inelastic clusters form few contact clusters).
  double local_packing_p90 = 0.0;
  // Over the particles of the `largest_count` largest clusters of >= minimum_size particles;
  // -1 when there is none.
  double large_clusters_local_packing = -1.0;
  FractalFit fractal;
};
ClusterShapes measure_cluster_shapes(const ParticleConfiguration& configuration,
                                     const ClusterAnalysis& clusters, double contact_distance,
                                     const ClusterShapeOptions& options);

}  // namespace freecool::comparisons
