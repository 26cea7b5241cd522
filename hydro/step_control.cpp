// Step control of the hydro (see step_control.hpp). The step is
// dt = cfl / max_cells [sum_a (|u_a| + c)/h_a + 2 D_max sum_a 1/h_a^2 + zeta psi],
// halved after a failure and grown back by 1.25 per accepted step.
#include "hydro/step_control.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/kinetic.hpp"
#include "hydro/petsc_support.hpp"
#include "hydro/sample_clock.hpp"

namespace freecool::hydro {

namespace {

// Smallest factor by which one step may reduce n or T in a cell (else the step is retried).
constexpr double minimum_step_ratio = 0.1;

// The fraction of the forward-Euler parabolic limit 1/parabolic_rate an RKL2 super-step
// counts on: the coefficients change with n and T within the step.
constexpr double parabolic_safety = 0.8;

}  // namespace

Diffusion diffusion_from_options() {
  const std::string name = option_string("-hydro_diffusion", "rkl2");
  if (name == "rkl2") return Diffusion::rkl2;
  if (name == "explicit") return Diffusion::explicit_in_ts;
  if (name == "imex") return Diffusion::imex;
  throw InputError(fmt::format("-hydro_diffusion {}: allowed values are \"rkl2\" (default), "
                               "\"imex\" and \"explicit\"",
                               name));
}

std::string to_string(Diffusion diffusion) {
  switch (diffusion) {
    case Diffusion::rkl2: return "rkl2";
    case Diffusion::imex: return "imex";
    default: return "explicit";
  }
}

Stepper::Stepper(const Case& run_case, const Grid& grid, const GranularGas& gas,
                 RightHandSide& rhs)
    : run_case_(run_case), grid_(grid), gas_(gas), rhs_(rhs), diffusion_(diffusion_from_options()) {
  check(DMCreateGlobalVector(grid_.dm(), &U_), "DMCreateGlobalVector");
  if (diffusion_ == Diffusion::rkl2) {
    super_stepper_.emplace(U_);
    rhs_.set_ts_terms(Terms::hyperbolic);
  }
  check(VecDuplicate(U_, &U_previous_), "VecDuplicate");
  check(TSCreate(PETSC_COMM_WORLD, &ts_), "TSCreate");
  check(TSSetDM(ts_, grid_.dm()), "TSSetDM");
  check(TSSetProblemType(ts_, TS_NONLINEAR), "TSSetProblemType");
  if (diffusion_ == Diffusion::imex) {
    set_up_imex();
  } else {
    check(TSSetType(ts_, TSSSP), "TSSetType");
    // Third-order strong-stability-preserving RK with 4 stages (SSP coefficient 2).
    check(TSSSPSetType(ts_, TSSSPRKS3), "TSSSPSetType");
    check(TSSSPSetNumStages(ts_, 4), "TSSSPSetNumStages");
  }
  check(TSSetRHSFunction(ts_, nullptr, &RightHandSide::callback, &rhs_), "TSSetRHSFunction");
  // The step loop is ours (advance()); TS only needs bounds that never bind.
  check(TSSetMaxTime(ts_, 1e300), "TSSetMaxTime");
  check(TSSetMaxSteps(ts_, PETSC_MAX_INT), "TSSetMaxSteps");
  check(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_STEPOVER), "TSSetExactFinalTime");
  check(TSSetTimeStep(ts_, 1e-3), "TSSetTimeStep");
  if (TSSetFromOptions(ts_) != 0)
    throw InputError("the PETSc TS options after '--' were rejected (see PETSc's message above)");
  check(TSSetSolution(ts_, U_), "TSSetSolution");
}

void Stepper::set_up_imex() {
  // Additive Runge-Kutta IMEX (ARKIMEX 2e: second order, L-stable implicit part): the Euler
  // fluxes and the sink explicit (the RHS function), the parabolic terms implicit (the
  // IFunction U_t - P(U)), solved by Jacobian-free Newton-Krylov (GMRES, no preconditioner
  // by default; every -snes_/-ksp_/-pc_ option applies).
  rhs_.set_ts_terms(Terms::hyperbolic);
  check(TSSetType(ts_, TSARKIMEX), "TSSetType");
  check(TSARKIMEXSetType(ts_, TSARKIMEX2E), "TSARKIMEXSetType");
  check(TSSetIFunction(ts_, nullptr, &RightHandSide::implicit_callback, &rhs_), "TSSetIFunction");
  TSAdapt adapt;
  check(TSGetAdapt(ts_, &adapt), "TSGetAdapt");
  check(TSAdaptSetType(adapt, TSADAPTNONE), "TSAdaptSetType");  // the step is ours
  check(TSSetErrorIfStepFails(ts_, PETSC_FALSE), "TSSetErrorIfStepFails");
  SNES snes;
  check(TSGetSNES(ts_, &snes), "TSGetSNES");
  check(SNESSetUseMatrixFree(snes, PETSC_FALSE, PETSC_TRUE), "SNESSetUseMatrixFree");
  KSP ksp;
  check(SNESGetKSP(snes, &ksp), "SNESGetKSP");
  PC pc;
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCNONE), "PCSetType");
}

Stepper::~Stepper() {
  VecDestroy(&U_previous_);
  VecDestroy(&U_);
  TSDestroy(&ts_);
}

std::string Stepper::ts_type() const {
  const char* type = nullptr;
  TSGetType(ts_, &type);
  return type ? type : "unknown";
}

Inspection Stepper::inspect(Vec U, bool rhs_domain_error, Vec previous,
                            bool checkpoint_wanted) const {
  const int dimension = grid_.dimension(), dof = grid_.dof();
  const auto& h = grid_.cell_size();
  const PetscScalar* u;
  const PetscScalar* old = nullptr;
  check(VecGetArrayRead(U, &u), "VecGetArrayRead");
  if (previous) check(VecGetArrayRead(previous, &old), "VecGetArrayRead");
  const std::size_t count = grid_.owned_count();
  // Sums: sink, n T, n, inadmissible cells, checkpoint wanted, inadmissible stages.
  double local[6] = {0, 0, 0, 0, checkpoint_wanted ? 1.0 : 0.0, rhs_domain_error ? 1.0 : 0.0};
  // Max rates: all terms, advection and sink, diffusion; and the largest density.
  double local_rate[4] = {0.0, 0.0, 0.0, 0.0};
  double inverse_h2 = 0.0;
  for (int a = 0; a < dimension; ++a) inverse_h2 += 1.0 / (h[a] * h[a]);
  for (std::size_t c = 0; c < count; ++c) {
    CellState cell;
    if (!gas_.primitive(&u[c * dof], cell)) {
      local[3] += 1.0;
      continue;
    }
    if (old) {
      // A step may not take n or T below a tenth of their values: that only happens where
      // the step is too long for the scheme to stay positive (strong rarefactions), and
      // refusing it keeps the state away from n, T = 0 instead of finding it there.
      CellState before;
      gas_.primitive(&old[c * dof], before);
      if (cell.n < minimum_step_ratio * before.n || cell.T < minimum_step_ratio * before.T) {
        local[3] += 1.0;
        continue;
      }
    }
    gas_.fill(cell);
    double speed = 0.0;
    for (int a = 0; a < dimension; ++a) speed += (std::abs(cell.u[a]) + cell.c) / h[a];
    // Explicit bound: advection + diffusion + the sink's own rate, per cell.
    const double hyperbolic = speed + cell.sink / (0.5 * dimension * cell.n * cell.T);
    const double parabolic = 2.0 * cell.diffusivity * inverse_h2;
    local_rate[0] = std::max(local_rate[0], hyperbolic + parabolic);
    local_rate[1] = std::max(local_rate[1], hyperbolic);
    local_rate[2] = std::max(local_rate[2], parabolic);
    local_rate[3] = std::max(local_rate[3], cell.n);
    local[0] += cell.sink;
    local[1] += cell.n * cell.T;
    local[2] += cell.n;
  }
  check(VecRestoreArrayRead(U, &u), "VecRestoreArrayRead");
  if (previous) check(VecRestoreArrayRead(previous, &old), "VecRestoreArrayRead");
  double total[6], rate[4];
  MPI_Allreduce(local, total, 6, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(local_rate, rate, 4, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  Inspection result;
  result.admissible = total[3] == 0.0 && total[5] == 0.0;
  result.inadmissible_cells = std::int64_t(total[3]);
  result.inadmissible_stages = total[5] > 0.0;
  result.sink_total = total[0] * grid_.cell_volume();
  result.max_rate = rate[0];
  result.hyperbolic_rate = rate[1];
  result.parabolic_rate = rate[2];
  result.max_packing_fraction = rate[3] * gas_.particle_volume();
  result.mean_temperature = total[2] > 0.0 ? total[1] / total[2] : 0.0;
  result.checkpoint_due = total[4] > 0.0;
  return result;
}

void Stepper::take_rates(const Inspection& inspection) {
  state_.max_rate = inspection.max_rate;
  state_.hyperbolic_rate = inspection.hyperbolic_rate;
  state_.parabolic_rate = inspection.parabolic_rate;
  state_.max_packing_fraction = inspection.max_packing_fraction;
}

double Stepper::step_length(double t_limit, bool& hits_limit) const {
  const StepState& s = state_;
  const double rate = diffusion_ == Diffusion::explicit_in_ts ? s.max_rate : s.hyperbolic_rate;
  double dt = s.step_shrink * run_case_.hydro.cfl / rate;
  const double remaining = t_limit - s.time;
  hits_limit = false;
  if (dt >= remaining) {
    dt = remaining;
    hits_limit = true;
  } else if (dt > 0.5 * remaining) {
    dt = 0.5 * remaining;  // two even steps instead of a long one and a sliver
  }
  return dt;
}

void Stepper::parabolic_substep(double dt) {
  // The rate is the state's at the start of the step; shrinking after a rejection
  // (step_shrink) shortens the explicit limit counted on as well.
  const double limit = parabolic_safety * state_.step_shrink / state_.parabolic_rate;
  const int stages = state_.parabolic_rate > 0.0 ? rkl2_stages(dt, limit) : 0;
  if (stages == 0) return;  // no gradients anywhere: nothing diffuses
  state_.parabolic_stages += stages;
  super_stepper_->step(U_, dt, stages,
                       [this](Vec U, Vec F) { rhs_.evaluate(U, F, Terms::parabolic); });
}

void Stepper::synchronise_internal_energy() {
  PetscScalar* u;
  check(VecGetArray(U_, &u), "VecGetArray");
  const int dof = grid_.dof();
  for (std::size_t c = 0; c < grid_.owned_count(); ++c) gas_.synchronise(&u[c * dof]);
  check(VecRestoreArray(U_, &u), "VecRestoreArray");
}

void Stepper::reject(const Inspection& inspection) {
  StepState& s = state_;
  check(VecCopy(U_previous_, U_), "VecCopy");
  check(TSSetTime(ts_, s.time), "TSSetTime");
  ++s.rejected;
  s.step_shrink *= 0.5;
  if (s.step_shrink < std::ldexp(1.0, -30)) fail(inspection);
}

void Stepper::fail(const Inspection& inspection) const {
  const StepState& s = state_;
  PetscReal densest_n = 0.0;
  check(VecStrideMax(U_previous_, 0, nullptr, &densest_n), "VecStrideMax");
  const double densest = densest_n * gas_.particle_volume();
  throw std::runtime_error(fmt::format(
      "hydro: positivity lost at t = {:.6g} (tau = {:.6g}): even a step 2^-30 times the "
      "CFL step makes the density or temperature non-positive, or drops one of them "
      "tenfold in a cell (or nu >= {}); the run stops ({} cells inadmissible after the last "
      "try{}; the densest cell holds nu = {:.4f}). Try a smaller hydro.cfl, more cells, or "
      "-hydro_limiter minmod.",
      s.time, tau_of(run_case_, s.time), packing_fraction_limit, inspection.inadmissible_cells,
      inspection.inadmissible_stages ? ", and in its stages" : "", densest));
}

Stepper::Step Stepper::advance(double t_limit, bool checkpoint_wanted) {
  StepState& s = state_;
  bool hits_limit = false;
  const double dt = step_length(t_limit, hits_limit);
  const double remaining = t_limit - s.time;
  check(VecCopy(U_, U_previous_), "VecCopy");
  rhs_.clear_domain_error();
  const bool split = diffusion_ == Diffusion::rkl2;
  if (split) parabolic_substep(0.5 * dt);
  check(TSSetTime(ts_, s.time), "TSSetTime");
  check(TSSetTimeStep(ts_, dt), "TSSetTimeStep");
  check(TSStep(ts_), "TSStep");
  TSConvergedReason reason;
  check(TSGetConvergedReason(ts_, &reason), "TSGetConvergedReason");
  const bool failed = reason < 0;
  if (failed) check(TSSetConvergedReason(ts_, TS_CONVERGED_ITERATING), "TSSetConvergedReason");
  PetscReal t_after;
  check(TSGetTime(ts_, &t_after), "TSGetTime");
  if (split && !failed) parabolic_substep(0.5 * dt);
  const Inspection inspection = inspect(U_, rhs_.domain_error(), U_previous_, checkpoint_wanted);
  if (failed || !inspection.admissible) {
    reject(inspection);
    return {false, false};
  }
  synchronise_internal_energy();
  const double taken = hits_limit ? remaining : double(t_after) - s.time;
  s.time = hits_limit ? t_limit : double(t_after);
  check(TSSetTime(ts_, s.time), "TSSetTime");
  // Energy budget: trapezoid of the total sink over the step.
  s.energy_dissipated += 0.5 * taken * (s.sink_total + inspection.sink_total);
  const int dimension = grid_.dimension();
  const double nu0 = run_case_.system.packing_fraction;
  s.collisions += 0.5 * taken *
                  (kinetic::enskog_collision_frequency(dimension, nu0, s.mean_temperature) +
                   kinetic::enskog_collision_frequency(dimension, nu0,
                                                       inspection.mean_temperature));
  s.sink_total = inspection.sink_total;
  take_rates(inspection);
  s.mean_temperature = inspection.mean_temperature;
  s.step_shrink = std::min(1.0, s.step_shrink * 1.25);
  ++s.steps;
  return {true, inspection.checkpoint_due};
}

}  // namespace freecool::hydro
