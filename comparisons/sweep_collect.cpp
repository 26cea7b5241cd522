// sweep.h5 from the points' comparison.h5 files (sweep_collect.hpp).
#include "comparisons/sweep_collect.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include "comparisons/classification.hpp"
#include "comparisons/sweep_observables.hpp"
#include "core/h5.hpp"
#include "stability/linear.hpp"
#include "stability/lines.hpp"

namespace freecool::comparisons {

StateProbabilities state_probabilities(const std::vector<std::string>& dominant) {
  StateProbabilities summary;
  summary.realisations = dominant.size();
  std::array<std::size_t, 4> counts{};
  for (const auto& label : dominant)
    for (std::size_t s = 0; s < sweep_states.size(); ++s)
      if (label == sweep_states[s]) {
        ++counts[s];
        ++summary.finished;
      }
  if (summary.finished == 0) return summary;
  std::size_t best = 0;
  for (std::size_t s = 0; s < sweep_states.size(); ++s) {
    summary.probability[s] = double(counts[s]) / double(summary.finished);
    if (counts[s] > counts[best]) best = s;
  }
  summary.most_probable = sweep_states[best];
  return summary;
}

namespace {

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
  g.attribute("seed", std::int64_t(point.seed));
  return state_label(dominant_state(states));
}

// /points: every point's parameters, whether it finished, and its dominant state (returned).
std::vector<std::string> collect_points(h5::File& file, const SweepSpec& spec,
                                        const std::filesystem::path& points_dir) {
  std::vector<double> restitution, phi, packing, particles, dimension, width, finished;
  std::vector<std::int64_t> seed, grid_index;
  std::vector<std::string> dominant, names;
  auto points_group = file.create_group("points");
  for (const auto& point : spec.points) {
    restitution.push_back(point.restitution);
    phi.push_back(point.phi);
    packing.push_back(point.packing_fraction);
    particles.push_back(double(point.particles));
    dimension.push_back(point.dimension);
    width.push_back(point.width);
    seed.push_back(std::int64_t(point.seed));
    grid_index.push_back(std::int64_t(point.grid_index));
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
  points_group.write("seed", seed);
  points_group.write("grid_index", grid_index);
  points_group.write("finished", finished);
  points_group.write("dominant_state", dominant);
  return dominant;
}

// /grid: one entry per grid point, its parameters and the state probabilities over its
// realisations (the points with that grid_index).
void collect_grid(h5::File& file, const SweepSpec& spec, const std::vector<std::string>& dominant) {
  std::vector<std::vector<std::string>> labels(spec.grid_points);
  std::vector<const SweepPoint*> first(spec.grid_points, nullptr);
  for (const auto& point : spec.points) {
    labels[point.grid_index].push_back(dominant[point.index]);
    if (!first[point.grid_index]) first[point.grid_index] = &point;
  }
  std::vector<double> restitution, phi, packing, particles, dimension, width;
  std::vector<std::int64_t> realisations, finished;
  std::array<std::vector<double>, 4> probability;
  std::vector<std::string> most_probable;
  for (std::size_t g = 0; g < spec.grid_points; ++g) {
    const SweepPoint& p = *first[g];
    restitution.push_back(p.restitution);
    phi.push_back(p.phi);
    packing.push_back(p.packing_fraction);
    particles.push_back(double(p.particles));
    dimension.push_back(p.dimension);
    width.push_back(p.width);
    const auto summary = state_probabilities(labels[g]);
    realisations.push_back(std::int64_t(summary.realisations));
    finished.push_back(std::int64_t(summary.finished));
    for (std::size_t s = 0; s < sweep_states.size(); ++s)
      probability[s].push_back(summary.probability[s]);
    most_probable.push_back(summary.most_probable);
  }
  auto grid = file.create_group("grid");
  grid.write("restitution", restitution);
  grid.write("phi", phi);
  grid.write("packing_fraction", packing);
  grid.write("particles", particles);
  grid.write("dimension", dimension);
  grid.write("width", width);
  grid.write("realisations", realisations);
  grid.write("finished", finished);
  for (std::size_t s = 0; s < sweep_states.size(); ++s)
    grid.write(std::string("probability_") + sweep_states[s], probability[s]);
  grid.write("most_probable_state", most_probable);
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

void write_sweep_file(const std::filesystem::path& result_file, const SweepSpec& spec,
                      const std::filesystem::path& points_dir, int ranks) {
  auto file = h5::File::create(result_file, spec.text);
  const auto dominant = collect_points(file, spec, points_dir);
  collect_grid(file, spec, dominant);
  write_lines(file, spec);
  // The figures' observables: kinetic-energy bumps, kurtosis collapse (sweep_observables.hpp).
  write_sweep_observables(file, spec, points_dir);
  file.attribute("ranks", ranks);
  file.commit();
}

}  // namespace freecool::comparisons
