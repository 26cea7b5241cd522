// HDF5 readers for particles.h5, hydro.h5 and theory.h5 (layout in docs/interface.md).
#include "comparisons/run_results.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/h5.hpp"

namespace freecool::comparisons {

namespace {

double attribute_or(const h5::Group& group, const std::string& name, double fallback) {
  return group.has_attribute(name) ? group.read_double_attribute(name) : fallback;
}

}  // namespace

SeriesTable read_series_group(const std::filesystem::path& file, const std::string& group_name) {
  SeriesTable table;
  h5::InputFile input(file);
  if (!input.exists(group_name)) return table;
  const auto group = input.open_group(group_name);
  for (const auto& name : group.children()) {
    try {
      const auto shape = group.shape(name);
      if (shape.size() != 1) continue;  // 2D extras (momentum rows) are not series
      table[name] = group.read_doubles(name);
    } catch (const std::exception&) {
      // a subgroup or a non-numeric dataset: not a series
    }
  }
  return table;
}

std::vector<Snapshot> read_particle_snapshots(const std::filesystem::path& file, int dimension,
                                              double box_side) {
  std::vector<Snapshot> snapshots;
  h5::InputFile input(file);
  if (!input.exists("snapshots")) return snapshots;
  const auto group = input.open_group("snapshots");
  for (const auto& name : group.children()) {
    const auto snapshot_group = group.open_group(name);
    Snapshot snapshot;
    snapshot.name = name;
    snapshot.time = attribute_or(snapshot_group, "time", 0.0);
    snapshot.tau = attribute_or(snapshot_group, "tau", 0.0);
    snapshot.configuration.dimension = dimension;
    snapshot.configuration.box_side = box_side;
    snapshot.configuration.positions = snapshot_group.read_doubles("position");
    if (snapshot_group.exists("velocity"))
      snapshot.configuration.velocities = snapshot_group.read_doubles("velocity");
    snapshot.configuration.check();
    snapshots.push_back(std::move(snapshot));
  }
  std::stable_sort(snapshots.begin(), snapshots.end(),
                   [](const Snapshot& a, const Snapshot& b) { return a.tau < b.tau; });
  return snapshots;
}

std::vector<HydroFieldSample> read_hydro_fields(const std::filesystem::path& file) {
  std::vector<HydroFieldSample> samples;
  h5::InputFile input(file);
  if (!input.exists("fields")) return samples;
  const auto group = input.open_group("fields");
  for (const auto& name : group.children()) {
    const auto field_group = group.open_group(name);
    HydroFieldSample sample;
    sample.name = name;
    sample.time = attribute_or(field_group, "time", 0.0);
    sample.tau = attribute_or(field_group, "tau", 0.0);
    sample.packing_fraction = field_group.read_doubles("packing_fraction");
    sample.velocity = field_group.read_doubles("velocity");
    sample.granular_temperature = field_group.read_doubles("granular_temperature");
    samples.push_back(std::move(sample));
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [](const auto& a, const auto& b) { return a.tau < b.tau; });
  return samples;
}

}  // namespace freecool::comparisons
