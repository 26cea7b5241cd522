// The finite-volume right-hand side of the hydro (see right_hand_side.hpp): every face of an
// owned cell is visited once per direction and feeds the two cells beside it.
#include "hydro/right_hand_side.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/case.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

FluxScheme flux_scheme_from_options() {
  FluxScheme scheme;
  try {
    scheme.limiter = parse_limiter(option_string("-hydro_limiter", "mc"));
    scheme.riemann = parse_riemann_solver(option_string("-hydro_riemann", "hll"));
  } catch (const std::invalid_argument& error) {
    throw InputError(error.what());
  }
  return scheme;
}

RightHandSide::RightHandSide(const Grid& grid, const GranularGas& gas, FluxScheme scheme)
    : grid_(grid), gas_(gas), scheme_(scheme),
      columns_(std::size_t(Column::count) * grid.ghosted_count()),
      rates_(std::size_t(grid.dof()) * grid.owned_count()),
      row_flux_(std::size_t(max_dof) * (grid.owned_size()[0] + 1)) {
  check(DMCreateLocalVector(grid_.dm(), &U_local_), "DMCreateLocalVector");
  cells_.n = column(Column::n);
  for (int a = 0; a < max_dimension; ++a) cells_.u[a] = column(Column(int(Column::u0) + a));
  cells_.T = column(Column::T);
  cells_.eta = column(Column::eta);
  cells_.gamma_b = column(Column::gamma_b);
  cells_.kappa = column(Column::kappa);
  cells_.mu_q = column(Column::mu_q);
  const auto stride = grid.ghost_stride();
  for (int b = 0; b < max_dimension; ++b) {
    row_.stride[b] = stride[b];
    row_.transverse_scale[b] = 0.25 / grid.cell_size()[b];
  }
  for (int v = 0; v < max_dof; ++v)
    row_.flux[v] = &row_flux_[std::size_t(v) * (grid.owned_size()[0] + 1)];
  for (int a = 0; a < grid.dimension(); ++a) {
    euler_[a] = euler_row_kernel(grid.dimension(), a, scheme.limiter, scheme.riemann);
    dissipative_[a] = dissipative_row_kernel(grid.dimension(), a);
  }
}

RightHandSide::~RightHandSide() { VecDestroy(&U_local_); }

PetscErrorCode RightHandSide::callback(TS, PetscReal, Vec U, Vec F, void* context) {
  auto* rhs = static_cast<RightHandSide*>(context);
  try {
    rhs->evaluate(U, F, rhs->ts_terms_);
  } catch (const std::exception& error) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "freecool hydro right-hand side: %s", error.what());
  }
  return 0;
}

PetscErrorCode RightHandSide::implicit_callback(TS, PetscReal, Vec U, Vec U_t, Vec F,
                                                void* context) {
  auto* rhs = static_cast<RightHandSide*>(context);
  try {
    rhs->evaluate(U, F, Terms::parabolic);
    check(VecAYPX(F, -1.0, U_t), "VecAYPX");
  } catch (const std::exception& error) {
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_LIB, "freecool hydro implicit function: %s", error.what());
  }
  return 0;
}

void RightHandSide::evaluate(Vec U, Vec F, Terms terms) {
  ++evaluations_;
  check(DMGlobalToLocalBegin(grid_.dm(), U, INSERT_VALUES, U_local_), "DMGlobalToLocalBegin");
  check(DMGlobalToLocalEnd(grid_.dm(), U, INSERT_VALUES, U_local_), "DMGlobalToLocalEnd");
  fill_cell_states();
  std::fill(rates_.begin(), rates_.end(), 0.0);
  for (int a = 0; a < grid_.dimension(); ++a) add_flux_divergence(a, terms);
  if (grid_.dimension() == 2)
    add_cell_sources<2>(terms);
  else
    add_cell_sources<3>(terms);
  // The owned rates into F, dof fastest.
  PetscScalar* f;
  check(VecGetArray(F, &f), "VecGetArray");
  const int dof = grid_.dof();
  const std::size_t owned = grid_.owned_count();
  for (int v = 0; v < dof; ++v) {
    const double* r = rate(v);
    for (std::size_t c = 0; c < owned; ++c) f[c * dof + v] = r[c];
  }
  check(VecRestoreArray(F, &f), "VecRestoreArray");
}

template <int D>
void RightHandSide::add_cell_sources(Terms terms) {
  // The sink of physics.md 5, I = (D/2) n zeta T psi(|phi|/T), in E and e; the pressure work
  // and the viscous heating in e (equations.hpp), from central cell gradients.
  const int E = gas_.energy_index(), e = gas_.internal_energy_index();
  const auto stride = grid_.ghost_stride();
  const int* xs = grid_.owned_begin();
  const int* xm = grid_.owned_size();
  double scale[max_dimension];
  for (int b = 0; b < D; ++b) scale[b] = 0.5 / grid_.cell_size()[b];
  const double* u[D];
  for (int c = 0; c < D; ++c) u[c] = cells_.u[c];
  const double* pressure = column(Column::p);
  const double* sink = column(Column::sink);
  double* rate_E = rate(E);
  double* rate_e = rate(e);
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j) {
      const std::size_t g0 = grid_.ghost_index(xs[0], j, k), o0 = grid_.owned_index(xs[0], j, k);
#pragma GCC ivdep
      for (int i = 0; i < xm[0]; ++i) {
        const std::size_t g = g0 + i, o = o0 + i;
        double grad_u[max_dimension][max_dimension] = {};
        for (int b = 0; b < D; ++b)
          for (int c = 0; c < D; ++c)
            grad_u[b][c] = (u[c][g + stride[b]] - u[c][g - stride[b]]) * scale[b];
        if (terms != Terms::parabolic) {
          rate_E[o] -= sink[g];
          rate_e[o] += GranularGas::pressure_work_of<D>(pressure[g], grad_u) - sink[g];
        }
        if (terms != Terms::hyperbolic)
          rate_e[o] += GranularGas::viscous_heating_of<D>(cells_.eta[g], cells_.gamma_b[g], grad_u);
      }
    }
}

void RightHandSide::fill_cell_states() {
  const PetscScalar* local;
  check(VecGetArrayRead(U_local_, &local), "VecGetArrayRead");
  const double V = gas_.particle_volume();
  const int dof = grid_.dof(), dimension = grid_.dimension();
  const std::size_t count = grid_.ghosted_count();
  double* n = column(Column::n);
  double* u = column(Column::u0);
  double* T = column(Column::T);
  double* p = column(Column::p);
  double* eta = column(Column::eta);
  double* gamma_b = column(Column::gamma_b);
  double* kappa = column(Column::kappa);
  double* mu_q = column(Column::mu_q);
  double* sink = column(Column::sink);
  for (std::size_t c = 0; c < count; ++c) {
    CellState cell;
    if (!gas_.primitive(&local[c * dof], cell)) {
      // An inadmissible stage: flag it (the step is retried) and continue with a harmless
      // state so that nothing below produces NaN or throws.
      domain_error_ = true;
      if (!(cell.n > 0.0) || !std::isfinite(cell.n)) cell.n = 1e-6;
      cell.n = std::min(cell.n, 0.99 * packing_fraction_limit / V);
      if (!(cell.T > 0.0) || !std::isfinite(cell.T)) cell.T = 1e-12;
      for (int a = 0; a < dimension; ++a)
        if (!std::isfinite(cell.u[a])) cell.u[a] = 0.0;
    }
    gas_.fill(cell);
    n[c] = cell.n;
    for (int a = 0; a < dimension; ++a) u[a * count + c] = cell.u[a];
    T[c] = cell.T;
    p[c] = cell.p;
    eta[c] = cell.eta;
    gamma_b[c] = cell.gamma_b;
    kappa[c] = cell.kappa;
    mu_q[c] = cell.mu_q;
    sink[c] = cell.sink;
  }
  check(VecRestoreArrayRead(U_local_, &local), "VecRestoreArrayRead");
}

void RightHandSide::row_fluxes(int a, std::size_t first, int count, Terms terms) {
  row_.first = first;
  row_.count = count;
  row_.direction = a;
  row_.inverse_h = 1.0 / grid_.cell_size()[a];
  if (terms == Terms::parabolic) {
    for (int v = 0; v < grid_.dof(); ++v) std::fill(row_.flux[v], row_.flux[v] + count, 0.0);
  } else {
    euler_[a](gas_, cells_, row_);
  }
  if (terms != Terms::hyperbolic) dissipative_[a](cells_, row_);
}

void RightHandSide::add_flux_divergence(int a, Terms terms) {
  const int dof = grid_.dof();
  const int* xs = grid_.owned_begin();
  const int* xm = grid_.owned_size();
  const double inverse_h = 1.0 / grid_.cell_size()[a];
  // Faces: the lower face of every owned cell, plus the upper face of the last one; along x a
  // row of xm + 1 faces, along y and z a row of faces per owned row and one more.
  const int upper[3] = {xs[0] + xm[0], xs[1] + xm[1] + (a == 1), xs[2] + xm[2] + (a == 2)};
  for (int k = xs[2]; k < upper[2]; ++k)
    for (int j = xs[1]; j < upper[1]; ++j) {
      const std::size_t first = grid_.ghost_index(xs[0], j, k);
      if (a == 0) {
        // Faces i = xs .. xs + xm: cell i gets face i and then loses face i + 1.
        row_fluxes(a, first, xm[0] + 1, terms);
        const std::size_t o = grid_.owned_index(xs[0], j, k);
        for (int v = 0; v < dof; ++v) {
          double* target = rate(v) + o;
          const double* flux = row_.flux[v];
          for (int i = 0; i < xm[0]; ++i) {
            target[i] += flux[i] * inverse_h;
            target[i] -= flux[i + 1] * inverse_h;
          }
        }
        continue;
      }
      row_fluxes(a, first, xm[0], terms);
      // The row of faces feeds the row of cells above it and the one below, where owned.
      const int along = a == 1 ? j : k;
      const bool above = along < xs[a] + xm[a], below = along - 1 >= xs[a];
      const std::size_t o_above = above ? grid_.owned_index(xs[0], j, k) : 0;
      const std::size_t o_below =
          below ? grid_.owned_index(xs[0], j - (a == 1), k - (a == 2)) : 0;
      for (int v = 0; v < dof; ++v) {
        const double* flux = row_.flux[v];
        if (above) {
          double* target = rate(v) + o_above;
          for (int i = 0; i < xm[0]; ++i) target[i] += flux[i] * inverse_h;
        }
        if (below) {
          double* target = rate(v) + o_below;
          for (int i = 0; i < xm[0]; ++i) target[i] -= flux[i] * inverse_h;
        }
      }
    }
}

}  // namespace freecool::hydro
