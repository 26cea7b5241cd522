// The hydro grid from the physics (hydro.cells = "auto"): cells of hydro.mean_free_paths_per_cell
// Enskog mean free paths (core/kinetic.hpp) that still resolve the shortest unstable wavelength
// of the linear theory (stability/linear.hpp) over the run. The rule is in hydro/README.md.
// Here, not in hydro/, because the hydro never uses stability/ (ARCHITECTURE.md).
#pragma once

#include <string>

#include "core/case.hpp"

namespace freecool::comparisons {

// Cells per shortest unstable wavelength that "auto" keeps at least (a second-order scheme
// gets a mode's growth rate within a few percent from about this many).
inline constexpr int cells_per_unstable_wavelength = 8;

struct HydroGrid {
  int cells = 0;                     // per direction
  double mean_free_path = 0.0;       // Enskog lambda at the case's packing fraction
  double cell_size = 0.0;            // L / cells
  double unstable_wavelength = 0.0;  // 2 pi / k_c, largest k_c over the run; L if none fits
  bool limited_by_instability = false;  // the wavelength, not the mean free path, set cells
  std::string description() const;      // one line for stderr
};

// The grid "auto" gives for `run_case` (its hydro.cells value is ignored). Throws InputError
// when the grid would need more than 4096 cells per direction.
HydroGrid auto_hydro_grid(const Case& run_case);

// `run_case` with hydro.cells = "auto" replaced by auto_hydro_grid's count (unchanged
// otherwise), so every stage and the result file see the same integer.
Case with_resolved_cells(const Case& run_case);

}  // namespace freecool::comparisons
