// The physics keys of each kind of result and the same-physics check (case_identity.hpp).
#include "core/case_identity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>

namespace freecool {
namespace {

// One key: its value as text (numbers in the shortest form that reads back exactly), and
// the kinds of result whose physics it defines.
struct PhysicsKey {
  const char* key;
  std::function<std::string(const Case&)> value;
  bool particles, hydro;
};

template <typename T>
std::string text(const T& value) {
  return fmt::format("{}", value);
}

// The snapshot times as a set: their order in the case file does not matter.
std::string snapshot_set(const Case& c) {
  auto taus = c.output.snapshots_tau;
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
  return fmt::format("[{}]", fmt::join(taus, ", "));
}

const std::vector<PhysicsKey>& table() {
  // The particle run samples on its own clock and must reproduce an uninterrupted run, so its
  // output clock is physics; the hydro continues at the first later sample of any clock.
  static const std::vector<PhysicsKey> keys = {
      {"system.dimension", [](const Case& c) { return text(c.system.dimension); }, true, true},
      {"system.particles", [](const Case& c) { return text(c.system.particles); }, true, true},
      {"system.packing_fraction", [](const Case& c) { return text(c.system.packing_fraction); },
       true, true},
      {"system.restitution", [](const Case& c) { return text(c.system.restitution); }, true, true},
      {"potential.phi", [](const Case& c) { return text(c.potential.phi); }, true, true},
      {"potential.width", [](const Case& c) { return text(c.potential.width); }, true, true},
      {"preparation.seed", [](const Case& c) { return text(c.preparation.seed); }, true, true},
      {"preparation.equilibration_collisions",
       [](const Case& c) { return text(c.preparation.equilibration_collisions); }, true, false},
      {"run.tc", [](const Case& c) { return text(c.run.tc); }, true, false},
      {"output.samples_per_decade", [](const Case& c) { return text(c.output.samples_per_decade); },
       true, false},
      {"output.first_tau", [](const Case& c) { return text(c.output.first_tau); }, true, false},
      {"output.elastic_samples", [](const Case& c) { return text(c.output.elastic_samples); },
       true, false},
      {"output.snapshots_tau", snapshot_set, true, false},
      {"hydro.cells", [](const Case& c) { return text(c.hydro.cells); }, false, true},
      {"hydro.initial", [](const Case& c) { return text(c.hydro.initial); }, false, true},
      {"hydro.perturbation", [](const Case& c) { return text(c.hydro.perturbation); }, false, true},
      {"hydro.mode", [](const Case& c) { return text(c.hydro.mode); }, false, true},
      {"hydro.initial_file", [](const Case& c) { return text(c.hydro.initial_file); }, false, true},
      {"hydro.transport", [](const Case& c) { return text(c.hydro.transport); }, false, true},
      {"hydro.cfl", [](const Case& c) { return text(c.hydro.cfl); }, false, true},
  };
  return keys;
}

bool defines(const PhysicsKey& key, ResultKind kind) {
  return kind == ResultKind::particles ? key.particles : key.hydro;
}

}  // namespace

std::vector<std::string> physics_keys(ResultKind kind) {
  std::vector<std::string> keys;
  for (const auto& key : table())
    if (defines(key, kind)) keys.emplace_back(key.key);
  return keys;
}

std::vector<KeyDifference> physics_differences(const Case& saved, const Case& now,
                                               ResultKind kind) {
  std::vector<KeyDifference> differences;
  for (const auto& key : table()) {
    if (!defines(key, kind)) continue;
    auto a = key.value(saved), b = key.value(now);
    if (a != b) differences.push_back({key.key, std::move(a), std::move(b)});
  }
  return differences;
}

void require_same_physics(const Case& saved, const Case& now, ResultKind kind,
                          std::string_view context, std::string_view what) {
  const auto differences = physics_differences(saved, now, kind);
  if (differences.empty()) return;
  std::vector<std::string> items;
  for (const auto& d : differences)
    items.push_back(fmt::format("{} was {}, is now {}", d.key, d.saved, d.now));
  throw InputError(fmt::format("{}: {} belongs to a different case ({}); only the keys of run "
                               "control ({}) may differ",
                               context, what, fmt::join(items, "; "),
                               kind == ResultKind::particles
                                   ? "run.stop_*, run.checkpoint_wall_seconds"
                                   : "run.*, output.*"));
}

}  // namespace freecool
