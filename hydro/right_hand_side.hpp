// The finite-volume right-hand side dU/dt = -div F(U) - I of physics.md section 5: limited
// MUSCL reconstruction of (n, u, T) to every face, the approximate Riemann flux of the Euler
// part, second-order central viscous and heat fluxes, and the sink I cell by cell.
#pragma once

#include <petscts.h>

#include <cstdint>
#include <vector>

#include "hydro/equations.hpp"
#include "hydro/face_kernel.hpp"
#include "hydro/grid.hpp"

namespace freecool::hydro {

// The reconstruction and Riemann solver, from the PETSc options -hydro_limiter (default mc)
// and -hydro_riemann (default hll) of the current options database.
struct FluxScheme {
  Limiter limiter = Limiter::monotonized_central;
  RiemannSolver riemann = RiemannSolver::hll;
};
// Throws InputError for an unknown name.
FluxScheme flux_scheme_from_options();

// Which terms of dU/dt an evaluation includes. `all` is the whole right-hand side;
// `hyperbolic` the Euler fluxes and the sink; `parabolic` the viscous and heat fluxes (the
// part a super-time-stepping or implicit integrator takes on its own).
enum class Terms { all, hyperbolic, parabolic };

class RightHandSide {
 public:
  RightHandSide(const Grid& grid, const GranularGas& gas, FluxScheme scheme);
  ~RightHandSide();
  RightHandSide(const RightHandSide&) = delete;
  RightHandSide& operator=(const RightHandSide&) = delete;

  // F = dU/dt for the global vector U (collective: fills the ghost cells). A cell that is no
  // admissible state (in a stage, or a ghost) sets domain_error() and is replaced by a
  // harmless state, so that nothing produces NaN; the caller retries the step.
  void evaluate(Vec U, Vec F, Terms terms = Terms::all);
  // The TS right-hand side function (the terms of set_ts_terms); context is the RightHandSide.
  static PetscErrorCode callback(TS ts, PetscReal t, Vec U, Vec F, void* context);
  // The TS implicit function F = U_t - P(U) of the parabolic terms P (IMEX).
  static PetscErrorCode implicit_callback(TS ts, PetscReal t, Vec U, Vec U_t, Vec F,
                                          void* context);
  // The terms the TS callback evaluates (all, unless the parabolic part is integrated apart).
  void set_ts_terms(Terms terms) { ts_terms_ = terms; }

  bool domain_error() const { return domain_error_; }
  void clear_domain_error() { domain_error_ = false; }
  std::int64_t evaluations() const { return evaluations_; }

 private:
  // The cell fields of every ghosted cell, one array each (face_kernel.hpp's CellColumns).
  enum class Column { n, u0, u1, u2, T, p, eta, gamma_b, kappa, mu_q, sink, count };
  double* column(Column q) { return &columns_[std::size_t(q) * grid_.ghosted_count()]; }
  const double* column(Column q) const {
    return &columns_[std::size_t(q) * grid_.ghosted_count()];
  }
  // The owned cells' dU/dt, one array per dof, while it is summed.
  double* rate(int v) { return &rates_[std::size_t(v) * grid_.owned_count()]; }

  // Primitive states and coefficients of every ghosted cell from the local vector.
  void fill_cell_states();
  // The same but psi, for a dimension known at compile time; true if a cell was inadmissible.
  template <int D>
  [[gnu::flatten]] bool fill_cell_states_of(const PetscScalar* local);
  // Harmless states in the cells whose (n, T) are not admissible.
  void replace_inadmissible_cells();
  // Adds the divergence of the fluxes along a to the rates of the owned cells.
  void add_flux_divergence(int a, Terms terms);
  // The fluxes of the terms through a row of faces (into row_.flux).
  void row_fluxes(int a, std::size_t first, int count, Terms terms);
  // Adds the cell sources of the terms to every owned cell: the sink I (in E and e), the
  // pressure work and the viscous heating (in e); writes the rates to f.
  template <int D>
  void add_cell_sources(Terms terms, PetscScalar* f);

  const Grid& grid_;
  const GranularGas& gas_;
  FluxScheme scheme_;
  Vec U_local_ = nullptr;
  CellColumns cells_;
  std::vector<double> columns_;  // Column::count x ghosted cells
  std::vector<double> conserved_;  // dof x ghosted cells
  std::vector<double> rates_;    // dof x owned cells
  std::vector<double> row_flux_;  // max_dof x faces of a row
  FaceRow row_;
  EulerRowKernel euler_[max_dimension] = {};
  DissipativeRowKernel dissipative_[max_dimension] = {};
  bool domain_error_ = false;
  Terms ts_terms_ = Terms::all;
  std::int64_t evaluations_ = 0;
};

}  // namespace freecool::hydro
