// The cell grid (cell_grid.hpp): the 3^D block around every cell against a brute-force
// enumeration with periodic wrap (indices, image shifts, order), the occupancy bits of blocks
// and slabs against the cell heads, the checker seeing a broken bit, and the Z order being a
// permutation that keeps 2^D blocks together.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "particles/cell_grid.hpp"

namespace freecool::particles {
namespace {

template <int D>
std::array<std::int16_t, D> coordinates(std::int32_t index, int n) {
  std::array<std::int16_t, D> c{};
  for (int d = 0; d < D; ++d) {
    c[d] = std::int16_t(index % n);
    index /= n;
  }
  return c;
}

template <int D>
void check_blocks(int n) {
  const double box = 10.0;
  CellGrid<D> grid;
  grid.resize(box, n);
  ASSERT_EQ(grid.cells(), std::size_t(std::pow(n, D)));
  const double side = box / n;
  for (std::int32_t index = 0; index < std::int32_t(grid.cells()); ++index) {
    const auto cell = coordinates<D>(index, n);
    ASSERT_EQ(grid.index(cell.data()), index);
    int k = 0;
    grid.for_each_neighbour_cell(cell.data(), [&](std::int32_t neighbour, const double* shift) {
      // Brute force: offset a_d - 1 along each axis, in the order of cell_places.
      std::int32_t expected = 0, stride = 1;
      for (int d = 0; d < D; ++d) {
        const int unwrapped = cell[d] + cell_places[k][d] - 1;
        const int wrapped = (unwrapped + n) % n;
        expected += wrapped * stride;
        stride *= n;
        EXPECT_EQ(shift[d], (unwrapped - wrapped) * side) << "cell " << index << " k " << k;
        // A point of the neighbour, shifted, lies next to a point of the cell.
        const double x = (cell[d] + 0.5) * side, y = (wrapped + 0.5) * side;
        EXPECT_NEAR(std::abs(x - y - shift[d]), std::abs(cell_places[k][d] - 1) * side, 1e-12);
      }
      EXPECT_EQ(neighbour, expected) << "cell " << index << " k " << k;
      ++k;
    });
    EXPECT_EQ(k, D == 2 ? 9 : 27);
  }
}

TEST(CellGrid, BlocksMatchBruteForce2D) {
  for (int n : {3, 4, 7}) check_blocks<2>(n);
}
TEST(CellGrid, BlocksMatchBruteForce3D) {
  for (int n : {3, 5}) check_blocks<3>(n);
}

template <int D>
void check_occupancy(int n, std::uint64_t seed) {
  CellGrid<D> grid;
  grid.resize(10.0, n);
  std::mt19937_64 random(seed);
  // Random cells filled and emptied, the heads kept beside the bits as the engine does.
  for (int step = 0; step < 4 * int(grid.cells()); ++step) {
    const auto c = std::int32_t(random() % grid.cells());
    const auto cell = coordinates<D>(c, n);
    const bool fill = random() % 3 != 0;
    grid.head(c) = fill ? 0 : -1;
    grid.set_occupied(cell.data(), fill);
  }
  EXPECT_EQ(grid.inconsistencies(), 0);
  for (std::int32_t index = 0; index < std::int32_t(grid.cells()); ++index) {
    const auto cell = coordinates<D>(index, n);
    std::int32_t coord[D][3];
    double shift[D][3];
    grid.block_of(cell.data(), coord, shift);
    std::uint32_t expected = 0;
    int k = 0;
    grid.for_each_neighbour_cell(cell.data(), [&](std::int32_t neighbour, const double*) {
      if (grid.head(neighbour) >= 0) expected |= 1u << k;
      ++k;
    });
    ASSERT_EQ(grid.occupied_block(cell.data(), coord, true, 0, 0), expected) << "cell " << index;
    for (int axis = 0; axis < D; ++axis)
      for (int side : {-1, 1}) {
        std::uint32_t slab = 0;
        for (int b = 0; b < (D == 2 ? 9 : 27); ++b)
          if (cell_places[b][axis] == 1 + side) slab |= expected & (1u << b);
        ASSERT_EQ(grid.occupied_block(cell.data(), coord, false, axis, side), slab)
            << "cell " << index << " axis " << axis << " side " << side;
      }
  }
  // A head that disagrees with its bit is seen.
  grid.head(0) = grid.head(0) >= 0 ? -1 : 0;
  EXPECT_GT(grid.inconsistencies(), 0);
  grid.clear();
  EXPECT_EQ(grid.inconsistencies(), 0);
}

TEST(CellGrid, OccupancyBitsMatchCellHeads2D) {
  for (int n : {3, 4, 9, 70}) check_occupancy<2>(n, n);
}
TEST(CellGrid, OccupancyBitsMatchCellHeads3D) {
  for (int n : {3, 4, 10}) check_occupancy<3>(n, n);
}

template <int D>
void check_morton(int n) {
  CellGrid<D> grid;
  grid.resize(1.0, n);
  std::vector<std::int32_t> order = grid.morton_order();
  ASSERT_EQ(order.size(), grid.cells());
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::int32_t> all(grid.cells());
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all) << "not a permutation, n = " << n;
  if ((n & (n - 1)) == 0) {
    // A power of two per side: each run of 2^D cells is one 2 x 2 (x 2) block.
    for (std::size_t start = 0; start < order.size(); start += 1u << D)
      for (std::size_t k = start; k < start + (1u << D); ++k) {
        const auto a = coordinates<D>(order[start], n), b = coordinates<D>(order[k], n);
        for (int d = 0; d < D; ++d) EXPECT_EQ(a[d] / 2, b[d] / 2);
      }
  }
}

TEST(CellGrid, MortonOrderIsAPermutation) {
  for (int n : {3, 5, 8, 16}) {
    check_morton<2>(n);
    check_morton<3>(n);
  }
}

TEST(CellGrid, StepCellWrapsPeriodically) {
  for (int n : {3, 5})
    for (int c = 0; c < n; ++c) {
      EXPECT_EQ(step_cell(c, 1, n), (c + 1) % n);
      EXPECT_EQ(step_cell(c, -1, n), (c + n - 1) % n);
    }
}

}  // namespace
}  // namespace freecool::particles
