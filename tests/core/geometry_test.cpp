// The preparation lattice and the geometry check (core/geometry.hpp) against closed forms:
// the square lattice of N = k^2 sites has spacing L / sqrt(N), FCC with N = 4 k^3 sites has
// nearest neighbours at L / (k sqrt 2); one particle more needs the next k. The densest
// packings are pi/4 (square) and pi / (3 sqrt 2) (FCC).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "core/kinetic.hpp"

namespace freecool {
namespace {

constexpr double side = 37.5;

TEST(PreparationLattice, SquareLatticeSpacingAtExactAndNonExactN) {
  for (std::int64_t k : {1, 2, 7, 40, 1000}) {
    const auto exact = preparation_lattice(2, k * k, side);
    EXPECT_EQ(exact.cells_per_side, k);
    EXPECT_EQ(exact.sites(), k * k);
    EXPECT_NEAR(exact.nearest_distance, side / std::sqrt(double(k * k)), 1e-12 * side);
    const auto more = preparation_lattice(2, k * k + 1, side);
    EXPECT_EQ(more.cells_per_side, k + 1);
    EXPECT_NEAR(more.nearest_distance, side / double(k + 1), 1e-12 * side);
  }
  // Below a full lattice: N = k^2 - 1 still needs k per side (k > 1).
  EXPECT_EQ(preparation_lattice(2, 48, side).cells_per_side, 7);
}

TEST(PreparationLattice, FccNearestNeighboursAtExactAndNonExactN) {
  for (std::int64_t k : {1, 2, 5, 20, 100}) {
    const std::int64_t n = 4 * k * k * k;
    const auto exact = preparation_lattice(3, n, side);
    EXPECT_EQ(exact.cells_per_side, k);
    EXPECT_EQ(exact.sites(), n);
    EXPECT_NEAR(exact.nearest_distance, side / (std::cbrt(double(n) / 4.0) * std::sqrt(2.0)),
                1e-12 * side);
    const auto more = preparation_lattice(3, n + 1, side);
    EXPECT_EQ(more.cells_per_side, k + 1);
    EXPECT_NEAR(more.nearest_distance, side / (double(k + 1) * std::sqrt(2.0)), 1e-12 * side);
  }
  EXPECT_EQ(preparation_lattice(3, 499, side).cells_per_side, 5);
}

TEST(PreparationLattice, PackingLimitIsTheDensestPackingOnAFullLattice) {
  EXPECT_NEAR(lattice_packing_limit(2, 400), std::numbers::pi / 4.0, 1e-14);
  EXPECT_NEAR(lattice_packing_limit(3, 500), std::numbers::pi / (3.0 * std::sqrt(2.0)), 1e-14);
  // One particle over a full lattice: k + 1 per side, N v / (k + 1)^2.
  EXPECT_NEAR(lattice_packing_limit(2, 401), 401.0 * std::numbers::pi / 4.0 / 441.0, 1e-14);
}

Case case_with(int dimension, std::int64_t particles, double packing_fraction, double width) {
  Case c;
  c.system.dimension = dimension;
  c.system.particles = particles;
  c.system.packing_fraction = packing_fraction;
  c.potential.width = width;
  return c;
}

TEST(GeometryCheck, LatticeFitsJustBelowTheLimitAndNotAbove) {
  for (const auto& [dimension, particles] : {std::pair{2, std::int64_t{400}}, {2, 401}, {3, 500},
                                              {3, 501}}) {
    const double limit = lattice_packing_limit(dimension, particles);
    EXPECT_EQ(geometry_problem(case_with(dimension, particles, limit * (1 - 1e-9), 1.5)), "");
    const auto problem = geometry_problem(case_with(dimension, particles, limit * (1 + 1e-9), 1.5));
    EXPECT_NE(problem.find("system.packing_fraction"), std::string::npos) << problem;
    EXPECT_NE(problem.find("lattice"), std::string::npos) << problem;
    const double box = kinetic::box_side(dimension, double(particles), limit * (1 + 1e-9));
    EXPECT_THROW(require_lattice_fits(preparation_lattice(dimension, particles, box), particles,
                                      limit * (1 + 1e-9)),
                 InputError);
  }
}

TEST(GeometryCheck, BoxMustExceedTwiceTheStepRadius) {
  // 2D, N = 4: L = sqrt(4 pi / 4 / nu) = sqrt(pi / nu); L = 3 at nu = pi / 9.
  const double nu = std::numbers::pi / 9.0;
  EXPECT_EQ(geometry_problem(case_with(2, 4, nu, 1.49)), "");
  const auto problem = geometry_problem(case_with(2, 4, nu, 1.51));
  EXPECT_NE(problem.find("twice the step radius"), std::string::npos) << problem;
}

}  // namespace
}  // namespace freecool
