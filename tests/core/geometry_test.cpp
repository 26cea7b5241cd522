// The preparation lattices and the geometry check (core/geometry.hpp) against closed forms and
// brute force: the square lattice of N = k^2 sites has spacing L / sqrt(N), FCC with N = 4 k^3
// sites has nearest neighbours at L / (k sqrt 2); one particle more needs the next k. The
// densest packings are pi/4 (square), pi / (2 sqrt 3) (triangular) and pi / (3 sqrt 2) (FCC).
// The triangular lattice's nearest distance is checked against its own sites (all pairs,
// minimum image) and its column and row counts against an exhaustive search.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "core/kinetic.hpp"

namespace freecool {
namespace {

constexpr double side = 37.5;

// The shortest distance between two sites or a site and its own image, by brute force.
double nearest_by_pairs(const std::vector<double>& sites, double box) {
  double nearest = box;  // a site's own image along an axis
  const std::size_t n = sites.size() / 2;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double dx = sites[2 * i] - sites[2 * j], dy = sites[2 * i + 1] - sites[2 * j + 1];
      dx -= box * std::round(dx / box);
      dy -= box * std::round(dy / box);
      nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy));
    }
  return nearest;
}

// A triangular lattice of nx x ny sites, not searched.
Lattice triangular(std::int64_t columns, std::int64_t rows, double box) {
  Lattice lattice;
  lattice.kind = LatticeKind::triangular;
  lattice.columns = columns;
  lattice.rows = rows;
  lattice.box_side = box;
  return lattice;
}

TEST(PreparationLattice, SquareLatticeSpacingAtExactAndNonExactN) {
  for (std::int64_t k : {1, 2, 7, 40, 1000}) {
    const auto exact = square_or_fcc_lattice(2, k * k, side);
    EXPECT_EQ(exact.kind, LatticeKind::square);
    EXPECT_EQ(exact.columns, k);
    EXPECT_EQ(exact.rows, k);
    EXPECT_EQ(exact.sites(), k * k);
    EXPECT_NEAR(exact.nearest_distance, side / std::sqrt(double(k * k)), 1e-12 * side);
    const auto more = square_or_fcc_lattice(2, k * k + 1, side);
    EXPECT_EQ(more.columns, k + 1);
    EXPECT_NEAR(more.nearest_distance, side / double(k + 1), 1e-12 * side);
  }
  // Below a full lattice: N = k^2 - 1 still needs k per side (k > 1).
  EXPECT_EQ(square_or_fcc_lattice(2, 48, side).columns, 7);
}

TEST(PreparationLattice, FccNearestNeighboursAtExactAndNonExactN) {
  for (std::int64_t k : {1, 2, 5, 20, 100}) {
    const std::int64_t n = 4 * k * k * k;
    const auto exact = preparation_lattice(3, n, side);
    EXPECT_EQ(exact.kind, LatticeKind::fcc);
    EXPECT_EQ(exact.columns, k);
    EXPECT_EQ(exact.sites(), n);
    EXPECT_NEAR(exact.nearest_distance, side / (std::cbrt(double(n) / 4.0) * std::sqrt(2.0)),
                1e-12 * side);
    const auto more = preparation_lattice(3, n + 1, side);
    EXPECT_EQ(more.columns, k + 1);
    EXPECT_NEAR(more.nearest_distance, side / (double(k + 1) * std::sqrt(2.0)), 1e-12 * side);
  }
  EXPECT_EQ(preparation_lattice(3, 499, side).columns, 5);
}

TEST(PreparationLattice, PackingLimitIsTheDensestPackingOnAFullLattice) {
  EXPECT_NEAR(lattice_packing_limit(square_or_fcc_lattice(2, 400, side), 400),
              std::numbers::pi / 4.0, 1e-14);
  EXPECT_NEAR(preparation_packing_limit(3, 500), std::numbers::pi / (3.0 * std::sqrt(2.0)),
              1e-14);
  // One particle over a full lattice: k + 1 per side, N v / (k + 1)^2.
  EXPECT_NEAR(lattice_packing_limit(square_or_fcc_lattice(2, 401, side), 401),
              401.0 * std::numbers::pi / 4.0 / 441.0, 1e-14);
  // In 2D the triangular lattice raises the limit above pi / 4, below pi / (2 sqrt 3).
  for (std::int64_t n : {400, 401, 6400}) {
    EXPECT_GT(preparation_packing_limit(2, n), std::numbers::pi / 4.0) << n;
    EXPECT_LT(preparation_packing_limit(2, n), std::numbers::pi / (2.0 * std::sqrt(3.0))) << n;
  }
}

TEST(PreparationLattice, TriangularLatticeOnlyAboveTheSquareLimit) {
  for (std::int64_t n : {12, 400, 401, 6400}) {
    const double square_limit = lattice_packing_limit(square_or_fcc_lattice(2, n, 1.0), n);
    for (double nu : {0.1, square_limit * (1 - 1e-9)})
      EXPECT_EQ(preparation_lattice(2, n, kinetic::box_side(2, double(n), nu)).kind,
                LatticeKind::square) << n << " " << nu;
    const double above = square_limit * (1 + 1e-9);
    const auto lattice = preparation_lattice(2, n, kinetic::box_side(2, double(n), above));
    EXPECT_EQ(lattice.kind, LatticeKind::triangular) << n;
    EXPECT_GT(lattice.nearest_distance, 1.0) << n;
  }
}

TEST(PreparationLattice, TriangularNearestDistanceIsThatOfItsSites) {
  for (std::int64_t n : {2, 7, 48, 401, 6400}) {
    const double box = kinetic::box_side(2, double(n), 0.8);
    const auto lattice = triangular_lattice(n, box);
    EXPECT_GE(lattice.sites(), n);
    EXPECT_EQ(lattice.rows % 2, 0);
    const auto sites = lattice_sites(lattice);
    ASSERT_EQ(std::int64_t(sites.size()), 2 * lattice.sites());
    for (double x : sites) {
      EXPECT_GE(x, 0.0);
      EXPECT_LT(x, box);
    }
    EXPECT_NEAR(nearest_by_pairs(sites, box), lattice.nearest_distance, 1e-12 * box) << n;
  }
  // The paper's size at nu = 0.8 (beyond the square lattice) starts on it.
  const double box = kinetic::box_side(2, 6400.0, 0.8);
  EXPECT_LT(square_or_fcc_lattice(2, 6400, box).nearest_distance, 1.0);
  const auto lattice = preparation_lattice(2, 6400, box);
  EXPECT_EQ(lattice.kind, LatticeKind::triangular);
  EXPECT_GT(nearest_by_pairs(lattice_sites(lattice), box), 1.0);
}

TEST(PreparationLattice, TriangularSearchFindsTheWidestColumnsAndRows) {
  // Every nx with the fewest even rows that hold N (more rows only bring rows closer),
  // measured on the sites themselves.
  for (std::int64_t n = 1; n <= 40; ++n) {
    double widest = 0.0;
    for (std::int64_t nx = 1; nx <= n; ++nx) {
      const std::int64_t ny = 2 * ((n + 2 * nx - 1) / (2 * nx));
      widest = std::max(widest, nearest_by_pairs(lattice_sites(triangular(nx, ny, side)), side));
    }
    EXPECT_NEAR(triangular_lattice(n, side).nearest_distance, widest, 1e-12 * side) << n;
  }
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
  for (const auto& [dimension, particles] : {std::pair{2, std::int64_t{400}}, {2, 401},
                                              {2, 6400}, {3, 500}, {3, 501}}) {
    const double limit = preparation_packing_limit(dimension, particles);
    EXPECT_EQ(geometry_problem(case_with(dimension, particles, limit * (1 - 1e-9), 1.5)), "");
    const auto problem = geometry_problem(case_with(dimension, particles, limit * (1 + 1e-9), 1.5));
    EXPECT_NE(problem.find("system.packing_fraction"), std::string::npos) << problem;
    EXPECT_NE(problem.find(dimension == 2 ? "triangular lattice" : "FCC lattice"),
              std::string::npos) << problem;
    const double box = kinetic::box_side(dimension, double(particles), limit * (1 + 1e-9));
    EXPECT_THROW(require_lattice_fits(preparation_lattice(dimension, particles, box), particles,
                                      limit * (1 + 1e-9)),
                 InputError);
  }
}

TEST(GeometryCheck, TooDenseNamesTheTriangularLatticeAndItsLimit) {
  const auto problem = geometry_problem(case_with(2, 6400, 0.9, 1.5));
  const auto lattice = preparation_lattice(2, 6400, kinetic::box_side(2, 6400.0, 0.9));
  ASSERT_EQ(lattice.kind, LatticeKind::triangular);
  for (const std::string& part :
       {std::string("system.packing_fraction' = 0.9"),
        fmt::format("triangular lattice of {} x {} sites", lattice.columns, lattice.rows),
        fmt::format("distance {:.4g}", lattice.nearest_distance),
        fmt::format("packing_fraction < {:.6g}", preparation_packing_limit(2, 6400))})
    EXPECT_NE(problem.find(part), std::string::npos) << part << " in: " << problem;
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
