// Reading and validating a case (TOML, toml++): one schema table lists every key with its
// type, default, allowed range and documentation; load checks types, ranges, unknown keys
// and derived quantities (box side, lattice fit), and fills in defaults.
#include "core/case.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/geometry.hpp"
#include "core/kinetic.hpp"

namespace freecool {
namespace {

enum class Kind { Integer, IntegerOrAuto, Float, Boolean, String, FloatArray };

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::Integer: return "an integer";
    case Kind::IntegerOrAuto: return "an integer or \"auto\"";
    case Kind::Float: return "a number";
    case Kind::Boolean: return "true or false";
    case Kind::String: return "a string";
    case Kind::FloatArray: return "an array of numbers";
  }
  return "?";
}

// The value of one key after type checking: exactly one member is meaningful.
struct Value {
  std::int64_t integer = 0;  // IntegerOrAuto: 0 for "auto"
  double number = 0.0;
  bool boolean = false;
  std::string text;
  std::vector<double> numbers;
};

struct KeySpec {
  std::string key;            // dotted: "system.dimension"
  Kind kind;
  std::string default_value;  // TOML text; empty: no default (optional or required)
  bool required = false;
  std::string allowed;        // human-readable range, used in errors and docs
  std::string doc;
  std::function<bool(const Value&)> in_range;  // null: any value of the type
  std::function<void(Case&, const Value&)> assign;
};

[[noreturn]] void fail(std::string_view source, const std::string& message) {
  throw InputError(fmt::format("{}: {}", source, message));
}

std::string show(const toml::node& node) {
  std::ostringstream out;
  if (auto* s = node.as_string()) {
    out << '"' << s->get() << '"';
  } else if (auto* f = node.as_floating_point()) {
    out << fmt::format("{}", f->get());
  } else {
    node.visit([&](auto&& n) { out << n; });
  }
  return out.str();
}

auto positive = [](const Value& v) { return v.number > 0.0; };

std::vector<KeySpec> make_schema() {
  std::vector<KeySpec> s;
  auto add = [&](KeySpec spec) { s.push_back(std::move(spec)); };
  // [system]
  add({"system.dimension", Kind::Integer, "", true, "2 or 3", "space dimension",
       [](const Value& v) { return v.integer == 2 || v.integer == 3; },
       [](Case& c, const Value& v) { c.system.dimension = int(v.integer); }});
  add({"system.particles", Kind::Integer, "", true, "2 <= N <= 100000000", "number of particles N",
       [](const Value& v) { return v.integer >= 2 && v.integer <= 100000000; },
       [](Case& c, const Value& v) { c.system.particles = v.integer; }});
  add({"system.packing_fraction", Kind::Float, "", true,
       "0 < nu < 0.9 (and the preparation lattice must fit)", "packing fraction nu",
       [](const Value& v) { return v.number > 0.0 && v.number < 0.9; },
       [](Case& c, const Value& v) { c.system.packing_fraction = v.number; }});
  add({"system.restitution", Kind::Float, "", true, "0 < r <= 1",
       "normal coefficient of restitution r of core collisions",
       [](const Value& v) { return v.number > 0.0 && v.number <= 1.0; },
       [](Case& c, const Value& v) { c.system.restitution = v.number; }});
  // [potential]
  add({"potential.phi", Kind::Float, "0.0", false, "-10 <= phi <= 10",
       "step height in units of T0: < 0 well (attractive), > 0 shoulder (repulsive), 0 hard",
       [](const Value& v) { return std::abs(v.number) <= 10.0; },
       [](Case& c, const Value& v) { c.potential.phi = v.number; }});
  add({"potential.width", Kind::Float, "1.5", false, "1 < omega <= 10",
       "step radius omega in diameters",
       [](const Value& v) { return v.number > 1.0 && v.number <= 10.0; },
       [](Case& c, const Value& v) { c.potential.width = v.number; }});
  // [preparation]
  add({"preparation.seed", Kind::Integer, "1", false, "0 <= seed < 2^63",
       "random seed (velocities, perturbations)",
       [](const Value& v) { return v.integer >= 0; },
       [](Case& c, const Value& v) { c.preparation.seed = std::uint64_t(v.integer); }});
  add({"preparation.equilibration_collisions", Kind::Float, "100.0", false, "0 <= C <= 1e6",
       "elastic collisions per particle (potential on) before cooling starts",
       [](const Value& v) { return v.number >= 0.0 && v.number <= 1e6; },
       [](Case& c, const Value& v) { c.preparation.equilibration_collisions = v.number; }});
  // [run]
  add({"run.stop_tau", Kind::Float, "", false, "tau > 0", "stop at this scaled time tau",
       positive, [](Case& c, const Value& v) { c.run.stop_tau = v.number; }});
  add({"run.stop_collisions_per_particle", Kind::Float, "", false, "C > 0",
       "stop after this many core collisions per particle", positive,
       [](Case& c, const Value& v) { c.run.stop_collisions_per_particle = v.number; }});
  add({"run.stop_temperature", Kind::Float, "", false, "0 < T < 1",
       "stop when the granular temperature falls below this (T0 = 1)",
       [](const Value& v) { return v.number > 0.0 && v.number < 1.0; },
       [](Case& c, const Value& v) { c.run.stop_temperature = v.number; }});
  add({"run.stop_wall_seconds", Kind::Float, "", false, "seconds > 0",
       "stop after this much wall-clock time (a checkpoint is written)", positive,
       [](Case& c, const Value& v) { c.run.stop_wall_seconds = v.number; }});
  add({"run.tc", Kind::Float, "1e-3", false, "0 <= tc <= 1",
       "TC-model time: a core collision is elastic if a partner collided less than tc ago "
       "(in run.tc_units; 0 disables)",
       [](const Value& v) { return v.number >= 0.0 && v.number <= 1.0; },
       [](Case& c, const Value& v) { c.run.tc = v.number; }});
  add({"run.tc_units", Kind::String, "\"collision_time\"", false, "\"time\" or \"collision_time\"",
       "units of run.tc: the time unit d sqrt(m/T0), or the current mean collision time "
       "(Enskog, at the current T_g of the whole system)",
       [](const Value& v) { return v.text == "time" || v.text == "collision_time"; },
       [](Case& c, const Value& v) { c.run.tc_units = v.text; }});
  add({"run.tc_speed", Kind::Float, "0.0", false, "0 <= speed <= 10",
       "the TC model acts only on core collisions whose normal relative speed is below this "
       "many sqrt(T_g/m) (T_g of the whole system; 0: on every core collision)",
       [](const Value& v) { return v.number >= 0.0 && v.number <= 10.0; },
       [](Case& c, const Value& v) { c.run.tc_speed = v.number; }});
  add({"run.elastic_speed", Kind::Float, "0.0", false, "0 <= speed <= 1",
       "a core collision whose normal relative speed is below this many sqrt(T_g/m) is "
       "elastic (T_g of the whole system; 0 disables)",
       [](const Value& v) { return v.number >= 0.0 && v.number <= 1.0; },
       [](Case& c, const Value& v) { c.run.elastic_speed = v.number; }});
  add({"run.checkpoint_wall_seconds", Kind::Float, "300.0", false, "seconds > 0",
       "wall-clock interval between checkpoints", positive,
       [](Case& c, const Value& v) { c.run.checkpoint_wall_seconds = v.number; }});
  // [output]
  add({"output.samples_per_decade", Kind::Integer, "20", false, "1 <= n <= 1000",
       "samples per decade of the logarithmic clock in tau",
       [](const Value& v) { return v.integer >= 1 && v.integer <= 1000; },
       [](Case& c, const Value& v) { c.output.samples_per_decade = int(v.integer); }});
  add({"output.first_tau", Kind::Float, "0.01", false, "0 < tau <= 1",
       "first nonzero sample of the logarithmic clock",
       [](const Value& v) { return v.number > 0.0 && v.number <= 1.0; },
       [](Case& c, const Value& v) { c.output.first_tau = v.number; }});
  add({"output.elastic_samples", Kind::Integer, "50", false, "2 <= n <= 100000",
       "samples of an elastic run (r = 1), evenly spaced in collisions per particle",
       [](const Value& v) { return v.integer >= 2 && v.integer <= 100000; },
       [](Case& c, const Value& v) { c.output.elastic_samples = int(v.integer); }});
  add({"output.snapshots_tau", Kind::FloatArray, "[]", false, "values tau >= 0",
       "write positions and velocities at these tau (0 = the prepared state)",
       [](const Value& v) {
         for (double x : v.numbers)
           if (!(x >= 0.0)) return false;
         return true;
       },
       [](Case& c, const Value& v) { c.output.snapshots_tau = v.numbers; }});
  // [theory]
  add({"theory.relative_tolerance", Kind::Float, "1e-10", false, "1e-14 <= rtol <= 1e-3",
       "CVODE relative tolerance of the mean-field cooling ODE",
       [](const Value& v) { return v.number >= 1e-14 && v.number <= 1e-3; },
       [](Case& c, const Value& v) { c.theory.relative_tolerance = v.number; }});
  add({"theory.absolute_tolerance", Kind::Float, "1e-14", false, "1e-20 <= atol <= 1e-3",
       "CVODE absolute tolerance (on ln T and on collisions per particle)",
       [](const Value& v) { return v.number >= 1e-20 && v.number <= 1e-3; },
       [](Case& c, const Value& v) { c.theory.absolute_tolerance = v.number; }});
  // [hydro]
  add({"hydro.cells", Kind::IntegerOrAuto, "128", false, "4 <= cells <= 4096 or \"auto\"",
       "grid cells per direction; \"auto\": cells of hydro.mean_free_paths_per_cell mean free "
       "paths that resolve the shortest unstable wavelength (hydro/README.md)",
       [](const Value& v) { return v.integer == 0 || (v.integer >= 4 && v.integer <= 4096); },
       [](Case& c, const Value& v) { c.hydro.cells = int(v.integer); }});
  add({"hydro.mean_free_paths_per_cell", Kind::Float, "1.0", false, "1 <= m <= 100",
       "with cells = \"auto\": the cell side in Enskog mean free paths (Navier-Stokes needs "
       "h >~ lambda)",
       [](const Value& v) { return v.number >= 1.0 && v.number <= 100.0; },
       [](Case& c, const Value& v) { c.hydro.mean_free_paths_per_cell = v.number; }});
  add({"hydro.initial", Kind::String, "\"random\"", false,
       "\"homogeneous\", \"random\", \"mode\" or \"file\"", "initial fields of the hydro run",
       [](const Value& v) {
         return v.text == "homogeneous" || v.text == "random" || v.text == "mode" ||
                v.text == "file";
       },
       [](Case& c, const Value& v) { c.hydro.initial = v.text; }});
  add({"hydro.perturbation", Kind::Float, "1e-3", false,
       "0 <= A < 1; \"mode\" with mode = \"density\": nu (1 + A) < 0.999; \"random\": "
       "< 1/sqrt(2M) = 0.144 (2D, M = 24 modes) or 0.0625 (3D, M = 128) for every seed, above "
       "that only if the drawn field stays positive (checked before the first step)",
       "relative amplitude of the initial perturbation",
       [](const Value& v) { return v.number >= 0.0 && v.number < 1.0; },
       [](Case& c, const Value& v) { c.hydro.perturbation = v.number; }});
  add({"hydro.mode", Kind::String, "\"shear\"", false, "\"shear\" or \"density\"",
       "with initial = \"mode\": the single mode at k_min along x",
       [](const Value& v) { return v.text == "shear" || v.text == "density"; },
       [](Case& c, const Value& v) { c.hydro.mode = v.text; }});
  add({"hydro.initial_file", Kind::String, "\"\"", false, "a path to an HDF5 file of fields",
       "with initial = \"file\": packing_fraction, velocity, granular_temperature datasets",
       nullptr, [](Case& c, const Value& v) { c.hydro.initial_file = v.text; }});
  add({"hydro.transport", Kind::String, "\"enskog\"", false, "\"enskog\" or \"garzo-dufty\"",
       "set of transport coefficients (physics.md section 5)",
       [](const Value& v) { return v.text == "enskog" || v.text == "garzo-dufty"; },
       [](Case& c, const Value& v) { c.hydro.transport = v.text; }});
  add({"hydro.cfl", Kind::Float, "0.4", false, "0 < cfl <= 1",
       "Courant number of the adaptive time step",
       [](const Value& v) { return v.number > 0.0 && v.number <= 1.0; },
       [](Case& c, const Value& v) { c.hydro.cfl = v.number; }});
  // [stability]
  add({"stability.critical_restitution", Kind::Float, "0.0", false, "0 (theory) or 0 < r_c < 1",
       "user-given classical r_c for the transition lines (0: use the theory's r_c)",
       [](const Value& v) { return v.number >= 0.0 && v.number < 1.0; },
       [](Case& c, const Value& v) { c.stability.critical_restitution = v.number; }});
  add({"stability.temperatures", Kind::FloatArray, "[1e-3, 1e-4, 1e-5]", false,
       "values 0 < T_g <= 1", "temperatures of the swept transition lines phi_c = Gamma*_c T_g",
       [](const Value& v) {
         for (double x : v.numbers)
           if (!(x > 0.0 && x <= 1.0)) return false;
         return true;
       },
       [](Case& c, const Value& v) { c.stability.temperatures = v.numbers; }});
  add({"stability.restitution_points", Kind::Integer, "200", false, "2 <= n <= 100000",
       "points in r of each transition line",
       [](const Value& v) { return v.integer >= 2 && v.integer <= 100000; },
       [](Case& c, const Value& v) { c.stability.restitution_points = int(v.integer); }});
  add({"stability.growth_threshold", Kind::Float, "10.0", false, "amplification > 1",
       "a mode's accumulated amplification that marks the onset of clustering/shear",
       [](const Value& v) { return v.number > 1.0; },
       [](Case& c, const Value& v) { c.stability.growth_threshold = v.number; }});
  add({"stability.harmonics", Kind::Integer, "4", false, "1 <= n <= 64",
       "modes k = n k_min, n = 1..harmonics, integrated in time",
       [](const Value& v) { return v.integer >= 1 && v.integer <= 64; },
       [](Case& c, const Value& v) { c.stability.harmonics = int(v.integer); }});
  return s;
}

const std::vector<KeySpec>& schema() {
  static const std::vector<KeySpec> table = make_schema();
  return table;
}

const KeySpec* find_spec(std::string_view key) {
  for (const auto& spec : schema())
    if (spec.key == key) return &spec;
  return nullptr;
}

std::string keys_of_section(std::string_view section) {
  std::vector<std::string> names;
  for (const auto& spec : schema()) {
    auto dot = spec.key.find('.');
    if (spec.key.substr(0, dot) == section) names.push_back(spec.key.substr(dot + 1));
  }
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string sections() {
  std::vector<std::string> names;
  for (const auto& spec : schema()) {
    auto name = spec.key.substr(0, spec.key.find('.'));
    if (names.empty() || names.back() != name) names.push_back(name);
  }
  return fmt::format("[{}]", fmt::join(names, "], ["));
}

// Type check and conversion of one node; the error names key, value and expected type.
Value convert(std::string_view source, const KeySpec& spec, const toml::node& node) {
  Value value;
  auto wrong_type = [&] {
    fail(source, fmt::format("key '{}' = {} has the wrong type: expected {} ({})", spec.key,
                             show(node), kind_name(spec.kind), spec.allowed));
  };
  auto finite = [&](double x) {
    if (!std::isfinite(x))
      fail(source, fmt::format("key '{}' = {} is not a finite number: allowed {}", spec.key,
                               show(node), spec.allowed));
    return x;
  };
  switch (spec.kind) {
    case Kind::Integer:
      if (!node.is_integer()) wrong_type();
      value.integer = node.as_integer()->get();
      break;
    case Kind::IntegerOrAuto:
      if (node.is_string() && node.as_string()->get() == "auto") break;  // integer 0
      if (!node.is_integer()) wrong_type();
      value.integer = node.as_integer()->get();
      if (value.integer == 0) value.integer = -1;  // 0 holds "auto": a given 0 is out of range
      break;
    case Kind::Float:
      if (node.is_integer())
        value.number = double(node.as_integer()->get());
      else if (node.is_floating_point())
        value.number = finite(node.as_floating_point()->get());
      else
        wrong_type();
      break;
    case Kind::Boolean:
      if (!node.is_boolean()) wrong_type();
      value.boolean = node.as_boolean()->get();
      break;
    case Kind::String:
      if (!node.is_string()) wrong_type();
      value.text = node.as_string()->get();
      break;
    case Kind::FloatArray: {
      const auto* array = node.as_array();
      if (!array) wrong_type();
      for (const auto& element : *array) {
        if (element.is_integer())
          value.numbers.push_back(double(element.as_integer()->get()));
        else if (element.is_floating_point())
          value.numbers.push_back(finite(element.as_floating_point()->get()));
        else
          wrong_type();
      }
      break;
    }
  }
  if (spec.in_range && !spec.in_range(value))
    fail(source, fmt::format("key '{}' = {} is out of range: allowed {}", spec.key, show(node),
                             spec.allowed));
  return value;
}

// Parses the value of --set KEY=VALUE as a TOML value; a bare word becomes a string.
void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected KEY=VALUE, e.g. system.restitution=0.9",
                                 assignment));
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const KeySpec* spec = find_spec(key);
  if (!spec) {
    const auto section = key.substr(0, key.find('.'));
    const auto known = keys_of_section(section);
    throw InputError(fmt::format("--set: unknown key '{}'; {}", key,
                                 known.empty() ? "sections are " + sections()
                                               : "keys of [" + section + "] are " + known));
  }
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("value", text);  // a bare word: take it as a string
  }
  const auto dot = key.find('.');
  const auto section = key.substr(0, dot), name = key.substr(dot + 1);
  if (!root.contains(section)) root.insert(section, toml::table{});
  auto* table = root[section].as_table();
  if (!table) throw InputError(fmt::format("--set {}: [{}] is not a table", key, section));
  auto* node = parsed.get("value");
  node->visit([&](auto&& v) { table->insert_or_assign(name, v); });
}

// TOML text of a checked value, numbers in their shortest round-trip form.
std::string value_as_toml(const KeySpec& spec, const Value& value) {
  auto number = [](double x) {
    std::string text = fmt::format("{}", x);
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    return text;
  };
  switch (spec.kind) {
    case Kind::Integer: return fmt::format("{}", value.integer);
    case Kind::IntegerOrAuto:
      return value.integer == 0 ? std::string("\"auto\"") : fmt::format("{}", value.integer);
    case Kind::Float: return number(value.number);
    case Kind::Boolean: return value.boolean ? "true" : "false";
    case Kind::String: {
      std::ostringstream out;
      out << toml::value<std::string>(value.text);
      return out.str();
    }
    case Kind::FloatArray: {
      std::vector<std::string> items;
      for (double x : value.numbers) items.push_back(number(x));
      return fmt::format("[{}]", fmt::join(items, ", "));
    }
  }
  return "";
}

void check_known_keys(std::string_view source, const toml::table& root) {
  for (auto&& [section, node] : root) {
    const std::string section_name(section.str());
    const auto* table = node.as_table();
    if (!table) {
      fail(source, fmt::format("unknown top-level key '{}': a case has the sections {}",
                               section_name, sections()));
    }
    const auto known = keys_of_section(section_name);
    if (known.empty())
      fail(source, fmt::format("unknown section [{}]: a case has the sections {}", section_name,
                               sections()));
    for (auto&& [key, value] : *table) {
      const auto dotted = section_name + "." + std::string(key.str());
      if (!find_spec(dotted))
        fail(source, fmt::format("unknown key '{}' (line {}): keys of [{}] are {}", dotted,
                                 value.source().begin.line, section_name, known));
    }
  }
}

void check_derived(std::string_view source, const Case& c) {
  if (const auto problem = geometry_problem(c); !problem.empty()) fail(source, problem);
  const auto& run = c.run;
  if (!run.stop_tau && !run.stop_collisions_per_particle && !run.stop_temperature &&
      !run.stop_wall_seconds)
    fail(source,
         "no stop condition: give at least one of run.stop_tau, "
         "run.stop_collisions_per_particle, run.stop_temperature, run.stop_wall_seconds");
  if (!c.dissipative() && !run.stop_collisions_per_particle && !run.stop_wall_seconds)
    fail(source, fmt::format("key 'system.restitution' = 1 (elastic): tau and the temperature "
                             "stay constant, so give run.stop_collisions_per_particle or "
                             "run.stop_wall_seconds"));
  // A single density mode reaches nu0 (1 + A); the hydro's closures end at nu = 0.999.
  if (c.hydro.initial == "mode" && c.hydro.mode == "density" &&
      c.system.packing_fraction * (1.0 + c.hydro.perturbation) >= 0.999)
    fail(source, fmt::format("key 'hydro.perturbation' = {} with hydro.initial = \"mode\", "
                             "hydro.mode = \"density\": the densest cell has nu0 (1 + A) = {:.4g} "
                             "(system.packing_fraction = {}); allowed A < {:.4g} "
                             "(nu0 (1 + A) < 0.999)",
                             c.hydro.perturbation,
                             c.system.packing_fraction * (1.0 + c.hydro.perturbation),
                             c.system.packing_fraction, 0.999 / c.system.packing_fraction - 1.0));
  if (c.hydro.initial == "file") {
    if (c.hydro.initial_file.empty())
      fail(source, "key 'hydro.initial' = \"file\" needs hydro.initial_file (an HDF5 file)");
    if (!std::filesystem::exists(c.hydro.initial_file))
      fail(source, fmt::format("key 'hydro.initial_file' = \"{}\": no such file",
                               c.hydro.initial_file));
  }
}

}  // namespace

double Case::box_side() const {
  return kinetic::box_side(system.dimension, double(system.particles), system.packing_fraction);
}

double Case::number_density() const {
  return kinetic::number_density(system.dimension, system.packing_fraction);
}

double Case::enskog_time() const {
  return kinetic::enskog_time(system.dimension, system.packing_fraction, 1.0);
}

double Case::lattice_nearest_distance() const {
  return preparation_lattice(system.dimension, system.particles, box_side()).nearest_distance;
}

Case parse_case(std::string_view toml_text, std::string_view source_name,
                const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& error) {
    throw InputError(fmt::format("{}: TOML syntax error at line {}, column {}: {}", source_name,
                                 error.source().begin.line, error.source().begin.column,
                                 error.description()));
  }
  check_known_keys(source_name, root);
  for (const auto& assignment : overrides) apply_override(root, assignment);

  Case result;
  std::string case_text, current_section;
  for (const auto& spec : schema()) {
    const auto dot = spec.key.find('.');
    const auto section = spec.key.substr(0, dot), name = spec.key.substr(dot + 1);
    const toml::node* node = nullptr;
    if (auto* table = root[section].as_table()) node = table->get(name);
    if (!node) {
      if (spec.required)
        fail(source_name, fmt::format("missing key '{}' ({}; allowed {})", spec.key, spec.doc,
                                      spec.allowed));
      if (spec.default_value.empty()) continue;  // optional without default
      // Fill the default into the table, so the stored case text is complete.
      apply_override(root, spec.key + "=" + spec.default_value);
      result.defaulted_keys.push_back(spec.key);
      node = root[section].as_table()->get(name);
    }
    const Value value = convert(source_name, spec, *node);
    spec.assign(result, value);
    if (section != current_section) {
      case_text += fmt::format("{}[{}]\n", case_text.empty() ? "" : "\n", section);
      current_section = section;
    }
    case_text += fmt::format("{} = {}\n", name, value_as_toml(spec, value));
  }
  check_derived(source_name, result);
  result.text = case_text;
  result.name = std::filesystem::path(std::string(source_name)).stem().string();
  return result;
}

Case load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(fmt::format("case file '{}': cannot be read (no such file?)", file.string()));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_case(buffer.str(), file.string(), overrides);
}

std::vector<KeyDoc> case_key_docs() {
  std::vector<KeyDoc> docs;
  for (const auto& spec : schema()) {
    std::string type = kind_name(spec.kind);
    docs.push_back({spec.key, type,
                    spec.required ? "required"
                                  : (spec.default_value.empty() ? "unset" : spec.default_value),
                    spec.allowed, spec.doc});
  }
  return docs;
}

}  // namespace freecool
