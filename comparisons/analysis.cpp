// Particle and hydro sample analysis and the linear prediction (see analysis.hpp).
#include "comparisons/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/kinetic.hpp"
#include "core/transport.hpp"
#include "stability/linear.hpp"

namespace freecool::comparisons {

AnalysisOptions default_analysis_options(int dimension) {
  AnalysisOptions options;
  options.spectrum.grid = dimension == 2 ? 64 : 32;
  options.spectrum.max_harmonic = 8;
  return options;
}

void fill_first_shell(SampleAnalysis& sample) {
  int count = 0;
  for (const auto& mode : sample.spectrum.modes) {
    const auto& n = mode.harmonic;
    if (n[0] * n[0] + n[1] * n[1] + n[2] * n[2] != 1) continue;
    sample.density_kmin += mode.density;
    sample.longitudinal_kmin += mode.longitudinal;
    sample.transverse_kmin += mode.transverse;
    ++count;
  }
  if (count > 0) {
    sample.density_kmin /= count;
    sample.longitudinal_kmin /= count;
    sample.transverse_kmin /= count;
  }
}

std::vector<SampleAnalysis> analyse_particle_snapshots(const std::vector<Snapshot>& snapshots,
                                                       double packing_fraction,
                                                       const AnalysisOptions& options) {
  std::vector<SampleAnalysis> samples;
  for (const auto& snapshot : snapshots) {
    SampleAnalysis sample;
    sample.tau = snapshot.tau;
    sample.time = snapshot.time;
    sample.spectrum = structure_spectrum(snapshot.configuration, options.spectrum);
    sample.granular_temperature = sample.spectrum.granular_temperature;
    sample.measures = measure_state(sample.spectrum, packing_fraction, options.criteria);
    sample.state = classify(sample.measures, options.criteria);
    const auto clusters = find_clusters(snapshot.configuration, options.contact_distance);
    sample.clusters = clusters.count();
    sample.largest_cluster = clusters.largest();
    sample.cluster_sizes = cluster_size_distribution(clusters.sizes);
    sample.cluster_size = clusters.sizes;
    sample.cluster_shapes = measure_cluster_shapes(snapshot.configuration, clusters,
                                                   options.contact_distance, options.cluster_shape);
    fill_first_shell(sample);
    samples.push_back(std::move(sample));
  }
  return samples;
}

std::vector<SampleAnalysis> analyse_hydro_fields(const std::vector<HydroFieldSample>& fields,
                                                 int dimension, int cells, double box_side,
                                                 double packing_fraction,
                                                 const AnalysisOptions& options) {
  std::vector<SampleAnalysis> samples;
  const double cell_volume = std::pow(box_side / cells, dimension);
  const double particle_volume = kinetic::particle_volume(dimension);
  for (const auto& field : fields) {
    const std::size_t count = field.packing_fraction.size();
    if (field.velocity.size() != count * dimension || field.granular_temperature.size() != count)
      throw std::runtime_error("hydro fields " + field.name + ": inconsistent sizes");
    std::vector<double> particles(count), momentum(count * dimension);
    double total = 0.0, twice_kinetic = 0.0;
    for (std::size_t c = 0; c < count; ++c) {
      particles[c] = field.packing_fraction[c] * cell_volume / particle_volume;
      total += particles[c];
      double u2 = 0.0;
      for (int d = 0; d < dimension; ++d) {
        momentum[c * dimension + d] = particles[c] * field.velocity[c * dimension + d];
        u2 += std::pow(field.velocity[c * dimension + d], 2);
      }
      twice_kinetic += particles[c] * (u2 + dimension * field.granular_temperature[c]);
    }
    SampleAnalysis sample;
    sample.tau = field.tau;
    sample.time = field.time;
    sample.granular_temperature = total > 0.0 ? twice_kinetic / (dimension * total) : 0.0;
    sample.spectrum = structure_spectrum_from_grid(
        dimension, cells, box_side, particles, momentum, sample.granular_temperature,
        0.5 * twice_kinetic, false, options.spectrum.max_harmonic);
    sample.measures = measure_state(sample.spectrum, packing_fraction, options.criteria);
    fill_first_shell(sample);
    samples.push_back(std::move(sample));
  }
  for (auto& sample : samples) {
    sample.growth = growth_factors(sample.measures, samples.front().measures);
    sample.state = classify_growth(sample.growth, sample.measures.band_anisotropy, options.criteria);
  }
  return samples;
}

LinearPrediction predict_linear_growth(const Case& run_case, const SeriesTable& theory_cooling,
                                       const SampleAnalysis& initial,
                                       const ClassificationCriteria& criteria) {
  LinearPrediction prediction;
  const auto find = [&](const char* name) -> const std::vector<double>& {
    static const std::vector<double> empty;
    auto it = theory_cooling.find(name);
    return it == theory_cooling.end() ? empty : it->second;
  };
  const auto& tau = find("tau");
  const auto& temperature = find("granular_temperature");
  const auto& collisions = find("collisions_per_particle");
  if (tau.empty() || tau.size() != temperature.size() || tau.size() != collisions.size())
    throw std::runtime_error("theory.h5: /cooling/{tau, granular_temperature, "
                             "collisions_per_particle} missing or of different lengths");

  stability::BaseState base;
  base.dimension = run_case.system.dimension;
  base.packing_fraction = run_case.system.packing_fraction;
  base.restitution = run_case.system.restitution;
  base.phi = 0.0;
  base.granular_temperature = 1.0;
  base.transport.model = transport::parse_transport_model(run_case.hydro.transport);
  const auto hard = stability::scaled_coefficients(base);
  const double k_min = initial.spectrum.k_min();
  const double phi = run_case.potential.phi;

  // The measured mode set, grouped by |n| (modes of equal |n| grow alike).
  const int max_n2 = criteria.modes * criteria.modes;
  std::map<int, std::vector<const WaveVectorMode*>> by_n2;
  for (const auto& mode : initial.spectrum.modes) {
    const auto& n = mode.harmonic;
    const int n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (n2 <= max_n2) by_n2[n2].push_back(&mode);
  }
  std::map<int, double> shear_integral, density_integral, last_shear, last_density;
  const double s_hom = initial.measures.homogeneous_structure_factor;
  for (std::size_t j = 0; j < tau.size(); ++j) {
    const auto c = stability::with_psi(hard, phi / temperature[j]);
    double density_mean = 0.0, shear_mean = 0.0, density_first = 0.0, shear_first = 0.0;
    int modes = 0, first = 0;
    for (const auto& [n2, members] : by_n2) {
      const double k = std::sqrt(double(n2)) * k_min;
      const double shear_rate = stability::shear_eigenvalue(c, k);
      const double density_rate = stability::longitudinal_eigenvalues(c, k)[0].real();
      if (j > 0) {  // trapezoid in C
        const double dC = collisions[j] - collisions[j - 1];
        shear_integral[n2] += 0.5 * dC * (shear_rate + last_shear[n2]);
        density_integral[n2] += 0.5 * dC * (density_rate + last_density[n2]);
      }
      last_shear[n2] = shear_rate;
      last_density[n2] = density_rate;
      // Power grows as amplitude squared; cap the exponent so a long unstable run stays finite.
      const double shear_gain = std::exp(std::min(2.0 * shear_integral[n2], 700.0));
      const double density_gain = std::exp(std::min(2.0 * density_integral[n2], 700.0));
      for (const auto* mode : members) {
        density_mean += mode->density * density_gain;
        shear_mean += mode->transverse * shear_gain;
        ++modes;
        if (n2 == 1) {
          density_first += mode->density * density_gain;
          shear_first += mode->transverse * shear_gain;
          ++first;
        }
      }
      if (n2 == 1) {
        prediction.shear_rate_kmin.push_back(shear_rate);
        prediction.density_rate_kmin.push_back(density_rate);
      }
    }
    prediction.tau.push_back(tau[j]);
    prediction.collisions_per_particle.push_back(collisions[j]);
    prediction.granular_temperature.push_back(temperature[j]);
    prediction.density_enhancement.push_back(density_mean / (modes * s_hom));
    prediction.shear_enhancement.push_back(shear_mean / modes);
    prediction.density_kmin.push_back(first > 0 ? density_first / first : 0.0);
    prediction.transverse_kmin.push_back(first > 0 ? shear_first / first : 0.0);
  }
  return prediction;
}

double first_crossing(const std::vector<double>& tau, const std::vector<double>& values,
                      double threshold) {
  for (std::size_t i = 0; i < values.size() && i < tau.size(); ++i) {
    if (values[i] < threshold) continue;
    if (i == 0) return tau[0];
    const double a = values[i - 1], b = values[i];
    const double fraction = b > a ? (threshold - a) / (b - a) : 1.0;
    if (tau[i - 1] > 0.0 && tau[i] > 0.0)
      return std::exp(std::log(tau[i - 1]) + fraction * (std::log(tau[i]) - std::log(tau[i - 1])));
    return tau[i - 1] + fraction * (tau[i] - tau[i - 1]);
  }
  return -1.0;
}

namespace {

// `growth`: the hydro's measures, the growth factors (analyse_hydro_fields).
double measured_onset(const std::vector<SampleAnalysis>& samples, bool shear,
                      const ClassificationCriteria& criteria, bool growth = false) {
  std::vector<double> tau, value;
  for (const auto& s : samples) {
    tau.push_back(s.tau);
    if (growth)
      value.push_back(shear ? s.growth.shear : s.growth.density);
    else
      value.push_back(shear ? s.measures.shear_enhancement : s.measures.density_enhancement);
  }
  return first_crossing(tau, value, shear ? criteria.shear_threshold : criteria.cluster_threshold);
}

}  // namespace

OnsetTimes onset_times(const std::vector<SampleAnalysis>& particle_samples,
                       const std::vector<SampleAnalysis>& hydro_samples,
                       const LinearPrediction& prediction, const ClassificationCriteria& criteria) {
  OnsetTimes onset;
  onset.predicted = {
      first_crossing(prediction.tau, prediction.shear_enhancement, criteria.shear_threshold),
      first_crossing(prediction.tau, prediction.density_enhancement, criteria.cluster_threshold)};
  onset.particles = {measured_onset(particle_samples, true, criteria),
                     measured_onset(particle_samples, false, criteria)};
  if (!hydro_samples.empty())
    onset.hydro = {measured_onset(hydro_samples, true, criteria, true),
                   measured_onset(hydro_samples, false, criteria, true)};
  return onset;
}

}  // namespace freecool::comparisons
