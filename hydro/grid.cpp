// The DMDA of the hydro solver, its owned block and its natural-order gather (see grid.hpp).
#include "hydro/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "core/case.hpp"
#include "hydro/equations.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

Grid::Grid(int dimension, std::array<int, 3> cells, double box_side)
    : dimension_(dimension), dof_(dof_count(dimension)), box_side_(box_side) {
  int ranks = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank_);
  MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
  const DMBoundaryType periodic = DM_BOUNDARY_PERIODIC;
  // Stencil: two cells for the limited reconstruction, box shape for the transverse
  // derivatives of the viscous stress.
  if (dimension_ == 2)
    check(DMDACreate2d(PETSC_COMM_WORLD, periodic, periodic, DMDA_STENCIL_BOX, cells[0],
                       cells[1], PETSC_DECIDE, PETSC_DECIDE, dof_, 2, nullptr, nullptr, &da_),
          "DMDACreate2d");
  else
    check(DMDACreate3d(PETSC_COMM_WORLD, periodic, periodic, periodic, DMDA_STENCIL_BOX,
                       cells[0], cells[1], cells[2], PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE,
                       dof_, 2, nullptr, nullptr, nullptr, &da_),
          "DMDACreate3d");
  check(DMSetFromOptions(da_), "DMSetFromOptions");
  if (DMSetUp(da_) != 0) {
    DMDestroy(&da_);
    throw InputError(fmt::format("hydro grid {} x {} x {} cannot be split over {} MPI ranks "
                                 "(each rank needs at least 2 cells per direction)",
                                 cells[0], cells[1], cells[2], ranks));
  }
  PetscInt M, N, P;
  check(DMDAGetInfo(da_, nullptr, &M, &N, &P, nullptr, nullptr, nullptr, nullptr, nullptr,
                    nullptr, nullptr, nullptr, nullptr),
        "DMDAGetInfo");
  cells_ = {int(M), int(N), dimension_ == 3 ? int(P) : 1};
  for (int a = 0; a < 3; ++a) cell_size_[a] = a < dimension_ ? box_side_ / cells_[a] : 1.0;
  const char* names[] = {"number_density", "momentum_x", "momentum_y", "momentum_z"};
  for (int v = 0; v < dof_; ++v)
    check(DMDASetFieldName(da_, v,
                           v == dof_ - 1   ? "internal_energy"
                           : v == dof_ - 2 ? "energy"
                                           : names[v]),
          "DMDASetFieldName");
  PetscInt xs[3] = {0, 0, 0}, xm[3] = {1, 1, 1}, gs[3] = {0, 0, 0}, gm[3] = {1, 1, 1};
  check(DMDAGetCorners(da_, &xs[0], &xs[1], &xs[2], &xm[0], &xm[1], &xm[2]), "DMDAGetCorners");
  check(DMDAGetGhostCorners(da_, &gs[0], &gs[1], &gs[2], &gm[0], &gm[1], &gm[2]),
        "DMDAGetGhostCorners");
  for (int a = 0; a < 3; ++a) {
    xs_[a] = int(xs[a]);
    xm_[a] = a < dimension_ ? int(xm[a]) : 1;
    gs_[a] = a < dimension_ ? int(gs[a]) : 0;
    gm_[a] = a < dimension_ ? int(gm[a]) : 1;
  }
  check(DMDACreateNaturalVector(da_, &natural_), "DMDACreateNaturalVector");
  check(VecScatterCreateToZero(natural_, &to_root_, &natural_root_), "VecScatterCreateToZero");
}

Grid::~Grid() {
  VecScatterDestroy(&to_root_);
  VecDestroy(&natural_root_);
  VecDestroy(&natural_);
  DMDestroy(&da_);
}

std::vector<double> Grid::gather_natural(Vec U) const {
  check(DMDAGlobalToNaturalBegin(da_, U, INSERT_VALUES, natural_), "DMDAGlobalToNaturalBegin");
  check(DMDAGlobalToNaturalEnd(da_, U, INSERT_VALUES, natural_), "DMDAGlobalToNaturalEnd");
  check(VecScatterBegin(to_root_, natural_, natural_root_, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterBegin");
  check(VecScatterEnd(to_root_, natural_, natural_root_, INSERT_VALUES, SCATTER_FORWARD),
        "VecScatterEnd");
  std::vector<double> values;
  if (rank_ == 0) {
    PetscInt size;
    const PetscScalar* data;
    check(VecGetLocalSize(natural_root_, &size), "VecGetLocalSize");
    check(VecGetArrayRead(natural_root_, &data), "VecGetArrayRead");
    values.assign(data, data + size);
    check(VecRestoreArrayRead(natural_root_, &data), "VecRestoreArrayRead");
  }
  return values;
}

h5::GridBlock Grid::owned_block() const {
  h5::GridBlock block;
  for (int a = 0; a < 3; ++a) {
    block.grid[a] = std::size_t(cells_[a]);
    block.begin[a] = std::size_t(xs_[a]);
    block.size[a] = std::size_t(xm_[a]);
  }
  return block;
}

std::vector<double> Grid::owned_values(Vec U) const {
  const PetscScalar* data;
  check(VecGetArrayRead(U, &data), "VecGetArrayRead");
  std::vector<double> values(data, data + owned_count() * std::size_t(dof_));
  check(VecRestoreArrayRead(U, &data), "VecRestoreArrayRead");
  return values;
}

void Grid::set_owned_values(std::span<const double> values, Vec U) const {
  if (values.size() != owned_count() * std::size_t(dof_))
    throw std::runtime_error("hydro: owned block size mismatch");
  PetscScalar* data;
  check(VecGetArray(U, &data), "VecGetArray");
  std::copy(values.begin(), values.end(), data);
  check(VecRestoreArray(U, &data), "VecRestoreArray");
}

}  // namespace freecool::hydro
