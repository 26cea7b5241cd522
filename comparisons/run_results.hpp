// Readers for the result files the comparison consumes (names of docs/interface.md):
// particles.h5 (/timeseries, /snapshots/NNNN/{position, velocity} with attributes time, tau),
// hydro.h5 (/timeseries, /fields/NNNN/{packing_fraction, velocity, granular_temperature}),
// theory.h5 (/cooling/...). Missing optional datasets come back empty, never invented.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "comparisons/particle_state.hpp"

namespace freecool::comparisons {

struct Snapshot {
  std::string name;  // NNNN
  double time = 0.0, tau = 0.0;
  ParticleConfiguration configuration;
};

// A named set of equally long series (/timeseries or /cooling).
using SeriesTable = std::map<std::string, std::vector<double>>;

SeriesTable read_series_group(const std::filesystem::path& file, const std::string& group);

// All snapshots of a particles.h5, sorted by tau. `dimension` and `box_side` from the case.
std::vector<Snapshot> read_particle_snapshots(const std::filesystem::path& file, int dimension,
                                              double box_side);

struct HydroFieldSample {
  std::string name;
  double time = 0.0, tau = 0.0;
  std::vector<double> packing_fraction, velocity, granular_temperature;
};
std::vector<HydroFieldSample> read_hydro_fields(const std::filesystem::path& file);

}  // namespace freecool::comparisons
