// Particles coarse-grained with the hydro's kernel against the hydro fields (see
// equal_resolution.hpp).
#include "comparisons/equal_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace freecool::comparisons {

bool same_sample(double tau_a, double tau_b) {
  return std::abs(tau_a - tau_b) <= 1e-7 * std::max({1.0, std::abs(tau_a), std::abs(tau_b)});
}

namespace {

void moments(const std::vector<double>& values, double& mean, double& deviation) {
  mean = values.empty()
             ? 0.0
             : std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  deviation = values.empty() ? 0.0 : std::sqrt(sum / double(values.size()));
}

// The spectrum of a coarse-grained particle field, normalised as the hydro's (analysis.hpp):
// T of S_L and S_T is the particles' T_g, the total kinetic energy per particle times 2/D.
SampleAnalysis coarse_sample(const Snapshot& snapshot, const GridFields& fields, int max_harmonic) {
  SampleAnalysis sample;
  sample.tau = snapshot.tau;
  sample.time = snapshot.time;
  const double particles = fields.total_particles();
  const double kinetic = fields.total_kinetic_energy();
  sample.granular_temperature =
      particles > 0.0 ? 2.0 * kinetic / (double(fields.dimension) * particles) : 0.0;
  sample.spectrum = structure_spectrum_from_grid(
      fields.dimension, fields.cells, fields.box_side, fields.particles_per_cell, fields.momentum,
      sample.granular_temperature, kinetic, false, max_harmonic);
  fill_first_shell(sample);
  return sample;
}

const HydroFieldSample* hydro_at(const std::vector<HydroFieldSample>& hydro, double tau) {
  for (const auto& h : hydro)
    if (same_sample(h.tau, tau)) return &h;
  return nullptr;
}

}  // namespace

DensityPdfSample compare_density_fields(const std::vector<double>& particles,
                                        const std::vector<double>& hydro, int bins) {
  DensityPdfSample sample;
  double top = 0.0;
  for (double v : particles) top = std::max(top, v);
  for (double v : hydro) top = std::max(top, v);
  const auto edges = uniform_edges(0.0, top > 0.0 ? top : 1.0, bins);
  sample.particles = density_histogram(particles, edges);
  sample.hydro = density_histogram(hydro, edges);
  sample.kolmogorov_smirnov = kolmogorov_smirnov_distance(particles, hydro);
  sample.l1 = l1_distance(sample.particles, sample.hydro);
  moments(particles, sample.particles_mean, sample.particles_deviation);
  moments(hydro, sample.hydro_mean, sample.hydro_deviation);
  return sample;
}

EqualResolution compare_at_equal_resolution(const std::vector<Snapshot>& snapshots,
                                            const std::vector<HydroFieldSample>& hydro,
                                            const EqualResolutionOptions& options) {
  EqualResolution result;
  result.options = options;
  std::vector<const Snapshot*> shared;
  std::vector<GridFields> fields;
  for (const auto& snapshot : snapshots) {
    if (!hydro_at(hydro, snapshot.tau)) continue;
    shared.push_back(&snapshot);
    fields.push_back(coarse_grain(snapshot.configuration, options.kernel));
    result.particles.push_back(coarse_sample(snapshot, fields.back(), options.max_harmonic));
  }
  std::vector<double> tau;
  for (const auto* s : shared) tau.push_back(s->tau);
  for (double target : options.pdf_tau) {
    const int i = nearest_sample(tau, target);
    if (i < 0) continue;
    const auto* h = hydro_at(hydro, tau[i]);
    if (h->packing_fraction.size() != fields[i].packing_fraction.size())
      throw std::runtime_error("hydro fields " + h->name + ": " +
                               std::to_string(h->packing_fraction.size()) +
                               " cells, the coarse-grained particles have " +
                               std::to_string(fields[i].packing_fraction.size()));
    auto sample =
        compare_density_fields(fields[i].packing_fraction, h->packing_fraction, options.pdf_bins);
    sample.target_tau = target;
    sample.tau = tau[i];
    result.pdf.push_back(std::move(sample));
  }
  return result;
}

}  // namespace freecool::comparisons
