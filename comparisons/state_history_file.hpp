// A state history (state_history.hpp) in a result file, the same in comparison.h5
// (/classification, /hydro_classification) and sweep.h5 (/points/<name>): into `group`
//   persistent_state [samples]                       ("none" before any state persisted)
//   sequence/{state, start_tau}                      the persistent states in order, where each began
//   temperature_lines/{granular_temperature, state, crossing_tau}
//                                                    the state at each T_g line (-1, "none": not reached)
//   @state_sequence ("HC>CL>HC"), @final_state, @transient (0/1), @persistence_decades.
// The per-line and per-entry series sit in subgroups so that the group's own series all have
// one length per sample (the time-series groups of core/h5_scales.cpp).
#pragma once

#include <vector>

#include "comparisons/classification.hpp"
#include "comparisons/state_history.hpp"
#include "core/h5.hpp"

namespace freecool::comparisons {

void write_state_history(h5::Group& group, const StateHistory& history,
                         const std::vector<TemperatureCrossing>& crossings,
                         double persistence_decades);

// The criteria the states were decided with, as attributes of `group`: @modes,
// @cluster_threshold, @shear_threshold, @band_threshold (persistence: write_state_history).
void write_criteria_attributes(h5::Group& group, const ClassificationCriteria& criteria);

}  // namespace freecool::comparisons
