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
      conserved_(std::size_t(grid.dof()) * grid.ghosted_count()),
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
  PetscScalar* f;
  check(VecGetArray(F, &f), "VecGetArray");
  if (grid_.dimension() == 2)
    add_cell_sources<2>(terms, f);
  else
    add_cell_sources<3>(terms, f);
  check(VecRestoreArray(F, &f), "VecRestoreArray");
}

template <int D>
void RightHandSide::add_cell_sources(Terms terms, PetscScalar* f) {
  // The sink of physics.md 5, I = (D/2) n zeta T psi(|phi|/T), in E and e; the pressure work
  // and the viscous heating in e (equations.hpp), from central cell gradients. Each owned
  // cell's rates then go to f, dof fastest.
  constexpr int dof = dof_count(D), E = D + 1, e = D + 2;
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
  const bool hyperbolic = terms != Terms::parabolic, parabolic = terms != Terms::hyperbolic;
  std::ptrdiff_t s[max_dimension];
  for (int b = 0; b < D; ++b) s[b] = stride[b];
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j) {
      const std::ptrdiff_t g0 = grid_.ghost_index(xs[0], j, k);
      const std::ptrdiff_t o0 = grid_.owned_index(xs[0], j, k);
#pragma GCC ivdep
      for (int i = 0; i < xm[0]; ++i) {
        const std::ptrdiff_t g = g0 + i, o = o0 + i;
        double grad_u[max_dimension][max_dimension] = {};
#pragma GCC unroll 8
        for (int b = 0; b < D; ++b)
#pragma GCC unroll 8
          for (int c = 0; c < D; ++c) grad_u[b][c] = (u[c][g + s[b]] - u[c][g - s[b]]) * scale[b];
        // Both parts computed, the terms' selected (no branch in the loop).
        const double work = GranularGas::pressure_work_of<D>(pressure[g], grad_u) - sink[g];
        const double heating =
            GranularGas::viscous_heating_of<D>(cells_.eta[g], cells_.gamma_b[g], grad_u);
        rate_E[o] = hyperbolic ? rate_E[o] - sink[g] : rate_E[o];
        const double with_work = hyperbolic ? rate_e[o] + work : rate_e[o];
        rate_e[o] = parabolic ? with_work + heating : with_work;
      }
    }
  // The owned rates into f, dof fastest.
  const std::size_t owned = grid_.owned_count();
  for (std::size_t c = 0; c < owned; ++c)
#pragma GCC unroll 8
    for (int v = 0; v < dof; ++v) f[c * dof + v] = rates_[v * owned + c];
}

void RightHandSide::fill_cell_states() {
  const PetscScalar* local;
  check(VecGetArrayRead(U_local_, &local), "VecGetArrayRead");
  const bool inadmissible =
      grid_.dimension() == 2 ? fill_cell_states_of<2>(local) : fill_cell_states_of<3>(local);
  check(VecRestoreArrayRead(U_local_, &local), "VecRestoreArrayRead");
  // A cell that is no admissible state (in a stage, or a ghost): the step is retried.
  if (inadmissible) domain_error_ = true;
  if (gas_.has_potential()) {
    // psi(|phi|/T) last, as GranularGas::fill multiplies it (a loop of its own: exp does not
    // vectorise).
    double* sink = column(Column::sink);
    const double* T = cells_.T;
    for (std::size_t c = 0; c < grid_.ghosted_count(); ++c) sink[c] *= gas_.psi(T[c]);
  }
}

template <int D>
bool RightHandSide::fill_cell_states_of(const PetscScalar* local) {
  constexpr int dof = dof_count(D);
  const std::size_t count = grid_.ghosted_count();
  // The conserved dofs one array each first: the loops below then read every quantity
  // contiguously (a stride of D + 3 does not vectorise).
  for (int v = 0; v < dof; ++v) {
    double* target = &conserved_[v * count];
    for (std::size_t c = 0; c < count; ++c) target[c] = local[c * dof + v];
  }
  const double* conserved = conserved_.data();
  double* n = column(Column::n);
  double* u = column(Column::u0);  // u_a of cell c at u[a * count + c]
  double* T = column(Column::T);
  int inadmissible = 0;
#pragma GCC ivdep
  for (std::size_t c = 0; c < count; ++c) {
    double U[dof];
#pragma GCC unroll 8
    for (int v = 0; v < dof; ++v) U[v] = conserved[v * count + c];
    CellState cell;
    inadmissible |= int(!gas_.primitive_of<D>(U, cell));
    n[c] = cell.n;
#pragma GCC unroll 8
    for (int a = 0; a < D; ++a) u[a * count + c] = cell.u[a];
    T[c] = cell.T;
  }
  if (inadmissible) replace_inadmissible_cells();
  // The coefficients of Enskog's model are inline and vectorise where the loop is small
  // enough for the compiler to move the test of the model out of it: two loops, each with a
  // copy of the gas of its own (which no store in the loop can alias).
  const GranularGas gas = gas_;
  double* p = column(Column::p);
  double* eta = column(Column::eta);
  double* gamma_b = column(Column::gamma_b);
#pragma GCC ivdep
  for (std::size_t c = 0; c < count; ++c) {
    const GranularGas::Coefficients k = gas.coefficients(n[c], T[c]);
    p[c] = k.p;
    eta[c] = k.eta;
    gamma_b[c] = k.gamma_b;
  }
  double* kappa = column(Column::kappa);
  double* mu_q = column(Column::mu_q);
  double* sink = column(Column::sink);
#pragma GCC ivdep
  for (std::size_t c = 0; c < count; ++c) {
    const GranularGas::Coefficients k = gas.coefficients(n[c], T[c]);
    kappa[c] = k.kappa;
    mu_q[c] = k.mu_q;
    sink[c] = k.sink_without_psi;
  }
  return inadmissible != 0;
}

void RightHandSide::replace_inadmissible_cells() {
  // An inadmissible stage (the step is retried): such a cell continues with a harmless state,
  // so that nothing below produces NaN or throws.
  const double V = gas_.particle_volume();
  const std::size_t count = grid_.ghosted_count();
  double* n = column(Column::n);
  double* u = column(Column::u0);
  double* T = column(Column::T);
  for (std::size_t c = 0; c < count; ++c) {
    if (gas_.admissible(n[c], T[c])) continue;
    if (!(n[c] > 0.0) || !std::isfinite(n[c])) n[c] = 1e-6;
    n[c] = std::min(n[c], 0.99 * packing_fraction_limit / V);
    if (!(T[c] > 0.0) || !std::isfinite(T[c])) T[c] = 1e-12;
    for (int a = 0; a < grid_.dimension(); ++a)
      if (!std::isfinite(u[a * count + c])) u[a * count + c] = 0.0;
  }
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
