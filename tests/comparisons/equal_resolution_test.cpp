// The particles against the hydro at equal resolution (comparisons/density_pdf.hpp,
// equal_resolution.hpp, initial_perturbation.hpp): histograms and their distances on samples
// with closed-form answers, the nearest sample in log tau, the structure factors of a field of
// particles sitting on cell centres against the direct sum over the particles, the pairing of
// the two engines' samples, and the scaling of the hydro start's perturbation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "comparisons/density_pdf.hpp"
#include "comparisons/equal_resolution.hpp"
#include "comparisons/initial_perturbation.hpp"
#include "core/kinetic.hpp"

namespace fc = freecool::comparisons;

TEST(DensityHistogram, UniformValuesGiveAFlatDensityThatIntegratesToOne) {
  std::vector<double> values;
  for (int i = 0; i < 1000; ++i) values.push_back((i + 0.5) / 1000.0 * 0.2);  // on [0, 0.2]
  const auto histogram = fc::density_histogram(values, fc::uniform_edges(0.0, 0.2, 10));
  double integral = 0.0;
  for (std::size_t b = 0; b < 10; ++b) {
    EXPECT_NEAR(histogram.density[b], 1.0 / 0.2, 1e-9);
    integral += histogram.density[b] * 0.02;
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(histogram.outside, 0u);
}

TEST(DensityHistogram, EdgesAndValuesOutside) {
  const auto histogram = fc::density_histogram({-0.1, 0.0, 0.5, 1.0, 1.5}, {0.0, 0.5, 1.0});
  EXPECT_EQ(histogram.outside, 2u);
  // 0.0 in the first bin, 0.5 (an inner edge) in the upper bin, 1.0 (the last edge) in the last.
  EXPECT_DOUBLE_EQ(histogram.density[0], 1.0 / (5 * 0.5));
  EXPECT_DOUBLE_EQ(histogram.density[1], 2.0 / (5 * 0.5));
  EXPECT_THROW(fc::uniform_edges(1.0, 1.0, 4), std::invalid_argument);
  EXPECT_THROW(fc::uniform_edges(0.0, 1.0, 0), std::invalid_argument);
}

TEST(KolmogorovSmirnov, ClosedFormDistances) {
  EXPECT_DOUBLE_EQ(fc::kolmogorov_smirnov_distance({1, 2, 3, 4}, {1, 2, 3, 4}), 0.0);
  EXPECT_DOUBLE_EQ(fc::kolmogorov_smirnov_distance({1, 2, 3, 4}, {3, 4, 5, 6}), 0.5);
  EXPECT_DOUBLE_EQ(fc::kolmogorov_smirnov_distance({1, 2}, {5, 6, 7}), 1.0);
  // Samples of different size: F_a(2) = 2/3, F_b(2) = 0.
  EXPECT_DOUBLE_EQ(fc::kolmogorov_smirnov_distance({1, 2, 3}, {2.5, 3.5}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(fc::kolmogorov_smirnov_distance({}, {1.0}), 0.0);
}

TEST(L1Distance, EqualAndDisjointHistograms) {
  const auto edges = fc::uniform_edges(0.0, 1.0, 4);
  const auto low = fc::density_histogram({0.1, 0.2}, edges);
  const auto high = fc::density_histogram({0.9, 0.8}, edges);
  const auto half = fc::density_histogram({0.1, 0.9}, edges);
  EXPECT_DOUBLE_EQ(fc::l1_distance(low, low), 0.0);
  EXPECT_DOUBLE_EQ(fc::l1_distance(low, high), 2.0);
  EXPECT_DOUBLE_EQ(fc::l1_distance(low, half), 1.0);
  EXPECT_THROW(fc::l1_distance(low, fc::density_histogram({0.1}, fc::uniform_edges(0, 2, 4))),
               std::invalid_argument);
}

TEST(NearestSample, InLogTauAndZeroForTheStart) {
  const std::vector<double> tau = {0.0, 1.0, 8.0, 12.0, 90.0};
  EXPECT_EQ(fc::nearest_sample(tau, 0.0), 0);
  EXPECT_EQ(fc::nearest_sample(tau, 10.0), 3);  // |ln 1.2| < |ln 0.8|
  EXPECT_EQ(fc::nearest_sample(tau, 100.0), 4);
  EXPECT_EQ(fc::nearest_sample(tau, 1000.0), 4);
  EXPECT_EQ(fc::nearest_sample({}, 10.0), -1);
}

namespace {

// M x M cells of side h; one particle on every cell centre and a second one on the centres
// of the left half (x index < M/2), all moving along y with u_y = U cos(2 pi x / L).
constexpr int cells = 8;
constexpr double cell_side = 3.0, flow = 0.3;

fc::Snapshot banded_snapshot(double tau) {
  fc::Snapshot snapshot;
  snapshot.tau = tau;
  auto& c = snapshot.configuration;
  c.dimension = 2;
  c.box_side = cells * cell_side;
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < cells; ++x)
      for (int copy = 0; copy < (x < cells / 2 ? 2 : 1); ++copy) {
        const double px = (x + 0.5) * cell_side, py = (y + 0.5) * cell_side;
        c.positions.insert(c.positions.end(), {px, py});
        c.velocities.insert(c.velocities.end(),
                            {0.0, flow * std::cos(2 * std::numbers::pi * px / c.box_side)});
      }
  return snapshot;
}

fc::HydroFieldSample uniform_hydro(double tau, double packing_fraction) {
  fc::HydroFieldSample h;
  h.tau = tau;
  h.packing_fraction.assign(cells * cells, packing_fraction);
  h.velocity.assign(2 * cells * cells, 0.0);
  h.granular_temperature.assign(cells * cells, 1.0);
  return h;
}

}  // namespace

TEST(EqualResolution, SpectraOfParticlesOnCellCentresAreTheDirectSums) {
  const auto snapshot = banded_snapshot(0.0);
  const auto& c = snapshot.configuration;
  const double particle_volume = freecool::kinetic::particle_volume(2);
  const auto result = fc::compare_at_equal_resolution(
      {snapshot}, {uniform_hydro(0.0, 1.5 * particle_volume / (cell_side * cell_side))},
      {{cells, 0.0}, {0.0}, 40, 2});
  ASSERT_EQ(result.particles.size(), 1u);
  // Direct sums over the particles at k = 2 pi (1, 0) / L and (0, 1): rho_k, j_k.
  const double N = double(c.count()), k = 2 * std::numbers::pi / c.box_side;
  double twice_kinetic = 0.0;
  std::complex<double> rho_x, jy_x, rho_y, jx_y;
  for (std::size_t i = 0; i < c.count(); ++i) {
    const double x = c.positions[2 * i], y = c.positions[2 * i + 1];
    const double vx = c.velocities[2 * i], vy = c.velocities[2 * i + 1];
    twice_kinetic += vx * vx + vy * vy;
    rho_x += std::polar(1.0, -k * x);
    jy_x += vy * std::polar(1.0, -k * x);
    rho_y += std::polar(1.0, -k * y);
    jx_y += vx * std::polar(1.0, -k * y);
  }
  const double T = twice_kinetic / (2 * N);
  const auto& sample = result.particles.front();
  EXPECT_NEAR(sample.granular_temperature, T, 1e-12);
  const double s_x = std::norm(rho_x) / N, s_y = std::norm(rho_y) / N;
  const double st_x = std::norm(jy_x) / (N * T), st_y = std::norm(jx_y) / (N * T);
  EXPECT_GT(s_x, 4.0);  // the band: S(k_min) = 4.55, well above 1
  EXPECT_NEAR(sample.density_kmin, 0.5 * (s_x + s_y), 1e-9 * s_x);
  EXPECT_NEAR(sample.transverse_kmin, 0.5 * (st_x + st_y), 1e-9 * st_x);
}

TEST(EqualResolution, DensityPdfsOfTwoValuedAndUniformFields) {
  const double particle_volume = freecool::kinetic::particle_volume(2);
  const double one = particle_volume / (cell_side * cell_side);  // one particle per cell
  const auto result = fc::compare_at_equal_resolution(
      {banded_snapshot(0.0)}, {uniform_hydro(0.0, 1.5 * one)}, {{cells, 0.0}, {0.0}, 40, 2});
  ASSERT_EQ(result.pdf.size(), 1u);
  const auto& pdf = result.pdf.front();
  // Half the cells at 2, half at 1 particle; the hydro at 1.5 everywhere.
  EXPECT_DOUBLE_EQ(pdf.kolmogorov_smirnov, 0.5);
  EXPECT_NEAR(pdf.l1, 2.0, 1e-12);
  EXPECT_NEAR(pdf.particles_mean, 1.5 * one, 1e-12);
  EXPECT_NEAR(pdf.particles_deviation, 0.5 * one, 1e-12);
  EXPECT_NEAR(pdf.hydro_deviation, 0.0, 1e-15);
  EXPECT_NEAR(pdf.particles.edges.back(), 2.0 * one, 1e-15);
  // The same field on both sides: no distance.
  const auto same = fc::compare_density_fields({one, 2 * one, one}, {2 * one, one, one}, 10);
  EXPECT_DOUBLE_EQ(same.kolmogorov_smirnov, 0.0);
  EXPECT_DOUBLE_EQ(same.l1, 0.0);
}

TEST(EqualResolution, PairsSamplesOfTheSameTauAndTakesTheNearestForThePdfs) {
  const double one = freecool::kinetic::particle_volume(2) / (cell_side * cell_side);
  std::vector<fc::Snapshot> snapshots;
  for (double tau : {0.0, 9.0, 12.0, 90.0}) snapshots.push_back(banded_snapshot(tau));
  // The hydro stopped after tau = 12 (e.g. its wall-time limit).
  std::vector<fc::HydroFieldSample> hydro;
  for (double tau : {0.0, 9.0 * (1 + 1e-12), 12.0}) hydro.push_back(uniform_hydro(tau, one));
  const auto result =
      fc::compare_at_equal_resolution(snapshots, hydro, {{cells, 0.0}, {0.0, 10.0, 100.0}, 8, 2});
  ASSERT_EQ(result.particles.size(), 3u);
  EXPECT_DOUBLE_EQ(result.particles[2].tau, 12.0);
  ASSERT_EQ(result.pdf.size(), 3u);
  EXPECT_DOUBLE_EQ(result.pdf[0].tau, 0.0);
  EXPECT_DOUBLE_EQ(result.pdf[1].tau, 9.0);
  EXPECT_DOUBLE_EQ(result.pdf[2].tau, 12.0);  // nearest shared sample to 100
  EXPECT_DOUBLE_EQ(result.pdf[2].target_tau, 100.0);
  hydro[1].packing_fraction.resize(4);
  EXPECT_THROW(fc::compare_at_equal_resolution(snapshots, hydro, {{cells, 0.0}, {10.0}, 8, 2}),
               std::runtime_error);
}

namespace {

// A coarse-grained field with a density, temperature and flow wave along x.
fc::GridFields wavy_fields(double amplitude) {
  fc::GridFields f;
  f.dimension = 2;
  f.cells = 16;
  f.box_side = 32.0;
  f.particle_volume = freecool::kinetic::particle_volume(2);
  const std::size_t count = f.cell_count();
  f.particles_per_cell.resize(count);
  f.packing_fraction.resize(count);
  f.granular_temperature.resize(count);
  f.velocity.resize(2 * count);
  f.momentum.resize(2 * count);
  f.kinetic_moment.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    const double phase = 2 * std::numbers::pi * double(c % 16) / 16.0;
    const double M = 2.0 * (1.0 + amplitude * std::cos(phase));
    const double T = 0.5 * (1.0 + amplitude * std::sin(phase));
    f.particles_per_cell[c] = M;
    f.packing_fraction[c] = M * f.particle_volume / f.cell_volume();
    f.granular_temperature[c] = T;
    f.velocity[2 * c] = 0.1 * std::sin(phase);
    f.velocity[2 * c + 1] = -0.2;
    f.momentum[2 * c] = M * f.velocity[2 * c];
    f.momentum[2 * c + 1] = M * f.velocity[2 * c + 1];
    f.kinetic_moment[c] = M * (0.01 * std::pow(std::sin(phase), 2) + 0.04 + 2 * T);
  }
  return f;
}

double log_deviation(const std::vector<double>& values, std::size_t c) {
  double mean = 0.0;
  for (double v : values) mean += std::log(v);
  return std::log(values[c]) - mean / double(values.size());
}

}  // namespace

TEST(PerturbationScale, ScalesLogDeviationsAndFlowKeepingMassAndThermalEnergy) {
  const auto original = wavy_fields(0.9);  // cells down to 0.1 of the mean: x2 must stay > 0
  for (double scale : {0.5, 2.0}) {
    auto scaled = original;
    fc::scale_perturbation(scaled, scale);
    EXPECT_NEAR(scaled.total_particles(), original.total_particles(), 1e-12 * 512);
    double thermal = 0.0, scaled_thermal = 0.0;
    for (std::size_t c = 0; c < original.cell_count(); ++c) {
      thermal += original.particles_per_cell[c] * original.granular_temperature[c];
      scaled_thermal += scaled.particles_per_cell[c] * scaled.granular_temperature[c];
      EXPECT_GT(scaled.packing_fraction[c], 0.0);
      EXPECT_NEAR(log_deviation(scaled.particles_per_cell, c),
                  scale * log_deviation(original.particles_per_cell, c), 1e-12);
      EXPECT_NEAR(log_deviation(scaled.granular_temperature, c),
                  scale * log_deviation(original.granular_temperature, c), 1e-12);
      EXPECT_NEAR(scaled.velocity[2 * c], scale * original.velocity[2 * c], 1e-15);
      EXPECT_NEAR(scaled.momentum[2 * c], scaled.particles_per_cell[c] * scaled.velocity[2 * c],
                  1e-14);
      EXPECT_NEAR(scaled.packing_fraction[c],
                  scaled.particles_per_cell[c] * scaled.particle_volume / scaled.cell_volume(),
                  1e-15);
    }
    EXPECT_NEAR(scaled_thermal, thermal, 1e-12 * thermal);
  }
  auto same = original;
  fc::scale_perturbation(same, 1.0);
  EXPECT_EQ(same.particles_per_cell, original.particles_per_cell);
  EXPECT_THROW(fc::scale_perturbation(same, 0.0), std::invalid_argument);
}
