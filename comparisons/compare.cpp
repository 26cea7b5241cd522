// The side-by-side case runner (the story is told in compare.hpp): one function per stage,
// the stages as child processes on the resolved case, then the analysis of their result files
// into comparison.h5 and the HTML report.
#include "comparisons/compare.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "comparisons/case_keys.hpp"
#include "comparisons/coarse_grain.hpp"
#include "comparisons/hydro_grid.hpp"
#include "comparisons/comparison_case.hpp"
#include "comparisons/comparison_file.hpp"
#include "comparisons/cooling_comparison.hpp"
#include "comparisons/equal_resolution.hpp"
#include "comparisons/initial_perturbation.hpp"
#include "comparisons/python_environment.hpp"
#include "comparisons/stage_runner.hpp"
#include "comparisons/stored_case.hpp"
#include "core/run_directory.hpp"
#include "core/run_lock.hpp"

namespace freecool::comparisons {

double smoothing_length_for(int dimension, double number_density, double cell_size,
                            double particles_per_kernel) {
  const double pi = std::numbers::pi;
  const double sigma = dimension == 2
                           ? std::sqrt(particles_per_kernel / (4.0 * pi * number_density))
                           : std::cbrt(particles_per_kernel / (std::pow(4.0 * pi, 1.5) * number_density));
  return std::max(sigma, cell_size);
}

void run_report_script(const std::string& script_name, const std::vector<std::string>& arguments) {
  const auto script = report_script_directory() / script_name;
  if (!std::filesystem::exists(script))
    throw std::runtime_error("report script not found: " + script.string() +
                             " (set FREECOOL_REPORT_DIR to comparisons/report/)");
  std::vector<std::string> script_arguments = {script.string()};
  script_arguments.insert(script_arguments.end(), arguments.begin(), arguments.end());
  const int status = run_program(python_command(script_arguments));
  if (status != 0)
    throw std::runtime_error(fmt::format("{} failed with exit status {}", script.string(), status));
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// One comparison under way: its options, its folder and the case every stage runs.
struct Comparison {
  const CompareOptions& options;
  std::filesystem::path directory;  // absolute
  Case run_case;                    // the user's case with the analysis snapshots
  std::filesystem::path case_file;  // DIR/case.toml, run_case's text
  AnalysisOptions analysis;

  std::filesystem::path file(const std::string& name) const { return directory / name; }
  void say(const std::string& text) const {
    if (!options.quiet) fmt::print("compare: {}\n", text);
    std::fflush(stdout);
  }
};

// With --reuse, a stage whose result file exists and was made from the case the stage runs
// now is not run again; one made from another case is removed and the stage re-run.
bool reusable(const Comparison& comparison, const std::string& stage, const std::string& result,
              const std::filesystem::path& case_file) {
  const auto file = comparison.file(result);
  if (!comparison.options.reuse || !std::filesystem::exists(file)) return false;
  const auto differences = stored_case_differences(file, load_case(case_file));
  if (differences.empty()) return true;
  comparison.say(fmt::format("{}: not reusing {}, it was made for a different case ({}); "
                             "running again", stage, result, describe(differences)));
  std::filesystem::remove(file);
  return false;
}

// A particle or hydro stage that a signal stopped left its checkpoint and its partial result
// file; if that file was made from the case the stage runs now, the stage continues from the
// checkpoint instead of starting again.
bool resumable(const Comparison& comparison, const std::string& stage, const std::string& result,
               const std::filesystem::path& case_file) {
  const std::string checkpoint = stage == "particles" ? "particles.checkpoint"
                                 : stage == "hydro"   ? "hydro.checkpoint.h5"
                                                      : "";
  const auto partial = comparison.file(result + ".partial");
  if (checkpoint.empty() || !std::filesystem::exists(comparison.file(checkpoint)) ||
      !std::filesystem::exists(partial))
    return false;
  const auto differences = stored_case_differences(partial, load_case(case_file));
  if (differences.empty()) return true;
  comparison.say(fmt::format("{}: not resuming from {}, it was made for a different case ({}); "
                             "running again", stage, checkpoint, describe(differences)));
  return false;
}

void run_stage_once(const Comparison& comparison, const std::string& stage,
                    const std::string& result, const std::filesystem::path& case_file,
                    const std::vector<std::string>& extra_args = {}) {
  if (reusable(comparison, stage, result, case_file)) {
    comparison.say(fmt::format("{}: reusing {}", stage, result));
    return;
  }
  std::vector<std::string> arguments = extra_args;
  if (resumable(comparison, stage, result, case_file)) {
    comparison.say(fmt::format("{}: resuming the interrupted run from its checkpoint", stage));
    arguments.insert(arguments.begin(), "--resume");
  }
  const auto start = Clock::now();
  run_stage({stage, case_file, comparison.directory, arguments});
  comparison.say(fmt::format("{}: done in {:.1f} s", stage, seconds_since(start)));
}

// The hydro grid of a comparison: "auto" (comparisons/hydro_grid.hpp) unless the case gives
// hydro.cells as a number, because Navier-Stokes holds only on cells of a mean free path or
// more (hydro/README.md); the count is written into the case, so every stage uses it.
Case with_compare_grid(const Case& user_case, std::string& note) {
  const auto& defaulted = user_case.defaulted_keys;
  const bool given = !user_case.hydro.auto_cells() &&
                     std::find(defaulted.begin(), defaulted.end(), "hydro.cells") == defaulted.end();
  if (given) return user_case;
  const HydroGrid grid = auto_hydro_grid(user_case);
  note = grid.description();
  return with_case_keys(user_case, {{"hydro.cells", std::int64_t(grid.cells)}});
}

// Checks the case, creates the folder and writes DIR/case.toml.
Comparison start(const CompareOptions& options) {
  require_comparable(options.user_case);
  if (!options.run_particles) {
    if (!options.run_hydro)
      throw InputError("--no-particles with --no-hydro: nothing would run; give one of them");
    require_hydro_start(options.user_case);
  }
  std::string grid_note;
  const Case user_case = with_compare_grid(options.user_case, grid_note);
  const auto directory = run_directory(options.out_dir, options.user_case.name);
  std::filesystem::create_directories(directory);
  Comparison comparison{options, std::filesystem::absolute(directory),
                        comparison_case(user_case, options.snapshots_per_decade),
                        {}, options.analysis};
  if (!grid_note.empty()) comparison.say(grid_note);
  comparison.case_file = comparison.file("case.toml");
  write_case_file(comparison.case_file, comparison.run_case);
  if (comparison.analysis.spectrum.grid == 0)
    comparison.analysis = default_analysis_options(comparison.run_case.system.dimension);
  return comparison;
}

// 1. The mean-field cooling: theory.h5 /cooling.
SeriesTable run_theory(const Comparison& comparison) {
  run_stage_once(comparison, "theory", "theory.h5", comparison.case_file);
  return read_series_group(comparison.file("theory.h5"), "cooling");
}

// 2. r_c, k's and lines: stability.h5 (read by the report only).
void run_stability(const Comparison& comparison) {
  run_stage_once(comparison, "stability", "stability.h5", comparison.case_file);
}

// 3. The particles, with snapshots at tau = 0 and on the analysis clock.
struct ParticleRun {
  std::vector<Snapshot> snapshots;  // by tau, the first at tau = 0
  SeriesTable series;               // /timeseries
};
ParticleRun run_particles(const Comparison& comparison) {
  run_stage_once(comparison, "particles", "particles.h5", comparison.case_file);
  const auto file = comparison.file("particles.h5");
  ParticleRun run{read_particle_snapshots(file, comparison.run_case.system.dimension,
                                          comparison.run_case.box_side()),
                  read_series_group(file, "timeseries")};
  if (run.snapshots.empty() || run.snapshots.front().tau > 0.0)
    throw std::runtime_error("particles.h5 has no snapshot at tau = 0 to start hydro from");
  return run;
}

// The kernel the hydro starts from: CIC on its cells, smoothed to hold ~smoothing_particles.
CoarseGrainOptions hydro_start_kernel(const Comparison& comparison) {
  const Case& c = comparison.run_case;
  const int cells = c.hydro.cells;
  return {cells, smoothing_length_for(c.system.dimension, c.number_density(), c.box_side() / cells,
                                      comparison.options.smoothing_particles)};
}

// 4. The tau = 0 snapshot coarse-grained onto the hydro grid: hydro_initial.h5.
std::filesystem::path coarse_grain_initial_state(const Comparison& comparison,
                                                 const Snapshot& initial) {
  const auto kernel = hydro_start_kernel(comparison);
  auto fields = coarse_grain(initial.configuration, kernel);
  const double scale = comparison.options.perturbation_scale;
  scale_perturbation(fields, scale);
  const auto file = comparison.file("hydro_initial.h5");
  write_hydro_initial_file(
      file, fields, comparison.run_case.text,
      fmt::format("cloud-in-cell + Gaussian sigma = {:.4g} d (~{} particles per kernel) of "
                  "particles.h5 snapshot {}{}",
                  kernel.smoothing_length, comparison.options.smoothing_particles, initial.name,
                  scale == 1.0 ? std::string()
                               : fmt::format(", perturbation scaled by {}", scale)));
  return file;
}

// 5. Hydro from those fields, on DIR/hydro_case.toml.
struct HydroRun {
  std::vector<HydroFieldSample> fields;  // empty without hydro
  SeriesTable series;                    // /timeseries
};
// The hydro stage's PETSc options: "--" then --petsc's, or none.
std::vector<std::string> hydro_petsc_arguments(const Comparison& comparison) {
  const auto& given = comparison.options.hydro_petsc_args;
  if (given.empty()) return {};
  std::vector<std::string> petsc = {"--"};
  petsc.insert(petsc.end(), given.begin(), given.end());
  return petsc;
}

HydroRun run_hydro(const Comparison& comparison, const Snapshot& initial) {
  const auto initial_file = coarse_grain_initial_state(comparison, initial);
  const auto case_file = comparison.file("hydro_case.toml");
  write_case_file(case_file, hydro_case(comparison.run_case, initial_file));
  run_stage_once(comparison, "hydro", "hydro.h5", case_file, hydro_petsc_arguments(comparison));
  return {read_hydro_fields(comparison.file("hydro.h5")),
          read_series_group(comparison.file("hydro.h5"), "timeseries")};
}

// 5'. Hydro alone (no particles): on DIR/case.toml, from the case's own hydro.initial.
HydroRun run_hydro_alone(const Comparison& comparison) {
  run_stage_once(comparison, "hydro", "hydro.h5", comparison.case_file,
                 hydro_petsc_arguments(comparison));
  return {read_hydro_fields(comparison.file("hydro.h5")),
          read_series_group(comparison.file("hydro.h5"), "timeseries")};
}

StateHistory history_of(const std::vector<SampleAnalysis>& samples,
                        const ClassificationCriteria& criteria) {
  std::vector<double> tau;
  std::vector<CoolingState> states;
  for (const auto& s : samples) {
    tau.push_back(s.tau);
    states.push_back(s.state);
  }
  return state_history(tau, states, criteria.persistence_decades);
}

// 6. Structure factors, states, clusters, the linear prediction, onsets, cooling, energies.
ComparisonResults analyse(const Comparison& comparison, const SeriesTable& theory,
                          const ParticleRun& particles, const HydroRun& hydro) {
  const auto start = Clock::now();
  const Case& c = comparison.run_case;
  const auto& analysis = comparison.analysis;
  ComparisonResults results;
  results.analysis = analysis;
  if (!hydro.fields.empty())
    results.hydro = analyse_hydro_fields(hydro.fields, c.system.dimension, c.hydro.cells,
                                         c.box_side(), c.system.packing_fraction, analysis);
  results.hydro_history = history_of(results.hydro, analysis.criteria);
  if (particles.snapshots.empty()) {  // the hydro alone
    results.analysis_seconds = seconds_since(start);
    return results;
  }
  results.particles =
      analyse_particle_snapshots(particles.snapshots, c.system.packing_fraction, analysis);
  results.prediction =
      predict_linear_growth(c, theory, results.particles.front(), analysis.criteria);
  results.particle_history = history_of(results.particles, analysis.criteria);
  const auto& hydro_T = series(hydro.series, "kinetic_temperature").empty()
                            ? series(hydro.series, "granular_temperature")
                            : series(hydro.series, "kinetic_temperature");
  results.cooling = compare_cooling(
      {series(particles.series, "tau"), series(particles.series, "granular_temperature")},
      {series(hydro.series, "tau"), hydro_T},
      {series(theory, "tau"), series(theory, "granular_temperature")},
      homogeneous_until(results.particles));
  results.kurtosis = kurtosis_series(particles.series, c);
  results.energy = energy_series(particles.series, c);
  results.onset = onset_times(results.particles, results.hydro, results.prediction,
                              analysis.criteria);
  if (!hydro.fields.empty())
    results.equal_resolution = compare_at_equal_resolution(
        particles.snapshots, hydro.fields,
        {hydro_start_kernel(comparison), {0.0, 10.0, 100.0}, 40, analysis.spectrum.max_harmonic});
  results.analysis_seconds = seconds_since(start);
  return results;
}

// 8. report/index.html (report/make_report.py).
std::filesystem::path write_report(const Comparison& comparison) {
  run_report_script("make_report.py", {comparison.directory.string()});
  const auto page = comparison.file("report") / "index.html";
  comparison.say(fmt::format("report: {}", page.string()));
  return page;
}

// The state table of one engine's samples (the hydro's measures are its growth factors).
void print_states(const std::vector<SampleAnalysis>& samples, const StateHistory& history,
                  bool hydro) {
  fmt::print("{:>10} {:>12} {:>6} {:>10} {:>10} {:>10} {:>10}\n", "tau", "T_g", "state",
             "persistent", hydro ? "S growth" : "S/S_hom", hydro ? "S_T growth" : "S_T",
             "band_aniso");
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    fmt::print("{:10.4g} {:12.5g} {:>6} {:>10} {:10.3g} {:10.3g} {:10.3g}\n", s.tau,
               s.granular_temperature, state_label(s.state),
               persistent_label(history.persistent[i]),
               hydro ? s.growth.density : s.measures.density_enhancement,
               hydro ? s.growth.shear : s.measures.shear_enhancement, s.measures.band_anisotropy);
  }
}

void print_summary(const ComparisonResults& results, Clock::time_point started) {
  if (results.particles.empty()) {
    print_states(results.hydro, results.hydro_history, true);
    fmt::print("hydro states: {} (final {}); wall {:.1f} s\n",
               results.hydro_history.sequence_text(),
               persistent_label(results.hydro_history.final_state), seconds_since(started));
    return;
  }
  const auto& history = results.particle_history;
  print_states(results.particles, history, false);
  const auto& cooling = results.cooling;
  fmt::print("states: {} (final {}); max |T/T_particles - 1| while homogeneous (tau <= {:.3g}): "
             "hydro {:.3g} (compared to tau {:.3g}), theory {:.3g} (to tau {:.3g}); wall {:.1f} s\n",
             history.sequence_text(), persistent_label(history.final_state),
             cooling.homogeneous_until_tau,
             cooling.hydro_max_relative_deviation, cooling.hydro_compared_until_tau,
             cooling.theory_max_relative_deviation, cooling.theory_compared_until_tau,
             seconds_since(started));
}

CompareSummary summary_of(const Comparison& comparison, const ComparisonResults& results) {
  CompareSummary summary;
  summary.directory = comparison.directory;
  summary.comparison_file = comparison.file("comparison.h5");
  const bool alone = results.particles.empty();  // the hydro alone
  for (const auto& s : alone ? results.hydro : results.particles) {
    summary.tau.push_back(s.tau);
    summary.states.push_back(s.state);
  }
  summary.history = alone ? results.hydro_history : results.particle_history;
  summary.hydro_temperature_deviation = results.cooling.hydro_max_relative_deviation;
  summary.theory_temperature_deviation = results.cooling.theory_max_relative_deviation;
  return summary;
}

}  // namespace

CompareSummary run_comparison(const CompareOptions& options) {
  const auto started = Clock::now();
  const RunLock lock = RunLock::acquire(run_directory(options.out_dir, options.user_case.name));
  const Comparison comparison = start(options);
  const auto theory = run_theory(comparison);
  if (options.run_stability) run_stability(comparison);
  const auto particles = options.run_particles ? run_particles(comparison) : ParticleRun{};
  const auto hydro = !options.run_hydro        ? HydroRun{}
                     : options.run_particles ? run_hydro(comparison, particles.snapshots.front())
                                             : run_hydro_alone(comparison);
  const auto results = analyse(comparison, theory, particles, hydro);
  // 7. comparison.h5.
  write_comparison_file(comparison.file("comparison.h5"), comparison.run_case, results);
  comparison.say(fmt::format("analysis: {} particle snapshots, {} hydro samples -> comparison.h5",
                             results.particles.size(), results.hydro.size()));
  auto summary = summary_of(comparison, results);
  if (options.write_report && options.run_particles)
    summary.report_file = write_report(comparison);
  else if (options.write_report)
    comparison.say("report: not drawn for the hydro alone (it lays the hydro beside the "
                   "particles); comparison.h5 holds the hydro's classification");
  if (!options.quiet) print_summary(results, started);
  return summary;
}

}  // namespace freecool::comparisons
