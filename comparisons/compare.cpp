// The side-by-side case runner (the story is told in compare.hpp): stages as child processes,
// then the analysis of their result files into comparison.h5 and the HTML report.
#include "comparisons/compare.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <set>

#include "comparisons/coarse_grain.hpp"
#include "comparisons/stage_runner.hpp"
#include "core/clock.hpp"
#include "core/h5.hpp"
#include "core/kinetic.hpp"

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

const std::vector<double>& series(const SeriesTable& table, const std::string& name) {
  static const std::vector<double> empty;
  auto it = table.find(name);
  return it == table.end() ? empty : it->second;
}

// Linear interpolation of ln T in ln(1 + tau); outside the range: the end values.
double interpolate_temperature(const std::vector<double>& tau, const std::vector<double>& T,
                               double at) {
  if (tau.empty()) return 0.0;
  if (at <= tau.front()) return T.front();
  if (at >= tau.back()) return T.back();
  const auto upper = std::upper_bound(tau.begin(), tau.end(), at);
  const std::size_t j = std::size_t(upper - tau.begin());
  const double x0 = std::log1p(tau[j - 1]), x1 = std::log1p(tau[j]), x = std::log1p(at);
  const double f = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
  return std::exp(std::log(T[j - 1]) + f * (std::log(T[j]) - std::log(T[j - 1])));
}

// Max |T_other/T_particles - 1| over particle samples with 0 < tau <= window_end that the
// other run also covers; `compared_until` is the last tau compared. -1 when fewer than two
// samples with tau > 0 could be compared (e.g. a hydro run stopped by its wall-time limit).
double max_deviation(const std::vector<double>& particle_tau, const std::vector<double>& particle_T,
                     const std::vector<double>& other_tau, const std::vector<double>& other_T,
                     double window_end, double& compared_until) {
  compared_until = 0.0;
  if (other_tau.size() < 2 || particle_tau.empty()) return -1.0;
  double worst = 0.0;
  int compared = 0;
  for (std::size_t i = 0; i < particle_tau.size(); ++i) {
    if (particle_tau[i] > window_end || particle_tau[i] > other_tau.back()) break;
    if (!(particle_T[i] > 0.0)) continue;
    worst = std::max(worst, std::abs(interpolate_temperature(other_tau, other_T, particle_tau[i]) /
                                         particle_T[i] - 1.0));
    if (particle_tau[i] > 0.0) {
      ++compared;
      compared_until = particle_tau[i];
    }
  }
  return compared >= 2 ? worst : -1.0;
}

std::string toml_array(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ',';
    text += fmt::format("{:.9g}", values[i]);
  }
  return text + "]";
}

void write_samples(h5::Group group, const std::vector<SampleAnalysis>& samples,
                   const ClassificationCriteria& criteria, const std::string& source) {
  std::vector<double> tau, time, temperature, density, longitudinal, shear, band, anisotropy, energy;
  std::vector<std::string> states;
  for (const auto& s : samples) {
    tau.push_back(s.tau);
    time.push_back(s.time);
    temperature.push_back(s.granular_temperature);
    density.push_back(s.measures.density_enhancement);
    longitudinal.push_back(s.measures.longitudinal_enhancement);
    shear.push_back(s.measures.shear_enhancement);
    band.push_back(s.measures.band_fraction);
    anisotropy.push_back(s.measures.band_anisotropy);
    energy.push_back(s.measures.shear_energy_fraction);
    states.push_back(state_label(s.state));
  }
  group.write("tau", tau);
  group.write("time", time);
  group.write("granular_temperature", temperature);
  group.write("state", states);
  group.write("density_enhancement", density);
  group.write("longitudinal_enhancement", longitudinal);
  group.write("shear_enhancement", shear);
  group.write("band_fraction", band);
  group.write("band_anisotropy", anisotropy);
  group.write("shear_energy_fraction", energy);
  group.attribute("source", source);
  group.attribute("modes", criteria.modes);
  group.attribute("cluster_threshold", criteria.cluster_threshold);
  group.attribute("shear_threshold", criteria.shear_threshold);
  group.attribute("band_threshold", criteria.band_threshold);
  if (!samples.empty())
    group.attribute("homogeneous_structure_factor",
                    samples.front().measures.homogeneous_structure_factor);
  group.attribute(
      "rule",
      "density_enhancement >= cluster_threshold: SB if band_anisotropy >= band_threshold else CL; "
      "else shear_enhancement >= shear_threshold: SS; else HC (comparisons/classification.hpp)");
  std::vector<CoolingState> sequence;
  for (const auto& s : samples) sequence.push_back(s.state);
  group.attribute("dominant_state", state_label(dominant_state(sequence)));
}

void write_spectra(h5::Group group, const std::vector<SampleAnalysis>& samples) {
  if (samples.empty()) return;
  const auto& modes = samples.front().spectrum.modes;
  std::vector<double> harmonic, wave_number, tau, density, longitudinal, transverse, dk, lk, tk;
  for (const auto& m : modes) {
    for (int d = 0; d < 3; ++d) harmonic.push_back(m.harmonic[d]);
    wave_number.push_back(m.wave_number);
  }
  for (const auto& s : samples) {
    tau.push_back(s.tau);
    dk.push_back(s.density_kmin);
    lk.push_back(s.longitudinal_kmin);
    tk.push_back(s.transverse_kmin);
    for (std::size_t i = 0; i < modes.size(); ++i) {
      const auto& m = i < s.spectrum.modes.size() ? s.spectrum.modes[i] : WaveVectorMode{};
      density.push_back(m.density);
      longitudinal.push_back(m.longitudinal);
      transverse.push_back(m.transverse);
    }
  }
  group.write("tau", tau);
  group.write("harmonic", harmonic, modes.size(), 3);
  group.write("wave_number", wave_number);
  group.write("density", density, samples.size(), modes.size());
  group.write("longitudinal", longitudinal, samples.size(), modes.size());
  group.write("transverse", transverse, samples.size(), modes.size());
  group.write("density_kmin", dk);
  group.write("longitudinal_kmin", lk);
  group.write("transverse_kmin", tk);
  group.attribute("k_min", samples.front().spectrum.k_min());
  group.attribute("definition",
                  "S = |rho_k|^2/N, S_L = |khat.j_k|^2/(N T), S_T = |j_perp,k|^2/((D-1) N T); "
                  "*_kmin = mean over |n| = 1 (comparisons/structure_factor.hpp)");
}

}  // namespace

CompareSummary run_comparison(const CompareOptions& options) {
  const auto started = Clock::now();
  auto say = [&](const std::string& text) {
    if (!options.quiet) fmt::print("compare: {}\n", text);
    std::fflush(stdout);
  };
  const Case run_case = load_case(options.case_file, options.overrides);
  if (!run_case.dissipative())
    throw InputError(fmt::format(
        "system.restitution = {}: compare needs a cooling gas (restitution < 1)",
        run_case.system.restitution));
  CompareSummary summary;
  summary.directory = options.out_dir.empty() ? std::filesystem::path("runs") / run_case.name
                                              : options.out_dir;
  std::filesystem::create_directories(summary.directory);
  const auto directory = std::filesystem::absolute(summary.directory);
  const int D = run_case.system.dimension;
  AnalysisOptions analysis = options.analysis;
  if (analysis.spectrum.grid == 0) analysis = default_analysis_options(D);

  auto stage = [&](const std::string& name, const std::string& result,
                   std::vector<std::string> extra_overrides, std::vector<std::string> extra_args) {
    if (options.reuse && std::filesystem::exists(directory / result)) {
      say(fmt::format("{}: reusing {}", name, result));
      return;
    }
    const auto t0 = Clock::now();
    StageCommand command{name, options.case_file, directory, options.overrides, extra_args};
    command.overrides.insert(command.overrides.end(), extra_overrides.begin(),
                             extra_overrides.end());
    run_stage(command);
    say(fmt::format("{}: done in {:.1f} s", name,
                    std::chrono::duration<double>(Clock::now() - t0).count()));
  };

  // 1-2. Theory and stability.
  stage("theory", "theory.h5", {}, {});
  const auto theory = read_series_group(directory / "theory.h5", "cooling");
  if (options.run_stability) stage("stability", "stability.h5", {}, {});

  // 3. Particles, with snapshots at tau = 0 and on the analysis clock up to the stop.
  const double stop_tau = run_case.run.stop_tau.value_or(
      series(theory, "tau").empty() ? 100.0 : series(theory, "tau").back());
  std::set<double> snapshot_set(run_case.output.snapshots_tau.begin(),
                                run_case.output.snapshots_tau.end());
  for (double tau : LogClock(run_case.output.first_tau, options.snapshots_per_decade).until(stop_tau))
    snapshot_set.insert(tau);
  const std::vector<double> snapshot_taus(snapshot_set.begin(), snapshot_set.end());
  const std::string snapshot_override = "output.snapshots_tau=" + toml_array(snapshot_taus);
  stage("particles", "particles.h5", {snapshot_override}, {});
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
    stage("hydro", "hydro.h5",
          {snapshot_override, "hydro.initial=\"file\"",
           "hydro.initial_file=\"" + initial_file.string() + "\""},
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
  const auto particle_samples =
      analyse_particle_snapshots(snapshots, run_case.system.packing_fraction, analysis);
  const auto prediction =
      predict_linear_growth(run_case, theory, particle_samples.front(), analysis.criteria);
  for (const auto& s : particle_samples) {
    summary.tau.push_back(s.tau);
    summary.states.push_back(s.state);
  }
  summary.dominant = dominant_state(summary.states);

  // Cooling: T/T_Haff of all three, and deviations while the particles are homogeneous.
  double homogeneous_until = particle_samples.back().tau;
  for (const auto& s : particle_samples)
    if (s.state != CoolingState::homogeneous) {
      homogeneous_until = s.tau;
      break;
    }
  const auto& p_tau = series(particle_series, "tau");
  const auto& p_T = series(particle_series, "granular_temperature");
  const auto& h_tau = series(hydro_series, "tau");
  const auto& h_T = series(hydro_series, "kinetic_temperature").empty()
                        ? series(hydro_series, "granular_temperature")
                        : series(hydro_series, "kinetic_temperature");
  double hydro_compared_until = 0.0, theory_compared_until = 0.0;
  summary.hydro_temperature_deviation =
      max_deviation(p_tau, p_T, h_tau, h_T, homogeneous_until, hydro_compared_until);
  summary.theory_temperature_deviation =
      max_deviation(p_tau, p_T, series(theory, "tau"), series(theory, "granular_temperature"),
                    homogeneous_until, theory_compared_until);

  const auto result_path = directory / "comparison.h5";
  {
    auto file = h5::File::create(result_path, run_case.text);
    write_samples(file.create_group("classification"), particle_samples, analysis.criteria,
                  "particles.h5 snapshots");
    if (!hydro_samples.empty())
      write_samples(file.create_group("hydro_classification"), hydro_samples, analysis.criteria,
                    "hydro.h5 fields");
    auto spectra = file.create_group("structure_factor");
    write_spectra(spectra.create_group("particles"), particle_samples);
    if (!hydro_samples.empty()) write_spectra(spectra.create_group("hydro"), hydro_samples);
    auto linear = spectra.create_group("linear");
    linear.write("tau", prediction.tau);
    linear.write("collisions_per_particle", prediction.collisions_per_particle);
    linear.write("density_kmin", prediction.density_kmin);
    linear.write("transverse_kmin", prediction.transverse_kmin);
    linear.write("density_enhancement", prediction.density_enhancement);
    linear.write("shear_enhancement", prediction.shear_enhancement);
    linear.write("shear_rate_kmin", prediction.shear_rate_kmin);
    linear.write("density_rate_kmin", prediction.density_rate_kmin);
    linear.attribute("definition",
                     "particles' tau = 0 values times exp(2 int lambda(k, C) dC) along the "
                     "mean-field cooling; lambda from stability/linear.hpp with psi(phi/T)");

    auto clusters = file.create_group("clusters");
    std::vector<double> c_tau, c_count, c_largest;
    for (std::size_t i = 0; i < particle_samples.size(); ++i) {
      const auto& s = particle_samples[i];
      c_tau.push_back(s.tau);
      c_count.push_back(double(s.clusters));
      c_largest.push_back(double(s.largest_cluster));
      auto g = clusters.create_group(fmt::format("{:04d}", i));
      g.write("size", s.cluster_sizes.size);
      g.write("count", s.cluster_sizes.count);
      g.write("cumulative", s.cluster_sizes.cumulative);
      g.write("normalised_size", s.cluster_sizes.normalised_size);
      g.attribute("tau", s.tau);
      g.attribute("granular_temperature", s.granular_temperature);
    }
    clusters.write("tau", c_tau);
    clusters.write("clusters", c_count);
    clusters.write("largest", c_largest);
    clusters.attribute("contact_distance", analysis.contact_distance);
    clusters.attribute("criterion", "centres closer than contact_distance (minimum image), "
                                    "connected components by union-find");

    auto kurtosis = file.create_group("kurtosis");
    kurtosis.write("tau", p_tau);
    for (const char* name : {"kurtosis_component", "kurtosis_speed"})
      if (!series(particle_series, name).empty())
        kurtosis.write(std::string(name).substr(9), series(particle_series, name));
    if (run_case.potential.phi != 0.0) {
      std::vector<double> inverse_gamma;
      for (double T : p_T) inverse_gamma.push_back(T / std::abs(run_case.potential.phi));
      kurtosis.write("inverse_gamma", inverse_gamma);
    }
    kurtosis.attribute("maxwell_speed", kinetic::maxwell_speed_kurtosis(D));
    kurtosis.attribute("cooling_component",
                       kinetic::component_kurtosis_cooling(D, run_case.system.restitution));

    auto cooling = file.create_group("cooling");
    auto q_haff = [](const std::vector<double>& tau, const std::vector<double>& T) {
      std::vector<double> q;
      for (std::size_t i = 0; i < tau.size() && i < T.size(); ++i)
        q.push_back(T[i] / kinetic::haff_temperature(tau[i]));
      return q;
    };
    cooling.write("particles_tau", p_tau);
    cooling.write("particles_q_haff", q_haff(p_tau, p_T));
    cooling.write("theory_tau", series(theory, "tau"));
    cooling.write("theory_q_haff", q_haff(series(theory, "tau"), series(theory, "granular_temperature")));
    if (!h_tau.empty()) {
      cooling.write("hydro_tau", h_tau);
      cooling.write("hydro_q_haff", q_haff(h_tau, h_T));
    }
    cooling.attribute("homogeneous_until_tau", homogeneous_until);
    cooling.attribute("hydro_max_relative_deviation", summary.hydro_temperature_deviation);
    cooling.attribute("theory_max_relative_deviation", summary.theory_temperature_deviation);
    cooling.attribute("hydro_compared_until_tau", hydro_compared_until);
    cooling.attribute("theory_compared_until_tau", theory_compared_until);
    cooling.attribute("deviation_definition",
                      "max over particle samples with tau <= homogeneous_until_tau (and within "
                      "the other run, up to *_compared_until_tau) of |T_other(tau)/T_particles(tau)"
                      " - 1|; -1 when fewer than two samples with tau > 0 could be compared");

    // Onset times: first tau at which each measure passes its threshold (-1: never).
    auto onset = file.create_group("onset");
    std::vector<std::string> kinds = {"shear", "clustering"};
    auto measured = [&](const std::vector<SampleAnalysis>& samples, bool shear) {
      std::vector<double> tau, value;
      for (const auto& s : samples) {
        tau.push_back(s.tau);
        value.push_back(shear ? s.measures.shear_enhancement : s.measures.density_enhancement);
      }
      return first_crossing(tau, value, shear ? analysis.criteria.shear_threshold
                                              : analysis.criteria.cluster_threshold);
    };
    const std::vector<double> predicted = {
        first_crossing(prediction.tau, prediction.shear_enhancement, analysis.criteria.shear_threshold),
        first_crossing(prediction.tau, prediction.density_enhancement, analysis.criteria.cluster_threshold)};
    const std::vector<double> particles_onset = {measured(particle_samples, true),
                                                 measured(particle_samples, false)};
    const std::vector<double> hydro_onset = {
        hydro_samples.empty() ? -1.0 : measured(hydro_samples, true),
        hydro_samples.empty() ? -1.0 : measured(hydro_samples, false)};
    onset.write("kind", kinds);
    onset.write("predicted_tau", predicted);
    onset.write("particles_tau", particles_onset);
    onset.write("hydro_tau", hydro_onset);
    onset.attribute("definition", "first tau at which shear_enhancement (shear) or "
                                  "density_enhancement (clustering) reaches its threshold; "
                                  "-1 = not within the run");
    file.attribute("analysis_seconds",
                   std::chrono::duration<double>(Clock::now() - t_analysis).count());
    file.attribute("dominant_state", state_label(summary.dominant));
    file.attribute("dimension", D);
    file.attribute("box_side", L);
    file.attribute("particles", std::int64_t(run_case.system.particles));
    file.attribute("packing_fraction", run_case.system.packing_fraction);
    file.attribute("restitution", run_case.system.restitution);
    file.attribute("phi", run_case.potential.phi);
    file.commit();
  }
  summary.comparison_file = result_path;
  say(fmt::format("analysis: {} particle snapshots, {} hydro samples -> comparison.h5",
                  particle_samples.size(), hydro_samples.size()));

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
               state_label(summary.dominant), homogeneous_until,
               summary.hydro_temperature_deviation, hydro_compared_until,
               summary.theory_temperature_deviation, theory_compared_until,
               std::chrono::duration<double>(Clock::now() - started).count());
  }
  return summary;
}

}  // namespace freecool::comparisons
