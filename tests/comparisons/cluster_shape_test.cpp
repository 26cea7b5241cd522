// Cluster density and compactness (comparisons/cluster_shape.hpp) on configurations whose
// answers are closed forms: ball-ball intersections against a quadrature written here; the
// packing fraction inside a hexagonal disk cluster (pi/(2 sqrt 3)) and an fcc ball
// (pi/(3 sqrt 2)); a dilute random gas (nu (N-1)/N); the radius of gyration of a uniform disk
// (R/sqrt 2) and ball (sqrt(3/5) R), of a straight chain ((n^2 - 1)/12 spacings^2, L/sqrt 12
// for long chains), unchanged when the cluster straddles the periodic boundary; a band joined
// to its own image is flagged; the fractal dimension of chains (1) and of compact disks (2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "comparisons/cluster_shape.hpp"
#include "synthetic_configurations.hpp"

namespace fc = freecool::comparisons;

namespace {

constexpr double pi = std::numbers::pi;
const double hexagonal_packing = pi / (2.0 * std::sqrt(3.0));
const double fcc_packing = pi / (3.0 * std::sqrt(2.0));

void add(fc::ParticleConfiguration& configuration, double x, double y, double z = 0.0) {
  configuration.positions.push_back(x);
  configuration.positions.push_back(y);
  if (configuration.dimension == 3) configuration.positions.push_back(z);
}

// Touching disks of a hexagonal lattice whose centres lie within `radius` of (cx, cy).
std::size_t add_hexagonal_disk(fc::ParticleConfiguration& configuration, double cx, double cy,
                               double radius) {
  std::size_t count = 0;
  const int reach = int(radius) + 2;
  for (int j = -2 * reach; j <= 2 * reach; ++j)
    for (int i = -2 * reach; i <= 2 * reach; ++i) {
      const double x = i + 0.5 * j, y = j * std::sqrt(3.0) / 2.0;
      if (x * x + y * y > radius * radius) continue;
      add(configuration, cx + x, cy + y);
      ++count;
    }
  return count;
}

// Touching spheres of an fcc lattice (nearest neighbours 1 d apart) within `radius`.
std::size_t add_fcc_ball(fc::ParticleConfiguration& configuration, double c, double radius) {
  std::size_t count = 0;
  const int reach = int(radius * std::sqrt(2.0)) + 2;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k) {
        if ((i + j + k) % 2 != 0) continue;
        const double x = i / std::sqrt(2.0), y = j / std::sqrt(2.0), z = k / std::sqrt(2.0);
        if (x * x + y * y + z * z > radius * radius) continue;
        add(configuration, c + x, c + y, c + z);
        ++count;
      }
  return count;
}

// Intersection of balls centred at 0 and s on an axis: the cross sections perpendicular to
// it are concentric, so the volume is a 1D integral of the smaller section (midpoint rule).
double intersection_by_quadrature(int dimension, double a, double b, double s) {
  const int steps = 200000;
  const double h = 2.0 * a / steps;
  double total = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double x = -a + (n + 0.5) * h;
    const double ra2 = a * a - x * x, rb2 = b * b - (x - s) * (x - s);
    if (rb2 <= 0.0) continue;
    const double r2 = std::min(ra2, rb2);
    total += (dimension == 2 ? 2.0 * std::sqrt(r2) : pi * r2) * h;
  }
  return total;
}

// Hard disks placed one by one at random positions, each kept only if it overlaps none
// before it (random sequential addition), found through a grid of 1 d cells.
fc::ParticleConfiguration hard_disk_gas(std::size_t count, double box_side, std::uint64_t seed) {
  fc::ParticleConfiguration configuration{2, box_side, {}, {}};
  const int side = int(box_side);
  std::vector<std::vector<std::size_t>> cells(std::size_t(side) * side);
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, box_side);
  while (configuration.count() < count) {
    const double x = uniform(generator), y = uniform(generator);
    const int cx = std::min(side - 1, int(x * side / box_side));
    const int cy = std::min(side - 1, int(y * side / box_side));
    bool free = true;
    for (int dy = -1; dy <= 1 && free; ++dy)
      for (int dx = -1; dx <= 1 && free; ++dx)
        for (std::size_t j :
             cells[std::size_t((cy + dy + side) % side) * side + (cx + dx + side) % side]) {
          const double sx = fc::minimum_image(configuration.positions[2 * j] - x, box_side);
          const double sy = fc::minimum_image(configuration.positions[2 * j + 1] - y, box_side);
          if (sx * sx + sy * sy < 1.0) free = false;
        }
    if (!free) continue;
    cells[std::size_t(cy) * side + cx].push_back(configuration.count());
    add(configuration, x, y);
  }
  return configuration;
}

}  // namespace

TEST(BallIntersection, LensVolumesMatchAQuadrature) {
  for (int dimension : {2, 3})
    for (double b : {0.5, 3.0})
      for (double s : {0.1, 0.4, 0.8, 2.6, 3.1, 3.45}) {
        const double exact = fc::ball_intersection_volume(dimension, 0.5, b, s);
        EXPECT_NEAR(exact, intersection_by_quadrature(dimension, 0.5, b, s), 2e-6)
            << "D = " << dimension << ", b = " << b << ", s = " << s;
      }
  EXPECT_DOUBLE_EQ(fc::ball_intersection_volume(2, 0.5, 3.0, 2.0), pi / 4.0);  // inside
  EXPECT_DOUBLE_EQ(fc::ball_intersection_volume(3, 0.5, 3.0, 2.5), pi / 6.0);  // touching inside
  EXPECT_EQ(fc::ball_intersection_volume(3, 0.5, 3.0, 3.5), 0.0);
  EXPECT_EQ(fc::ball_intersection_volume(2, 0.5, 0.5, 1.0), 0.0);  // hard cores in contact
}

TEST(ClusterShape, HexagonalDiskIsCompactWithTheLatticePackingInside) {
  fc::ParticleConfiguration configuration{2, 100.0, {}, {}};
  const double radius = 20.0;
  const std::size_t n = add_hexagonal_disk(configuration, 50.0, 50.0, radius);
  const auto clusters = fc::find_clusters(configuration, 1.1);
  ASSERT_EQ(clusters.count(), 1u);
  const auto shapes = fc::measure_cluster_shapes(configuration, clusters, 1.1, {});
  // Uniform disk of the cluster's area (sqrt(3)/2 per particle): R_g = R/sqrt(2).
  const double disk_radius = std::sqrt(n * std::sqrt(3.0) / 2.0 / pi);
  EXPECT_NEAR(shapes.radius_of_gyration[0], disk_radius / std::sqrt(2.0), 0.01 * disk_radius);
  EXPECT_FALSE(shapes.percolating[0]);
  // Particles whose shell (out to 3.5 d) lies inside the disk see the lattice's packing.
  const auto local = fc::local_packing_fractions(configuration, 1.5, 3.5);
  int interior = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = configuration.positions[2 * i] - 50.0,
                 y = configuration.positions[2 * i + 1] - 50.0;
    if (std::hypot(x, y) > radius - 4.0) continue;
    EXPECT_NEAR(local[i], hexagonal_packing, 0.002 * hexagonal_packing);
    ++interior;
  }
  EXPECT_GT(interior, 500);
  // The cluster mean includes the rim, where half the ball is empty.
  EXPECT_LT(shapes.local_packing[0], hexagonal_packing);
  EXPECT_GT(shapes.local_packing[0], 0.75 * hexagonal_packing);
  EXPECT_DOUBLE_EQ(shapes.large_clusters_local_packing, shapes.local_packing[0]);
}

// A compact cluster holding 40% of the particles in a gas: the densest 10% of the particles
// are inside it, so the 90th percentile of the local packing is the lattice's.
TEST(ClusterShape, NinetiethPercentileFindsTheClusterInAGas) {
  const double L = 200.0;
  auto configuration = fc::testing::poisson_configuration(2, 2000, L, 5);
  configuration.velocities.clear();
  // Keep the gas outside the disk, so that no gas particle overlaps the cluster.
  fc::ParticleConfiguration combined{2, L, {}, {}};
  for (std::size_t i = 0; i < configuration.count(); ++i) {
    const double x = configuration.positions[2 * i], y = configuration.positions[2 * i + 1];
    if (std::hypot(x - 100.0, y - 100.0) > 22.0) add(combined, x, y);
  }
  const std::size_t gas = combined.count();
  const std::size_t n = add_hexagonal_disk(combined, 100.0, 100.0, 20.0);
  ASSERT_GT(double(n), 0.4 * double(gas));
  const auto clusters = fc::find_clusters(combined, 1.1);
  const auto shapes = fc::measure_cluster_shapes(combined, clusters, 1.1, {});
  EXPECT_NEAR(shapes.local_packing_p90, hexagonal_packing, 0.002 * hexagonal_packing);
  EXPECT_EQ(clusters.sizes[shapes.by_size.front()], n);
  EXPECT_DOUBLE_EQ(shapes.large_clusters_local_packing,
                   shapes.local_packing[shapes.by_size.front()]);
}

TEST(ClusterShape, ClusterAcrossTheBoundaryHasTheSameShape) {
  fc::ParticleConfiguration inside{2, 60.0, {}, {}}, across{2, 60.0, {}, {}};
  add_hexagonal_disk(inside, 30.0, 30.0, 8.0);
  add_hexagonal_disk(across, 0.3, 59.9, 8.0);  // straddles a corner: four pieces when wrapped
  const auto inside_clusters = fc::find_clusters(inside, 1.1);
  const auto across_clusters = fc::find_clusters(across, 1.1);
  ASSERT_EQ(across_clusters.count(), 1u);
  const auto a = fc::measure_cluster_shapes(inside, inside_clusters, 1.1, {});
  const auto b = fc::measure_cluster_shapes(across, across_clusters, 1.1, {});
  EXPECT_NEAR(b.radius_of_gyration[0], a.radius_of_gyration[0], 1e-9);
  // Lattice distances of exactly 1 and 3 d put neighbours where a lens meets the shell's inner
  // and outer circles, at which the lens grows as the square root of the distance: rounding
  // of the shifted positions (1e-15) shows as 1e-8.
  EXPECT_NEAR(b.local_packing[0], a.local_packing[0], 1e-7);
  EXPECT_FALSE(b.percolating[0]);
}

TEST(ClusterShape, StraightChainHasTheRodsRadiusOfGyration) {
  for (double start : {10.0, 85.0}) {  // the second chain crosses x = L
    fc::ParticleConfiguration configuration{2, 100.0, {}, {}};
    const int n = 40;
    for (int i = 0; i < n; ++i) add(configuration, start + 1.0 * i, 50.0);
    const auto clusters = fc::find_clusters(configuration, 1.1);
    ASSERT_EQ(clusters.count(), 1u);
    const auto shapes = fc::measure_cluster_shapes(configuration, clusters, 1.1, {});
    // n points 1 d apart: R_g^2 = (n^2 - 1)/12, -> L/sqrt(12) with L = n d.
    EXPECT_NEAR(shapes.radius_of_gyration[0], std::sqrt((n * n - 1.0) / 12.0), 1e-9);
    EXPECT_NEAR(shapes.radius_of_gyration[0], n / std::sqrt(12.0), 0.001 * n);
  }
}

TEST(ClusterShape, BandJoinedToItsOwnImageIsFlaggedAndLeftOutOfTheFit) {
  fc::ParticleConfiguration configuration{2, 40.0, {}, {}};
  for (int i = 0; i < 40; ++i) add(configuration, 20.0, 1.0 * i);  // a column around the box
  for (int i = 0; i < 12; ++i) add(configuration, 5.0 + i, 5.0);   // and an ordinary chain
  const auto clusters = fc::find_clusters(configuration, 1.1);
  ASSERT_EQ(clusters.count(), 2u);
  const auto shapes = fc::measure_cluster_shapes(configuration, clusters, 1.1, {});
  EXPECT_TRUE(shapes.percolating[clusters.label[0]]);
  EXPECT_FALSE(shapes.percolating[clusters.label[40]]);
  EXPECT_EQ(shapes.by_size.front(), clusters.label[0]);
  EXPECT_EQ(shapes.fractal.clusters, 1u);  // only the chain
  EXPECT_EQ(shapes.fractal.dimension, -1.0);
}

TEST(ClusterShape, ChainsHaveFractalDimensionOneAndDisksTwo) {
  fc::ParticleConfiguration chains{2, 600.0, {}, {}};
  int row = 0;
  for (int n : {10, 14, 20, 30, 45, 70, 100, 150, 220, 330})
    for (int copy = 0; copy < 2; ++copy, ++row)
      for (int i = 0; i < n; ++i) add(chains, 5.0 + i, 5.0 + 3.0 * row);
  const auto chain_clusters = fc::find_clusters(chains, 1.1);
  const auto chain_shapes = fc::measure_cluster_shapes(chains, chain_clusters, 1.1, {});
  EXPECT_EQ(chain_shapes.fractal.clusters, 20u);
  EXPECT_EQ(chain_shapes.fractal.minimum_size, 10.0);
  EXPECT_EQ(chain_shapes.fractal.maximum_size, 330.0);
  EXPECT_NEAR(chain_shapes.fractal.dimension, 1.0, 0.02);

  fc::ParticleConfiguration disks{2, 400.0, {}, {}};
  double x = 5.0;
  for (double radius : {2.5, 3.5, 5.0, 7.0, 10.0, 14.0, 20.0, 28.0}) {
    x += radius;
    add_hexagonal_disk(disks, x, 200.0, radius);
    x += radius + 5.0;
  }
  const auto disk_clusters = fc::find_clusters(disks, 1.1);
  ASSERT_EQ(disk_clusters.count(), 8u);
  const auto disk_shapes = fc::measure_cluster_shapes(disks, disk_clusters, 1.1, {});
  EXPECT_GE(disk_shapes.fractal.bins, 5u);
  EXPECT_NEAR(disk_shapes.fractal.dimension, 2.0, 0.1);
}

TEST(ClusterShape, DiluteRandomGasHasItsPackingFractionLocally) {
  for (int dimension : {2, 3}) {
    const std::size_t N = 20000;
    const double nu = 0.05;
    const double volume = N * (dimension == 2 ? pi / 4.0 : pi / 6.0) / nu;
    const double L = dimension == 2 ? std::sqrt(volume) : std::cbrt(volume);
    const auto gas = fc::testing::poisson_configuration(dimension, N, L, 7);
    const auto clusters = fc::find_clusters(gas, 1.1);
    const auto shapes = fc::measure_cluster_shapes(gas, clusters, 1.1, {});
    // Independent positions: E[covered fraction of any region] = (N-1) V_p / L^D exactly;
    // the sampling error of the mean here is ~1e-3.
    EXPECT_NEAR(shapes.mean_local_packing, nu * (N - 1.0) / N, 0.004) << "D = " << dimension;
  }
}

// Hard disks: no other centre within 1 d, so the first half diameter around a particle is
// depleted; the shell from 1.5 d sees the gas (this one: +0.6%; from 0.5 d it reads -5%).
TEST(ClusterShape, DiluteHardDiskGasHasItsPackingFractionLocally) {
  const std::size_t N = 20000;
  const double nu = 0.03;
  const double L = std::sqrt(N * pi / 4.0 / nu);
  const auto gas = hard_disk_gas(N, L, 11);
  const auto local = fc::local_packing_fractions(gas, 1.5, 3.5);
  double mean = 0.0;
  for (double value : local) mean += value / double(N);
  EXPECT_NEAR(mean, nu, 0.03 * nu);
}

TEST(ClusterShape, FccBallIsCompactWithTheLatticePackingInside) {
  fc::ParticleConfiguration configuration{3, 40.0, {}, {}};
  const double radius = 8.0;
  const std::size_t n = add_fcc_ball(configuration, 20.0, radius);
  const auto clusters = fc::find_clusters(configuration, 1.1);
  ASSERT_EQ(clusters.count(), 1u);
  const auto shapes = fc::measure_cluster_shapes(configuration, clusters, 1.1, {});
  // Uniform ball of the cluster's volume (1/sqrt(2) per particle): R_g = sqrt(3/5) R.
  const double ball_radius = std::cbrt(3.0 * n / (4.0 * pi * std::sqrt(2.0)));
  EXPECT_NEAR(shapes.radius_of_gyration[0], std::sqrt(0.6) * ball_radius, 0.01 * ball_radius);
  const auto local = fc::local_packing_fractions(configuration, 1.5, 3.5);
  int interior = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) r2 += std::pow(configuration.positions[3 * i + d] - 20.0, 2);
    if (std::sqrt(r2) > radius - 4.0) continue;
    EXPECT_NEAR(local[i], fcc_packing, 0.005 * fcc_packing);
    ++interior;
  }
  EXPECT_GT(interior, 100);
}

TEST(ClusterShape, RejectsAShellInsideAParticleOrOfNoWidth) {
  fc::ParticleConfiguration configuration{2, 10.0, {1.0, 1.0}, {}};
  EXPECT_THROW(fc::local_packing_fractions(configuration, 0.4, 3.5), std::invalid_argument);
  EXPECT_THROW(fc::local_packing_fractions(configuration, 1.5, 1.5), std::invalid_argument);
}
