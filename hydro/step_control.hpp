// Step control of the explicit integration: one PETSc TS step toward a sample time with the
// step set from the CFL bound, the inspection of the new state (admissible, no cell's n or T
// falling tenfold, the next stable rate, the total sink, the mean temperature), and the retry
// with half the step after a failure. Keeps the run's counters and energy budget.
#pragma once

#include <petscts.h>

#include <cstdint>
#include <optional>
#include <string>

#include "core/case.hpp"
#include "hydro/equations.hpp"
#include "hydro/grid.hpp"
#include "hydro/right_hand_side.hpp"
#include "hydro/super_time_stepping.hpp"

namespace freecool::hydro {

// How the viscous and heat fluxes are integrated (PETSc option -hydro_diffusion):
// `rkl2` (default): split from the Euler step (Strang: half a parabolic step, the TS step,
// half a parabolic step), each half an RKL2 super-step, so that the step follows the advective
// CFL bound alone; `explicit`: inside the TS step, with the diffusive bound dt ~ h^2 in the
// step (the reference); `imex`: implicit inside an ARKIMEX TS step (Jacobian-free Newton-Krylov),
// the step following the advective bound.
enum class Diffusion { explicit_in_ts, rkl2, imex };
// Throws InputError for an unknown name.
Diffusion diffusion_from_options();
std::string to_string(Diffusion diffusion);

// Everything the step loop carries from one step to the next.
struct StepState {
  double time = 0.0;
  double max_rate = 0.0;     // max over cells of the explicit rate (1/time), all terms
  double hyperbolic_rate = 0.0;  // the same of advection and the sink alone
  double parabolic_rate = 0.0;   // the same of diffusion alone: 2 D_max sum_a 1/h_a^2
  double step_shrink = 1.0;  // < 1 after rejected steps
  double energy_dissipated = 0.0;  // trapezoid integral of the total sink
  double sink_total = 0.0;         // sum I dV of the current state
  double collisions = 0.0;         // integral of the Enskog frequency at the mean T
  double mean_temperature = 1.0;
  double max_packing_fraction = 0.0;  // of the densest cell
  std::int64_t steps = 0, rejected = 0;
  std::int64_t parabolic_stages = 0;  // RKL2 stages taken (accepted and rejected steps)
};

// A state after a step, reduced over all ranks.
struct Inspection {
  bool admissible = true;
  double sink_total = 0.0, max_rate = 0.0, mean_temperature = 1.0;
  double hyperbolic_rate = 0.0, parabolic_rate = 0.0;
  double max_packing_fraction = 0.0;
  bool checkpoint_due = false;
  std::int64_t inadmissible_cells = 0;  // after the step
  bool inadmissible_stages = false;     // in an intermediate stage (or a ghost cell)
};

class Stepper {
 public:
  // Creates the solution vector and the TS (TSSSP rks3, 4 stages, unless the options say
  // otherwise). Throws InputError if PETSc rejects the TS options.
  Stepper(const Case& run_case, const Grid& grid, const GranularGas& gas, RightHandSide& rhs);
  ~Stepper();
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  Vec solution() const { return U_; }
  StepState& state() { return state_; }
  const StepState& state() const { return state_; }
  std::string ts_type() const;
  Diffusion diffusion() const { return diffusion_; }
  // Sets the state's rates from an inspection (at the start of a run or a resume).
  void take_rates(const Inspection& inspection);

  // Collective. `previous`: the state before the step (for the tenfold-drop check), or null.
  // `checkpoint_wanted` (read on rank 0) is reduced with the rest into checkpoint_due.
  Inspection inspect(Vec U, bool rhs_domain_error, Vec previous, bool checkpoint_wanted) const;

  struct Step {
    bool accepted = false;
    bool checkpoint_due = false;
  };
  // One step toward t_limit (ending exactly there if it reaches it). A rejected step is undone
  // and the next is half as long; throws std::runtime_error after 30 halvings.
  Step advance(double t_limit, bool checkpoint_wanted);

 private:
  // The ARKIMEX TS of Diffusion::imex.
  void set_up_imex();
  // The length of the next step: the CFL bound of the terms the TS integrates.
  double step_length(double t_limit, bool& hits_limit) const;
  // Half of a split step: an RKL2 super-step of the parabolic terms over dt.
  void parabolic_substep(double dt);
  // e = E - n|u|^2/2 in every owned cell where that difference is resolved (equations.hpp).
  void synchronise_internal_energy();
  // Undoes a failed step and halves the next; throws after 30 halvings.
  void reject(const Inspection& inspection);
  [[noreturn]] void fail(const Inspection& inspection) const;
  const Case& run_case_;
  const Grid& grid_;
  const GranularGas& gas_;
  RightHandSide& rhs_;
  Diffusion diffusion_;
  TS ts_ = nullptr;
  Vec U_ = nullptr, U_previous_ = nullptr;
  StepState state_;
  std::optional<SuperTimeStepper> super_stepper_;  // with Diffusion::rkl2
};

}  // namespace freecool::hydro
