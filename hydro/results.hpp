// The result files of a hydro run (interface.md): DIR/hydro.h5 with /timeseries (and a
// description of each derived quantity), /fields/NNNN with the grid, /solver, /performance,
// written as the run goes; and DIR/hydro.xdmf, which opens the field series in ParaView.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/h5.hpp"
#include "core/time_series.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

// The /solver and /performance part of hydro.h5.
struct SolverReport {
  std::string ts_type, limiter, riemann_solver, diffusion, energy;
  std::int64_t steps = 0, rejected_steps = 0, rhs_evaluations = 0;
  int mpi_ranks = 1;
  std::string stop_reason;
  double wall_seconds = 0.0;
};

// DIR/hydro.h5 written as the run goes, collectively by every rank of PETSC_COMM_WORLD (each
// call on every rank; the time series and attributes are rank 0's, each rank writes its own
// cells of the fields): under hydro.h5.partial, each sample's
// row appended to /timeseries and each snapshot's fields written to /fields/NNNN when taken
// (core/time_series.hpp, core/snapshots.hpp); finish() adds the grid, /solver and
// /performance, commits the file and writes DIR/hydro.xdmf.
class ResultFile {
 public:
  static ResultFile create(const std::filesystem::path& out_dir, const Case& run_case);
  // The file as a checkpoint recorded it: its first `samples` rows and snapshots 0 ..
  // snapshots - 1 (a committed hydro.h5 is continued as a copy, replaced at finish()).
  // Throws InputError if it holds fewer.
  static ResultFile reopen(const std::filesystem::path& out_dir, const Case& run_case,
                           std::size_t samples, std::size_t snapshots);

  Timeseries read_series() const;          // the rows in the file
  void append(const Timeseries& series);   // writes the rows not yet written
  void add_snapshot(const Snapshot& snapshot);
  std::size_t samples() const { return series_.rows(); }
  void finish(const Grid& grid, const SolverReport& report);
  // After a failed write: the file stays open until exit, never closed (write_failure.hpp).
  void abandon();

 private:
  ResultFile(const std::filesystem::path& out_dir, const Case& run_case, h5::File file);
  std::filesystem::path out_dir_;
  const Case* case_;
  std::optional<h5::File> file_;
  output::SeriesAppender<Timeseries> series_;
  std::vector<Snapshot> snapshot_times_;  // index, time, tau (no fields) for the XDMF
};

// Collective over PETSC_COMM_WORLD: every rank reopens the result file of a resumed run (see
// ResultFile::reopen) and holds rank 0's time series. Throws InputError on every rank if
// the file does not hold what the checkpoint recorded.
std::optional<ResultFile> reopen_results(const std::filesystem::path& out_dir,
                                         const Case& run_case, std::size_t samples,
                                         std::size_t snapshots, Timeseries& series);

}  // namespace freecool::hydro
