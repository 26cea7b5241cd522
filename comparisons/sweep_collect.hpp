// OUT/sweep.h5 of a sweep: every point's parameters and classification over time (/points),
// the state probabilities of each grid point over its realisations (/grid), and the
// transition lines of the paper's two phase diagrams (/lines, stability/lines.hpp). Written
// from the points' comparison.h5 files alone, so it is the same whichever rank or task ran a
// point, and in whatever order.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "comparisons/sweep_spec.hpp"

namespace freecool::comparisons {

// The states in the order of the /grid probability datasets.
inline constexpr std::array<const char*, 4> sweep_states = {"HC", "CL", "SS", "SB"};

// A grid point's realisations: how many finished, and the fraction of those whose dominant
// state is each of sweep_states (0 when none finished).
struct StateProbabilities {
  std::size_t realisations = 0, finished = 0;
  std::array<double, 4> probability{};
  std::string most_probable = "none";  // ties: the earlier in sweep_states
};

// Counts `dominant` (one label per realisation, "none" for an unfinished one).
StateProbabilities state_probabilities(const std::vector<std::string>& dominant);

// Writes OUT/sweep.h5 (committed atomically) from OUT/points/<name>/comparison.h5.
void write_sweep_file(const std::filesystem::path& result_file, const SweepSpec& spec,
                      const std::filesystem::path& points_dir, int ranks);

}  // namespace freecool::comparisons
