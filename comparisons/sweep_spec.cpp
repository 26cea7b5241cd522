// The sweep file and its points (sweep_spec.hpp): keys checked, the grid expanded, every
// point's case resolved and checked once at load.
#include "comparisons/sweep_spec.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "comparisons/case_keys.hpp"
#include "comparisons/comparison_case.hpp"
#include "comparisons/point_name.hpp"
#include "comparisons/sweep_keys.hpp"
#include "core/case.hpp"

namespace freecool::comparisons {

namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& message) {
  throw InputError(fmt::format("{}: {}", file.string(), message));
}

std::vector<double> number_list(const std::filesystem::path& file, const toml::node& node,
                                const std::string& key) {
  std::vector<double> values;
  const auto* array = node.as_array();
  if (!array || array->empty())
    bad(file, fmt::format("'{}' must be a non-empty array of numbers", key));
  for (const auto& element : *array) {
    if (auto v = element.value<double>())
      values.push_back(*v);
    else
      bad(file, fmt::format("'{}' must be a non-empty array of numbers", key));
  }
  return values;
}

std::string number_text(double value) { return fmt::format("{:.9g}", value); }

// A TOML value as the file gives it, for messages (a string quoted).
std::string value_text(const toml::node& node) {
  std::ostringstream out;
  if (const auto* text = node.as_string())
    out << '"' << text->get() << '"';
  else
    node.visit([&](auto&& n) { out << n; });
  return out.str();
}

// A grid axis lists each value once: a repeated value would run the same points twice.
void require_distinct(const std::filesystem::path& file, const std::string& key,
                      const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (values[i] == values[j])
        bad(file, fmt::format("'{}' lists {} twice: the grid would have duplicate points; give "
                              "each value once",
                              key, values[i]));
}

// An axis of counts (dimension, particles): whole numbers only, never rounded.
void require_integers(const std::filesystem::path& file, const std::string& key,
                      const std::vector<double>& values) {
  for (double v : values)
    if (!(std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9.0e15))
      bad(file, fmt::format("{} = {}: each value must be an integer", key, v));
}

// The base case with the point's values set; the optional axes only when the sweep has them.
Case point_case(const Case& base, const SweepPoint& point, const toml::table& root) {
  std::vector<CaseKey> keys;
  if (root["dimension"]) keys.push_back({"system.dimension", std::int64_t{point.dimension}});
  if (root["particles"]) keys.push_back({"system.particles", point.particles});
  if (root["packing_fraction"]) keys.push_back({"system.packing_fraction", point.packing_fraction});
  if (root["width"]) keys.push_back({"potential.width", point.width});
  if (root["seeds"]) keys.push_back({"preparation.seed", std::int64_t(point.seed)});
  keys.push_back({"system.restitution", point.restitution});
  keys.push_back({"potential.phi", point.phi});
  return with_case_keys(base, keys);
}

// The point's case, valid and one that compare runs to the end (InputError naming the point).
Case checked_point_case(const SweepSpec& spec, const Case& base, const SweepPoint& point,
                        const toml::table& root) {
  try {
    Case c = point_case(base, point, root);
    require_comparable(c);
    if (!spec.particle_runs) require_hydro_start(c);
    comparison_case(c, spec.snapshots_per_decade);
    return c;
  } catch (const InputError& error) {
    bad(spec.sweep_file,
        fmt::format("point {} ({}): {}", point.index, fmt::join(point.keys, " "), error.what()));
  }
}

// The top-level keys of sweep_keys.cpp's table, for checking and for the message.
bool is_top_key(std::string_view key) {
  static const auto keys = sweep_top_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The sweep file as a table (its text in `text`), keys checked, [quick] applied if asked.
toml::table read_sweep_table(const std::filesystem::path& file, bool quick, std::string& text) {
  std::ifstream input(file);
  if (!input) throw InputError(fmt::format("{}: cannot open the sweep file", file.string()));
  std::stringstream buffer;
  buffer << input.rdbuf();
  text = buffer.str();
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& error) {
    bad(file, fmt::format("TOML syntax error at line {}: {}", error.source().begin.line,
                          error.description()));
  }
  for (const auto& [key, value] : root)
    if (!is_top_key(key.str()))
      bad(file, fmt::format("unknown key '{}' (allowed: {}; `freecool keys --sweep` lists them)",
                            key.str(), fmt::join(sweep_top_keys(), ", ")));
  for (const char* table : {"diagram", "quick"})
    if (root[table] && !root[table].is_table())
      bad(file, fmt::format("'{}' must be a table ([{}])", table, table));
  // [quick] replaces top-level keys.
  if (quick) {
    if (const auto* q = root["quick"].as_table())
      for (const auto& [key, value] : *q) {
        if (!is_top_key(key.str()) || key.str() == "quick" || key.str() == "diagram")
          bad(file, fmt::format("unknown key 'quick.{}' (allowed: the top-level keys but quick "
                                "and diagram)",
                                key.str()));
        root.insert_or_assign(key.str(), value);
      }
  }
  return root;
}

// `set`: the KEY=VALUE overrides of every point.
std::vector<std::string> common_set(const std::filesystem::path& file, const toml::table& root) {
  std::vector<std::string> common;
  if (const auto* set = root["set"].as_array())
    for (const auto& element : *set) {
      auto text = element.value<std::string>();
      if (!text || text->find('=') == std::string::npos)
        bad(file, "'set' must be an array of \"KEY=VALUE\" strings");
      common.push_back(*text);
    }
  else if (root["set"])
    bad(file, "'set' must be an array of \"KEY=VALUE\" strings");
  return common;
}

// hydro and particle_runs: which engines run at every point (`particle_runs`: the command's
// --no-particles if given, else the file's).
void read_engines(const std::filesystem::path& file, const toml::table& root, SweepSpec& spec,
                  std::optional<bool> particle_runs) {
  for (const char* key : {"hydro", "particle_runs"})
    if (root[key] && !root[key].value_exact<bool>())
      bad(file, fmt::format("{} = {}: allowed true or false", key, value_text(*root[key].node())));
  spec.hydro = root["hydro"].value_or(false);
  spec.particle_runs = particle_runs.value_or(root["particle_runs"].value_or(true));
  if (spec.particle_runs) return;
  if (root["hydro"] && !spec.hydro)
    bad(file, "particle_runs = false with hydro = false: nothing would run at a point; allowed: "
              "hydro = true or no hydro key (the hydro alone runs)");
  spec.hydro = true;
}

// snapshots_per_decade and [diagram].
void read_run_options(const std::filesystem::path& file, const toml::table& root, SweepSpec& spec) {
  if (root["snapshots_per_decade"]) {
    auto s = root["snapshots_per_decade"].value<int64_t>();
    if (!s || *s < 1 || *s > 100) bad(file, "'snapshots_per_decade' must be an integer in 1..100");
    spec.snapshots_per_decade = int(*s);
  }
  if (const auto* diagram = root["diagram"].as_table()) {
    for (const auto& [key, value] : *diagram) {
      const std::string k(key.str());
      if (k == "critical_restitution") {
        auto v = value.value<double>();
        if (!v || *v < 0.0 || *v >= 1.0)
          bad(file, "'diagram.critical_restitution' must be in [0, 1) (0: from theory)");
        spec.critical_restitution = *v;
      } else if (k == "gamma_critical_restitutions") {
        spec.gamma_critical_restitutions = number_list(file, value, "diagram." + k);
        for (double rc : spec.gamma_critical_restitutions)
          if (!(rc > 0.0 && rc < 1.0))
            bad(file, fmt::format("diagram.gamma_critical_restitutions = {}: each r_c of the "
                                  "r-Gamma* lines must be in (0, 1)",
                                  rc));
      } else if (k == "temperatures") {
        spec.temperatures = number_list(file, value, "diagram." + k);
        for (double t : spec.temperatures)
          if (!(t > 0.0 && std::isfinite(t)))
            bad(file, fmt::format("diagram.temperatures = {}: each granular temperature T_g "
                                  "must be > 0 (phi_c = Gamma*_c T_g)",
                                  t));
      } else {
        bad(file, fmt::format("unknown key 'diagram.{}' (allowed: critical_restitution, "
                              "gamma_critical_restitutions, temperatures)",
                              k));
      }
    }
  }
}

// `seeds`: a count n (the base case's seed and the n - 1 after it) or distinct seed values;
// absent: the base case's seed alone (and no preparation.seed key is set).
std::vector<std::uint64_t> read_seeds(const std::filesystem::path& file, const toml::table& root,
                                      const Case& base) {
  const auto* node = root["seeds"].node();
  if (!node) return {base.preparation.seed};
  const std::string allowed =
      "allowed: a count 1..10000 (seeds = 4) or an array of distinct integer seeds in "
      "0..2^63-1 (seeds = [1, 7, 9])";
  std::vector<std::uint64_t> seeds;
  if (const auto count = node->value_exact<std::int64_t>()) {
    if (*count < 1 || *count > 10000) bad(file, fmt::format("seeds = {}: {}", *count, allowed));
    for (std::int64_t k = 0; k < *count; ++k)
      seeds.push_back(base.preparation.seed + std::uint64_t(k));
    return seeds;
  }
  const auto* array = node->as_array();
  if (!array || array->empty())
    bad(file, "'seeds' must be a count or an array of seeds; " + allowed);
  for (const auto& element : *array) {
    const auto seed = element.value_exact<std::int64_t>();
    if (!seed || *seed < 0)
      bad(file, fmt::format("seeds[{}] is not an integer seed >= 0; {}", seeds.size(), allowed));
    for (auto s : seeds)
      if (s == std::uint64_t(*seed))
        bad(file, fmt::format("'seeds' lists {} twice: the same realisation would run twice; {}",
                              *seed, allowed));
    seeds.push_back(std::uint64_t(*seed));
  }
  return seeds;
}

// The grid's axes: the optional ones default to the base case's value (one entry, no key set).
struct GridAxes {
  std::vector<double> dimensions, particle_counts, packings, widths, restitutions, phis;
  std::vector<std::uint64_t> seeds;
};

GridAxes read_axes(const SweepSpec& spec, const toml::table& root, const Case& base,
                   std::vector<double> restitutions, std::vector<double> phis) {
  auto optional_axis = [&](const char* key, double fallback) {
    auto values = root[key] ? number_list(spec.sweep_file, *root[key].node(), key)
                            : std::vector<double>{fallback};
    require_distinct(spec.sweep_file, key, values);
    return values;
  };
  GridAxes axes;
  axes.dimensions = optional_axis("dimension", base.system.dimension);
  axes.particle_counts = optional_axis("particles", double(base.system.particles));
  require_integers(spec.sweep_file, "dimension", axes.dimensions);
  for (double d : axes.dimensions)
    if (d != 2.0 && d != 3.0)
      bad(spec.sweep_file, fmt::format("dimension = {}: allowed 2 or 3", d));
  require_integers(spec.sweep_file, "particles", axes.particle_counts);
  axes.packings = optional_axis("packing_fraction", base.system.packing_fraction);
  axes.widths = optional_axis("width", base.potential.width);
  axes.restitutions = std::move(restitutions);
  axes.phis = std::move(phis);
  axes.seeds = read_seeds(spec.sweep_file, root, base);
  return axes;
}

// The point's own keys (the grid's axes and seeds the sweep file gives) as KEY=VALUE.
std::vector<std::string> point_keys(const SweepPoint& p, const toml::table& root) {
  std::vector<std::string> keys;
  if (root["dimension"]) keys.push_back(fmt::format("system.dimension={}", p.dimension));
  if (root["particles"]) keys.push_back(fmt::format("system.particles={}", p.particles));
  if (root["packing_fraction"])
    keys.push_back("system.packing_fraction=" + number_text(p.packing_fraction));
  if (root["width"]) keys.push_back("potential.width=" + number_text(p.width));
  keys.push_back("system.restitution=" + number_text(p.restitution));
  keys.push_back("potential.phi=" + number_text(p.phi));
  if (root["seeds"]) keys.push_back(fmt::format("preparation.seed={}", p.seed));
  return keys;
}

// One realisation: its case resolved and checked, its folder named by the case's hash.
void add_point(SweepSpec& spec, const toml::table& root, const Case& base, SweepPoint point) {
  point.index = spec.points.size();
  point.keys = point_keys(point, root);
  point.run_case = checked_point_case(spec, base, point, root);
  const auto stem =
      fmt::format("D{}_N{}_nu{}_w{}_r{}_phi{}_seed{}", point.dimension, point.particles,
                  number_text(point.packing_fraction), number_text(point.width),
                  number_text(point.restitution), number_text(point.phi), point.seed);
  point.name = point_folder_name(comparison_case(point.run_case, spec.snapshots_per_decade), stem,
                                 spec.particle_runs);
  spec.points.push_back(std::move(point));
}

// The grid: D x N x nu x omega x r x phi, each grid point once per seed (innermost).
void add_points(SweepSpec& spec, const toml::table& root, const Case& base, const GridAxes& axes) {
  spec.seeds_per_point = axes.seeds.size();
  for (double dimension : axes.dimensions)
    for (double particles : axes.particle_counts)
      for (double packing : axes.packings)
        for (double width : axes.widths)
          for (double r : axes.restitutions)
            for (double phi : axes.phis) {
              SweepPoint point;
              point.grid_index = spec.grid_points++;
              point.dimension = int(dimension);
              point.particles = std::int64_t(std::llround(particles));
              point.packing_fraction = packing;
              point.restitution = r;
              point.phi = phi;
              point.width = width;
              for (const auto seed : axes.seeds) {
                point.seed = seed;
                add_point(spec, root, base, point);
              }
            }
  // Distinct cases have distinct hashes but for a 1-in-1e12 chance per pair: never share one.
  std::map<std::string, std::size_t> seen;
  for (const auto& p : spec.points)
    if (auto [it, fresh] = seen.emplace(p.name.substr(0, p.name.find('_')), p.index); !fresh)
      bad(spec.sweep_file, fmt::format("points {} and {} have the same case hash {}: change a "
                                       "value slightly",
                                       it->second, p.index, it->first));
}

}  // namespace

SweepSpec load_sweep(const std::filesystem::path& file, bool quick,
                     std::optional<bool> particle_runs) {
  SweepSpec spec;
  spec.sweep_file = file;
  const toml::table root = read_sweep_table(file, quick, spec.text);
  const auto case_value = root["case"].value<std::string>();
  if (!case_value) bad(file, "'case' (the base case file) is required, a string");
  spec.base_case = std::filesystem::path(*case_value).is_absolute()
                       ? std::filesystem::path(*case_value)
                       : file.parent_path() / *case_value;
  if (!root["restitution"]) bad(file, "'restitution' (array of r in (0, 1)) is required");
  if (!root["phi"]) bad(file, "'phi' (array of step heights) is required");
  const auto restitutions = number_list(file, *root["restitution"].node(), "restitution");
  for (double r : restitutions)
    if (!(r > 0.0 && r < 1.0))
      bad(file, fmt::format("restitution = {}: each r must be in (0, 1) (a cooling gas)", r));
  const auto phis = number_list(file, *root["phi"].node(), "phi");
  require_distinct(file, "restitution", restitutions);
  require_distinct(file, "phi", phis);
  const auto common = common_set(file, root);
  read_engines(file, root, spec, particle_runs);
  read_run_options(file, root, spec);
  const Case base = load_case(spec.base_case, common);
  add_points(spec, root, base, read_axes(spec, root, base, restitutions, phis));
  return spec;
}

}  // namespace freecool::comparisons
