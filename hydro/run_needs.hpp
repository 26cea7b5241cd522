// What a hydro run needs of the machine, estimated at load from the case: its memory (about
// 21 doubles per cell and field: the state, the Runge-Kutta stages, ghosted copies, fluxes and
// sampling buffers, plus ~50 MB of program and libraries per rank) and the size of one
// checkpoint (the state). Calibrated on peak RSS (/usr/bin/time -v) of 256^2 and 1024^2 cells
// in 2D and 32^3 and 96^3 in 3D: 673 and 840 bytes per cell (168 per cell and field).
#pragma once

#include <filesystem>

#include "core/case.hpp"

namespace freecool::hydro {

struct RunNeeds {
  double memory_bytes = 0.0;      // all ranks together, besides their ~50 MB each
  double checkpoint_bytes = 0.0;  // one DIR/hydro.checkpoint.h5
};

RunNeeds estimate_run_needs(const Case& c);

// Collective over PETSC_COMM_WORLD: refuses (InputError, exit 2) a case whose share of memory
// on rank 0's node exceeds what that node has available (naming hydro.cells), or whose first
// checkpoint does not fit in the free space of `out`, before any work is done.
void require_run_fits(const Case& c, const std::filesystem::path& out);

}  // namespace freecool::hydro
