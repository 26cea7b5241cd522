// OUT/sweep.h5 of a sweep: every point's parameters and classification over time (/points),
// the state probabilities of each grid point over its realisations (/grid), and the
// transition lines of the paper's two phase diagrams (/lines, stability/lines.hpp). Written
// from the points' comparison.h5 files alone, so it is the same whichever rank or task ran a
// point, and in whatever order. Each point's states are decided again at collection from the
// spectra its comparison.h5 stores (reclassification.hpp) with the criteria given here, so a
// finished sweep can be classified with other criteria without rerunning it; with the
// defaults they are the states its comparison.h5 holds. A point's summary is its persistent
// history (state_history.hpp): the sequence, the final state, and the state when T_g first
// falls below each of the sweep's temperature lines ([diagram] temperatures).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "comparisons/classification.hpp"
#include "comparisons/sweep_spec.hpp"

namespace freecool::comparisons {

// The states in the order of the /grid probability datasets.
inline constexpr std::array<const char*, 4> sweep_states = {"HC", "CL", "SS", "SB"};

// A grid point's realisations: how many, how many have a state (finished, and persisted
// or reached the line), and the fraction of those in each of sweep_states (0 when none).
struct StateProbabilities {
  std::size_t realisations = 0, classified = 0;
  std::array<double, 4> probability{};
  std::string most_probable = "none";  // ties: the earlier in sweep_states
};

// Counts `labels` (one per realisation; "none" for one without a state).
StateProbabilities state_probabilities(const std::vector<std::string>& labels);

// Writes OUT/sweep.h5 (committed atomically) to `result_file` from
// OUT/points/<name>/comparison.h5, the states decided with `criteria`.
void write_sweep_file(const std::filesystem::path& result_file, const SweepSpec& spec,
                      const std::filesystem::path& points_dir, int ranks,
                      const ClassificationCriteria& criteria = {});

}  // namespace freecool::comparisons
