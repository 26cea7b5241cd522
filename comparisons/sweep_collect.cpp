// sweep.h5 from the points' comparison.h5 files (sweep_collect.hpp).
#include "comparisons/sweep_collect.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include "comparisons/classification.hpp"
#include "comparisons/reclassification.hpp"
#include "comparisons/state_history.hpp"
#include "comparisons/state_history_file.hpp"
#include "comparisons/sweep_observables.hpp"
#include "core/h5.hpp"
#include "stability/linear.hpp"
#include "stability/lines.hpp"

namespace freecool::comparisons {

StateProbabilities state_probabilities(const std::vector<std::string>& labels) {
  StateProbabilities summary;
  summary.realisations = labels.size();
  std::array<std::size_t, 4> counts{};
  for (const auto& label : labels)
    for (std::size_t s = 0; s < sweep_states.size(); ++s)
      if (label == sweep_states[s]) {
        ++counts[s];
        ++summary.classified;
      }
  if (summary.classified == 0) return summary;
  std::size_t best = 0;
  for (std::size_t s = 0; s < sweep_states.size(); ++s) {
    summary.probability[s] = double(counts[s]) / double(summary.classified);
    if (counts[s] > counts[best]) best = s;
  }
  summary.most_probable = sweep_states[best];
  return summary;
}

namespace {

// What the grid needs of one point ("none" throughout for an unfinished one, and for an
// engine that did not run there).
struct PointSummary {
  bool finished = false, transient = false;
  std::string final_state = "none", sequence = "none";
  std::vector<std::string> at_temperature;  // one per sweep temperature line
  std::string hydro_final_state = "none", hydro_sequence = "none";
};

void write_criteria(h5::Group& group, const ClassificationCriteria& criteria) {
  write_criteria_attributes(group, criteria);
  group.attribute("persistence_decades", criteria.persistence_decades);
  group.attribute("classification_source",
                  "each point's /structure_factor/particles, states decided again with these "
                  "criteria (comparisons/reclassification.hpp, state_history.hpp); hydro: "
                  "each point's /hydro_classification states as its run decided them, "
                  "persistence with these criteria");
}

// The hydro's states of a finished point (/hydro_classification, as the run decided them)
// with the persistence of `criteria` -> /points/<name>/hydro; its final state and sequence.
void collect_hydro(h5::Group& point_group, const SweepSpec& spec,
                   const std::filesystem::path& comparison, const ClassificationCriteria& criteria,
                   PointSummary& summary) {
  const h5::InputFile file(comparison);
  const auto stored = file.open_group("hydro_classification");
  const auto tau = stored.read_doubles("tau");
  const auto temperature = stored.read_doubles("granular_temperature");
  const auto labels = stored.read_strings("state");
  std::vector<CoolingState> states;
  for (const auto& label : labels) states.push_back(state_from_label(label));
  const auto history = state_history(tau, states, criteria.persistence_decades);
  auto g = point_group.create_group("hydro");
  g.write("tau", tau);
  g.write("granular_temperature", temperature);
  g.write("state", labels);
  for (const char* growth : {"density_growth", "shear_growth"})
    g.write(growth, stored.read_doubles(growth));
  write_state_history(g, history,
                      states_at_temperatures(tau, temperature, history, spec.temperatures),
                      criteria.persistence_decades);
  summary.hydro_final_state = persistent_label(history.final_state);
  summary.hydro_sequence = history.sequence_text();
}

// The particles' classification over time of a finished point, decided again with `criteria`
// (reclassification.hpp) -> /points/<name>; its summary into `summary`.
void collect_particles(h5::Group& g, const SweepSpec& spec, const std::filesystem::path& comparison,
                       const ClassificationCriteria& criteria, PointSummary& summary) {
  const auto samples = reclassify_particles(comparison, criteria);
  const auto history = state_history(samples.tau, samples.states, criteria.persistence_decades);
  const auto crossings = states_at_temperatures(samples.tau, samples.granular_temperature, history,
                                                spec.temperatures);
  std::vector<std::string> states;
  std::vector<double> density, shear, band, anisotropy;
  for (std::size_t i = 0; i < samples.states.size(); ++i) {
    states.push_back(state_label(samples.states[i]));
    density.push_back(samples.measures[i].density_enhancement);
    shear.push_back(samples.measures[i].shear_enhancement);
    band.push_back(samples.measures[i].band_fraction);
    anisotropy.push_back(samples.measures[i].band_anisotropy);
  }
  summary.transient = history.transient();
  summary.final_state = persistent_label(history.final_state);
  summary.sequence = history.sequence_text();
  summary.at_temperature.clear();
  for (const auto& c : crossings) summary.at_temperature.push_back(persistent_label(c.state));
  g.write("tau", samples.tau);
  g.write("granular_temperature", samples.granular_temperature);
  g.write("state", states);
  g.write("density_enhancement", density);
  g.write("shear_enhancement", shear);
  g.write("band_fraction", band);
  g.write("band_anisotropy", anisotropy);
  write_state_history(g, history, crossings, criteria.persistence_decades);
}

// One finished point: its particles' classification over time, decided with `criteria`, and
// its hydro's when it ran -> /points/<name>.
PointSummary collect_point(h5::Group& points_group, const SweepSpec& spec, const SweepPoint& point,
                           const std::filesystem::path& comparison,
                           const ClassificationCriteria& criteria) {
  PointSummary summary;
  summary.finished = true;
  summary.at_temperature.assign(spec.temperatures.size(), "none");
  auto g = points_group.create_group(point.name);
  g.attribute("restitution", point.restitution);
  g.attribute("phi", point.phi);
  g.attribute("width", point.width);
  g.attribute("seed", std::int64_t(point.seed));
  if (h5::InputFile(comparison).exists("hydro_classification"))
    collect_hydro(g, spec, comparison, criteria, summary);
  if (spec.particle_runs) collect_particles(g, spec, comparison, criteria, summary);
  return summary;
}

// /points: every point's parameters, whether it finished, and its summary (returned).
std::vector<PointSummary> collect_points(h5::File& file, const SweepSpec& spec,
                                         const std::filesystem::path& points_dir,
                                         const ClassificationCriteria& criteria) {
  std::vector<double> restitution, phi, packing, particles, dimension, width, finished;
  std::vector<std::int64_t> seed, grid_index, transient;
  std::vector<std::string> names, final_state, sequence, hydro_final_state, hydro_sequence;
  std::vector<PointSummary> summaries;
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
    PointSummary summary;
    summary.at_temperature.assign(spec.temperatures.size(), "none");
    if (std::filesystem::exists(comparison))
      summary = collect_point(points_group, spec, point, comparison, criteria);
    finished.push_back(summary.finished ? 1.0 : 0.0);
    final_state.push_back(summary.final_state);
    hydro_final_state.push_back(summary.hydro_final_state);
    hydro_sequence.push_back(summary.hydro_sequence);
    sequence.push_back(summary.sequence);
    transient.push_back(summary.transient ? 1 : 0);
    summaries.push_back(std::move(summary));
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
  points_group.write("final_state", final_state);
  points_group.write("state_sequence", sequence);
  points_group.write("transient", transient);
  if (spec.hydro) {
    points_group.write("hydro_final_state", hydro_final_state);
    points_group.write("hydro_state_sequence", hydro_sequence);
  }
  write_criteria(points_group, criteria);
  return summaries;
}

// The probabilities of `labels[g]` (one label per realisation of grid point g) into `group`.
void write_probabilities(h5::Group& group, const std::vector<std::vector<std::string>>& labels) {
  std::vector<std::int64_t> classified;
  std::array<std::vector<double>, 4> probability;
  std::vector<std::string> most_probable;
  for (const auto& of_point : labels) {
    const auto summary = state_probabilities(of_point);
    classified.push_back(std::int64_t(summary.classified));
    for (std::size_t s = 0; s < sweep_states.size(); ++s)
      probability[s].push_back(summary.probability[s]);
    most_probable.push_back(summary.most_probable);
  }
  group.write("classified", classified);
  for (std::size_t s = 0; s < sweep_states.size(); ++s)
    group.write(std::string("probability_") + sweep_states[s], probability[s]);
  group.write("most_probable_state", most_probable);
}

// /grid: one entry per grid point, its parameters and the state probabilities over its
// realisations (the points with that grid_index): of the final state, and under
// /grid/at_temperature/NN of the state at each temperature line.
void collect_grid(h5::File& file, const SweepSpec& spec, const std::vector<PointSummary>& points) {
  const std::size_t lines = spec.temperatures.size();
  std::vector<std::vector<std::string>> final_labels(spec.grid_points),
      hydro_labels(spec.grid_points);
  std::vector<std::vector<std::vector<std::string>>> line_labels(
      lines, std::vector<std::vector<std::string>>(spec.grid_points));
  std::vector<const SweepPoint*> first(spec.grid_points, nullptr);
  std::vector<std::int64_t> realisations(spec.grid_points), finished(spec.grid_points);
  std::vector<double> transient(spec.grid_points);
  for (const auto& point : spec.points) {
    const auto& summary = points[point.index];
    const std::size_t g = point.grid_index;
    final_labels[g].push_back(summary.final_state);
    hydro_labels[g].push_back(summary.hydro_final_state);
    for (std::size_t l = 0; l < lines; ++l) line_labels[l][g].push_back(summary.at_temperature[l]);
    ++realisations[g];
    finished[g] += summary.finished;
    transient[g] += summary.transient;
    if (!first[g]) first[g] = &point;
  }
  std::vector<double> restitution, phi, packing, particles, dimension, width;
  for (std::size_t g = 0; g < spec.grid_points; ++g) {
    const SweepPoint& p = *first[g];
    restitution.push_back(p.restitution);
    phi.push_back(p.phi);
    packing.push_back(p.packing_fraction);
    particles.push_back(double(p.particles));
    dimension.push_back(p.dimension);
    width.push_back(p.width);
    transient[g] = finished[g] > 0 ? transient[g] / double(finished[g]) : 0.0;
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
  grid.write("transient_fraction", transient);
  write_probabilities(grid, final_labels);
  if (spec.hydro) {
    auto hydro = grid.create_group("hydro");
    write_probabilities(hydro, hydro_labels);
  }
  for (std::size_t l = 0; l < lines; ++l) {
    auto at = grid.create_group(fmt::format("at_temperature/{:02d}", l));
    write_probabilities(at, line_labels[l]);
    at.attribute("granular_temperature", spec.temperatures[l]);
  }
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
                      const std::filesystem::path& points_dir, int ranks,
                      const ClassificationCriteria& criteria) {
  auto file = h5::File::create(result_file, spec.text);
  const auto points = collect_points(file, spec, points_dir, criteria);
  collect_grid(file, spec, points);
  write_lines(file, spec);
  // The figures' observables: kinetic-energy bumps, kurtosis collapse (sweep_observables.hpp).
  write_sweep_observables(file, spec, points_dir);
  file.attribute("ranks", ranks);
  file.attribute("particle_runs", spec.particle_runs ? 1 : 0);
  file.attribute("hydro", spec.hydro ? 1 : 0);
  file.commit();
}

}  // namespace freecool::comparisons
