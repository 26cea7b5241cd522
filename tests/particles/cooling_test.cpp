// Homogeneous cooling of small, stable systems against theory (physics.md sections 3, 7):
// T/T0 = exp(-(1-r^2) C/D) within 1.5% and Haff's (1+tau)^-2 within 4% in 2D and 3D; the
// dissipated energy equals the loss of total energy (with a well); strong dissipation r = 0.5
// with the TC model runs without stalling; the repulsive 3D case (nu = 0.0052, phi = 1e-3)
// follows the mean-field ODE of stability/cooling.hpp (CVODE).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/kinetic.hpp"
#include "helpers.hpp"
#include "stability/cooling.hpp"

namespace freecool::particles {
namespace {

using testing::make_case;

template <int D>
void check_homogeneous_cooling(long N, double nu, double r, std::uint64_t seed) {
  const Case c = make_case(D, N, nu, r, 0.0, 1.5, 20.0, seed);
  auto engine = prepare_engine<D>(c);
  double worst_collisions = 0.0, worst_haff = 0.0;
  for (double tau : {0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5}) {
    AdvanceLimits limits;
    limits.true_time = kinetic::time_from_tau(tau, D, nu, r);
    engine.advance(limits);
    const double T = engine.granular_temperature();
    const double C = 2.0 * double(engine.counts().core) / double(N);
    const double by_collisions = kinetic::haff_temperature_from_collisions(C, D, r);
    worst_collisions = std::max(worst_collisions, std::abs(T / by_collisions - 1.0));
    worst_haff = std::max(worst_haff, std::abs(T / kinetic::haff_temperature(tau) - 1.0));
  }
  EXPECT_LT(worst_collisions, 0.015);
  EXPECT_LT(worst_haff, 0.04);
  std::cout << "D=" << D << ": max |T/exp(-(1-r^2)C/D) - 1| = " << worst_collisions
            << ", max |T/T_Haff - 1| = " << worst_haff << "\n";
  const auto report = engine.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
}

TEST(HomogeneousCooling, TemperatureFollowsCollisionCountAndHaffLaw2D) {
  // Shear-stable: N = 3000 below N_c = pi^2/(nu g^2 (1-r^2)) ~ 8.7e3 (physics.md section 6);
  // ~2.8e5 collisions keep the statistical scatter of ln T near 0.5%.
  check_homogeneous_cooling<2>(3000, 0.05, 0.99, 21);
}

TEST(HomogeneousCooling, TemperatureFollowsCollisionCountAndHaffLaw3D) {
  check_homogeneous_cooling<3>(1500, 0.05, 0.98, 22);
}

TEST(EnergyBalance, DissipatedEnergyEqualsLossOfTotalEnergyWithAWell) {
  const Case c = make_case(2, 1000, 0.1, 0.8, -0.05, 1.5, 10.0, 4);
  auto engine = prepare_engine<2>(c);
  const double e0 = engine.kinetic_energy() + engine.potential_energy();
  AdvanceLimits limits;
  limits.core_collisions = 50 * 1000;
  engine.advance(limits);
  const double e = engine.kinetic_energy() + engine.potential_energy();
  ASSERT_GT(engine.energy_dissipated(), 0.5 * e0);  // most of the energy is gone
  EXPECT_NEAR((e0 - e) / engine.energy_dissipated(), 1.0, 1e-9);
  for (double p : engine.total_momentum()) EXPECT_LT(std::abs(p), 1e-9);
}

TEST(TcModel, StrongDissipationRunsWithoutStalling) {
  // r = 0.5 in a dense 2D gas clusters and collapses without the TC model; with it the run
  // reaches its collision target within a bounded number of queue operations, the clock
  // advances, and T falls by decades (through velocity rescalings).
  const double r = 0.5;
  const Case c = make_case(2, 1000, 0.25, r, 0.0, 1.5, 10.0, 8, "");
  Case with_tc = c;
  with_tc.run.tc = 1e-4;
  auto engine = prepare_engine<2>(with_tc);
  AdvanceLimits limits;
  limits.core_collisions = 250 * 1000;  // 500 collisions per particle
  limits.max_queue_pops = 40'000'000;
  const auto result = engine.advance(limits);
  EXPECT_EQ(result, AdvanceResult::collisions_reached);
  EXPECT_GT(engine.counts().made_elastic, 0);
  const double T = engine.granular_temperature();
  EXPECT_TRUE(std::isfinite(T));
  EXPECT_LT(T, 1e-3);
  EXPECT_GT(engine.counts().rescales, 0);
  EXPECT_GT(engine.current_time(), 10.0);
  const auto report = engine.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
  std::cout << "r=0.5 TC: T = " << T << ", made elastic " << engine.counts().made_elastic
            << " of " << engine.counts().core << " collisions, t = " << engine.current_time()
            << ", " << engine.counts().events() << " events\n";
}

TEST(RepulsiveCooling, FollowsTheMeanFieldTheory3D) {
  // The paper's repulsive homogeneous case: 3D, nu = 0.0052, phi = +1e-3, here r = 0.9.
  const double nu = 0.0052, r = 0.9, phi = 1e-3;
  const long N = 2000;
  const Case c = make_case(3, N, nu, r, phi, 1.5, 20.0, 31);
  auto engine = prepare_engine<3>(c);
  std::vector<double> taus;
  for (double tau = 0.1; tau <= 300.0 * 1.0001; tau *= std::pow(10.0, 0.25)) taus.push_back(tau);
  stability::CoolingParameters mean_field{3, nu, r, phi, 1e-10, 1e-14};
  stability::CoolingStop stop;
  stop.tau = taus.back();
  const auto theory = stability::integrate_cooling(mean_field, taus, stop);
  ASSERT_GE(theory.tau.size(), taus.size());
  double worst = 0.0, worst_tau = 0.0;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    AdvanceLimits limits;
    limits.true_time = kinetic::time_from_tau(taus[k], 3, nu, r);
    engine.advance(limits);
    double expected = 0.0;
    for (std::size_t m = 0; m < theory.tau.size(); ++m)
      if (std::abs(theory.tau[m] / taus[k] - 1.0) < 1e-9) expected = theory.granular_temperature[m];
    ASSERT_GT(expected, 0.0);
    const double deviation = std::abs(engine.granular_temperature() / expected - 1.0);
    if (deviation > worst) { worst = deviation; worst_tau = taus[k]; }
  }
  std::cout << "repulsive 3D: max |T/T_mean-field - 1| = " << worst << " at tau " << worst_tau
            << " (tau 0.1..300, T falls to " << engine.granular_temperature() << ")\n";
  EXPECT_LT(worst, 0.03);  // measured: 1.4% (N = 2000, seed 31)
  // The shoulder really slows the cooling: T stays far above Haff's law at the end.
  EXPECT_GT(engine.granular_temperature(), 3.0 * kinetic::haff_temperature(taus.back()));
}

}  // namespace
}  // namespace freecool::particles
