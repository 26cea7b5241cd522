// The result files of a hydro run (see results.hpp), written collectively over
// PETSC_COMM_WORLD.
#include "hydro/results.hpp"

#include <petscsys.h>

#include <fmt/format.h>

#include "core/h5.hpp"
#include "core/snapshots.hpp"
#include "core/write_failure.hpp"
#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

namespace {

const std::string fields_group = "fields";

void describe_grid(h5::Group& fields, const Grid& grid) {
  const auto& cells = grid.cells();
  const auto& cell_size = grid.cell_size();
  fields.attribute("layout", "natural order, x fastest: index = (z*ny + y)*nx + x; velocity [N x D]");
  fields.attribute("cells", std::vector<double>{double(cells[0]), double(cells[1]),
                                                double(cells[2])});
  fields.attribute("cell_size", std::vector<double>{cell_size[0], cell_size[1], cell_size[2]});
  fields.attribute("box_side", grid.box_side());
}

void write_solver(h5::Group& solver, const Case& run_case, const SolverReport& report) {
  solver.attribute("ts_type", report.ts_type);
  solver.attribute("diffusion", report.diffusion);
  solver.attribute("energy", report.energy);
  solver.attribute("limiter", report.limiter);
  solver.attribute("riemann_solver", report.riemann_solver);
  solver.attribute("transport", run_case.hydro.transport);
  solver.attribute("contact_correlation", "dense (Torquato 1995, capped)");
  solver.attribute("cfl", run_case.hydro.cfl);
  solver.attribute("steps", report.steps);
  solver.attribute("rejected_steps", report.rejected_steps);
  solver.attribute("rhs_evaluations", report.rhs_evaluations);
  solver.attribute("mpi_ranks", report.mpi_ranks);
  solver.attribute("stop_reason", report.stop_reason);
}

}  // namespace

ResultFile::ResultFile(const std::filesystem::path& out_dir, const Case& run_case, h5::File file)
    : out_dir_(out_dir), case_(&run_case) {
  file_.emplace(std::move(file));
}

ResultFile ResultFile::create(const std::filesystem::path& out_dir, const Case& run_case) {
  ResultFile result(out_dir, run_case,
                    h5::File::create(out_dir / "hydro.h5", run_case.text, h5::File::Partial::keep,
                                     PETSC_COMM_WORLD));
  auto series = result.file_->create_group("timeseries");
  result.series_ = output::SeriesAppender<Timeseries>::create(series, timeseries_fields());
  result.file_->create_group(fields_group);
  result.file_->flush();
  return result;
}

ResultFile ResultFile::reopen(const std::filesystem::path& out_dir, const Case& run_case,
                              std::size_t samples, std::size_t snapshots) {
  const auto path = out_dir / "hydro.h5";
  try {
    ResultFile result(out_dir, run_case,
                      h5::File::reopen(path, run_case.text, h5::File::Partial::keep,
                                       PETSC_COMM_WORLD));
    h5::File& file = *result.file_;
    // Checked before anything is cut: a refused resume leaves the file as it was.
    output::require_snapshots(file, fields_group, snapshots);
    auto series = file.open_group("timeseries");
    result.series_ = output::SeriesAppender<Timeseries>::reopen(series, timeseries_fields(), samples);
    output::keep_snapshots(file, fields_group, snapshots);
    for (const char* group : {"solver", "performance"})
      if (file.exists(group)) file.remove(group);
    if (!file.exists(fields_group)) file.create_group(fields_group);
    const auto fields = file.open_group(fields_group);
    for (std::size_t k = 0; k < snapshots; ++k) {
      const auto group = fields.open_group(output::snapshot_name(k));
      result.snapshot_times_.push_back({int(k), group.read_double_attribute("time"),
                                        group.read_double_attribute("tau"), {}});
    }
    file.flush();
    return result;
  } catch (const h5::Error& error) {
    throw InputError(fmt::format("--resume: the result file {}(.partial) does not hold what the "
                                 "checkpoint recorded ({} samples, {} snapshots): {}",
                                 path.string(), samples, snapshots, error.what()));
  }
}

Timeseries ResultFile::read_series() const {
  return timeseries_fields().read(file_->open_group("timeseries"));
}

void ResultFile::append(const Timeseries& series) {
  series_.append(series);
  file_->flush();
}

void ResultFile::add_snapshot(const Snapshot& snapshot) {
  auto group = output::create_snapshot(*file_, fields_group, std::size_t(snapshot.index),
                                       snapshot.time, snapshot.tau);
  write_fields(group, snapshot.fields, snapshot.block);
  file_->flush();
  snapshot_times_.push_back({snapshot.index, snapshot.time, snapshot.tau, {}});
}

void ResultFile::finish(const Grid& grid, const SolverReport& report) {
  auto fields = file_->open_group(fields_group);
  describe_grid(fields, grid);
  auto solver = file_->create_group("solver");
  write_solver(solver, *case_, report);
  auto performance = file_->create_group("performance");
  double wall_seconds = report.wall_seconds;  // rank 0's (the ranks' clocks differ)
  MPI_Bcast(&wall_seconds, 1, MPI_DOUBLE, 0, PETSC_COMM_WORLD);
  performance.attribute("wall_seconds", wall_seconds);
  performance.attribute("cell_updates_per_second",
                        grid.total_cells() * double(report.steps) / wall_seconds);
  series_ = {};  // its datasets closed, so that the commit closes the file on every rank
  file_->commit();
  h5::on_root(file_->access(), [&] {
    h5::write_file_atomically(out_dir_ / "hydro.xdmf",
                              xdmf_text("hydro.h5", snapshot_times_, grid.dimension(),
                                        grid.cells(), grid.cell_size(), case_->dissipative()));
  });
}

void ResultFile::abandon() {
  if (file_) keep_open_until_exit(std::move(*file_));
  file_.reset();
}

std::optional<ResultFile> reopen_results(const std::filesystem::path& out_dir,
                                         const Case& run_case, std::size_t samples,
                                         std::size_t snapshots, Timeseries& series) {
  std::optional<ResultFile> result;
  result.emplace(ResultFile::reopen(out_dir, run_case, samples, snapshots));
  series = result->read_series();
  timeseries_fields().broadcast(series, PETSC_COMM_WORLD, 0);  // rank 0's, to the bit
  return result;
}

}  // namespace freecool::hydro
