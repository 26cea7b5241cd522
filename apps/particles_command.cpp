// `freecool particles CASE [--out DIR] [--set K=V]... [--resume]`: the event-driven run of a
// case (particles/run.hpp) written to DIR/particles.h5, with a progress line on stderr.
// SIGINT/SIGTERM write DIR/particles.checkpoint and exit with 128 + the signal number.
#include <fmt/core.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "apps/common.hpp"
#include "core/write_failure.hpp"
#include "particles/preparation.hpp"
#include "particles/run.hpp"

namespace freecool::apps {
namespace {

struct ParticlesOptions {
  CaseCommandOptions common;
  bool resume = false;
  bool quiet = false;
  double cell_side = 0.0;
  double neighbour_skin = -1.0;
  std::string tuning_given;  // the first of --cell-side, --neighbour-skin given, if any
};

void run_particles_command(const ParticlesOptions& options) {
  // A resume continues the checkpoint's cells and lists, so that it stays bit-identical.
  if (options.resume && !options.tuning_given.empty())
    throw InputError(fmt::format("{} with --resume: a resumed run keeps the cell side and the "
                                 "neighbour skin of its checkpoint (a bit-identical resume); "
                                 "give {} only to a run started afresh",
                                 options.tuning_given, options.tuning_given));
  const Case run_case = load_case(options.common);
  particles::EngineTuning tuning;
  tuning.cell_side = options.cell_side;
  tuning.neighbour_skin = options.neighbour_skin;
  particles::validate_engine_tuning(run_case, tuning);
  const auto directory = run_directory(options.common, run_case);
  particles::RunOptions run_options;
  run_options.resume = options.resume;
  run_options.progress = !options.quiet;
  run_options.tuning = tuning;
  particles::RunSummary summary;
  try {
    summary = particles::run_particles(run_case, directory, run_options);
  } catch (const WriteError& error) {
    // Ends without HDF5's at-exit clean-up, which can crash on the file that failed.
    fmt::print(stderr, "\nfreecool: run failed: {}\n", error.what());
    std::fflush(nullptr);
    std::_Exit(1);
  }
  if (summary.interrupted) {
    fmt::print(stderr, "freecool particles: {} received; checkpoint written to {}; continue with "
                       "--resume\n", summary.stop_reason, summary.checkpoint_file.string());
    std::exit(summary.stop_reason == "SIGINT" ? 128 + SIGINT : 128 + SIGTERM);
  }
  const auto& n = summary.counts;
  fmt::print("particles: D = {}, N = {}, nu = {}, r = {}, phi = {}; stopped by {}\n",
             run_case.system.dimension, run_case.system.particles,
             run_case.system.packing_fraction, run_case.system.restitution,
             run_case.potential.phi, summary.stop_reason);
  fmt::print("  time {:.6g}, tau {:.6g}, T_g {:.6g}, {:.2f} collisions per particle, {} samples, "
             "{} snapshots\n",
             summary.time, summary.tau, summary.granular_temperature,
             summary.collisions_per_particle, summary.samples, summary.snapshots);
  fmt::print("  events: {} core, {} capture, {} escape, {} bounce, {} cell crossings, {} neighbour-list "
             "updates, {} made elastic by TC\n",
             n.core, n.capture, n.escape, n.bounce, n.cell_crossing, n.list_updates,
             n.made_elastic);
  fmt::print("  {:.3g} s preparation, {:.3g} s cooling: {:.3g} events/s, {:.3g} collisions/s, "
             "{:.0f} bytes/particle\n",
             summary.preparation_seconds, summary.wall_seconds, summary.events_per_second,
             summary.collisions_per_second, summary.bytes_per_particle);
  fmt::print("wrote {}\n", summary.result_file.string());
}

}  // namespace

void register_particles_command(CLI::App& app) {
  auto* command = app.add_subcommand(
      "particles", "event-driven simulation of the case (inelastic hard disks/spheres with a "
                   "square well or shoulder); writes DIR/particles.h5");
  auto options = std::make_shared<ParticlesOptions>();
  add_case_options(*command, options->common);
  command->add_flag("--resume", options->resume,
                    "continue from DIR/particles.checkpoint (bit-identical to an uninterrupted run; "
                    "only run.stop_* may change)");
  command->add_flag("--quiet", options->quiet, "no progress line");
  auto* cell_side = command->add_option("--cell-side", options->cell_side,
                      "engine cell side in diameters (default: automatic; never below the "
                      "interaction range)")
      ->check(CLI::NonNegativeNumber);
  auto* skin = command->add_option("--neighbour-skin", options->neighbour_skin,
                      "neighbour-list skin in diameters: 0 cells only, > 0 Verlet lists with this "
                      "skin (default: automatic by density, switching to lists when the run "
                      "clusters)")
      ->check(CLI::NonNegativeNumber);
  command->callback([options, cell_side, skin] {
    if (cell_side->count() > 0) options->tuning_given = "--cell-side";
    else if (skin->count() > 0) options->tuning_given = "--neighbour-skin";
    run_particles_command(*options);
  });
}

}  // namespace freecool::apps
