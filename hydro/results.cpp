// The result files of a hydro run (see results.hpp).
#include "hydro/results.hpp"

#include "core/h5.hpp"

namespace freecool::hydro {

namespace {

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

void write_results(const std::filesystem::path& out_dir, const Case& run_case, const Grid& grid,
                   const Timeseries& series, const std::vector<Snapshot>& snapshots,
                   const SolverReport& report) {
  auto file = h5::File::create(out_dir / "hydro.h5", run_case.text);
  auto series_group = file.create_group("timeseries");
  timeseries_fields().write(series_group, series);
  auto fields = file.create_group("fields");
  write_snapshots(fields, snapshots);
  describe_grid(fields, grid);
  auto solver = file.create_group("solver");
  write_solver(solver, run_case, report);
  auto performance = file.create_group("performance");
  performance.attribute("wall_seconds", report.wall_seconds);
  performance.attribute("cell_updates_per_second",
                        grid.total_cells() * double(report.steps) / report.wall_seconds);
  file.commit();
  h5::write_file_atomically(out_dir / "hydro.xdmf",
                            xdmf_text("hydro.h5", snapshots, grid.dimension(), grid.cells(),
                                      grid.cell_size(), run_case.dissipative()));
}

}  // namespace freecool::hydro
