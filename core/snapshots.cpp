// Snapshot groups of a result file (snapshots.hpp).
#include "core/snapshots.hpp"

#include <fmt/format.h>

namespace freecool::output {

std::string snapshot_name(std::size_t index) { return fmt::format("{:04d}", index); }

h5::Group create_snapshot(h5::Group& file, const std::string& parent, std::size_t index,
                          double time, double tau) {
  auto group = file.create_group(parent + "/" + snapshot_name(index));
  group.attribute("time", time);
  group.attribute("tau", tau);
  return group;
}

void require_snapshots(const h5::Group& file, const std::string& parent, std::size_t count) {
  if (count == 0) return;
  if (!file.exists(parent))
    throw h5::Error(fmt::format("HDF5: no /{} group, expected {} snapshot(s)", parent, count));
  const auto group = file.open_group(parent);
  for (std::size_t k = 0; k < count; ++k)
    if (!group.exists(snapshot_name(k)))
      throw h5::Error(fmt::format("HDF5: snapshot /{}/{} is missing", parent, snapshot_name(k)));
}

void keep_snapshots(h5::Group& file, const std::string& parent, std::size_t count) {
  require_snapshots(file, parent, count);
  if (!file.exists(parent)) return;
  {
    auto group = file.open_group(parent);
    for (const auto& name : group.children())
      if (std::size_t(std::stoul(name)) >= count) group.remove(name);
  }
  if (count == 0) file.remove(parent);
}

}  // namespace freecool::output
