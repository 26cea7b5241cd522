// The history of a run's states (classification.hpp decides one per sample): which states
// persist, the persistent state at every sample, the sequence of persistent states
// (e.g. HC>SS>CL>HC), the final one, and the state when the granular temperature first falls
// below each of the paper's T_g lines (its phase-diagram figure draws phi_c = Gamma*_c T_g for
// T_g = 1e-3, 1e-4, 1e-5).
//
// Persistence: a run of consecutive samples in one state counts once it spans at least
// `persistence_decades` of tau, log10(tau_last / tau_first) (samples at tau <= 0 sit at the
// first positive tau: they add no span). Then the persistent state becomes that state from
// the first sample of the run on (dated back: the state held from there). Samples of runs that
// do not persist keep the persistent state before them: a flicker never counts, a transient
// cluster phase that holds long enough does, and a state that begins too near the end of the
// run to be confirmed is not counted. Before the first persistent run there is no persistent
// state (std::nullopt, "none").
//
// Default 0.25 decade: in Haff's regime T_g ~ tau^-2, so a quarter decade of tau is T_g falling
// by 10^0.5 ~ 3.2, half the spacing of the paper's T_g lines (a decade of T_g apart), so a
// state that holds between two lines is resolved; and it is 2D/(1 - r^2) ln(10^0.25) = 0.58
// 2D/(1 - r^2) collisions per particle (3.6 at r = 0.6, 116 at r = 0.99 in 2D), many collision
// times. A single sample spans nothing, so it never counts; at 4 (5) snapshots per decade a
// state must hold in 2 (3) consecutive samples.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "comparisons/classification.hpp"

namespace freecool::comparisons {

using PersistentState = std::optional<CoolingState>;  // nullopt: none persisted yet

std::string persistent_label(const PersistentState& state);  // "HC", ..., or "none"

// How developed a state is: HC 0 < SS 1 < CL = SB 2 (the shear mode grows first and turns into
// clusters or bands: McNamara & Young 1996; the paper's snapshot figures).
int development(CoolingState state);

struct StateHistory {
  std::vector<PersistentState> persistent;  // per sample
  std::vector<CoolingState> sequence;       // the persistent states in order, each != the last
  std::vector<double> sequence_tau;         // the tau at which each entry of sequence began
  PersistentState final_state;              // of the last sample

  // "HC>CL>HC" ("none" when nothing persisted).
  std::string sequence_text() const;
  // Whether the sequence went through a state more developed than its final one (HC>CL>HC,
  // CL>SS): a transient structure that the run left again.
  bool transient() const;
};

// `tau` ascending, one state per sample; persistence_decades >= 0 (0: every run counts).
StateHistory state_history(const std::vector<double>& tau, const std::vector<CoolingState>& states,
                           double persistence_decades = default_persistence_decades);

// The first sample at which T_g < temperature, and the persistent state there; tau = -1 and
// state none when T_g never falls below it within the run.
struct TemperatureCrossing {
  double temperature = 0.0;
  double tau = -1.0;
  PersistentState state;
};
std::vector<TemperatureCrossing> states_at_temperatures(
    const std::vector<double>& tau, const std::vector<double>& granular_temperature,
    const StateHistory& history, const std::vector<double>& temperatures);

}  // namespace freecool::comparisons
