// The comparison.h5 writer (layout in comparison_file.hpp and comparisons/README.md).
#include "comparisons/comparison_file.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "comparisons/state_history_file.hpp"
#include "core/h5.hpp"

namespace freecool::comparisons {

namespace {

void write_samples(h5::Group group, const std::vector<SampleAnalysis>& samples,
                   const StateHistory& history, const ClassificationCriteria& criteria,
                   const std::vector<double>& temperatures, bool hydro) {
  std::vector<double> tau, time, temperature, density, longitudinal, shear, band, anisotropy, energy;
  std::vector<double> density_growth, longitudinal_growth, shear_growth;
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
    density_growth.push_back(s.growth.density);
    longitudinal_growth.push_back(s.growth.longitudinal);
    shear_growth.push_back(s.growth.shear);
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
  if (hydro) {
    group.write("density_growth", density_growth);
    group.write("longitudinal_growth", longitudinal_growth);
    group.write("shear_growth", shear_growth);
  }
  group.attribute("source", hydro ? "hydro.h5 fields" : "particles.h5 snapshots");
  write_criteria_attributes(group, criteria);
  if (!samples.empty())
    group.attribute("homogeneous_structure_factor",
                    samples.front().measures.homogeneous_structure_factor);
  const std::string density_measure = hydro ? "density_growth" : "density_enhancement";
  const std::string shear_measure = hydro ? "shear_growth" : "shear_enhancement";
  group.attribute("rule", density_measure + " >= cluster_threshold: SB if band_anisotropy >= "
                          "band_threshold else CL; else " + shear_measure +
                          " >= shear_threshold: SS; else HC (comparisons/classification.hpp)" +
                          (hydro ? "; *_growth = *_enhancement / its value at the first sample"
                                 : ""));
  write_state_history(group, history,
                      states_at_temperatures(tau, temperature, history, temperatures),
                      criteria.persistence_decades);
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

void write_linear_prediction(h5::Group linear, const LinearPrediction& prediction) {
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
}

// The shapes of one snapshot's clusters of >= 2 particles, largest first.
void write_snapshot_shapes(h5::Group& group, const SampleAnalysis& s) {
  std::vector<double> size, radius, packing, percolating;
  for (std::size_t c : s.cluster_shapes.by_size) {
    if (c >= s.cluster_size.size() || s.cluster_size[c] < 2) break;
    size.push_back(double(s.cluster_size[c]));
    radius.push_back(s.cluster_shapes.radius_of_gyration[c]);
    packing.push_back(s.cluster_shapes.local_packing[c]);
    percolating.push_back(s.cluster_shapes.percolating[c] ? 1.0 : 0.0);
  }
  group.write("shape_size", size);
  group.write("radius_of_gyration", radius);
  group.write("local_packing", packing);
  group.write("percolating", percolating);
  group.attribute("mean_local_packing", s.cluster_shapes.mean_local_packing);
  group.attribute("fractal_dimension", s.cluster_shapes.fractal.dimension);
}

// Per snapshot: the largest cluster's shape, the large clusters' packing, the fractal fit.
void write_shape_series(h5::Group& clusters, const std::vector<SampleAnalysis>& samples,
                        const ClusterShapeOptions& options) {
  std::vector<double> radius, packing, percolating, large, mean, p90, fractal, fit_min, fit_max,
      fit_clusters, fit_bins;
  for (const auto& s : samples) {
    const auto& shapes = s.cluster_shapes;
    const bool any = !shapes.by_size.empty();
    const std::size_t c = any ? shapes.by_size.front() : 0;
    radius.push_back(any ? shapes.radius_of_gyration[c] : 0.0);
    packing.push_back(any ? shapes.local_packing[c] : -1.0);
    percolating.push_back(any && shapes.percolating[c] ? 1.0 : 0.0);
    large.push_back(shapes.large_clusters_local_packing);
    mean.push_back(shapes.mean_local_packing);
    p90.push_back(shapes.local_packing_p90);
    fractal.push_back(shapes.fractal.dimension);
    fit_min.push_back(shapes.fractal.minimum_size);
    fit_max.push_back(shapes.fractal.maximum_size);
    fit_clusters.push_back(double(shapes.fractal.clusters));
    fit_bins.push_back(double(shapes.fractal.bins));
  }
  clusters.write("largest_radius_of_gyration", radius);
  clusters.write("largest_local_packing", packing);
  clusters.write("largest_percolating", percolating);
  clusters.write("large_clusters_local_packing", large);
  clusters.write("mean_local_packing", mean);
  clusters.write("local_packing_p90", p90);
  clusters.write("fractal_dimension", fractal);
  clusters.write("fractal_minimum_size", fit_min);
  clusters.write("fractal_maximum_size", fit_max);
  clusters.write("fractal_clusters", fit_clusters);
  clusters.write("fractal_bins", fit_bins);
  clusters.attribute("packing_inner_radius", options.packing_inner_radius);
  clusters.attribute("packing_radius", options.packing_radius);
  clusters.attribute("minimum_size", std::int64_t(options.minimum_size));
  clusters.attribute("largest_count", std::int64_t(options.largest_count));
  clusters.attribute("fit_bins_per_decade", options.fit_bins_per_decade);
  clusters.attribute(
      "shape_definition",
      "local packing of a particle: fraction of the shell packing_inner_radius <= |x - r_i| <= "
      "packing_radius around its centre covered by the other particles; radius of gyration of the "
      "centres unwrapped through the contact graph (percolating = joined to its own periodic "
      "image); fractal_dimension d_f of R_g ~ n^(1/d_f) fitted over logarithmic size bins of "
      "the non-percolating clusters of n >= minimum_size (-1: fewer than 3 bins); "
      "large_clusters_local_packing over the largest_count largest clusters of n >= "
      "minimum_size (-1: none); local_packing_p90 exceeded by 10% of the particles "
      "(comparisons/cluster_shape.hpp)");
}

void write_clusters(h5::Group clusters, const std::vector<SampleAnalysis>& samples,
                    const AnalysisOptions& options) {
  std::vector<double> tau, count, largest;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    tau.push_back(s.tau);
    count.push_back(double(s.clusters));
    largest.push_back(double(s.largest_cluster));
    auto g = clusters.create_group(fmt::format("{:04d}", i));
    g.write("size", s.cluster_sizes.size);
    g.write("count", s.cluster_sizes.count);
    g.write("cumulative", s.cluster_sizes.cumulative);
    g.write("normalised_size", s.cluster_sizes.normalised_size);
    g.attribute("tau", s.tau);
    g.attribute("granular_temperature", s.granular_temperature);
    write_snapshot_shapes(g, s);
  }
  clusters.write("tau", tau);
  clusters.write("clusters", count);
  clusters.write("largest", largest);
  write_shape_series(clusters, samples, options.cluster_shape);
  clusters.attribute("contact_distance", options.contact_distance);
  clusters.attribute("criterion", "centres closer than contact_distance (minimum image), "
                                  "connected components by union-find");
}

void write_kurtosis(h5::Group group, const KurtosisSeries& kurtosis) {
  group.write("tau", kurtosis.tau);
  if (!kurtosis.component.empty()) group.write("component", kurtosis.component);
  if (!kurtosis.speed.empty()) group.write("speed", kurtosis.speed);
  if (!kurtosis.inverse_gamma.empty()) group.write("inverse_gamma", kurtosis.inverse_gamma);
  group.attribute("maxwell_speed", kurtosis.maxwell_speed);
  group.attribute("cooling_component", kurtosis.cooling_component);
}

void write_energy(h5::Group group, const EnergySeries& e) {
  group.write("tau", e.tau);
  group.write("kinetic_energy", e.kinetic_energy);
  group.write("potential_energy", e.potential_energy);
  group.write("pressure", e.pressure);
  group.write("granular_temperature", e.granular_temperature);
  group.attribute("number_density", e.number_density);
  group.attribute("hard_core_compressibility", e.hard_core_compressibility);
  group.attribute("pressure_definition",
                  "particles.h5 virial pressure; hard_core_compressibility = p/(n T_g) of the "
                  "homogeneous hard-core gas, 1 + 2^(D-2) (1 + r) nu g(nu) (core/kinetic.hpp)");
  group.attribute("bump_found", e.bump.found ? 1 : 0);
  group.attribute("bump_height", e.bump.height);
  group.attribute("bump_onset_tau", e.bump.onset_tau);
  group.attribute("bump_peak_tau", e.bump.peak_tau);
  group.attribute("bump_after_tau", e.options.after_tau);
  group.attribute("bump_minimum_rise", e.options.minimum_rise);
  group.attribute("bump_minimum_energy_rise", e.options.minimum_energy_rise);
  group.attribute("bump_definition",
                  "over the samples with tau >= bump_after_tau, the largest kinetic_energy(peak) "
                  "/ kinetic_energy(smallest sample before it) among the rises that gain more "
                  "than bump_minimum_energy_rise = 0.01 N |phi| (height, 1 = monotone); found "
                  "when height > 1 + bump_minimum_rise; onset = tau of that minimum, -1 when "
                  "not found (comparisons/energy_bump.hpp)");
}

void write_cooling(h5::Group cooling, const CoolingComparison& c) {
  cooling.write("particles_tau", c.particles_tau);
  cooling.write("particles_q_haff", c.particles_q_haff);
  cooling.write("theory_tau", c.theory_tau);
  cooling.write("theory_q_haff", c.theory_q_haff);
  if (!c.hydro_tau.empty()) {
    cooling.write("hydro_tau", c.hydro_tau);
    cooling.write("hydro_q_haff", c.hydro_q_haff);
  }
  cooling.attribute("homogeneous_until_tau", c.homogeneous_until_tau);
  cooling.attribute("hydro_max_relative_deviation", c.hydro_max_relative_deviation);
  cooling.attribute("theory_max_relative_deviation", c.theory_max_relative_deviation);
  cooling.attribute("hydro_compared_until_tau", c.hydro_compared_until_tau);
  cooling.attribute("theory_compared_until_tau", c.theory_compared_until_tau);
  cooling.attribute("deviation_definition",
                    "max over particle samples with tau <= homogeneous_until_tau (and within "
                    "the other run, up to *_compared_until_tau) of |T_other(tau)/T_particles(tau)"
                    " - 1|; -1 when fewer than two samples with tau > 0 could be compared");
}

void write_onset(h5::Group onset, const OnsetTimes& times) {
  const std::vector<std::string> kinds(OnsetTimes::kinds.begin(), OnsetTimes::kinds.end());
  auto values = [](const std::array<double, 2>& a) { return std::vector<double>(a.begin(), a.end()); };
  onset.write("kind", kinds);
  onset.write("predicted_tau", values(times.predicted));
  onset.write("particles_tau", values(times.particles));
  onset.write("hydro_tau", values(times.hydro));
  onset.attribute("definition", "first tau at which shear_enhancement (shear) or "
                                "density_enhancement (clustering) reaches its threshold; "
                                "-1 = not within the run");
}

// The particles coarse-grained with the hydro's start kernel: their spectra beside the hydro's
// and the density PDFs of both at the chosen samples.
void write_equal_resolution(h5::File& file, h5::Group& spectra, const EqualResolution& equal) {
  if (equal.particles.empty()) return;
  auto coarse = spectra.create_group("particles_coarse");
  write_spectra(spectra.open_group("particles_coarse"), equal.particles);
  const auto& kernel = equal.options.kernel;
  coarse.attribute("cells", kernel.cells);
  coarse.attribute("smoothing_length", kernel.smoothing_length);
  coarse.attribute("kernel", "each particle snapshot coarse-grained as the hydro's start "
                             "(cloud-in-cell on the hydro's cells + Gaussian smoothing_length), "
                             "spectra as the hydro's, without window correction "
                             "(comparisons/equal_resolution.hpp)");
  auto pdf = file.create_group("density_pdf");
  std::vector<double> target, tau, edges, particles, hydro, ks, l1, pm, hm, pd, hd;
  for (const auto& s : equal.pdf) {
    target.push_back(s.target_tau);
    tau.push_back(s.tau);
    edges.insert(edges.end(), s.particles.edges.begin(), s.particles.edges.end());
    particles.insert(particles.end(), s.particles.density.begin(), s.particles.density.end());
    hydro.insert(hydro.end(), s.hydro.density.begin(), s.hydro.density.end());
    ks.push_back(s.kolmogorov_smirnov);
    l1.push_back(s.l1);
    pm.push_back(s.particles_mean);
    hm.push_back(s.hydro_mean);
    pd.push_back(s.particles_deviation);
    hd.push_back(s.hydro_deviation);
  }
  const std::size_t samples = equal.pdf.size(), bins = std::size_t(equal.options.pdf_bins);
  pdf.write("target_tau", target);
  pdf.write("tau", tau);
  pdf.write("edges", edges, samples, bins + 1);
  pdf.write("particles", particles, samples, bins);
  pdf.write("hydro", hydro, samples, bins);
  pdf.write("kolmogorov_smirnov", ks);
  pdf.write("l1_distance", l1);
  pdf.write("particles_mean", pm);
  pdf.write("hydro_mean", hm);
  pdf.write("particles_deviation", pd);
  pdf.write("hydro_deviation", hd);
  pdf.attribute("cells", kernel.cells);
  pdf.attribute("smoothing_length", kernel.smoothing_length);
  pdf.attribute("definition",
                "histograms (probability density in the packing fraction) over the cells of the "
                "particles coarse-grained as the hydro's start and of the hydro's field at the "
                "sample nearest target_tau in log tau; kolmogorov_smirnov = sup |F_p - F_h| of "
                "the cells' values, l1_distance = int |p_p - p_h| dnu on the common bins "
                "(comparisons/density_pdf.hpp)");
}

void write_case_attributes(h5::File& file, const Case& run_case, const ComparisonResults& results) {
  file.attribute("analysis_seconds", results.analysis_seconds);
  const bool particles = !results.particles.empty(), hydro = !results.hydro.empty();
  file.attribute("engines", std::string(particles ? "particles" : "") +
                                (particles && hydro ? " " : "") + (hydro ? "hydro" : ""));
  if (particles) {
    file.attribute("final_state", persistent_label(results.particle_history.final_state));
    file.attribute("state_sequence", results.particle_history.sequence_text());
  }
  if (hydro) {
    file.attribute("hydro_final_state", persistent_label(results.hydro_history.final_state));
    file.attribute("hydro_state_sequence", results.hydro_history.sequence_text());
  }
  file.attribute("dimension", run_case.system.dimension);
  file.attribute("box_side", run_case.box_side());
  file.attribute("particles", std::int64_t(run_case.system.particles));
  file.attribute("packing_fraction", run_case.system.packing_fraction);
  file.attribute("restitution", run_case.system.restitution);
  file.attribute("phi", run_case.potential.phi);
}

// Everything measured on (or against) the particles; absent for the hydro alone.
void write_particle_groups(h5::File& file, h5::Group& spectra, const ComparisonResults& results,
                           const std::vector<double>& lines) {
  write_samples(file.create_group("classification"), results.particles,
                results.particle_history, results.analysis.criteria, lines, false);
  write_spectra(spectra.create_group("particles"), results.particles);
  write_linear_prediction(spectra.create_group("linear"), results.prediction);
  write_clusters(file.create_group("clusters"), results.particles, results.analysis);
  write_kurtosis(file.create_group("kurtosis"), results.kurtosis);
  write_cooling(file.create_group("cooling"), results.cooling);
  write_energy(file.create_group("energy"), results.energy);
  write_onset(file.create_group("onset"), results.onset);
}

}  // namespace

void write_comparison_file(const std::filesystem::path& path, const Case& run_case,
                           const ComparisonResults& results) {
  auto file = h5::File::create(path, run_case.text);
  const auto& criteria = results.analysis.criteria;
  const auto& lines = run_case.stability.temperatures;
  if (!results.hydro.empty())
    write_samples(file.create_group("hydro_classification"), results.hydro,
                  results.hydro_history, criteria, lines, true);
  auto spectra = file.create_group("structure_factor");
  if (!results.hydro.empty()) write_spectra(spectra.create_group("hydro"), results.hydro);
  if (!results.particles.empty()) write_particle_groups(file, spectra, results, lines);
  write_equal_resolution(file, spectra, results.equal_resolution);
  write_case_attributes(file, run_case, results);
  file.commit();
}

}  // namespace freecool::comparisons
