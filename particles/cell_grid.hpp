// The engine's cell grid over the periodic box: the head of each cell's particle list, one
// "occupied" bit per cell in rows padded by their periodic neighbours (a search reads three
// cells with one load), the 3^D block of cells around a cell, and the cells in Z (Morton) order.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "particles/huge_pages.hpp"

namespace freecool::particles {

// The 3^D block of cells around a cell in a fixed order: entry k = a0 + 3 a1 + 9 a2 is the
// cell at offset a_d - 1 along axis d (the bit layout of occupied_block, the order of
// for_each_neighbour_cell).
inline constexpr std::array<std::array<std::uint8_t, 3>, 27> cell_places = [] {
  std::array<std::array<std::uint8_t, 3>, 27> places{};
  for (int k = 0; k < 27; ++k)
    places[k] = {std::uint8_t(k % 3), std::uint8_t(k / 3 % 3), std::uint8_t(k / 9)};
  return places;
}();

// The cells of a slab in that layout: those whose a_axis is 1 + side.
template <int D>
constexpr std::uint32_t slab_bits(int axis, int side) {
  std::uint32_t mask = 0;
  for (int k = 0; k < (D == 2 ? 9 : 27); ++k)
    if (cell_places[k][axis] == 1 + side) mask |= 1u << k;
  return mask;
}

// The occupancy bits of the slab entered along `axis` towards `side` (+-1).
template <int D>
inline std::uint32_t slab_mask(int axis, int side) {
  static constexpr auto masks = [] {
    std::array<std::array<std::uint32_t, 2>, D> m{};
    for (int d = 0; d < D; ++d) m[d] = {slab_bits<D>(d, -1), slab_bits<D>(d, 1)};
    return m;
  }();
  return masks[axis][side > 0];
}

// Cell coordinate c + side (side = +-1) on a periodic axis of n cells, by integer masks (the
// direction is unpredictable).
inline int step_cell(int c, int side, int n) {
  c += side;
  c += n & -int(c < 0);
  return c & -int(c != n);
}

// Coordinate x wrapped into [0, L) (x - L floor(x / L), with a result rounded up to L put at
// 0), and in `periods` the number of box sides taken off: x = wrapped + periods L.
inline double wrap_into_box(double x, double box_side, std::int32_t& periods) {
  const double shift = std::floor(x / box_side);
  x -= box_side * shift;
  periods = std::int32_t(shift);
  if (x >= box_side) {
    x = 0.0;
    ++periods;
  }
  return x;
}

template <int D>
class CellGrid {
 public:
  // n^D empty cells of side box_side / n.
  void resize(double box_side, int n);
  int cells_per_side() const { return n_; }
  double cell_side() const { return side_; }
  std::size_t cells() const { return head_.size(); }

  std::int32_t index(const std::int16_t* cell) const {
    std::int32_t index = cell[D - 1];
    for (int d = D - 2; d >= 0; --d) index = index * n_ + cell[d];
    return index;
  }
  // The first particle of cell c (-1: empty); the lists run through the host's records.
  std::int32_t& head(std::int32_t c) { return head_[c]; }
  std::int32_t head(std::int32_t c) const { return head_[c]; }
  void set_occupied(const std::int16_t* cell, bool occupied);
  void clear();  // every cell empty (heads and occupancy bits)
  void size_occupancy();  // occupancy bits for the grid, all clear

  // The three cells along each axis around `cell` (c - 1, c, c + 1, periodically wrapped) and
  // the shift of each (what a position there must lose to come next to `cell`).
  void block_of(const std::int16_t* cell, std::int32_t (&coord)[D][3], double (&shift)[D][3]) const;
  // Calls visit(cell index, periodic shift[D]) for the 3^D cells around `cell` (itself
  // included), in the order of cell_places.
  template <class Visit>
  void for_each_neighbour_cell(const std::int16_t* cell, Visit&& visit) const;
  // The occupied cells of the block of `cell` (coord from block_of), bit k for cell_places[k];
  // all of them (`full`), or only the slab entered along `axis` towards `side`.
  std::uint32_t occupied_block(const std::int16_t* cell, const std::int32_t (&coord)[D][3],
                               bool full, int axis, int side) const;
  // Cache hints for what occupied_block and the walks of the block will read.
  void prefetch_block(const std::int16_t* cell, const std::int32_t (&coord)[D][3]) const;

  // The cell indices in Z (Morton) order: the cells of a neighbourhood lie close together in
  // it in every direction, not only along rows.
  const std::vector<std::int32_t>& morton_order();

  // Occupancy bits (with their periodic mirrors) that disagree with the cell heads.
  std::int64_t inconsistencies() const;
  std::size_t bytes() const {
    return head_.capacity() * sizeof(std::int32_t) + occupied_.capacity() +
           morton_.capacity() * sizeof(std::int32_t);
  }

  // The checkpointed state (Self: the grid, const when saving); the occupancy bits are
  // derived (size_occupancy, then set_occupied for every particle's cell).
  template <class Self, class Io>
  static void fields(Self& g, Io& io) {
    io.value(g.side_);
    io.value(g.n_);
    io.vector(g.head_);
  }
  void after_load(double box_side) {
    box_side_ = box_side;
    size_occupancy();
    move_to_huge_pages(head_);
  }

 private:
  int n_ = 0;
  double side_ = 0.0, box_side_ = 0.0;
  std::vector<std::int32_t> head_;
  // One bit per cell, "holds a particle", in rows along x padded by the periodic neighbour at
  // each end (bit x + 1 is cell x; bit 0 mirrors cell n - 1, bit n + 1 cell 0). Derived.
  std::vector<std::uint8_t> occupied_;
  std::size_t stride_ = 0;  // bytes per row (with room for an 8-byte load)
  std::vector<std::int32_t> morton_;  // derived
};

template <int D>
void CellGrid<D>::resize(double box_side, int n) {
  n_ = n;
  box_side_ = box_side;
  side_ = box_side / n;
  std::size_t cells = 1;
  for (int d = 0; d < D; ++d) cells *= std::size_t(n);
  reserve_on_huge_pages(head_, cells);
  head_.assign(cells, -1);
  size_occupancy();
}

template <int D>
void CellGrid<D>::size_occupancy() {
  stride_ = std::size_t(n_ + 2 + 7) / 8 + 8;
  occupied_.assign(head_.size() / std::size_t(n_) * stride_, 0);
}

template <int D>
void CellGrid<D>::set_occupied(const std::int16_t* cell, bool occupied) {
  std::size_t row = 0;
  for (int d = D - 1; d >= 1; --d) row = row * std::size_t(n_) + std::size_t(cell[d]);
  std::uint8_t* bits = occupied_.data() + row * stride_;
  auto put = [&](int bit) {
    const std::uint8_t mask = std::uint8_t(1u << (bit & 7));
    bits[bit >> 3] = occupied ? std::uint8_t(bits[bit >> 3] | mask) : std::uint8_t(bits[bit >> 3] & ~mask);
  };
  put(cell[0] + 1);
  if (cell[0] == n_ - 1) put(0);
  if (cell[0] == 0) put(n_ + 1);
}

template <int D>
void CellGrid<D>::clear() {
  std::fill(head_.begin(), head_.end(), -1);
  std::fill(occupied_.begin(), occupied_.end(), std::uint8_t(0));
}

template <int D>
void CellGrid<D>::block_of(const std::int16_t* cell, std::int32_t (&coord)[D][3],
                           double (&shift)[D][3]) const {
  // By arithmetic rather than branches: whether a cell is at the box's edge is unpredictable.
  const int n = n_;
  for (int d = 0; d < D; ++d) {
    const std::int32_t c = cell[d];
    const std::int32_t low = -std::int32_t(c == 0), high = -std::int32_t(c == n - 1);  // 0 or -1
    coord[d][0] = c - 1 + (n & low);
    coord[d][1] = c;
    coord[d][2] = (c + 1) & ~high;
    shift[d][0] = double(low) * box_side_;
    shift[d][1] = 0.0;
    shift[d][2] = double(-high) * box_side_;
  }
}

template <int D>
template <class Visit>
void CellGrid<D>::for_each_neighbour_cell(const std::int16_t* cell, Visit&& visit) const {
  const int n = n_;
  std::int32_t coord[D][3];
  double shift[D][3];
  block_of(cell, coord, shift);
  for (int k = 0; k < (D == 2 ? 9 : 27); ++k) {
    const std::uint8_t* a = cell_places[k].data();
    std::int32_t index = coord[D - 1][a[D - 1]];
    for (int d = D - 2; d >= 0; --d) index = index * n + coord[d][a[d]];
    double s[D];
    for (int d = 0; d < D; ++d) s[d] = shift[d][a[d]];
    visit(index, static_cast<const double*>(s));
  }
}

template <int D>
[[gnu::always_inline]] inline std::uint32_t CellGrid<D>::occupied_block(const std::int16_t* cell,
                                                 const std::int32_t (&coord)[D][3], bool full,
                                                 int axis, int side) const {
  // One load of the occupancy bits per row of three cells along x: every row of the 3^D block
  // is read, each into the bits of its cells at the fixed places of cell_places, and a slab
  // keeps its cells by a mask: fixed loops, no per-row bookkeeping.
  std::uint32_t occupied = 0;
  const int x = cell[0];  // bit x + 1 is cell x (padded rows)
  const std::uint8_t* bits = occupied_.data() + (x >> 3);
  const int bit_shift = x & 7;  // so that bits 0, 1, 2 are cells x - 1, x, x + 1
  auto row_bits = [&](std::size_t offset) {
    std::uint64_t word;
    std::memcpy(&word, bits + offset, 8);
    return std::uint32_t(word >> bit_shift) & 7u;
  };
  // A slab across y (z) reads its one row (plane) of rows again in place of the others, whose
  // bits the slab's mask drops: the same line, no further miss in a large system.
  const int slab_row = 1 + side;
  const std::int32_t across_y = -std::int32_t(!full & (axis == 1));  // -1 or 0
  const std::int32_t across_z = -std::int32_t(!full & (axis == 2));
  std::size_t y_offset[3];
  for (int a = 0; a < 3; ++a)
    y_offset[a] = std::size_t(coord[1][a + ((slab_row - a) & across_y)]) * stride_;
  if constexpr (D == 2) {
    for (int a1 = 0; a1 < 3; ++a1) occupied |= row_bits(y_offset[a1]) << (3 * a1);
  } else {
    for (int a2 = 0; a2 < 3; ++a2) {
      const std::size_t z_offset =
          std::size_t(coord[2][a2 + ((slab_row - a2) & across_z)]) * std::size_t(n_) * stride_;
      for (int a1 = 0; a1 < 3; ++a1)
        occupied |= row_bits(z_offset + y_offset[a1]) << (3 * a1 + 9 * a2);
    }
  }
  if (!full) occupied &= slab_mask<D>(axis, side);
  return occupied;
}

template <int D>
[[gnu::always_inline]] inline void CellGrid<D>::prefetch_block(const std::int16_t* cell,
                                 const std::int32_t (&coord)[D][3]) const {
  // The rows of the block: occupancy bits and both ends of the three cell heads.
  const int n = n_;
  const int x = cell[0];
  auto row = [&](std::int32_t r) {
    __builtin_prefetch(occupied_.data() + std::size_t(r) * stride_ + (x >> 3));
    __builtin_prefetch(&head_[std::size_t(r) * n + coord[0][0]]);
    __builtin_prefetch(&head_[std::size_t(r) * n + coord[0][2]]);
  };
  if constexpr (D == 2) {
    for (int a1 = 0; a1 < 3; ++a1) row(coord[1][a1]);
  } else {
    for (int a2 = 0; a2 < 3; ++a2)
      for (int a1 = 0; a1 < 3; ++a1) row(coord[2][a2] * n + coord[1][a1]);
  }
}

template <int D>
const std::vector<std::int32_t>& CellGrid<D>::morton_order() {
  if (morton_.size() == head_.size()) return morton_;
  const std::size_t cells = head_.size();
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    std::uint64_t key = 0, rest = c;
    std::uint64_t coordinate[D];
    for (int d = 0; d < D; ++d) {
      coordinate[d] = rest % std::uint64_t(n_);
      rest /= std::uint64_t(n_);
    }
    for (int bit = 0; bit < 21; ++bit)
      for (int d = 0; d < D; ++d) key |= ((coordinate[d] >> bit) & 1u) << (bit * D + d);
    keyed[c] = {key, std::int32_t(c)};
  }
  std::sort(keyed.begin(), keyed.end());
  morton_.resize(cells);
  for (std::size_t k = 0; k < cells; ++k) morton_[k] = keyed[k].second;
  return morton_;
}

template <int D>
std::int64_t CellGrid<D>::inconsistencies() const {
  std::int64_t wrong = 0;
  const int n = n_;
  for (std::size_t row = 0; row * std::size_t(n) < head_.size(); ++row) {
    const std::uint8_t* bits = occupied_.data() + row * stride_;
    auto bit = [&](int b) { return (bits[b >> 3] >> (b & 7)) & 1; };
    for (int x = 0; x < n; ++x)
      if (bit(x + 1) != int(head_[row * std::size_t(n) + std::size_t(x)] >= 0)) ++wrong;
    if (bit(0) != bit(n) || bit(n + 1) != bit(1)) ++wrong;
  }
  return wrong;
}

}  // namespace freecool::particles
