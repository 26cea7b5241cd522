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
    : grid_(grid), gas_(gas), scheme_(scheme), cells_(grid.ghosted_count()),
      primitives_(grid.ghosted_count() * std::size_t(grid.dimension() + 2)) {
  check(DMCreateLocalVector(grid_.dm(), &U_local_), "DMCreateLocalVector");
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
  PetscScalar* f;
  check(VecZeroEntries(F), "VecZeroEntries");
  check(VecGetArray(F, &f), "VecGetArray");
  for (int a = 0; a < grid_.dimension(); ++a) add_flux_divergence(a, terms, f);
  add_cell_sources(terms, f);
  check(VecRestoreArray(F, &f), "VecRestoreArray");
}

void RightHandSide::add_cell_sources(Terms terms, PetscScalar* f) const {
  // The sink of physics.md 5, I = (D/2) n zeta T psi(|phi|/T), in E and e; the pressure work
  // and the viscous heating in e (equations.hpp), from central cell gradients.
  const int dof = grid_.dof(), dimension = grid_.dimension();
  const int E = gas_.energy_index(), e = gas_.internal_energy_index();
  const auto stride = grid_.ghost_stride();
  const int* xs = grid_.owned_begin();
  const int* xm = grid_.owned_size();
  for (int k = xs[2]; k < xs[2] + xm[2]; ++k)
    for (int j = xs[1]; j < xs[1] + xm[1]; ++j)
      for (int i = xs[0]; i < xs[0] + xm[0]; ++i) {
        const std::size_t g = grid_.ghost_index(i, j, k);
        const CellState& cell = cells_[g];
        double* target = &f[grid_.owned_index(i, j, k) * dof];
        double grad_u[max_dimension][max_dimension] = {};
        for (int b = 0; b < dimension; ++b) {
          const double scale = 0.5 / grid_.cell_size()[b];
          for (int c = 0; c < dimension; ++c)
            grad_u[b][c] = (cells_[g + stride[b]].u[c] - cells_[g - stride[b]].u[c]) * scale;
        }
        if (terms != Terms::parabolic) {
          target[E] -= cell.sink;
          target[e] += gas_.pressure_work(cell, grad_u) - cell.sink;
        }
        if (terms != Terms::hyperbolic) target[e] += gas_.viscous_heating(cell, grad_u);
      }
}

void RightHandSide::fill_cell_states() {
  const PetscScalar* local;
  check(VecGetArrayRead(U_local_, &local), "VecGetArrayRead");
  const double V = gas_.particle_volume();
  const int dof = grid_.dof(), nw = grid_.dimension() + 2;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    CellState& cell = cells_[c];
    if (!gas_.primitive(&local[c * dof], cell)) {
      // An inadmissible stage: flag it (the step is retried) and continue with a harmless
      // state so that nothing below produces NaN or throws.
      domain_error_ = true;
      if (!(cell.n > 0.0) || !std::isfinite(cell.n)) cell.n = 1e-6;
      cell.n = std::min(cell.n, 0.99 * packing_fraction_limit / V);
      if (!(cell.T > 0.0) || !std::isfinite(cell.T)) cell.T = 1e-12;
      for (int a = 0; a < grid_.dimension(); ++a)
        if (!std::isfinite(cell.u[a])) cell.u[a] = 0.0;
    }
    gas_.fill(cell);
    // The reconstructed variables, packed: n, u_1..u_D, T.
    double* w = &primitives_[c * nw];
    w[0] = cell.n;
    for (int a = 0; a < grid_.dimension(); ++a) w[1 + a] = cell.u[a];
    w[nw - 1] = cell.T;
  }
  check(VecRestoreArrayRead(U_local_, &local), "VecRestoreArrayRead");
}

void RightHandSide::face_flux(int a, std::size_t L, std::size_t R, double inverse_h,
                              Terms terms, double* flux) const {
  if (terms == Terms::parabolic)
    std::fill(flux, flux + max_dof, 0.0);
  else
    euler_flux(a, L, R, flux);
  if (terms != Terms::hyperbolic) add_dissipative_flux(a, L, R, inverse_h, flux);
}

void RightHandSide::euler_flux(int a, std::size_t L, std::size_t R, double* flux) const {
  const int dimension = grid_.dimension();
  const auto stride = grid_.ghost_stride();
  const int nw = dimension + 2;  // reconstructed: n, u_1..u_D, T
  const double* cL = &primitives_[L * nw];
  const double* cR = &primitives_[R * nw];
  const double* cLL = &primitives_[(L - stride[a]) * nw];
  const double* cRR = &primitives_[(R + stride[a]) * nw];
  // Limited MUSCL reconstruction of (n, u, T) to the face.
  double wL[max_dof] = {}, wR[max_dof] = {};
  for (int v = 0; v < nw; ++v) {
    const double l = cL[v], r = cR[v];
    wL[v] = l + 0.5 * limited_slope(l - cLL[v], r - l, scheme_.limiter);
    wR[v] = r - 0.5 * limited_slope(r - l, cRR[v] - r, scheme_.limiter);
  }
  if (!gas_.admissible(wL[0], wL[nw - 1]) || !gas_.admissible(wR[0], wR[nw - 1])) {
    // Only possible with the unlimited slope: fall back to first order here.
    for (int v = 0; v < nw; ++v) {
      wL[v] = cL[v];
      wR[v] = cR[v];
    }
  }
  gas_.riemann_flux(a, scheme_.riemann, wL[0], &wL[1], wL[nw - 1], wR[0], &wR[1], wR[nw - 1],
                    flux);
}

void RightHandSide::add_dissipative_flux(int a, std::size_t L, std::size_t R, double inverse_h,
                                         double* flux) const {
  const int dimension = grid_.dimension();
  const auto stride = grid_.ghost_stride();
  const CellState& cL = cells_[L];
  const CellState& cR = cells_[R];
  // Second-order central gradients at the face: normal from the two cells, transverse from
  // the mean of the two cells' central differences.
  double grad_u[max_dimension][max_dimension] = {};
  double u_face[max_dimension] = {0.0, 0.0, 0.0};
  for (int c = 0; c < dimension; ++c) {
    grad_u[a][c] = (cR.u[c] - cL.u[c]) * inverse_h;
    u_face[c] = 0.5 * (cL.u[c] + cR.u[c]);
  }
  for (int b = 0; b < dimension; ++b) {
    if (b == a) continue;
    const double scale = 0.25 / grid_.cell_size()[b];
    const CellState& Rp = cells_[R + stride[b]];
    const CellState& Rm = cells_[R - stride[b]];
    const CellState& Lp = cells_[L + stride[b]];
    const CellState& Lm = cells_[L - stride[b]];
    for (int c = 0; c < dimension; ++c)
      grad_u[b][c] = (Rp.u[c] - Rm.u[c] + Lp.u[c] - Lm.u[c]) * scale;
  }
  gas_.add_dissipative_flux(a, grad_u, (cR.T - cL.T) * inverse_h, (cR.n - cL.n) * inverse_h,
                            u_face, 0.5 * (cL.eta + cR.eta), 0.5 * (cL.gamma_b + cR.gamma_b),
                            0.5 * (cL.kappa + cR.kappa), 0.5 * (cL.mu_q + cR.mu_q), flux);
}

void RightHandSide::add_flux_divergence(int a, Terms terms, PetscScalar* f) const {
  const int dof = grid_.dof();
  const int* xs = grid_.owned_begin();
  const int* xm = grid_.owned_size();
  const auto stride = grid_.ghost_stride();
  const double inverse_h = 1.0 / grid_.cell_size()[a];
  // Faces: the lower face of every owned cell, plus the upper face of the last one.
  const int upper[3] = {xs[0] + xm[0] + (a == 0), xs[1] + xm[1] + (a == 1),
                        xs[2] + xm[2] + (a == 2)};
  for (int k = xs[2]; k < upper[2]; ++k)
    for (int j = xs[1]; j < upper[1]; ++j)
      for (int i = xs[0]; i < upper[0]; ++i) {
        const std::size_t R = grid_.ghost_index(i, j, k), L = R - stride[a];
        double flux[max_dof];
        face_flux(a, L, R, inverse_h, terms, flux);
        // The face feeds its two cells, where they are owned by this rank.
        const int along = a == 0 ? i : (a == 1 ? j : k);
        if (along < xs[a] + xm[a]) {
          double* target = &f[grid_.owned_index(i, j, k) * dof];
          for (int v = 0; v < dof; ++v) target[v] += flux[v] * inverse_h;
        }
        if (along - 1 >= xs[a]) {
          double* target = &f[grid_.owned_index(i - (a == 0), j - (a == 1), k - (a == 2)) * dof];
          for (int v = 0; v < dof; ++v) target[v] -= flux[v] * inverse_h;
        }
      }
}

}  // namespace freecool::hydro
