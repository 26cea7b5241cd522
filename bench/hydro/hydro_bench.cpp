// Throughput of the PETSc granular-hydrodynamics solver (hydro/solver.hpp) for a 2D 256^2 and a
// 3D 64^3 grid of the paper's gas (nu = 0.057, r = 0.9) started from a random perturbation.
// The figure (docs/benchmarks.md): cells x right-hand-side evaluations per second of the step
// loop's wall time, all ranks together and per rank; also cell-updates per second (one
// accepted time step of one cell: 4 SSP-RK3 stages and the step inspection). Set-up and output
// are excluded. Usage:
//   hydro_bench [steps_2d=40] [steps_3d=10]            (serial; steps >= 1)
//   mpirun -n 2 hydro_bench                             (2 ranks)
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/case.hpp"
#include "hydro/solver.hpp"

namespace {

freecool::hydro::Summary bench(int dimension, int cells, long steps) {
  const std::string text = fmt::format(R"(
[system]
dimension = {}
particles = {}
packing_fraction = 0.057
restitution = 0.9
[run]
stop_tau = 1000.0
[hydro]
cells = {}
initial = "random"
perturbation = 0.01
)", dimension, dimension == 2 ? 6400 : 20000, cells);
  const auto run_case = freecool::parse_case(text, "hydro_bench");
  freecool::hydro::RunOptions options;
  options.write_files = false;
  options.progress = false;
  options.max_steps = steps;
  // The figure is the explicit scheme's: every evaluation the whole right-hand side.
  options.petsc_args = {"-hydro_diffusion", "explicit"};
  return freecool::hydro::run_hydro(run_case, options);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps_2d = argc > 1 ? std::atol(argv[1]) : 40;
  const long steps_3d = argc > 2 ? std::atol(argv[2]) : 10;
  if (steps_2d < 1 || steps_3d < 1) {
    std::fprintf(stderr, "hydro_bench: steps must be >= 1 (0 would run to tau = 1000)\n");
    return 2;
  }
  freecool::hydro::ensure_petsc_initialized();
  const int rank = freecool::hydro::world_rank();
  const int ranks = freecool::hydro::world_size();
  for (const auto& [dimension, cells, steps] :
       {std::tuple{2, 256, steps_2d}, std::tuple{3, 64, steps_3d}}) {
    const auto summary = bench(dimension, cells, steps);
    const double total_cells = std::pow(double(cells), dimension);
    const double rhs_rate =
        total_cells * double(summary.rhs_evaluations) / summary.stepping_seconds;
    if (rank == 0)
      fmt::print("hydro_bench: {}D {}^{} cells, {} rank(s), {} steps, {} rhs evaluations in "
                 "{:.3f} s: {:.4g} cells x rhs/s ({:.4g} per rank), {:.4g} cell-updates/s\n",
                 dimension, cells, dimension, ranks, summary.steps, summary.rhs_evaluations,
                 summary.stepping_seconds, rhs_rate, rhs_rate / ranks,
                 summary.cell_updates_per_second);
  }
  return 0;
}
