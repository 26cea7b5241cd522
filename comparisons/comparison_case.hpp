// The cases a comparison runs, resolved once: the user's case (file + --set) with the
// snapshot times of the analysis clock added as output.snapshots_tau. Every stage runs on it
// (DIR/case.toml); hydro on the same case started from the coarse-grained particle state
// (hydro.initial = "file", DIR/hydro_case.toml).
#pragma once

#include <filesystem>
#include <vector>

#include "core/case.hpp"

namespace freecool::comparisons {

// Where the analysis clock ends: run.stop_tau, else the tau at which the mean-field cooling
// (stability/cooling.hpp, what the theory stage integrates) meets the case's stop condition.
double analysis_clock_end(const Case& user_case);

// The case's own snapshot times and the analysis clock (tau = 0, then `per_decade` per decade
// from output.first_tau, core/clock.hpp) up to `end_tau`, sorted; each rounded to 9
// significant digits, which keeps case.toml readable and is far below any time resolution of
// the analysis.
std::vector<double> analysis_snapshot_taus(const Case& user_case, int per_decade, double end_tau);

// Throws InputError naming the key if `compare` cannot run this case to the end: not a
// cooling gas (restitution < 1), or a transport set the analysis and hydro do not have in its
// dimension (stability/analysis.hpp base_state). Checked before any stage runs.
void require_comparable(const Case& user_case);

// Throws InputError naming hydro.initial if the hydro cannot run alone from the case: a
// "homogeneous" start has nothing to grow against (its classification is from growth over the
// first sample), so the hydro alone needs "random", "mode" or "file".
void require_hydro_start(const Case& user_case);

// The user's case with those snapshot times and hydro.cells = "auto" resolved to its count
// (hydro_grid.hpp).
Case comparison_case(const Case& user_case, int snapshots_per_decade);

// The comparison case with hydro started from the fields in `initial_file` (which must exist).
Case hydro_case(const Case& comparison_case, const std::filesystem::path& initial_file);

}  // namespace freecool::comparisons
