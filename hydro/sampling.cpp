// Sampling of a hydro state (see sampling.hpp); the names of the time series are those of
// hydro.h5 /timeseries (interface.md).
#include "hydro/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

Fields fields_from_natural(const Grid& grid, const GranularGas& gas,
                           const std::vector<double>& natural) {
  const int dimension = grid.dimension(), dof = grid.dof();
  Fields f;
  f.cells = grid.cells();
  f.dimension = dimension;
  const std::size_t count = natural.size() / dof;
  f.packing_fraction.resize(count);
  f.velocity.resize(count * dimension);
  f.granular_temperature.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    CellState cell;
    gas.primitive(&natural[c * dof], cell);
    f.packing_fraction[c] = cell.n * gas.particle_volume();
    for (int a = 0; a < dimension; ++a) f.velocity[c * dimension + a] = cell.u[a];
    f.granular_temperature[c] = cell.T;
  }
  return f;
}

namespace {

// Global sums over the cells of one state: n, n u (3), E, n T, n|u|^2/2, nu, u_y cos(k_min x),
// u_y sin, nu cos, nu sin (13 slots), the extrema of nu and T, and sum (nu - mean nu)^2.
struct StateSums {
  double total[13];
  double min_nu, min_T, max_nu;
  double nu_square_deviation;
};

StateSums sum_over_cells(const Grid& grid, const GranularGas& gas, Vec U) {
  const int dimension = grid.dimension(), dof = grid.dof();
  const int* xs = grid.owned_begin();
  const int* xm = grid.owned_size();
  const PetscScalar* u;
  check(VecGetArrayRead(U, &u), "VecGetArrayRead");
  const std::size_t count = grid.owned_count();
  const double V = gas.particle_volume();
  const double k_min = 2.0 * std::numbers::pi / grid.box_side();
  double local[13] = {};
  double local_min[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double local_max = 0.0;
  std::size_t c = 0;
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j)
      for (int i = xs[0]; i < xs[0] + xm[0]; ++i, ++c) {
        CellState cell;
        gas.primitive(&u[c * dof], cell);
        const double nu = cell.n * V;
        const double x = (i + 0.5) * grid.cell_size()[0];
        const double cs = std::cos(k_min * x), sn = std::sin(k_min * x);
        local[0] += cell.n;
        double u2 = 0.0;
        for (int a = 0; a < dimension; ++a) {
          local[1 + a] += u[c * dof + 1 + a];
          u2 += cell.u[a] * cell.u[a];
        }
        local[4] += u[c * dof + gas.energy_index()];
        local[5] += cell.n * cell.T;
        local[6] += 0.5 * cell.n * u2;
        local[7] += nu;
        local[8] += cell.u[1] * cs;
        local[9] += cell.u[1] * sn;
        local[10] += nu * cs;
        local[11] += nu * sn;
        local_min[0] = std::min(local_min[0], nu);
        local_min[1] = std::min(local_min[1], cell.T);
        local_max = std::max(local_max, nu);
      }
  StateSums sums;
  MPI_Allreduce(local, sums.total, 13, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  double global_min[2];
  MPI_Allreduce(local_min, global_min, 2, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
  MPI_Allreduce(&local_max, &sums.max_nu, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  sums.min_nu = global_min[0];
  sums.min_T = global_min[1];
  const double mean_nu = sums.total[7] / grid.total_cells();
  // Second pass for the variance (no cancellation at small amplitude).
  double local_variance = 0.0;
  for (std::size_t q = 0; q < count; ++q) {
    const double d = u[q * dof] * V - mean_nu;
    local_variance += d * d;
  }
  MPI_Allreduce(&local_variance, &sums.nu_square_deviation, 1, MPI_DOUBLE, MPI_SUM,
                PETSC_COMM_WORLD);
  check(VecRestoreArrayRead(U, &u), "VecRestoreArrayRead");
  return sums;
}

}  // namespace

void Sampler::record(Vec U, double time, double tau, double energy_dissipated, bool snapshot) {
  const StateSums sums = sum_over_cells(grid_, gas_, U);
  const double* total = sums.total;
  const int dimension = grid_.dimension();
  const double cells = grid_.total_cells();
  const double dV = grid_.cell_volume();
  auto& s = series;
  s.time.push_back(time);
  s.tau.push_back(tau);
  s.granular_temperature.push_back(total[5] / total[0]);
  s.density_variance.push_back(sums.nu_square_deviation / cells);
  s.flow_kinetic_energy.push_back(total[6] / total[0]);
  s.shear_mode_amplitude.push_back(std::hypot(total[8], total[9]) / cells);
  s.density_mode_amplitude.push_back(std::hypot(total[10], total[11]) / cells);
  s.particles.push_back(total[0] * dV);
  for (int a = 0; a < 3; ++a) s.momentum.push_back(a < dimension ? total[1 + a] * dV : 0.0);
  s.total_energy.push_back(total[4] * dV);
  s.energy_dissipated.push_back(energy_dissipated);
  s.kinetic_temperature.push_back(2.0 / dimension * total[4] / total[0]);
  s.min_packing_fraction.push_back(sums.min_nu);
  s.max_packing_fraction.push_back(sums.max_nu);
  s.min_temperature.push_back(sums.min_T);
  // lambda(nu) falls with nu (nu g grows): the extrema of Kn are at the extrema of nu.
  const auto& h = grid_.cell_size();
  const double smallest_side = *std::min_element(h.begin(), h.begin() + dimension);
  s.min_knudsen_number.push_back(gas_.mean_free_path(sums.max_nu) / smallest_side);
  s.max_knudsen_number.push_back(gas_.mean_free_path(sums.min_nu) / smallest_side);
  if (snapshot) {
    snapshots.push_back({snapshot_counter, time, tau,
                         fields_from_natural(grid_, gas_, grid_.owned_values(U)),
                         grid_.owned_block()});
    ++snapshot_counter;
  }
}

}  // namespace freecool::hydro
