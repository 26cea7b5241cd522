// `freecool sweep SWEEP.toml`: grid of cases -> OUT/sweep.h5 and the paper's two phase diagrams
// (OUT/phase_diagram.html). Under `mpirun -n P` rank 0 hands out the points as ranks become
// free; `--list` prints the points and `--point I` runs one alone (a Slurm array task), with no
// MPI. The only subcommand that initialises MPI itself (comparisons/sweep.hpp).
#include <fmt/core.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <optional>

#include "apps/classification_options.hpp"
#include "apps/common.hpp"
#include "comparisons/point_needs.hpp"
#include "comparisons/point_scheduler.hpp"
#include "comparisons/sweep.hpp"
#include "core/run_directory.hpp"
#include "hydro/run_needs.hpp"
#include "particles/run_needs.hpp"

namespace freecool::apps {

namespace {

// MPI_Init for this command's lifetime (MPI_Finalize also when the sweep throws).
struct MpiSession {
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(nullptr, nullptr);
  }
  ~MpiSession() {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  }
};

struct Options {
  std::string sweep_file, out_dir;
  bool quick = false, no_draw = false, list = false, collect = false, no_particles = false;
  long long point_index = -1;
  std::optional<long long> point;
  comparisons::CollectOptions collect_options;
  std::string result_file;
};

// "memory 12 MB, time >= 3 s" of a point: its particle run's peak memory (and its hydro's, the
// larger of the two stages that run one after the other), and point_needs.hpp's rough time.
std::string point_needs(const comparisons::SweepSpec& spec, const comparisons::SweepPoint& point) {
  if (!spec.particle_runs)
    return fmt::format("memory {:.0f} MB (the hydro alone)",
                       (hydro::estimate_run_needs(point.run_case).memory_bytes + 50.0e6) / 1.0e6);
  double memory = particles::estimate_run_needs(point.run_case).memory_bytes;
  if (spec.hydro)
    memory = std::max(memory, hydro::estimate_run_needs(point.run_case).memory_bytes + 50.0e6);
  const double seconds = comparisons::estimated_particle_seconds(point.run_case);
  return fmt::format("memory {:.0f} MB, time >= {:.{}f} s", memory / 1.0e6, seconds,
                     seconds < 10.0 ? 1 : 0);
}

// The number of processes a launcher started this one among (OpenMPI, MPICH/Hydra, Slurm's PMI),
// read from its environment without initialising MPI; 1 when none did.
long launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"})
    if (const char* value = std::getenv(name)) return std::max(1L, std::strtol(value, nullptr, 10));
  return 1;
}

void run(const Options& options) {
  if (options.list + options.point.has_value() + options.collect > 1)
    throw InputError("--list, --point and --collect exclude each other: give one");
  if (!options.result_file.empty() && (options.list || options.point))
    throw InputError(fmt::format("--result {}: names where a collection writes sweep.h5; "
                                 "allowed without --list and --point only",
                                 options.result_file));
  if (options.point && launched_ranks() > 1)
    throw InputError(fmt::format(
        "--point {}: runs one point alone, but this process is one of {} started by mpirun; "
        "allowed: one process per --point (a batch array task, GNU parallel), or mpirun "
        "without --point, which hands out the points itself",
        *options.point, launched_ranks()));
  const auto spec =
      comparisons::load_sweep(options.sweep_file, options.quick,
                              options.no_particles ? std::optional<bool>(false) : std::nullopt);
  if (options.list) {
    fmt::print("{}", comparisons::list_points(spec, [&](const comparisons::SweepPoint& p) {
                 return point_needs(spec, p);
               }));
    return;
  }
  if (options.point && (*options.point < 0 || std::size_t(*options.point) >= spec.points.size()))
    throw InputError(
        fmt::format("--point {}: allowed 0..{} (the sweep has {} points; "
                    "`--list` prints them)",
                    *options.point, spec.points.size() - 1, spec.points.size()));
  const auto out = freecool::run_directory(
      options.out_dir,
      std::filesystem::path(options.sweep_file).stem().string() + (options.quick ? "-quick" : ""));
  if (options.point) {
    const auto outcome = comparisons::run_sweep_point(spec, out, std::size_t(*options.point));
    if (outcome.failed_here > 0)
      throw std::runtime_error(fmt::format("sweep point {} failed (see points/{}/compare.log)",
                                           *options.point, spec.points[*options.point].name));
    return;
  }
  MpiSession mpi;
  auto collect = options.collect_options;
  collect.result_file = options.result_file;
  const auto outcome = comparisons::run_sweep(spec, out, !options.no_draw, !options.collect, collect);
  // Ranks that are done wait for rank 0's collection without spinning a core.
  comparisons::sleeping_barrier(MPI_COMM_WORLD);
  if (outcome.failed_here > 0)
    throw std::runtime_error(
        fmt::format("{} sweep point(s) failed or were skipped on this rank "
                    "(see the lines above and points/*/compare.log)",
                    outcome.failed_here));
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "sweep",
      "grid of cases over r and phi (and N, nu, D, omega, seeds) -> OUT/sweep.h5 and "
      "the phase diagrams; `mpirun -n P freecool sweep ...` hands the points to ranks "
      "as they become free; finished points are skipped on a rerun");
  command->add_option("sweep", options->sweep_file, "sweep file (TOML)")->required();
  command->add_option(
      "--out", options->out_dir,
      "output folder (default: runs/<sweep stem>/, runs/<stem>-quick/ with --quick)");
  command->add_flag("--quick", options->quick, "apply the sweep file's [quick] table");
  command->add_flag("--no-draw", options->no_draw, "write sweep.h5 but no figures");
  command->add_flag("--no-particles", options->no_particles,
                    "the hydro alone at every point, as the sweep file's particle_runs = false "
                    "(its points have folders of their own)");
  command->add_flag("--list", options->list,
                    "print the points (index, folder, keys, memory and time) and exit");
  auto* point = command->add_option(
      "--point", options->point_index,
      "run point I of --list alone (no MPI; a Slurm array or GNU parallel task)");
  command->add_flag("--collect", options->collect,
                    "run no point: collect the finished ones into sweep.h5 and draw");
  add_classification_options(*command, options->collect_options.criteria);
  command->add_option("--result", options->result_file,
                      "write sweep.h5 (and the figures, beside it) to FILE instead of "
                      "OUT/sweep.h5: with --collect and other criteria, a finished sweep "
                      "classified again, leaving OUT as it is");
  command->callback([options, point] {
    if (point->count() > 0) options->point = options->point_index;
    run(*options);
  });
}

}  // namespace freecool::apps
