// The finite-volume right-hand side of hydro/right_hand_side.hpp on a PETSc grid:
//  - a uniform gas, at rest or in uniform motion, has no flux divergence: dn/dt and
//    d(n u)/dt vanish exactly (every face carries the same flux), and dE/dt is the sink alone,
//    -(D/2) n zeta T psi with Haff's rate zeta = (1 - r^2) omega_E / D, omega_E the Enskog
//    collision frequency (2^D D / sqrt(pi)) nu g sqrt(T) with the Henderson (2D) or
//    Carnahan-Starling (3D) contact value, psi = 1, exp(-phi/T) or 2 - exp(-|phi|/T);
//  - for any state the fluxes telescope: the sums over the periodic grid of dn/dt and
//    d(n u)/dt vanish, and that of dE/dt is minus the total sink.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/transport.hpp"
#include "hydro/grid.hpp"
#include "hydro/petsc_support.hpp"
#include "hydro/right_hand_side.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {
namespace {

const transport::TransportOptions enskog_dense{transport::TransportModel::enskog,
                                               transport::ContactCorrelation::dense};

double haff_cooling_rate(int dimension, double nu, double r, double T) {
  const double g = dimension == 2 ? (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu))
                                  : (1.0 - nu / 2.0) / std::pow(1.0 - nu, 3);
  const double omega = std::pow(2.0, dimension) * dimension / std::sqrt(std::numbers::pi) * nu *
                       g * std::sqrt(T);
  return (1.0 - r * r) * omega / dimension;
}

double psi_closed_form(double phi, double T) {
  if (phi == 0.0) return 1.0;
  return phi > 0.0 ? std::exp(-phi / T) : 2.0 - std::exp(phi / T);
}

// dU/dt on a grid of `cells` with every owned cell set by `state(global index, U)`.
template <class State>
std::vector<double> rhs_of(const Grid& grid, const GranularGas& gas, FluxScheme scheme,
                           State state) {
  RightHandSide rhs(grid, gas, scheme);
  Vec U, F;
  check(DMCreateGlobalVector(grid.dm(), &U), "DMCreateGlobalVector");
  check(VecDuplicate(U, &F), "VecDuplicate");
  PetscScalar* u;
  check(VecGetArray(U, &u), "VecGetArray");
  const int* xs = grid.owned_begin();
  const int* xm = grid.owned_size();
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j)
      for (int i = xs[0]; i < xs[0] + xm[0]; ++i)
        state(i, j, k, &u[grid.owned_index(i, j, k) * grid.dof()]);
  check(VecRestoreArray(U, &u), "VecRestoreArray");
  rhs.evaluate(U, F);
  EXPECT_FALSE(rhs.domain_error());
  const PetscScalar* f;
  check(VecGetArrayRead(F, &f), "VecGetArrayRead");
  std::vector<double> values(f, f + grid.owned_count() * grid.dof());
  check(VecRestoreArrayRead(F, &f), "VecRestoreArrayRead");
  VecDestroy(&F);
  VecDestroy(&U);
  return values;
}

TEST(HydroRightHandSide, UniformStateHasOnlyTheHaffSink) {
  ensure_petsc_initialized();
  const double nu = 0.057, r = 0.9, T = 0.8;
  for (int dimension : {2, 3})
    for (double phi : {0.0, 0.3, -0.3})
      for (auto riemann : {RiemannSolver::hll, RiemannSolver::rusanov}) {
        const Grid grid(dimension, {8, 6, 5}, 20.0);
        const GranularGas gas(dimension, r, phi, enskog_dense);
        const double n = nu / gas.particle_volume();
        const double velocity[3] = {0.3, -0.2, 0.1};
        const auto f = rhs_of(grid, gas, {Limiter::monotonized_central, riemann},
                              [&](int, int, int, double* U) { gas.conserved(n, velocity, T, U); });
        const double sink = 0.5 * dimension * n * haff_cooling_rate(dimension, nu, r, T) * T *
                            psi_closed_form(phi, T);
        // n, n u, E, e: only the energies change, both by the sink.
        const int dof = dimension + 3, E = dimension + 1, e = dimension + 2;
        for (std::size_t c = 0; c < f.size() / dof; ++c) {
          for (int v = 0; v < E; ++v) ASSERT_EQ(f[c * dof + v], 0.0) << "dof " << v;
          for (int v : {E, e})
            ASSERT_NEAR(f[c * dof + v] / -sink, 1.0, 1e-12)
                << "D = " << dimension << ", phi = " << phi << ", dof " << v;
        }
      }
}

TEST(HydroRightHandSide, FluxesTelescopeOverThePeriodicGrid) {
  ensure_petsc_initialized();
  for (int dimension : {2, 3})
    for (auto limiter : {Limiter::minmod, Limiter::monotonized_central, Limiter::van_leer}) {
      const std::array<int, 3> cells{8, 6, 5};
      const double side = 20.0;
      const Grid grid(dimension, cells, side);
      const GranularGas gas(dimension, 0.9, 0.0, enskog_dense);
      const double k = 2.0 * std::numbers::pi / side;
      double total_sink = 0.0;
      const auto state = [&](int i, int j, int l, double* U) {
        const double x = i + 0.5, y = j + 0.5, z = l + 0.5;
        const double n = (0.1 + 0.03 * std::sin(k * 2.5 * x + 0.7 * y)) / gas.particle_volume();
        const double u[3] = {0.2 * std::cos(k * 2.5 * y + z), -0.1 * std::sin(k * 2.5 * x),
                             0.15 * std::cos(k * 2.5 * (x + z))};
        const double T = 1.0 + 0.3 * std::cos(k * 2.5 * (x - y) + 0.4 * z);
        gas.conserved(n, u, T, U);
        CellState cell;
        gas.primitive(U, cell);
        gas.fill(cell);
        total_sink += cell.sink;
      };
      const auto f = rhs_of(grid, gas, {limiter, RiemannSolver::hll}, state);
      const int dof = dimension + 3, E = dimension + 1;  // the internal energy e has cell sources
      std::vector<double> sum(dof, 0.0), scale(dof, 0.0);
      for (std::size_t c = 0; c < f.size() / dof; ++c)
        for (int v = 0; v < dof; ++v) {
          sum[v] += f[c * dof + v];
          scale[v] += std::abs(f[c * dof + v]);
        }
      for (int v = 0; v < E; ++v) EXPECT_LE(std::abs(sum[v]), 1e-12 * scale[v]) << v;
      EXPECT_NEAR(sum[E] / -total_sink, 1.0, 1e-12) << "D = " << dimension;
    }
}

}  // namespace
}  // namespace freecool::hydro
