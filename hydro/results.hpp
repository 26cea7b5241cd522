// The result files of a hydro run (interface.md): DIR/hydro.h5 with /timeseries (and a
// description of each derived quantity), /fields/NNNN with the grid, /solver, /performance;
// and DIR/hydro.xdmf, which opens the field series in ParaView.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

// The /solver and /performance part of hydro.h5.
struct SolverReport {
  std::string ts_type, limiter, riemann_solver;
  std::int64_t steps = 0, rejected_steps = 0, rhs_evaluations = 0;
  int mpi_ranks = 1;
  std::string stop_reason;
  double wall_seconds = 0.0;
};

// Serial (rank 0): writes out_dir/hydro.h5 (committed atomically) and out_dir/hydro.xdmf.
void write_results(const std::filesystem::path& out_dir, const Case& run_case, const Grid& grid,
                   const Timeseries& series, const std::vector<Snapshot>& snapshots,
                   const SolverReport& report);

}  // namespace freecool::hydro
