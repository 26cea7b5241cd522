// The sweep file (`freecool sweep SWEEP.toml`) and its points: a grid over restitution r and
// step height phi (optionally N, nu, D, well width omega) around a base case, each grid point
// run once per seed of the `seeds` axis (realisations). Every point's case is the base case
// with the sweep's `set` and the point's values as keys, resolved and checked once at load
// (also what compare checks before it runs), and names its folder (point_name.hpp).
//
// Sweep file keys (all but `case`, `restitution`, `phi` optional):
//   case = "../demo.toml"             base case, relative to the sweep file
//   restitution = [0.6, 0.9, 0.99]    phi = [-1e-4, 0.0, 1e-4]
//   particles = [...]  packing_fraction = [...]  dimension = [...]  width = [...]
//                                     (particles, dimension: integers; no axis repeats a value)
//   seeds = 4  or  seeds = [1, 7, 9]  realisations per grid point: a count (the base case's
//                                     preparation.seed and the next ones) or the seed values
//   set = ["run.stop_tau=10"]         --set overrides for every point
//   hydro = false                     run hydro at every point too
//   particle_runs = true              false: the hydro alone (compare --no-particles), from
//                                     each point's hydro.initial; its folders are its own
//   snapshots_per_decade = 5
//   [diagram] critical_restitution = 0.97 (0: the theory's shear r_c of the base case),
//             gamma_critical_restitutions = [0.9, 0.6], temperatures = [1e-3, 1e-4, 1e-5] (> 0)
//   [quick]   any of the top-level keys above, replacing them under --quick
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::comparisons {

struct SweepPoint {
  std::size_t index = 0;       // place in the list (`--point I`)
  std::size_t grid_index = 0;  // the grid point it realises (/grid in sweep.h5)
  std::string name;            // folder name, e.g. 5d0c2f9a41_D2_N400_nu0.05_w1.5_r0.9_phi0_seed1
  int dimension = 2;
  std::int64_t particles = 0;
  double packing_fraction = 0.0, restitution = 0.0, phi = 0.0, width = 1.5;
  std::uint64_t seed = 1;
  Case run_case;  // the base case with the sweep's `set` and this point's values as keys
  std::vector<std::string> keys;  // the point's own keys as KEY=VALUE (for --list)
};

struct SweepSpec {
  std::filesystem::path sweep_file, base_case;
  std::string text;  // the sweep file, stored in sweep.h5
  std::vector<SweepPoint> points;
  std::size_t grid_points = 0, seeds_per_point = 1;
  bool hydro = false;
  bool particle_runs = true;  // false: the hydro alone at every point (hydro is then true)
  int snapshots_per_decade = 5;
  double critical_restitution = 0.0;  // r-phi lines; 0 = theory
  std::vector<double> gamma_critical_restitutions = {0.9, 0.6};
  std::vector<double> temperatures = {1e-3, 1e-4, 1e-5};
};

// Parses and validates a sweep file and every point's case, including what compare checks
// before it runs (InputError naming the key, or the point, for bad input); `quick` applies
// its [quick] table; `particle_runs`, when given, replaces the file's key (sweep
// --no-particles).
SweepSpec load_sweep(const std::filesystem::path& file, bool quick,
                     std::optional<bool> particle_runs = std::nullopt);

}  // namespace freecool::comparisons
