// Cooling curves compared (T/T_Haff, the largest relative deviation while homogeneous) and
// onset times, against Haff's law and closed-form interpolations.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "comparisons/analysis.hpp"
#include "comparisons/cooling_comparison.hpp"

using namespace freecool::comparisons;

namespace {

CoolingCurve haff_curve(const std::vector<double>& tau, double factor) {
  CoolingCurve curve{tau, {}};
  for (double t : tau) curve.temperature.push_back(factor / ((1.0 + t) * (1.0 + t)));
  return curve;
}

}  // namespace

TEST(CoolingComparison, HaffsLawHasQOne) {
  for (double q : q_haff(haff_curve({0.0, 0.3, 2.0, 50.0}, 1.0))) EXPECT_NEAR(q, 1.0, 1e-15);
}

// ln T is linear in ln(1 + tau) on Haff's law, so the interpolation is exact between samples.
TEST(CoolingComparison, InterpolationIsExactOnHaffsLaw) {
  const auto curve = haff_curve({0.0, 1.0, 3.0, 9.0}, 1.0);
  for (double tau : {0.5, 2.0, 7.5}) EXPECT_NEAR(interpolate_temperature(curve, tau), 1.0 / ((1 + tau) * (1 + tau)), 1e-14);
  EXPECT_EQ(interpolate_temperature(curve, 20.0), curve.temperature.back());
}

TEST(CoolingComparison, DeviationOfAScaledCurveIsTheScale) {
  const auto particles = haff_curve({0.0, 0.5, 1.0, 2.0, 4.0, 8.0}, 1.0);
  const auto other = haff_curve({0.0, 0.7, 3.0, 5.0}, 1.05);  // ends at tau = 5
  double until = 0.0;
  EXPECT_NEAR(max_deviation(particles, other, 100.0, until), 0.05, 1e-12);
  EXPECT_EQ(until, 4.0);  // the last particle sample the other run covers
  EXPECT_NEAR(max_deviation(particles, other, 1.0, until), 0.05, 1e-12);
  EXPECT_EQ(until, 1.0);  // the window ends there
  // Fewer than two compared samples with tau > 0: -1.
  EXPECT_EQ(max_deviation(particles, other, 0.6, until), -1.0);
  EXPECT_EQ(max_deviation(particles, CoolingCurve{{0.0}, {1.0}}, 100.0, until), -1.0);
}

TEST(CoolingComparison, HomogeneousUntilTheFirstStructuredSample) {
  std::vector<SampleAnalysis> samples(4);
  for (int i = 0; i < 4; ++i) samples[i].tau = i;
  EXPECT_EQ(homogeneous_until(samples), 3.0);
  samples[2].state = CoolingState::strong_shear;
  EXPECT_EQ(homogeneous_until(samples), 2.0);
}

TEST(CoolingComparison, CompareCoolingFillsEveryCurve) {
  const auto particles = haff_curve({0.0, 1.0, 2.0}, 1.0);
  const auto theory = haff_curve({0.0, 1.0, 2.0}, 0.9);
  const auto c = compare_cooling(particles, CoolingCurve{}, theory, 2.0);
  EXPECT_NEAR(c.theory_q_haff.back(), 0.9, 1e-15);
  EXPECT_NEAR(c.theory_max_relative_deviation, 0.1, 1e-12);
  EXPECT_TRUE(c.hydro_tau.empty());
  EXPECT_EQ(c.hydro_max_relative_deviation, -1.0);
}

// Measured onsets interpolate linearly in log tau between the samples around the threshold.
TEST(OnsetTimes, MeasuredAndPredictedCrossings) {
  std::vector<SampleAnalysis> samples(3);
  const double tau[] = {0.0, 1.0, 4.0}, shear[] = {1.0, 2.0, 6.0};
  for (int i = 0; i < 3; ++i) {
    samples[i].tau = tau[i];
    samples[i].measures.shear_enhancement = shear[i];
    samples[i].measures.density_enhancement = 1.0;
  }
  LinearPrediction prediction;
  prediction.tau = {1.0, 10.0};
  prediction.shear_enhancement = {1.0, 7.0};
  prediction.density_enhancement = {5.0, 6.0};
  ClassificationCriteria criteria;  // thresholds 4
  const auto onset = onset_times(samples, {}, prediction, criteria);
  EXPECT_NEAR(onset.particles[0], std::exp(0.5 * std::log(4.0)), 1e-12);  // halfway 2 -> 6
  EXPECT_EQ(onset.particles[1], -1.0);
  EXPECT_NEAR(onset.predicted[0], std::exp(0.5 * std::log(10.0)), 1e-12);
  EXPECT_EQ(onset.predicted[1], 1.0);  // above threshold from the first sample
  EXPECT_EQ(onset.hydro[0], -1.0);
  EXPECT_EQ(onset.hydro[1], -1.0);
}
