// State classification (comparisons/classification.hpp) on synthetic configurations of the
// paper's system size (2D, N = 6400, nu = 0.0578): a Poisson gas is HC, a dense blob is CL,
// a density plane wave is SB, a shear wave on a homogeneous gas is SS; and in 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "comparisons/classification.hpp"
#include "core/kinetic.hpp"
#include "synthetic_configurations.hpp"

namespace fc = freecool::comparisons;

namespace {

constexpr double packing = 0.0578;
constexpr std::size_t particles = 6400;

double paper_box(int dimension) {
  return freecool::kinetic::box_side(dimension, double(particles), packing);
}

fc::StateMeasures measure(const fc::ParticleConfiguration& configuration) {
  return fc::measure_state(fc::structure_spectrum(configuration, {64, 4}), packing);
}

}  // namespace

TEST(Classification, PoissonGasIsHomogeneous) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto configuration = fc::testing::poisson_configuration(2, particles, paper_box(2), seed);
    const auto measures = measure(configuration);
    // S = 1 over S_hom(0.0578) = 0.79: the enhancement of an ideal gas is ~1.27.
    EXPECT_LT(measures.density_enhancement, 3.0);
    EXPECT_LT(measures.shear_enhancement, 3.0);
    EXPECT_EQ(fc::classify(measures), fc::CoolingState::homogeneous) << "seed " << seed;
  }
}

TEST(Classification, DenseBlobIsClustering) {
  const double box = paper_box(2);
  auto configuration = fc::testing::poisson_configuration(2, particles, box, 7);
  std::mt19937_64 generator(8);
  std::normal_distribution<double> spread(0.0, 15.0);
  for (std::size_t i = 0; i < particles / 2; ++i) {  // half the particles into one blob
    configuration.positions[2 * i] = 0.3 * box + spread(generator);
    configuration.positions[2 * i + 1] = 0.6 * box + spread(generator);
  }
  const auto measures = measure(configuration);
  EXPECT_GT(measures.density_enhancement, 100.0);
  EXPECT_LT(measures.band_fraction, 0.4);
  EXPECT_LT(measures.band_anisotropy, 3.0);  // a round blob modulates every direction alike
  EXPECT_EQ(fc::classify(measures), fc::CoolingState::clustering);
}

TEST(Classification, DensityPlaneWaveIsShearBand) {
  const double box = paper_box(2);
  auto configuration = fc::testing::profile_configuration(2, 160, 40, box, 0.8, 1);
  auto thermal = fc::testing::poisson_configuration(2, configuration.count(), box, 9);
  configuration.velocities = thermal.velocities;
  const auto measures = measure(configuration);
  EXPECT_GT(measures.band_fraction, 0.9);
  EXPECT_GT(measures.band_anisotropy, 100.0);  // S(1,0) = N a^2/4 = 1024 over ~0 across the band
  EXPECT_EQ(fc::classify(measures), fc::CoolingState::shear_bands);
}

// Two blobs 0.2 L apart along y: anisotropic at k_min (S(1,0) > S(0,1)) yet
// localised, so the perpendicular modes are far above the thermal level: CL, not SB.
TEST(Classification, ElongatedClusterIsNotABand) {
  const double box = paper_box(2);
  auto configuration = fc::testing::poisson_configuration(2, particles, box, 13);
  std::mt19937_64 generator(14);
  std::normal_distribution<double> spread(0.0, 12.0);
  for (std::size_t i = 0; i < particles / 2; ++i) {
    configuration.positions[2 * i] = 0.5 * box + spread(generator);
    configuration.positions[2 * i + 1] = (i % 2 ? 0.4 : 0.6) * box + spread(generator);
  }
  const auto measures = measure(configuration);
  EXPECT_GT(measures.density_enhancement, 10.0);
  EXPECT_LT(measures.band_anisotropy, 10.0);
  EXPECT_EQ(fc::classify(measures), fc::CoolingState::clustering);
}

TEST(Classification, ShearWaveOnHomogeneousGasIsStrongShear) {
  const double box = paper_box(2);
  auto configuration = fc::testing::poisson_configuration(2, particles, box, 10);
  for (std::size_t i = 0; i < particles; ++i)
    configuration.velocities[2 * i] +=
        1.0 * std::sin(2.0 * std::numbers::pi * configuration.positions[2 * i + 1] / box);
  const auto measures = measure(configuration);
  EXPECT_GT(measures.shear_enhancement, 50.0);
  EXPECT_GT(measures.shear_energy_fraction, 0.1);
  EXPECT_LT(measures.density_enhancement, 3.0);
  EXPECT_EQ(fc::classify(measures), fc::CoolingState::strong_shear);
}

TEST(Classification, ThreeDimensionalGasAndBlob) {
  const double box = paper_box(3);
  auto configuration = fc::testing::poisson_configuration(3, particles, box, 11);
  EXPECT_EQ(fc::classify(fc::measure_state(fc::structure_spectrum(configuration, {32, 4}), packing)),
            fc::CoolingState::homogeneous);
  std::mt19937_64 generator(12);
  std::normal_distribution<double> spread(0.0, 3.0);
  for (std::size_t i = 0; i < particles / 2; ++i)
    for (int d = 0; d < 3; ++d) configuration.positions[3 * i + d] = 0.5 * box + spread(generator);
  EXPECT_EQ(fc::classify(fc::measure_state(fc::structure_spectrum(configuration, {32, 4}), packing)),
            fc::CoolingState::clustering);
}

TEST(Classification, Labels) {
  using S = fc::CoolingState;
  for (S s : {S::homogeneous, S::clustering, S::strong_shear, S::shear_bands})
    EXPECT_EQ(fc::state_from_label(fc::state_label(s)), s);
  EXPECT_THROW(fc::state_from_label("XX"), std::invalid_argument);
}

// Hydro states come from growth against the first sample: a field whose density modes start
// below the hard-core level (smoothed) and grow fivefold is CL although S/S_hom stays below 4;
// a field whose modes decay is HC; shear that grows fivefold is SS; a plane wave that grows is
// SB (its anisotropy is a ratio within one field).
TEST(Classification, HydroStatesFromGrowthAgainstTheInitialPerturbation) {
  using S = fc::CoolingState;
  fc::StateMeasures initial;
  initial.density_enhancement = 0.3;
  initial.longitudinal_enhancement = 0.8;
  initial.shear_enhancement = 0.5;
  fc::StateMeasures grown = initial;
  grown.density_enhancement = 1.5;
  grown.band_anisotropy = 2.0;
  const auto growth = fc::growth_factors(grown, initial);
  EXPECT_DOUBLE_EQ(growth.density, 5.0);
  EXPECT_DOUBLE_EQ(growth.longitudinal, 1.0);
  EXPECT_DOUBLE_EQ(growth.shear, 1.0);
  EXPECT_EQ(fc::classify(grown), S::homogeneous);  // S/S_hom = 1.5: not clustered by level
  EXPECT_EQ(fc::classify_growth(growth, grown.band_anisotropy), S::clustering);
  EXPECT_EQ(fc::classify_growth(growth, 50.0), S::shear_bands);
  fc::StateMeasures decayed = initial;
  decayed.density_enhancement = 0.01;
  decayed.shear_enhancement = 0.02;
  EXPECT_EQ(fc::classify_growth(fc::growth_factors(decayed, initial), 1.0), S::homogeneous);
  fc::StateMeasures sheared = initial;
  sheared.shear_enhancement = 2.5;
  EXPECT_EQ(fc::classify_growth(fc::growth_factors(sheared, initial), 1.0), S::strong_shear);
  // The thresholds apply to the growth factor.
  fc::ClassificationCriteria strict;
  strict.cluster_threshold = 6.0;
  EXPECT_EQ(fc::classify_growth(growth, 1.0, strict), S::homogeneous);
  // Growth from nothing is unbounded; nothing from nothing is no growth.
  fc::StateMeasures zero;
  EXPECT_TRUE(std::isinf(fc::growth_factors(grown, zero).density));
  EXPECT_DOUBLE_EQ(fc::growth_factors(zero, zero).density, 1.0);
}
