// The linear prediction of comparisons/analysis.hpp: without a potential the growth rate is
// constant in collisions per particle, so S_T(C) = S_T(0) exp(2 lambda C) exactly (Haff's
// cooling gives C(tau) in closed form); with a well, psi(phi/T) makes the rate change in time
// and the prediction must agree with the independent CVODE integration of the shear mode in
// stability/growth.hpp. Also first_crossing on a known series.
#include <gtest/gtest.h>

#include <cmath>

#include "comparisons/analysis.hpp"
#include "core/case.hpp"
#include "core/clock.hpp"
#include "stability/cooling.hpp"
#include "stability/growth.hpp"
#include "stability/linear.hpp"
#include "synthetic_configurations.hpp"

namespace fc = freecool::comparisons;

namespace {

freecool::Case paper_case(double restitution, double phi) {
  return freecool::parse_case(
      "[system]\ndimension = 2\nparticles = 6400\npacking_fraction = 0.0578\nrestitution = " +
          std::to_string(restitution) + "\n[potential]\nphi = " + std::to_string(phi) +
          "\n[run]\nstop_tau = 100.0\n",
      "test");
}

// The measured sample the prediction starts from: a Poisson gas of the case's size.
fc::SampleAnalysis initial_sample(const freecool::Case& run_case) {
  const auto configuration =
      fc::testing::poisson_configuration(2, 6400, run_case.box_side(), 5);
  std::vector<fc::Snapshot> snapshots(1);
  snapshots[0].configuration = configuration;
  return fc::analyse_particle_snapshots(snapshots, run_case.system.packing_fraction,
                                        fc::default_analysis_options(2))
      .front();
}

double first_shell_transverse(const fc::SampleAnalysis& sample) {
  return sample.transverse_kmin;
}

}  // namespace

TEST(LinearPrediction, HardParticlesGrowAsExpOfConstantRateTimesCollisions) {
  const double r = 0.9;
  const auto run_case = paper_case(r, 0.0);
  // Haff: T = (1 + tau)^-2, C = (2D/(1 - r^2)) ln(1 + tau) (docs/physics.md section 3).
  fc::SeriesTable haff;
  for (double tau : freecool::LogClock(1e-2, 10).until(100.0)) {
    haff["tau"].push_back(tau);
    haff["granular_temperature"].push_back(1.0 / ((1.0 + tau) * (1.0 + tau)));
    haff["collisions_per_particle"].push_back(4.0 / (1.0 - r * r) * std::log1p(tau));
  }
  const auto initial = initial_sample(run_case);
  const auto prediction = fc::predict_linear_growth(run_case, haff, initial, {});
  freecool::stability::BaseState base;
  base.dimension = 2;
  base.packing_fraction = 0.0578;
  base.restitution = r;
  const double k_min = initial.spectrum.k_min();
  const double rate = freecool::stability::shear_eigenvalue(base, k_min);
  ASSERT_GT(rate, 0.0);  // r = 0.9 is below this box's shear r_c: the k_min shear mode grows
  for (std::size_t j = 0; j < prediction.tau.size(); ++j) {
    const double expected =
        first_shell_transverse(initial) * std::exp(2.0 * rate * haff["collisions_per_particle"][j]);
    EXPECT_NEAR(prediction.transverse_kmin[j] / expected, 1.0, 1e-9) << "tau " << prediction.tau[j];
    EXPECT_NEAR(prediction.shear_rate_kmin[j], rate, 1e-12);
  }
}

// With a well the base state is not stationary in C: the trapezoid rule of the prediction on
// the theory's log clock (20 samples per decade) against CVODE's integration of
// d ln A/ds = lambda(k, T(s)) at tolerance 1e-10 (stability/growth.hpp).
TEST(LinearPrediction, WithAWellAgreesWithTheCvodeModeIntegration) {
  const double r = 0.95, phi = -1e-2;
  auto run_case = paper_case(r, phi);
  run_case.output.samples_per_decade = 20;
  const auto cooling = freecool::stability::integrate_cooling(run_case);
  fc::SeriesTable theory;
  theory["tau"] = cooling.tau;
  theory["granular_temperature"] = cooling.granular_temperature;
  theory["collisions_per_particle"] = cooling.collisions_per_particle;
  const auto initial = initial_sample(run_case);
  const auto prediction = fc::predict_linear_growth(run_case, theory, initial, {});

  freecool::stability::BaseState base;
  base.dimension = 2;
  base.packing_fraction = 0.0578;
  base.restitution = r;
  base.phi = phi;
  const auto growth = freecool::stability::integrate_mode_growth(
      base, initial.spectrum.k_min(), 1, cooling.collisions_per_particle, 10.0);
  const auto& shear = growth.modes.front();
  ASSERT_EQ(shear.kind, freecool::stability::ModeKind::shear);
  ASSERT_EQ(shear.amplification.size(), prediction.tau.size());
  double largest_gain = 0.0;
  for (std::size_t j = 0; j < prediction.tau.size(); ++j) {
    const double gain = prediction.transverse_kmin[j] / first_shell_transverse(initial);
    const double expected = shear.amplification[j] * shear.amplification[j];
    EXPECT_NEAR(gain / expected, 1.0, 2e-3) << "tau " << prediction.tau[j];
    largest_gain = std::max(largest_gain, gain);
  }
  EXPECT_GT(largest_gain, 10.0);  // the test covers real growth, not a flat line
}

TEST(LinearPrediction, FirstCrossingInterpolatesInLogTau) {
  const std::vector<double> tau = {0.0, 1.0, 10.0, 100.0};
  const std::vector<double> value = {1.0, 2.0, 6.0, 20.0};
  // Between tau = 1 (2) and 10 (6), 4 is halfway: tau = 10^0.5.
  EXPECT_NEAR(fc::first_crossing(tau, value, 4.0), std::sqrt(10.0), 1e-12);
  EXPECT_EQ(fc::first_crossing(tau, value, 50.0), -1.0);
  EXPECT_EQ(fc::first_crossing(tau, value, 0.5), 0.0);
}
