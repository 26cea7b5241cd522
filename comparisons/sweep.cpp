// (r, phi) sweeps over MPI ranks, resumable, collected into sweep.h5 and drawn as the paper's
// phase diagrams (see sweep.hpp for the file format and the scheduling rule).
#include "comparisons/sweep.hpp"

#include <mpi.h>
#include <fmt/core.h>
#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "comparisons/case_keys.hpp"
#include "comparisons/classification.hpp"
#include "comparisons/compare.hpp"
#include "comparisons/comparison_case.hpp"
#include "comparisons/stage_runner.hpp"
#include "comparisons/stored_case.hpp"
#include "core/case.hpp"
#include "core/h5.hpp"
#include "core/run_lock.hpp"
#include "stability/lines.hpp"
#include "stability/linear.hpp"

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

// A grid axis lists each value once: a repeated value would run the same points twice.
void require_distinct(const std::filesystem::path& file, const std::string& key,
                      const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (values[i] == values[j])
        bad(file, fmt::format("'{}' lists {} twice: the grid would have duplicate points; give "
                              "each value once", key, values[i]));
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
    comparison_case(c, spec.snapshots_per_decade);
    return c;
  } catch (const InputError& error) {
    bad(spec.sweep_file, fmt::format("point {}: {}", point.name, error.what()));
  }
}

const std::set<std::string> top_keys = {"case",      "restitution",      "phi",
                                        "particles", "packing_fraction", "dimension",
                                        "set",       "hydro",            "snapshots_per_decade",
                                        "width",     "diagram",          "quick"};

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
    if (!top_keys.count(std::string(key.str())))
      bad(file, fmt::format("unknown key '{}' (allowed: case, restitution, phi, particles, "
                            "packing_fraction, dimension, width, set, hydro, snapshots_per_decade, "
                            "[diagram], [quick])", key.str()));
  // [quick] replaces top-level keys.
  if (quick) {
    if (const auto* q = root["quick"].as_table())
      for (const auto& [key, value] : *q) {
        if (!top_keys.count(std::string(key.str())) || key.str() == "quick" || key.str() == "diagram")
          bad(file, fmt::format("unknown key 'quick.{}'", key.str()));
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

// hydro, snapshots_per_decade and [diagram].
void read_run_options(const std::filesystem::path& file, const toml::table& root, SweepSpec& spec) {
  if (root["hydro"]) {
    auto h = root["hydro"].value<bool>();
    if (!h) bad(file, "'hydro' must be true or false");
    spec.hydro = *h;
  }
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
                                  "r-Gamma* lines must be in (0, 1)", rc));
      } else if (k == "temperatures") {
        spec.temperatures = number_list(file, value, "diagram." + k);
        for (double t : spec.temperatures)
          if (!(t > 0.0 && std::isfinite(t)))
            bad(file, fmt::format("diagram.temperatures = {}: each granular temperature T_g "
                                  "must be > 0 (phi_c = Gamma*_c T_g)", t));
      } else {
        bad(file, fmt::format("unknown key 'diagram.{}' (allowed: critical_restitution, "
                              "gamma_critical_restitutions, temperatures)", k));
      }
    }
  }
}

// The grid: D x N x nu x omega x r x phi, r and phi given, the optional axes defaulting to the
// base case's value (one entry, no key set).
void add_points(SweepSpec& spec, const toml::table& root, const Case& base,
                const std::vector<double>& restitutions, const std::vector<double>& phis) {
  auto optional_axis = [&](const char* key, double fallback) {
    auto values = root[key] ? number_list(spec.sweep_file, *root[key].node(), key)
                            : std::vector<double>{fallback};
    require_distinct(spec.sweep_file, key, values);
    return values;
  };
  const auto dimensions = optional_axis("dimension", base.system.dimension);
  const auto particle_counts = optional_axis("particles", double(base.system.particles));
  require_integers(spec.sweep_file, "dimension", dimensions);
  for (double d : dimensions)
    if (d != 2.0 && d != 3.0) bad(spec.sweep_file, fmt::format("dimension = {}: allowed 2 or 3", d));
  require_integers(spec.sweep_file, "particles", particle_counts);
  const auto packings = optional_axis("packing_fraction", base.system.packing_fraction);
  const auto widths = optional_axis("width", base.potential.width);
  for (double dimension : dimensions)
    for (double particles : particle_counts)
      for (double packing : packings)
        for (double width : widths)
          for (double r : restitutions)
            for (double phi : phis) {
              SweepPoint point;
              point.index = spec.points.size();
              point.dimension = int(dimension);
              point.particles = std::int64_t(std::llround(particles));
              point.packing_fraction = packing;
              point.restitution = r;
              point.phi = phi;
              point.width = width;
              point.name = fmt::format("{:04d}_D{}_N{}_nu{}_w{}_r{}_phi{}", point.index,
                                       point.dimension, point.particles, number_text(packing),
                                       number_text(width), number_text(r), number_text(phi));
              point.run_case = checked_point_case(spec, base, point, root);
              spec.points.push_back(std::move(point));
            }
}

}  // namespace

SweepSpec load_sweep(const std::filesystem::path& file, bool quick) {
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
  read_run_options(file, root, spec);
  const Case base = load_case(spec.base_case, common);
  add_points(spec, root, base, restitutions, phis);
  return spec;
}

namespace {

// `freecool compare DIR/point.toml` for one point, its output in DIR/compare.log; returns its
// exit status.
int run_point(const SweepSpec& spec, const SweepPoint& point, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto case_file = dir / "point.toml";
  write_case_file(case_file, point.run_case);
  std::vector<std::string> arguments = {
      freecool_executable().string(), "compare", case_file.string(), "--out", dir.string(),
      "--no-report", "--no-stability", "--reuse",
      "--snapshots-per-decade", std::to_string(spec.snapshots_per_decade)};
  if (!spec.hydro) arguments.push_back("--no-hydro");
  return run_program(arguments, dir / "compare.log");
}

// Whether a finished point's comparison.h5 holds the analysis of a hydro run.
bool has_hydro(const std::filesystem::path& comparison) {
  return h5::InputFile(comparison).exists("hydro_classification");
}

// A point to run; `stale`: its folder holds results of another case (the differing keys),
// removed before it runs.
struct PendingPoint {
  const SweepPoint* point;
  std::string stale;
};

// The points without a comparison.h5 of the point's case now (the case its compare run
// resolves: comparison_case.hpp) and, when the sweep runs hydro, with hydro results. Every rank sees the same file system, so every rank
// derives the same list.
std::vector<PendingPoint> pending_points(const SweepSpec& spec,
                                         const std::filesystem::path& points_dir,
                                         SweepOutcome& outcome) {
  std::vector<PendingPoint> pending;
  for (const auto& point : spec.points) {
    const auto comparison = points_dir / point.name / "comparison.h5";
    if (!std::filesystem::exists(comparison)) {
      pending.push_back({&point, {}});
      continue;
    }
    auto differences = stored_case_differences(
        comparison, comparison_case(point.run_case, spec.snapshots_per_decade));
    if (spec.hydro && differences.empty() && !has_hydro(comparison))
      differences.push_back({"hydro", "false", "true"});
    if (differences.empty()) {
      ++outcome.finished_before;
      continue;
    }
    pending.push_back({&point, describe(differences)});
  }
  return pending;
}

// Everything in a point folder but its lock: the results of another case.
void remove_results(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().filename() != run_lock_name) std::filesystem::remove_all(entry.path());
}

// Point i of the pending list on rank i mod size; each point's output goes to its
// compare.log, a failed point leaves failed.txt and has the end of its log printed.
void run_points_of_rank(const SweepSpec& spec, const std::vector<PendingPoint>& pending,
                        const std::filesystem::path& points_dir, int rank, int size,
                        SweepOutcome& outcome) {
  for (std::size_t i = std::size_t(rank); i < pending.size(); i += std::size_t(size)) {
    const auto& point = *pending[i].point;
    const auto dir = points_dir / point.name;
    // Each point folder is locked on its own, so independent tasks can share one sweep.
    const auto lock = RunLock::try_acquire(dir);
    if (!lock) {
      ++outcome.failed_here;
      fmt::print("sweep: rank {} point {} skipped: another freecool run holds {}\n", rank,
                 point.name, (dir / run_lock_name).string());
      continue;
    }
    if (!pending[i].stale.empty()) remove_results(dir);
    const auto started = std::chrono::steady_clock::now();
    const int status = run_point(spec, point, dir);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (status == 0) {
      ++outcome.run_here;
    } else {
      ++outcome.failed_here;
      std::ofstream(points_dir / point.name / "failed.txt")
          << "freecool compare exited with status " << status << "\n";
    }
    fmt::print("sweep: rank {} point {} {} in {:.1f} s\n", rank, point.name,
               status == 0 ? "done" : fmt::format("FAILED (status {})", status), seconds);
    if (status != 0) {
      const auto log = points_dir / point.name / "compare.log";
      fmt::print("sweep: the last lines of {}:\n{}", log.string(), last_lines(log, 12));
    }
    std::fflush(stdout);
  }
}

// One finished point's classification over time -> /points/<name>; returns its dominant state.
std::string collect_point(h5::Group& points_group, const SweepPoint& point,
                          const std::filesystem::path& comparison) {
  h5::InputFile input(comparison);
  const auto classification = input.open_group("classification");
  const auto labels = classification.read_strings("state");
  std::vector<CoolingState> states;
  for (const auto& l : labels) states.push_back(state_from_label(l));
  auto g = points_group.create_group(point.name);
  g.write("tau", classification.read_doubles("tau"));
  g.write("granular_temperature", classification.read_doubles("granular_temperature"));
  g.write("state", labels);
  g.write("density_enhancement", classification.read_doubles("density_enhancement"));
  g.write("shear_enhancement", classification.read_doubles("shear_enhancement"));
  g.write("band_fraction", classification.read_doubles("band_fraction"));
  g.write("band_anisotropy", classification.read_doubles("band_anisotropy"));
  g.attribute("restitution", point.restitution);
  g.attribute("phi", point.phi);
  g.attribute("width", point.width);
  return state_label(dominant_state(states));
}

// /points: every point's parameters, whether it finished, and its dominant state.
void collect_points(h5::File& file, const SweepSpec& spec, const std::filesystem::path& points_dir) {
  std::vector<double> restitution, phi, packing, particles, dimension, width, finished;
  std::vector<std::string> dominant, names;
  auto points_group = file.create_group("points");
  for (const auto& point : spec.points) {
    restitution.push_back(point.restitution);
    phi.push_back(point.phi);
    packing.push_back(point.packing_fraction);
    particles.push_back(double(point.particles));
    dimension.push_back(point.dimension);
    width.push_back(point.width);
    names.push_back(point.name);
    const auto comparison = points_dir / point.name / "comparison.h5";
    const bool done = std::filesystem::exists(comparison);
    finished.push_back(done ? 1.0 : 0.0);
    dominant.push_back(done ? collect_point(points_group, point, comparison) : "none");
  }
  points_group.write("name", names);
  points_group.write("restitution", restitution);
  points_group.write("phi", phi);
  points_group.write("packing_fraction", packing);
  points_group.write("particles", particles);
  points_group.write("dimension", dimension);
  points_group.write("width", width);
  points_group.write("finished", finished);
  points_group.write("dominant_state", dominant);
}

// The r_c of the r-phi lines: the sweep file's, else the theory's shear r_c at k_min of the
// base case, else the paper's 0.97; with a sentence saying which.
std::pair<double, std::string> critical_restitution_of(const SweepSpec& spec) {
  if (spec.critical_restitution > 0.0)
    return {spec.critical_restitution, "sweep file (diagram.critical_restitution)"};
  const Case& base = spec.points.front().run_case;
  stability::BaseState state;
  state.dimension = base.system.dimension;
  state.packing_fraction = base.system.packing_fraction;
  const double k_min = stability::minimum_wave_number(
      base.system.dimension, double(base.system.particles), base.system.packing_fraction);
  try {
    return {stability::critical_restitution(stability::Criterion::shear, state, k_min),
            "theory: shear mode at k_min of the base case (stability/linear.hpp)"};
  } catch (const std::exception& error) {
    return {0.97, std::string("the paper's 0.97 (theory failed: ") + error.what() + ")"};
  }
}

void write_line(h5::Group group, double rc, const std::vector<double>& temperatures) {
  for (auto sign : {stability::PotentialSign::shoulder, stability::PotentialSign::well}) {
    const auto line = stability::paper_line(sign, rc, 200);
    auto g = group.create_group(stability::to_string(sign));
    g.write("restitution", line.restitution);
    g.write("gamma_star", line.gamma_star);
    g.write("phi", stability::swept_phi(line, temperatures), temperatures.size(),
            line.restitution.size());
  }
  group.attribute("critical_restitution", rc);
}

// Transition lines (stability/lines.hpp): r-phi for the sweep's r_c, r-Gamma* for each r_c.
void write_lines(h5::File& file, const SweepSpec& spec) {
  const auto [critical, critical_source] = critical_restitution_of(spec);
  auto lines = file.create_group("lines");
  auto r_phi = lines.create_group("r_phi");
  write_line(lines.open_group("r_phi"), critical, spec.temperatures);
  r_phi.attribute("critical_restitution_source", critical_source);
  lines.write("temperatures", spec.temperatures);
  for (std::size_t i = 0; i < spec.gamma_critical_restitutions.size(); ++i)
    write_line(lines.create_group(fmt::format("r_gamma/{:02d}", i)),
               spec.gamma_critical_restitutions[i], spec.temperatures);
}

}  // namespace

SweepOutcome run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir, bool draw) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto points_dir = std::filesystem::absolute(out_dir) / "points";
  if (rank == 0) std::filesystem::create_directories(points_dir);
  MPI_Barrier(MPI_COMM_WORLD);

  SweepOutcome outcome;
  outcome.points = spec.points.size();
  const auto pending = pending_points(spec, points_dir, outcome);
  MPI_Barrier(MPI_COMM_WORLD);  // nobody starts before everybody has listed
  if (rank == 0) {
    fmt::print("sweep: {} points, {} finished before, {} to run on {} rank(s)\n",
               outcome.points, outcome.finished_before, pending.size(), size);
    for (const auto& p : pending)
      if (!p.stale.empty())
        fmt::print("sweep: point {} was finished for a different case ({}); running it again\n",
                   p.point->name, p.stale);
  }
  std::fflush(stdout);
  run_points_of_rank(spec, pending, points_dir, rank, size, outcome);
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank != 0) return outcome;

  // Rank 0: collect, write the lines, draw (every handle closed before the script opens it).
  outcome.result_file = std::filesystem::absolute(out_dir) / "sweep.h5";
  {
    auto file = h5::File::create(outcome.result_file, spec.text);
    collect_points(file, spec, points_dir);
    write_lines(file, spec);
    file.attribute("ranks", size);
    file.commit();
  }
  fmt::print("sweep: collected {} points into {}\n", spec.points.size(),
             outcome.result_file.string());
  std::fflush(stdout);
  if (draw) run_report_script("phase_diagram.py", {std::filesystem::absolute(out_dir).string()});
  return outcome;
}

}  // namespace freecool::comparisons
