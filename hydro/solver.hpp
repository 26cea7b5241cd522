// Public API of the PETSc finite-volume solver of granular hydrodynamics (physics.md section 5:
// Navier-Stokes order balances of Brey-Dufty-Kim-Santos 1998 with the psi(Gamma) sink of
// Muller & Luding 2011), periodic square/cube, 2D and 3D, MPI-parallel through a PETSc DMDA.
//
// Conserved variables per cell (d = m = 1): number density n, momentum n u, total energy
// E = n |u|^2/2 + (D/2) n T. Fluxes: limited second-order (MUSCL) reconstruction of (n, u, T)
// with an HLL (or Rusanov) flux for the Euler part, second-order central viscous and heat
// fluxes; sink I = (D/2) n zeta T psi(|phi|/T) cell by cell. Time: PETSc TS (default TSSSP
// rks3, 4 stages), step set every step from a CFL bound that grows as 1/sqrt(T); a step that
// would make n or T non-positive (or non-finite) is retried with half the step.
//
// Usage from C++ (comparisons, tests):
//   freecool::hydro::RunOptions options;  options.out_dir = "runs/demo";
//   auto summary = freecool::hydro::run_hydro(my_case, options);
// PETSc is initialised on first use (MPI too when not started by mpirun) and finalised at
// program exit; every call runs in its own PETSc options database built from petsc_args.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/write_failure.hpp"

namespace freecool::hydro {

// Cell fields in "natural" order, x fastest: cell (x, y, z) is index (z*ny + y)*nx + x.
// The layout of /fields/NNNN in hydro.h5 and of hydro.initial_file.
struct Fields {
  std::array<int, 3> cells{1, 1, 1};     // nx, ny, nz (nz = 1 in 2D)
  int dimension = 2;
  std::vector<double> packing_fraction;  // [N_cells]
  std::vector<double> velocity;          // [N_cells x D], row-major
  std::vector<double> granular_temperature;  // [N_cells]
  std::size_t size() const { return packing_fraction.size(); }
};

// One row per sample of the log clock (interface.md names first, then extras).
struct Timeseries {
  std::vector<double> time, tau;
  std::vector<double> granular_temperature;   // mass-weighted mean thermal T = sum n T / sum n
  std::vector<double> density_variance;       // variance over cells of the packing fraction
  std::vector<double> flow_kinetic_energy;    // per particle: sum n |u|^2/2 / sum n
  std::vector<double> shear_mode_amplitude;   // |(1/N_cells) sum_cells u_y exp(-i k_min x)|
  std::vector<double> density_mode_amplitude; // |(1/N_cells) sum_cells nu exp(-i k_min x)|
  // Extras: budget and diagnostics.
  std::vector<double> particles;              // sum n dV (the hydro's particle number)
  std::vector<double> momentum;               // [samples x 3] sum n u dV (zero-padded in 2D)
  std::vector<double> total_energy;           // sum E dV
  std::vector<double> energy_dissipated;      // integral of sum I dV dt (trapezoid per step)
  std::vector<double> kinetic_temperature;    // (2/D) total kinetic energy per particle
  std::vector<double> min_packing_fraction, max_packing_fraction, min_temperature;
  // Local Knudsen number lambda(nu)/h (Enskog mean free path over the smallest cell side),
  // extrema over cells: the largest is in the most dilute cell.
  std::vector<double> min_knudsen_number, max_knudsen_number;
  std::size_t size() const { return time.size(); }
};

struct RunOptions {
  std::filesystem::path out_dir = ".";    // hydro.h5, hydro.xdmf, hydro.checkpoint.h5
  std::vector<std::string> petsc_args;    // PETSc options, e.g. {"-ts_type", "rk"}
  bool resume = false;                    // continue from out_dir/hydro.checkpoint.h5
  bool write_files = true;                // false: only the returned Summary (tests)
  // Gather the final state to rank 0 into Summary::final_fields (tests and library callers);
  // off, no rank ever holds the whole grid (the result files are written collectively).
  bool keep_final_fields = false;
  bool progress = true;                   // progress line on stderr (rank 0)
  // SIGINT/SIGTERM: finish the step, write the checkpoint, return with interrupted = true
  // (the command sets it; off by default so that library callers keep the default action).
  bool handle_signals = false;
  // Per-direction cells (0: hydro.cells). Lets tests run quasi-1D grids such as 64 x 4.
  // hydro.cells = "auto" must be resolved by the caller (comparisons/hydro_grid.hpp, as
  // `freecool hydro` and `compare` do) or overridden here; run_hydro throws InputError otherwise.
  std::array<int, 3> cells{0, 0, 0};
  // For initial = "mode", density: the longitudinal eigenvector to start from, relative to
  // the density perturbation A cos(k x): dT/T = temperature_ratio A cos(k x),
  // u_x = velocity_ratio A sqrt(T0) sin(k x). Default (0, 0): density perturbation only.
  double mode_temperature_ratio = 0.0;
  double mode_velocity_ratio = 0.0;
  // Extra sample times in tau (merged into the log clock), e.g. for rate fits.
  std::vector<double> extra_sample_taus;
  // Stop after this many accepted steps (0: no limit); for benchmarks.
  std::int64_t max_steps = 0;
};

struct Summary {
  double time = 0.0, tau = 0.0, granular_temperature = 1.0;
  std::int64_t steps = 0, rejected_steps = 0, rhs_evaluations = 0;
  double wall_seconds = 0.0;
  double stepping_seconds = 0.0;          // wall time of the step loop (no set-up, no output)
  double cell_updates_per_second = 0.0;   // cells x steps / stepping_seconds (all ranks)
  int ranks = 1;
  std::array<int, 3> cells{1, 1, 1};      // the grid (nz = 1 in 2D)
  std::string stop_reason;                // "SIGINT" / "SIGTERM" when interrupted
  bool interrupted = false;               // by a signal: only the checkpoint was written
  std::filesystem::path result_file;      // empty when write_files = false or interrupted
  std::filesystem::path checkpoint_file;  // when interrupted
  Timeseries timeseries;                  // on every rank
  Fields final_fields;                    // with keep_final_fields, on rank 0 only
};

// A write of the run's output failed (core/write_failure.hpp).
using freecool::WriteError;

// Runs the case's hydrodynamics to its stop condition (run.stop_tau, stop_temperature,
// stop_collisions_per_particle, stop_wall_seconds). Collective over PETSC_COMM_WORLD.
// Checkpoints (out_dir/hydro.checkpoint.h5) are written every run.checkpoint_wall_seconds and
// when a stop that is not the end of the clock is reached (temperature, collisions, wall
// time, max_steps), so `resume` can continue such a run, possibly with other run.* keys; the
// physics keys (system, potential, seed, hydro) must be the same. A finished run removes it.
// Throws InputError for bad input (exit 2), std::runtime_error for a failed run (exit 1),
// e.g. a positivity loss that halving the step 30 times does not cure, WriteError (exit 1) for
// failed output on every rank.
Summary run_hydro(const Case& run_case, const RunOptions& options);

// Reads a fields file (datasets packing_fraction, velocity, granular_temperature, natural
// order; shape checked against `cells`). Throws InputError naming the file and dataset.
Fields read_fields(const std::filesystem::path& file, int dimension, std::array<int, 3> cells);

// PETSc set-up helpers: initialise if needed (idempotent; the arguments reach PETSc's global
// options database only on the first call, which is what -log_view needs), rank and size.
void ensure_petsc_initialized(const std::vector<std::string>& petsc_args = {});
int world_rank();
int world_size();

}  // namespace freecool::hydro
