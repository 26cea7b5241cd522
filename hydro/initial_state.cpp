// The initial states of hydro.initial (see initial_state.hpp). The random spectrum: each
// field f = sum_m cos(k.x + phase_f,m) / sqrt(M/2) has unit RMS; then nu = nu0 (1 + A f_nu),
// u_a = A sqrt(T0) f_a, T = T0 (1 + A f_T) with A = hydro.perturbation, mean flow removed.
#include "hydro/initial_state.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "hydro/fields_io.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform01(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ a) ^ (b + 0x632be59bd9b4e019ULL));
  return double(h >> 11) * 0x1.0p-53;
}

std::vector<RandomMode> random_modes(int dimension, int dof, std::uint64_t seed) {
  const int m_max = 4;
  const int mz_max = dimension == 3 ? m_max : 0;
  std::vector<RandomMode> modes;
  std::uint64_t index = 0;
  for (int mz = -mz_max; mz <= mz_max; ++mz)
    for (int my = -m_max; my <= m_max; ++my)
      for (int mx = -m_max; mx <= m_max; ++mx, ++index) {
        const int norm2 = mx * mx + my * my + mz * mz;
        if (norm2 == 0 || norm2 > m_max * m_max) continue;
        // Half space: the first nonzero component (x, then y, then z) is positive.
        const bool representative = mx > 0 || (mx == 0 && (my > 0 || (my == 0 && mz > 0)));
        if (!representative) continue;
        RandomMode mode;
        mode.m[0] = mx;
        mode.m[1] = my;
        mode.m[2] = mz;
        for (int f = 0; f < dof; ++f) {
          const double phase = 2.0 * std::numbers::pi * uniform01(seed, index, std::uint64_t(f));
          mode.cos_phase[f] = std::cos(phase);
          mode.sin_phase[f] = std::sin(phase);
        }
        modes.push_back(mode);
      }
  return modes;
}

namespace {

// Packing fraction, velocity and temperature of cell (i, j, k) for the initial states given
// by formula (homogeneous, mode, random).
struct InitialFormula {
  const Case& run_case;
  const RunOptions& options;
  const Grid& grid;
  std::vector<RandomMode> modes;

  void primitive(int i, int j, int k, double& nu, double* u, double& T) const {
    const double nu0 = run_case.system.packing_fraction;
    const double amplitude = run_case.hydro.perturbation;
    const auto& h = grid.cell_size();
    const double x[3] = {(i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]};
    const double k_min = 2.0 * std::numbers::pi / grid.box_side();
    nu = nu0;
    T = 1.0;
    u[0] = u[1] = u[2] = 0.0;
    const auto& initial = run_case.hydro.initial;
    if (initial == "mode") {
      const double c = std::cos(k_min * x[0]), s = std::sin(k_min * x[0]);
      if (run_case.hydro.mode == "shear") {
        u[1] = amplitude * c;  // transverse velocity, T0 = 1
      } else {
        nu = nu0 * (1.0 + amplitude * c);
        T = 1.0 + options.mode_temperature_ratio * amplitude * c;
        u[0] = options.mode_velocity_ratio * amplitude * s;
      }
    } else if (initial == "random") {
      const int fields = grid.dimension() + 2;  // n, u_1..u_D, T
      double field[max_dof] = {};
      for (const auto& mode : modes) {
        // cos(k.x + phase_f) = cos(k.x) cos(phase_f) - sin(k.x) sin(phase_f).
        const double phase_x = k_min * (mode.m[0] * x[0] + mode.m[1] * x[1] + mode.m[2] * x[2]);
        const double c = std::cos(phase_x), s = std::sin(phase_x);
        for (int f = 0; f < fields; ++f) field[f] += c * mode.cos_phase[f] - s * mode.sin_phase[f];
      }
      const double normalisation = 1.0 / std::sqrt(0.5 * double(modes.size()));
      nu = nu0 * (1.0 + amplitude * normalisation * field[0]);
      for (int a = 0; a < grid.dimension(); ++a) u[a] = amplitude * normalisation * field[1 + a];
      T = 1.0 + amplitude * normalisation * field[grid.dimension() + 1];
    }
  }
};

// Every rank reads its block of hydro.initial_file (collectively); every rank throws the
// InputError.
void set_state_from_file(const Case& run_case, const Grid& grid, const GranularGas& gas, Vec U) {
  const int dimension = grid.dimension(), dof = grid.dof();
  const double V = gas.particle_volume();
  const Fields f = read_fields_block(run_case.hydro.initial_file, dimension, grid.owned_block(),
                                     PETSC_COMM_WORLD);
  std::vector<double> owned(f.size() * dof);
  for (std::size_t c = 0; c < f.size(); ++c)
    gas.conserved(f.packing_fraction[c] / V, &f.velocity[c * dimension],
                  f.granular_temperature[c], &owned[c * dof]);
  grid.set_owned_values(owned, U);
}

// Removes the mean flow (total momentum = 0), keeping each cell's thermal energy.
void remove_mean_flow(const Grid& grid, const GranularGas& gas, Vec U) {
  const int dimension = grid.dimension(), dof = grid.dof();
  PetscScalar* u;
  double local[4] = {0, 0, 0, 0}, total[4];
  check(VecGetArray(U, &u), "VecGetArray");
  const std::size_t count = grid.owned_count();
  for (std::size_t q = 0; q < count; ++q) {
    local[0] += u[q * dof];
    for (int a = 0; a < dimension; ++a) local[1 + a] += u[q * dof + 1 + a];
  }
  MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  for (std::size_t q = 0; q < count; ++q) {
    CellState cell;
    gas.primitive(&u[q * dof], cell);
    for (int a = 0; a < dimension; ++a) cell.u[a] -= total[1 + a] / total[0];
    gas.conserved(cell.n, cell.u, cell.T, &u[q * dof]);
  }
  check(VecRestoreArray(U, &u), "VecRestoreArray");
}

}  // namespace

void set_initial_state(const Case& run_case, const RunOptions& options, const Grid& grid,
                       const GranularGas& gas, Vec U) {
  const auto& initial = run_case.hydro.initial;
  if (initial == "file") {
    set_state_from_file(run_case, grid, gas, U);
    return;
  }
  const bool random = initial == "random";
  const InitialFormula formula{
      run_case, options, grid,
      random ? random_modes(grid.dimension(), grid.dimension() + 2, run_case.preparation.seed)
             : std::vector<RandomMode>{}};
  const double V = gas.particle_volume();
  const int dof = grid.dof();
  const int* xs = grid.owned_begin();
  const int* xm = grid.owned_size();
  PetscScalar* u;
  check(VecGetArray(U, &u), "VecGetArray");
  std::size_t c = 0;
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j)
      for (int i = xs[0]; i < xs[0] + xm[0]; ++i, ++c) {
        double nu, velocity[3], T;
        formula.primitive(i, j, k, nu, velocity, T);
        gas.conserved(nu / V, velocity, T, &u[c * dof]);
      }
  check(VecRestoreArray(U, &u), "VecRestoreArray");
  if (random) remove_mean_flow(grid, gas, U);
}

}  // namespace freecool::hydro
