// Step control of the explicit integration: one PETSc TS step toward a sample time with the
// step set from the CFL bound, the inspection of the new state (admissible, no cell's n or T
// falling tenfold, the next stable rate, the total sink, the mean temperature), and the retry
// with half the step after a failure. Keeps the run's counters and energy budget.
#pragma once

#include <petscts.h>

#include <cstdint>
#include <string>

#include "core/case.hpp"
#include "hydro/equations.hpp"
#include "hydro/grid.hpp"
#include "hydro/right_hand_side.hpp"

namespace freecool::hydro {

// Everything the step loop carries from one step to the next.
struct StepState {
  double time = 0.0;
  double max_rate = 0.0;     // max over cells of the explicit rate (1/time)
  double step_shrink = 1.0;  // < 1 after rejected steps
  double energy_dissipated = 0.0;  // trapezoid integral of the total sink
  double sink_total = 0.0;         // sum I dV of the current state
  double collisions = 0.0;         // integral of the Enskog frequency at the mean T
  double mean_temperature = 1.0;
  std::int64_t steps = 0, rejected = 0;
};

// A state after a step, reduced over all ranks.
struct Inspection {
  bool admissible = true;
  double sink_total = 0.0, max_rate = 0.0, mean_temperature = 1.0;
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
  const Case& run_case_;
  const Grid& grid_;
  const GranularGas& gas_;
  RightHandSide& rhs_;
  TS ts_ = nullptr;
  Vec U_ = nullptr, U_previous_ = nullptr;
  StepState state_;
};

}  // namespace freecool::hydro
