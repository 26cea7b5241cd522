// The grid of the hydro solver: a periodic PETSc DMDA with D + 3 dofs per cell and a box
// stencil of width 2, this rank's owned and ghosted blocks, the cell geometry, this rank's
// block as a block of the natural-order (x fastest) grid of the result files, and the gather
// of a whole state to rank 0 (for a result kept in memory, never for a file).
#pragma once

#include <petscdmda.h>

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/h5.hpp"

namespace freecool::hydro {

class Grid {
 public:
  // `cells` per direction (entries beyond `dimension` are ignored); collective. Throws
  // InputError if the grid cannot be split over the MPI ranks.
  Grid(int dimension, std::array<int, 3> cells, double box_side);
  ~Grid();
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;

  DM dm() const { return da_; }
  int dimension() const { return dimension_; }
  int dof() const { return dof_; }
  int rank() const { return rank_; }  // in PETSC_COMM_WORLD
  const std::array<int, 3>& cells() const { return cells_; }  // nz = 1 in 2D
  const std::array<double, 3>& cell_size() const { return cell_size_; }
  double box_side() const { return box_side_; }
  double cell_volume() const { return cell_size_[0] * cell_size_[1] * cell_size_[2]; }
  double total_cells() const { return double(cells_[0]) * cells_[1] * cells_[2]; }

  // Owned block: cells owned_begin[a] .. owned_begin[a] + owned_size[a] - 1 along a; the
  // ghosted block likewise (width 1 and start 0 along unused directions).
  const int* owned_begin() const { return xs_; }
  const int* owned_size() const { return xm_; }
  std::size_t owned_count() const { return std::size_t(xm_[0]) * xm_[1] * xm_[2]; }
  std::size_t ghosted_count() const { return std::size_t(gm_[0]) * gm_[1] * gm_[2]; }
  // Index of global cell (i, j, k) in a ghosted local array, and in this rank's owned block.
  std::size_t ghost_index(int i, int j, int k) const {
    return std::size_t(((k - gs_[2]) * gm_[1] + (j - gs_[1])) * gm_[0] + (i - gs_[0]));
  }
  std::size_t owned_index(int i, int j, int k) const {
    return std::size_t(((k - xs_[2]) * xm_[1] + (j - xs_[1])) * xm_[0] + (i - xs_[0]));
  }
  // Distance in a ghosted local array between neighbours along each direction.
  std::array<int, 3> ghost_stride() const { return {1, gm_[0], gm_[0] * gm_[1]}; }

  // This rank's owned cells as a block of the natural-order grid (core/h5.hpp), which the
  // ranks' blocks cover together; the owned part of a global Vec lists the block's cells in
  // natural order, dof fastest.
  h5::GridBlock owned_block() const;
  // The owned dofs of U (owned_count() x dof), and U's owned dofs set from such values.
  std::vector<double> owned_values(Vec U) const;
  void set_owned_values(std::span<const double> values, Vec U) const;

  // Collective. The dofs of every cell in natural order on rank 0, empty elsewhere.
  std::vector<double> gather_natural(Vec U) const;

 private:
  int dimension_, dof_;
  int rank_ = 0;
  std::array<int, 3> cells_{1, 1, 1};
  std::array<double, 3> cell_size_{1.0, 1.0, 1.0};
  double box_side_ = 1.0;
  // Owned and ghosted corners of this rank's part of the grid.
  int xs_[3] = {0, 0, 0}, xm_[3] = {1, 1, 1}, gs_[3] = {0, 0, 0}, gm_[3] = {1, 1, 1};
  DM da_ = nullptr;
  Vec natural_ = nullptr, natural_root_ = nullptr;
  VecScatter to_root_ = nullptr;
};

}  // namespace freecool::hydro
