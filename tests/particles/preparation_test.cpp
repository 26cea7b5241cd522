// The preparation's lattice start (particles/preparation.hpp): N positions on the lattice of
// core/geometry.hpp, square cell centres where the square lattice fits, and beyond it (nu = 0.8)
// positions no closer than one diameter, measured over all pairs with the minimum image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "core/kinetic.hpp"
#include "particles/preparation.hpp"

namespace freecool::particles {
namespace {

TEST(LatticePositions, SquareLatticeWhereItFitsIsTheCellCentres) {
  const double box = kinetic::box_side(2, 400.0, 0.5);
  const auto positions = lattice_positions(2, 400, box);
  ASSERT_EQ(positions.size(), 800u);
  for (int k = 0; k < 400; ++k) {
    EXPECT_DOUBLE_EQ(positions[2 * k], (k % 20 + 0.5) * box / 20.0) << k;
    EXPECT_DOUBLE_EQ(positions[2 * k + 1], (k / 20 + 0.5) * box / 20.0) << k;
  }
}

TEST(LatticePositions, DenseDisksStartOnTheTriangularLatticeApartByItsDistance) {
  for (std::int64_t n : {6400, 6000}) {  // a full lattice (6450 sites) and vacancies spread
    const double box = kinetic::box_side(2, double(n), 0.8);
    const Lattice lattice = preparation_lattice(2, n, box);
    ASSERT_EQ(lattice.kind, LatticeKind::triangular);
    const auto p = lattice_positions(2, n, box);
    ASSERT_EQ(std::int64_t(p.size()), 2 * n);
    double closest = box;
    for (std::int64_t i = 0; i < n; ++i)
      for (std::int64_t j = 0; j < i; ++j) {
        const double dx = std::remainder(p[2 * i] - p[2 * j], box);
        const double dy = std::remainder(p[2 * i + 1] - p[2 * j + 1], box);
        closest = std::min(closest, std::hypot(dx, dy));
      }
    EXPECT_GT(closest, 1.0) << n;
    EXPECT_NEAR(closest, lattice.nearest_distance, 1e-12 * box) << n;
  }
}

}  // namespace
}  // namespace freecool::particles
