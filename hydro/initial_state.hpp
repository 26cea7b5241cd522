// The initial state of a hydro run (hydro.initial): homogeneous, a single mode at k_min,
// random modes with phases from a counter-based generator (splitmix64, independent of the
// MPI decomposition), or the fields of hydro.initial_file.
#pragma once

#include <petscvec.h>

#include <cstdint>
#include <vector>

#include "core/case.hpp"
#include "hydro/equations.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

// splitmix64 (Steele, Lea & Flood, OOPSLA 2014): the output for state x, i.e. the mix of
// x + 0x9e3779b97f4a7c15.
std::uint64_t splitmix64(std::uint64_t x);
// A uniform double in [0, 1) from (seed, a, b) alone (53 bits of a splitmix64 chain).
double uniform01(std::uint64_t seed, std::uint64_t a, std::uint64_t b);

// One wave vector m (k = 2 pi m / L) of hydro.initial = "random" with a phase per field.
struct RandomMode {
  int m[3] = {0, 0, 0};
  double cos_phase[max_dof] = {}, sin_phase[max_dof] = {};
};

// Every integer m with 0 < |m| <= 4 (m_z = 0 in 2D), one of each pair +-m (the first nonzero
// component positive), phases uniform in [0, 2 pi) from (seed, mode, field), `dof` fields.
std::vector<RandomMode> random_modes(int dimension, int dof, std::uint64_t seed);

// Sets U (collective) to the case's initial state on `grid`.
void set_initial_state(const Case& run_case, const RunOptions& options, const Grid& grid,
                       const GranularGas& gas, Vec U);

}  // namespace freecool::hydro
