// Phase-diagram sweeps (`freecool sweep SWEEP.toml`): a grid over restitution r and step
// height phi (optionally N, nu, D, well width omega) around a base case; every point is a `freecool compare`
// run (particles + analysis, hydro optional) in OUT/points/<name>/, on the point's case
// resolved once and written to OUT/points/<name>/point.toml, its output kept in
// OUT/points/<name>/compare.log. Every option and every point's case is checked at load,
// before any point runs. Distributed over MPI
// ranks (one point per rank at a time, point i of the unfinished list on rank i mod P),
// resumable (a point whose comparison.h5 exists and stores the point's case now is finished:
// that file is committed atomically, so a killed point is simply run again; one of another
// case is removed and run again). Rank 0 collects every point's state
// classes over time into OUT/sweep.h5 and draws the paper's two phase diagrams
// (comparisons/report/phase_diagram.py): r-phi with the lines phi_c = Gamma*_c(r) T_g at the
// given T_g, and r-Gamma* with the lines for the given r_c (stability/lines.hpp).
//
// Sweep file keys (all but `case`, `restitution`, `phi` optional):
//   case = "../demo.toml"             base case, relative to the sweep file
//   restitution = [0.6, 0.9, 0.99]    phi = [-1e-4, 0.0, 1e-4]
//   particles = [...]  packing_fraction = [...]  dimension = [...]  width = [...]
//                                     (particles, dimension: integers; no axis repeats a value)
//   set = ["run.stop_tau=10"]         --set overrides for every point
//   hydro = false                     run hydro at every point too
//   snapshots_per_decade = 5
//   [diagram] critical_restitution = 0.97 (0: the theory's shear r_c of the base case),
//             gamma_critical_restitutions = [0.9, 0.6], temperatures = [1e-3, 1e-4, 1e-5] (> 0)
//   [quick]   any of the top-level keys above, replacing them under --quick
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::comparisons {

struct SweepPoint {
  std::size_t index = 0;
  std::string name;  // folder name, e.g. 0003_r0.9_phi-0.0001
  int dimension = 2;
  std::int64_t particles = 0;
  double packing_fraction = 0.0, restitution = 0.0, phi = 0.0, width = 1.5;
  Case run_case;  // the base case with the sweep's `set` and this point's values as keys
};

struct SweepSpec {
  std::filesystem::path sweep_file, base_case;
  std::string text;  // the sweep file, stored in sweep.h5
  std::vector<SweepPoint> points;
  bool hydro = false;
  int snapshots_per_decade = 5;
  double critical_restitution = 0.0;  // r-phi lines; 0 = theory
  std::vector<double> gamma_critical_restitutions = {0.9, 0.6};
  std::vector<double> temperatures = {1e-3, 1e-4, 1e-5};
};

// Parses and validates a sweep file and every point's case, including what compare checks
// before it runs (InputError naming the key, or the point, for bad input); `quick` applies
// its [quick] table.
SweepSpec load_sweep(const std::filesystem::path& file, bool quick);

struct SweepOutcome {
  std::size_t points = 0, finished_before = 0, run_here = 0, failed_here = 0;
  std::filesystem::path result_file;  // rank 0: OUT/sweep.h5
};

// Runs the sweep on this rank of MPI_COMM_WORLD (MPI must be initialised), then rank 0
// collects and draws. `draw` = false skips the Python figures (sweep.h5 is still written).
SweepOutcome run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool draw);

}  // namespace freecool::comparisons
