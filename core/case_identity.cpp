// The physics keys of each kind of result and the same-physics check (case_identity.hpp).
#include "core/case_identity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include <algorithm>
#include <functional>
#include <map>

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
      {"run.tc_units", [](const Case& c) { return text(c.run.tc_units); }, true, false},
      {"run.tc_speed", [](const Case& c) { return text(c.run.tc_speed); }, true, false},
      {"run.elastic_speed", [](const Case& c) { return text(c.run.elastic_speed); }, true, false},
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

// A TOML value as text that is equal exactly when the values are: numbers in the shortest
// form that reads back exactly; the snapshot times as a set (as snapshot_set).
std::string value_text(const std::string& key, const toml::node& node) {
  if (const auto* array = node.as_array()) {
    std::vector<std::string> items;
    std::vector<double> numbers;
    for (const auto& element : *array) {
      if (auto v = element.value<double>(); v && element.is_number())
        numbers.push_back(*v);
      items.push_back(value_text(key, element));
    }
    if (key == "output.snapshots_tau" && numbers.size() == array->size()) {
      std::sort(numbers.begin(), numbers.end());
      numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
      return fmt::format("[{}]", fmt::join(numbers, ", "));
    }
    return fmt::format("[{}]", fmt::join(items, ", "));
  }
  if (auto v = node.as_integer()) return text(v->get());
  if (auto v = node.as_floating_point()) return text(v->get());
  if (auto v = node.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = node.as_string()) return fmt::format("\"{}\"", v->get());
  return "?";
}

// dotted key -> value text of a case text ([section] key = value).
std::map<std::string, std::string> flat_keys(const toml::table& root) {
  std::map<std::string, std::string> keys;
  for (const auto& [section, node] : root) {
    const auto* table = node.as_table();
    if (!table) {
      keys[std::string(section.str())] = value_text(std::string(section.str()), node);
      continue;
    }
    for (const auto& [name, value] : *table) {
      const auto key = fmt::format("{}.{}", section.str(), name.str());
      keys[key] = value_text(key, value);
    }
  }
  return keys;
}

}  // namespace

std::vector<KeyDifference> result_differences(std::string_view stored_text, const Case& now) {
  toml::table stored_root, now_root;
  try {
    stored_root = toml::parse(stored_text);
  } catch (const toml::parse_error&) {
    return {{"case", "unreadable", "the requested case"}};
  }
  now_root = toml::parse(now.text);
  auto stored = flat_keys(stored_root), requested = flat_keys(now_root);
  for (auto* keys : {&stored, &requested}) keys->erase("run.checkpoint_wall_seconds");
  std::vector<KeyDifference> differences;
  for (const auto& [key, value] : stored) {
    const auto other = requested.find(key);
    const std::string now_value = other == requested.end() ? "unset" : other->second;
    if (now_value != value) differences.push_back({key, value, now_value});
  }
  for (const auto& [key, value] : requested)
    if (!stored.count(key)) differences.push_back({key, "unset", value});
  return differences;
}

std::string result_identity(const Case& c) {
  auto keys = flat_keys(toml::parse(c.text));
  keys.erase("run.checkpoint_wall_seconds");
  std::string identity;
  for (const auto& [key, value] : keys) identity += fmt::format("{} = {}\n", key, value);
  return identity;
}

std::string describe(const std::vector<KeyDifference>& differences) {
  std::vector<std::string> items;
  for (const auto& d : differences)
    items.push_back(fmt::format("{} was {}, is now {}", d.key, d.saved, d.now));
  return fmt::format("{}", fmt::join(items, "; "));
}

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
  throw InputError(fmt::format("{}: {} belongs to a different case ({}); only the keys of run "
                               "control ({}) may differ",
                               context, what, describe(differences),
                               kind == ResultKind::particles
                                   ? "run.stop_*, run.checkpoint_wall_seconds"
                                   : "run.*, output.*"));
}

}  // namespace freecool
