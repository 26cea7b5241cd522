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

}  // namespace

Stepper::Stepper(const Case& run_case, const Grid& grid, const GranularGas& gas,
                 RightHandSide& rhs)
    : run_case_(run_case), grid_(grid), gas_(gas), rhs_(rhs) {
  check(DMCreateGlobalVector(grid_.dm(), &U_), "DMCreateGlobalVector");
  check(VecDuplicate(U_, &U_previous_), "VecDuplicate");
  check(TSCreate(PETSC_COMM_WORLD, &ts_), "TSCreate");
  check(TSSetDM(ts_, grid_.dm()), "TSSetDM");
  check(TSSetProblemType(ts_, TS_NONLINEAR), "TSSetProblemType");
  check(TSSetType(ts_, TSSSP), "TSSetType");
  // Third-order strong-stability-preserving RK with 4 stages (SSP coefficient 2).
  check(TSSSPSetType(ts_, TSSSPRKS3), "TSSSPSetType");
  check(TSSSPSetNumStages(ts_, 4), "TSSSPSetNumStages");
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
  double local_rate = 0.0;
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
    const double rate = speed + 2.0 * cell.diffusivity * inverse_h2 +
                        cell.sink / (0.5 * dimension * cell.n * cell.T);
    local_rate = std::max(local_rate, rate);
    local[0] += cell.sink;
    local[1] += cell.n * cell.T;
    local[2] += cell.n;
  }
  check(VecRestoreArrayRead(U, &u), "VecRestoreArrayRead");
  if (previous) check(VecRestoreArrayRead(previous, &old), "VecRestoreArrayRead");
  double total[6], rate = 0.0;
  MPI_Allreduce(local, total, 6, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Allreduce(&local_rate, &rate, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  Inspection result;
  result.admissible = total[3] == 0.0 && total[5] == 0.0;
  result.inadmissible_cells = std::int64_t(total[3]);
  result.inadmissible_stages = total[5] > 0.0;
  result.sink_total = total[0] * grid_.cell_volume();
  result.max_rate = rate;
  result.mean_temperature = total[2] > 0.0 ? total[1] / total[2] : 0.0;
  result.checkpoint_due = total[4] > 0.0;
  return result;
}

Stepper::Step Stepper::advance(double t_limit, bool checkpoint_wanted) {
  StepState& s = state_;
  double dt = s.step_shrink * run_case_.hydro.cfl / s.max_rate;
  const double remaining = t_limit - s.time;
  bool hits_limit = false;
  if (dt >= remaining) {
    dt = remaining;
    hits_limit = true;
  } else if (dt > 0.5 * remaining) {
    dt = 0.5 * remaining;  // two even steps instead of a long one and a sliver
  }
  check(VecCopy(U_, U_previous_), "VecCopy");
  rhs_.clear_domain_error();
  check(TSSetTime(ts_, s.time), "TSSetTime");
  check(TSSetTimeStep(ts_, dt), "TSSetTimeStep");
  check(TSStep(ts_), "TSStep");
  TSConvergedReason reason;
  check(TSGetConvergedReason(ts_, &reason), "TSGetConvergedReason");
  const bool failed = reason < 0;
  if (failed) check(TSSetConvergedReason(ts_, TS_CONVERGED_ITERATING), "TSSetConvergedReason");
  PetscReal t_after;
  check(TSGetTime(ts_, &t_after), "TSGetTime");
  const Inspection inspection = inspect(U_, rhs_.domain_error(), U_previous_, checkpoint_wanted);
  if (failed || !inspection.admissible) {
    check(VecCopy(U_previous_, U_), "VecCopy");
    check(TSSetTime(ts_, s.time), "TSSetTime");
    ++s.rejected;
    s.step_shrink *= 0.5;
    if (s.step_shrink < std::ldexp(1.0, -30))
      throw std::runtime_error(fmt::format(
          "hydro: positivity lost at t = {:.6g} (tau = {:.6g}): even a step 2^-30 times the "
          "CFL step makes the density or temperature non-positive, or drops one of them "
          "tenfold in a cell (or nu >= {}); the run "
          "stops ({} cells inadmissible after the last try{}). Try a smaller hydro.cfl, "
          "more cells, or -hydro_limiter minmod.",
          s.time, tau_of(run_case_, s.time), packing_fraction_limit,
          inspection.inadmissible_cells,
          inspection.inadmissible_stages ? ", and in its stages" : ""));
    return {false, false};
  }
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
  s.max_rate = inspection.max_rate;
  s.mean_temperature = inspection.mean_temperature;
  s.step_shrink = std::min(1.0, s.step_shrink * 1.25);
  ++s.steps;
  return {true, inspection.checkpoint_due};
}

}  // namespace freecool::hydro
