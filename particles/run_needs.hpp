// What a particle run needs of the machine, estimated at load from the case alone: its peak
// memory (the engine's records, schedule, cells, lists and queue, and the checkpoint's two
// buffers while it is written) and the size of one checkpoint. Calibrated on peak RSS
// (/usr/bin/time -v) and checkpoint sizes at N = 2e5 and 8e5, nu = 0.05 and 0.3, 2D and 3D:
// within 10% there; 3D costs more at high density, where the engine keeps neighbour lists.
#pragma once

#include <filesystem>

#include "core/case.hpp"

namespace freecool::particles {

struct RunNeeds {
  double memory_bytes = 0.0;      // peak resident memory of the run
  double checkpoint_bytes = 0.0;  // one DIR/particles.checkpoint
};

RunNeeds estimate_run_needs(const Case& c);

// Refuses (InputError, exit 2) a case whose estimated memory exceeds what the machine has
// available (naming system.particles), or whose first checkpoint does not fit in the free
// space of `out` (an existing folder), before any work is done.
void require_run_fits(const Case& c, const std::filesystem::path& out);

}  // namespace freecool::particles
