// The side-by-side case runner (the story is told in compare.hpp): stages as child processes,
// then the analysis of their result files into comparison.h5 and the HTML report.
#include "comparisons/compare.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "comparisons/case_keys.hpp"
#include "comparisons/coarse_grain.hpp"
#include "comparisons/comparison_case.hpp"
#include "comparisons/comparison_file.hpp"
#include "comparisons/cooling_comparison.hpp"
#include "comparisons/stage_runner.hpp"

#ifndef FREECOOL_REPORT_DIR
#define FREECOOL_REPORT_DIR ""
#endif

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
  std::filesystem::path directory = FREECOOL_REPORT_DIR;
  if (const char* env = std::getenv("FREECOOL_REPORT_DIR"); env && *env) directory = env;
  const auto script = directory / script_name;
  if (!std::filesystem::exists(script))
    throw std::runtime_error("report script not found: " + script.string() +
                             " (set FREECOOL_REPORT_DIR to comparisons/report/)");
  std::vector<std::string> argv = {"/usr/bin/python3", script.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const int status = run_program(argv);
  if (status != 0)
    throw std::runtime_error(fmt::format("{} failed with exit status {}", script.string(), status));
}

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

CompareSummary run_comparison(const CompareOptions& options) {
  const auto started = Clock::now();
  auto say = [&](const std::string& text) {
    if (!options.quiet) fmt::print("compare: {}\n", text);
    std::fflush(stdout);
  };
  if (!options.user_case.dissipative())
    throw InputError(fmt::format(
        "system.restitution = {}: compare needs a cooling gas (restitution < 1)",
        options.user_case.system.restitution));
  CompareSummary summary;
  summary.directory = options.out_dir.empty()
                          ? std::filesystem::path("runs") / options.user_case.name
                          : options.out_dir;
  std::filesystem::create_directories(summary.directory);
  const auto directory = std::filesystem::absolute(summary.directory);
  const Case run_case = comparison_case(options.user_case, options.snapshots_per_decade);
  const auto case_file = directory / "case.toml";
  write_case_file(case_file, run_case);
  const int D = run_case.system.dimension;
  AnalysisOptions analysis = options.analysis;
  if (analysis.spectrum.grid == 0) analysis = default_analysis_options(D);

  auto stage = [&](const std::string& name, const std::string& result,
                   const std::filesystem::path& stage_case, std::vector<std::string> extra_args) {
    if (options.reuse && std::filesystem::exists(directory / result)) {
      say(fmt::format("{}: reusing {}", name, result));
      return;
    }
    const auto t0 = Clock::now();
    run_stage({name, stage_case, directory, extra_args});
    say(fmt::format("{}: done in {:.1f} s", name,
                    std::chrono::duration<double>(Clock::now() - t0).count()));
  };

  // 1-2. Theory and stability.
  stage("theory", "theory.h5", case_file, {});
  const auto theory = read_series_group(directory / "theory.h5", "cooling");
  if (options.run_stability) stage("stability", "stability.h5", case_file, {});

  // 3. Particles, with snapshots at tau = 0 and on the analysis clock up to the stop.
  stage("particles", "particles.h5", case_file, {});
  const double L = run_case.box_side();
  const auto snapshots = read_particle_snapshots(directory / "particles.h5", D, L);
  if (snapshots.empty() || snapshots.front().tau > 0.0)
    throw std::runtime_error("particles.h5 has no snapshot at tau = 0 to start hydro from");
  const auto particle_series = read_series_group(directory / "particles.h5", "timeseries");

  // 4-5. Coarse-grain the prepared state and run hydro from it.
  std::vector<SampleAnalysis> hydro_samples;
  SeriesTable hydro_series;
  if (options.run_hydro) {
    const int cells = run_case.hydro.cells;
    const double sigma =
        smoothing_length_for(D, run_case.number_density(), L / cells, options.smoothing_particles);
    const auto fields = coarse_grain(snapshots.front().configuration, {cells, sigma});
    const auto initial_file = directory / "hydro_initial.h5";
    write_hydro_initial_file(initial_file, fields, run_case.text,
                             fmt::format("cloud-in-cell + Gaussian sigma = {:.4g} d "
                                         "(~{} particles per kernel) of particles.h5 snapshot {}",
                                         sigma, options.smoothing_particles,
                                         snapshots.front().name));
    const auto hydro_case_file = directory / "hydro_case.toml";
    write_case_file(hydro_case_file, hydro_case(run_case, initial_file));
    stage("hydro", "hydro.h5", hydro_case_file,
          options.hydro_petsc_args.empty()
              ? std::vector<std::string>{}
              : [&] {
                  std::vector<std::string> args{"--"};
                  args.insert(args.end(), options.hydro_petsc_args.begin(),
                              options.hydro_petsc_args.end());
                  return args;
                }());
    hydro_series = read_series_group(directory / "hydro.h5", "timeseries");
    hydro_samples = analyse_hydro_fields(read_hydro_fields(directory / "hydro.h5"), D, cells, L,
                                         run_case.system.packing_fraction, analysis);
  }

  // 6. Analysis.
  const auto t_analysis = Clock::now();
  ComparisonResults results;
  results.analysis = analysis;
  results.hydro = std::move(hydro_samples);
  results.particles =
      analyse_particle_snapshots(snapshots, run_case.system.packing_fraction, analysis);
  const auto& particle_samples = results.particles;
  results.prediction =
      predict_linear_growth(run_case, theory, particle_samples.front(), analysis.criteria);
  for (const auto& s : particle_samples) {
    summary.tau.push_back(s.tau);
    summary.states.push_back(s.state);
  }
  summary.dominant = dominant_state(summary.states);
  results.dominant = summary.dominant;

  // Cooling: T/T_Haff of all three, and deviations while the particles are homogeneous.
  const double homogeneous_until_tau = homogeneous_until(particle_samples);
  const CoolingCurve particle_curve{series(particle_series, "tau"),
                                    series(particle_series, "granular_temperature")};
  const CoolingCurve hydro_curve{series(hydro_series, "tau"),
                                 series(hydro_series, "kinetic_temperature").empty()
                                     ? series(hydro_series, "granular_temperature")
                                     : series(hydro_series, "kinetic_temperature")};
  const CoolingCurve theory_curve{series(theory, "tau"), series(theory, "granular_temperature")};
  results.cooling = compare_cooling(particle_curve, hydro_curve, theory_curve, homogeneous_until_tau);
  summary.hydro_temperature_deviation = results.cooling.hydro_max_relative_deviation;
  summary.theory_temperature_deviation = results.cooling.theory_max_relative_deviation;
  results.kurtosis = kurtosis_series(particle_series, run_case);
  results.onset = onset_times(particle_samples, results.hydro, results.prediction, analysis.criteria);
  results.analysis_seconds = std::chrono::duration<double>(Clock::now() - t_analysis).count();

  const auto result_path = directory / "comparison.h5";
  write_comparison_file(result_path, run_case, results);
  summary.comparison_file = result_path;
  say(fmt::format("analysis: {} particle snapshots, {} hydro samples -> comparison.h5",
                  particle_samples.size(), results.hydro.size()));

  // 7. Report.
  if (options.write_report) {
    run_report_script("make_report.py", {directory.string()});
    summary.report_file = directory / "report" / "index.html";
    say(fmt::format("report: {}", summary.report_file.string()));
  }
  if (!options.quiet) {
    fmt::print("{:>10} {:>12} {:>6} {:>10} {:>10} {:>10}\n", "tau", "T_g", "state", "S/S_hom",
               "S_T", "band_aniso");
    for (const auto& s : particle_samples)
      fmt::print("{:10.4g} {:12.5g} {:>6} {:10.3g} {:10.3g} {:10.3g}\n", s.tau,
                 s.granular_temperature, state_label(s.state), s.measures.density_enhancement,
                 s.measures.shear_enhancement, s.measures.band_anisotropy);
    fmt::print("dominant state: {}; max |T/T_particles - 1| while homogeneous (tau <= {:.3g}): "
               "hydro {:.3g} (compared to tau {:.3g}), theory {:.3g} (to tau {:.3g}); wall {:.1f} s\n",
               state_label(summary.dominant), homogeneous_until_tau,
               summary.hydro_temperature_deviation, results.cooling.hydro_compared_until_tau,
               summary.theory_temperature_deviation, results.cooling.theory_compared_until_tau,
               std::chrono::duration<double>(Clock::now() - started).count());
  }
  return summary;
}

}  // namespace freecool::comparisons
