// `freecool compare CASE`: one case run three ways and laid side by side. The case is
// resolved once (file + --set + the analysis snapshot times, comparison_case.hpp) and written
// to DIR/case.toml; every stage is `freecool <stage> DIR/case.toml` as a child process. The
// story of a run:
//   1. theory     - mean-field cooling (freecool theory -> theory.h5);
//   2. stability  - r_c, k's and lines (freecool stability -> stability.h5);
//   3. particles  - the event-driven truth, with snapshots at tau = 0 and on a log clock;
//   4. coarse-grain the tau = 0 snapshot onto the hydro grid -> hydro_initial.h5 (its noise
//                   optionally scaled, initial_perturbation.hpp);
//   5. hydro      - started from those fields (DIR/hydro_case.toml: hydro.initial = "file");
//   6. analysis   - structure factors, clusters and their shapes, states of particles and
//                   hydro, the linear prediction, onset times, cooling deviations, the
//                   particles' energies and pressure with the kinetic-energy bump, the
//                   particles coarse-grained as the hydro's start against the hydro fields
//                   (S(k) and density PDFs at equal resolution, equal_resolution.hpp);
//   7. write      - comparison.h5 (comparison_file.hpp);
//   8. report     - report/index.html (comparisons/report/make_report.py, figures embedded).
// With the hydro alone (--no-particles) stages 3 and 4 are skipped: hydro runs on DIR/case.toml
// from the case's own hydro.initial (not "homogeneous"), the analysis classifies the hydro
// fields alone (growth against the first sample), comparison.h5 holds the hydro's groups
// only, and no report is drawn (it lays the hydro beside the particles).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "comparisons/analysis.hpp"
#include "comparisons/state_history.hpp"

namespace freecool::comparisons {

struct CompareOptions {
  Case user_case;                      // the case file with its --set overrides
  std::filesystem::path out_dir;       // empty: runs/<case stem>/
  bool run_hydro = true;
  bool run_particles = true;           // false: the hydro alone (run_hydro must be true)
  bool run_stability = true;
  bool write_report = true;
  bool reuse = false;                  // keep stage results that already exist in out_dir
  int snapshots_per_decade = 5;        // analysis clock in tau (plus tau = 0)
  double smoothing_particles = 20.0;   // Gaussian width chosen to hold this many particles
  double perturbation_scale = 1.0;     // the hydro start's deviation from homogeneity times this
  std::vector<std::string> hydro_petsc_args;
  AnalysisOptions analysis{};          // filled by default_analysis_options when grid = 0
  bool quiet = false;
};

struct CompareSummary {
  std::filesystem::path directory, comparison_file, report_file;
  std::vector<double> tau;
  std::vector<CoolingState> states;    // particles, per snapshot (the hydro's without particles)
  StateHistory history;                // of those states (state_history.hpp)
  double hydro_temperature_deviation = -1.0;   // max |T_hydro/T_particles - 1| while HC
  double theory_temperature_deviation = -1.0;  // max |T_theory/T_particles - 1| while HC
};

CompareSummary run_comparison(const CompareOptions& options);

// Gaussian smoothing length for coarse-graining N particles in a box so that one kernel holds
// about `particles_per_kernel` particles (2D: n 4 pi s^2; 3D: n (4 pi)^(3/2) s^3, the
// effective sample sizes of a Gaussian-weighted mean), and at least one cell.
double smoothing_length_for(int dimension, double number_density, double cell_size,
                            double particles_per_kernel);

// The report step alone (also used by the sweep for its phase diagrams): runs
// `PYTHON SCRIPT ARGS...` with the interpreter, script folder and freecool Python package of
// python_environment.hpp.
void run_report_script(const std::string& script_name, const std::vector<std::string>& arguments);

}  // namespace freecool::comparisons
