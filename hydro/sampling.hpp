// Sampling of a hydro state: one row of the time series (sums and extrema over all cells,
// collective) and, at snapshot samples, each rank's block of the fields.
#pragma once

#include <petscvec.h>

#include <vector>

#include "hydro/equations.hpp"
#include "hydro/fields_io.hpp"
#include "hydro/grid.hpp"
#include "hydro/solver.hpp"

namespace freecool::hydro {

// Packing fraction, velocity and temperature of a natural-order state (all cells' dofs).
Fields fields_from_natural(const Grid& grid, const GranularGas& gas,
                           const std::vector<double>& natural);

class Sampler {
 public:
  Sampler(const Grid& grid, const GranularGas& gas) : grid_(grid), gas_(gas) {}

  // Collective. Appends a row for state U at (time, tau) to series (every rank); with
  // `snapshot` also this rank's block of the fields, as snapshot number snapshot_counter.
  void record(Vec U, double time, double tau, double energy_dissipated, bool snapshot);

  Timeseries series;               // every rank
  std::vector<Snapshot> snapshots;  // this rank's blocks
  int snapshot_counter = 0;

 private:
  const Grid& grid_;
  const GranularGas& gas_;
};

}  // namespace freecool::hydro
