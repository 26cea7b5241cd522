// `freecool hydro CASE [--out DIR] [--set K=V]... [--resume] [-- PETSC_OPTIONS...]`: the PETSc
// finite-volume granular hydrodynamics of hydro/solver.hpp (physics.md section 5), written to
// DIR/hydro.h5 (+ DIR/hydro.xdmf). Runs under `mpirun -n P` as well.
// SIGINT/SIGTERM write DIR/hydro.checkpoint.h5 and exit with 128 + the signal number; a
// failed write (full disk) exits with 1 and the OS error, the last checkpoint kept.
#include <fmt/core.h>

#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "apps/common.hpp"
#include "comparisons/hydro_grid.hpp"
#include "hydro/petsc_support.hpp"
#include "hydro/run_needs.hpp"
#include "hydro/solver.hpp"

namespace freecool::apps {
namespace {

struct HydroCommandOptions {
  CaseCommandOptions common;
  bool resume = false;
  std::vector<std::string> petsc_args;
};


void run_hydro_command(const HydroCommandOptions& options) {
  const Case user_case = load_case(options.common);
  // "auto": the count goes into the case (and its text in hydro.h5), so a resume and every
  // rank see the same grid.
  const Case run_case = comparisons::with_resolved_cells(user_case);
  hydro::RunOptions run_options;
  run_options.out_dir = run_directory(options.common, run_case, FolderLock::none);
  run_options.petsc_args = options.petsc_args;
  run_options.resume = options.resume;
  run_options.handle_signals = true;
  hydro::ensure_petsc_initialized(options.petsc_args);
  if (user_case.hydro.auto_cells() && hydro::world_rank() == 0)
    fmt::print(stderr, "freecool hydro: {}\n", comparisons::auto_hydro_grid(user_case).description());
  // Rank 0 locks the run folder for all ranks; a refusal reaches every rank.
  hydro::on_rank_zero([&] { lock_run_directory(run_options.out_dir); },
                      "run folder refused on rank 0");
  hydro::require_run_fits(run_case, run_options.out_dir);
  hydro::Summary summary;
  try {
    summary = hydro::run_hydro(run_case, run_options);
  } catch (const hydro::WriteError& error) {
    // Ends without HDF5's at-exit clean-up, which can crash on the file that failed.
    if (hydro::world_rank() == 0) fmt::print(stderr, "freecool: run failed: {}\n", error.what());
    std::fflush(nullptr);
    std::_Exit(1);
  }
  if (summary.interrupted) {
    if (hydro::world_rank() == 0)
      fmt::print(stderr, "freecool hydro: {} received; checkpoint written to {}; continue with "
                         "--resume\n", summary.stop_reason, summary.checkpoint_file.string());
    std::exit(summary.stop_reason == "SIGINT" ? 128 + SIGINT : 128 + SIGTERM);
  }
  if (hydro::world_rank() != 0) return;
  const auto& s = summary.timeseries;
  fmt::print("hydro: D = {}, nu = {}, r = {}, phi = {}, {} cells per direction, {} MPI rank(s)\n",
             run_case.system.dimension, run_case.system.packing_fraction,
             run_case.system.restitution, run_case.potential.phi,
             summary.cells[0], summary.ranks);
  fmt::print("{:>12} {:>14} {:>14} {:>14} {:>14}\n", "tau", "T", "density var", "flow KE",
             "shear amp");
  const std::size_t stride = std::max<std::size_t>(1, s.size() / 12);
  for (std::size_t i = 0; i < s.size(); i += stride)
    fmt::print("{:12.5g} {:14.6g} {:14.6g} {:14.6g} {:14.6g}\n", s.tau[i],
               s.granular_temperature[i], s.density_variance[i], s.flow_kinetic_energy[i],
               s.shear_mode_amplitude[i]);
  fmt::print("stop: {} at tau = {:.6g}; {} steps ({} rejected), {:.1f} s, {:.3g} "
             "cell-updates/s\n",
             summary.stop_reason, summary.tau, summary.steps, summary.rejected_steps,
             summary.wall_seconds, summary.cell_updates_per_second);
  fmt::print("wrote {}\n", summary.result_file.string());
}

}  // namespace

void register_hydro_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "hydro",
      "granular hydrodynamics (PETSc finite volumes, psi(Gamma) sink); writes DIR/hydro.h5 and "
      "DIR/hydro.xdmf. PETSc options go after '--', e.g. -- -ts_type rk -hydro_limiter minmod");
  auto options = std::make_shared<HydroCommandOptions>();
  add_case_options(*command, options->common);
  command->add_flag("--resume", options->resume,
                    "continue from DIR/hydro.checkpoint.h5 (written every "
                    "run.checkpoint_wall_seconds)");
  command->add_option("petsc_options", options->petsc_args,
                      "PETSc options after '--' (-ts_type, -hydro_limiter minmod|mc|vanleer|none, "
                      "-hydro_riemann hll|rusanov, -log_view, ...)");
  command->callback([options] { run_hydro_command(*options); });
}

}  // namespace freecool::apps
