// Running a sweep (sweep_spec.hpp holds the file and its points): every point is a `freecool
// compare` run (particles + analysis, hydro optional) in OUT/points/<name>/, on the point's
// case written to OUT/points/<name>/point.toml, its output kept in OUT/points/<name>/compare.log.
// Under MPI, rank 0 hands out the points as ranks become free (point_scheduler.hpp); one point
// alone runs with `--point I` (a Slurm array task), each point folder locked on its own
// (core/run_lock.hpp). Resumable: a point whose comparison.h5 exists and stores the point's
// case now is finished (that file is committed atomically, so a killed point is simply run
// again). Rank 0 then collects every point into OUT/sweep.h5 (sweep_collect.hpp) and draws the
// paper's two phase diagrams (comparisons/report/phase_diagram.py).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "comparisons/classification.hpp"
#include "comparisons/sweep_spec.hpp"

namespace freecool::comparisons {

struct SweepOutcome {
  std::size_t points = 0, finished_before = 0, run_here = 0, failed_here = 0;
  std::filesystem::path result_file;  // rank 0: OUT/sweep.h5
};

// How rank 0 collects: the criteria its states are decided with (from each point's stored
// spectra, sweep_collect.hpp), and where sweep.h5 goes (empty: OUT/sweep.h5; the figures go
// beside it), so that a finished sweep can be classified again elsewhere, leaving it as it is.
struct CollectOptions {
  ClassificationCriteria criteria{};
  std::filesystem::path result_file;
};

// Runs the sweep on this rank of MPI_COMM_WORLD (MPI must be initialised), then rank 0
// collects and draws. `draw` = false skips the Python figures (sweep.h5 is still written).
// `run_points` = false only collects what has finished (`--collect`).
SweepOutcome run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool draw,
                       bool run_points = true, const CollectOptions& collect = {});

// Runs point `index` alone (no MPI), in its folder under OUT/points locked for the run
// (InputError if another run holds it); returns the outcome of this one point. A finished
// point is not run again.
SweepOutcome run_sweep_point(const SweepSpec& spec, const std::filesystem::path& out_dir,
                             std::size_t index);

// One line per point: index, folder, its keys and, if given, what `needs` says of it (the
// command adds the memory and a rough time, from modules this library does not link).
std::string list_points(const SweepSpec& spec,
                        const std::function<std::string(const SweepPoint&)>& needs = {});

}  // namespace freecool::comparisons
