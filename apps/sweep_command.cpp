// `freecool sweep SWEEP.toml`: (r, phi) grid of cases -> OUT/sweep.h5 and the paper's two phase
// diagrams (OUT/phase_diagram.html). Run under `mpirun -n P` to spread points over ranks; the
// only subcommand that initialises MPI itself (comparisons/sweep.hpp).
#include <mpi.h>
#include <fmt/core.h>

#include "apps/common.hpp"
#include "comparisons/sweep.hpp"
#include "core/run_directory.hpp"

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

}  // namespace

void register_sweep_command(CLI::App& app) {
  struct Options {
    std::string sweep_file, out_dir;
    bool quick = false, no_draw = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "sweep", "grid of cases over r and phi (and N, nu, D) -> OUT/sweep.h5 and the phase "
               "diagrams; `mpirun -n P freecool sweep ...` spreads the points over ranks; "
               "finished points are skipped on a rerun");
  command->add_option("sweep", options->sweep_file, "sweep file (TOML)")->required();
  command->add_option("--out", options->out_dir,
                      "output folder (default: runs/<sweep stem>/, runs/<stem>-quick/ with --quick)");
  command->add_flag("--quick", options->quick, "apply the sweep file's [quick] table");
  command->add_flag("--no-draw", options->no_draw, "write sweep.h5 but no figures");
  command->callback([options] {
    const auto spec = comparisons::load_sweep(options->sweep_file, options->quick);
    const auto out = freecool::run_directory(
        options->out_dir, std::filesystem::path(options->sweep_file).stem().string() +
                              (options->quick ? "-quick" : ""));
    MpiSession mpi;
    const auto outcome = comparisons::run_sweep(spec, out, !options->no_draw);
    if (outcome.failed_here > 0)
      throw std::runtime_error(fmt::format("{} sweep point(s) failed on this rank (see "
                                           "points/*/compare.log)", outcome.failed_here));
  });
}

}  // namespace freecool::apps
