// comparison.h5, the result of `freecool compare`: the analysis of one case's particles,
// hydro and theory (names listed in comparisons/README.md "comparison.h5"; read by
// report/make_report.py, report/phase_diagram.py and the sweep). The one writer of that file.
#pragma once

#include <filesystem>
#include <vector>

#include "comparisons/analysis.hpp"
#include "comparisons/cooling_comparison.hpp"
#include "comparisons/energy_bump.hpp"
#include "comparisons/equal_resolution.hpp"
#include "comparisons/state_history.hpp"
#include "core/case.hpp"

namespace freecool::comparisons {

struct ComparisonResults {
  std::vector<SampleAnalysis> particles;  // one per particle snapshot, by tau
  std::vector<SampleAnalysis> hydro;      // one per hydro field sample; empty without hydro
  LinearPrediction prediction;
  CoolingComparison cooling;
  KurtosisSeries kurtosis;
  EnergySeries energy;                    // particles' energies, pressure, kinetic-energy bump
  OnsetTimes onset;
  EqualResolution equal_resolution;       // particles at the hydro's resolution; empty without hydro
  AnalysisOptions analysis;               // the criteria and cluster contact distance used
  StateHistory particle_history;  // of results.particles' states (state_history.hpp)
  StateHistory hydro_history;     // of results.hydro's; empty without hydro
  double analysis_seconds = 0.0;
};

// Writes `file` (under its .partial name until complete; core/h5.hpp) with the case text
// and the case's system as root attributes; the states at the T_g lines are those at the
// case's stability.temperatures.
void write_comparison_file(const std::filesystem::path& file, const Case& run_case,
                           const ComparisonResults& results);

}  // namespace freecool::comparisons
