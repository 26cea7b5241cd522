// The kinetic-energy bump (comparisons/energy_bump.hpp) on constructed series: Haff's
// monotone decay (with and without noise below the threshold) has none; a decay with a rise
// of known onset, peak and height between samples gives exactly those; a rise inside the
// transient or below the threshold is not a bump. The energy series carry the homogeneous
// hard-core pressure reference, written here in closed form (Henderson 2D).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "comparisons/energy_bump.hpp"
#include "core/case.hpp"
#include "small_case.hpp"

namespace fc = freecool::comparisons;

namespace {

// The log clock: tau = 0 and 10 samples per decade from 0.01 to 1000.
std::vector<double> log_clock() {
  std::vector<double> tau = {0.0};
  for (int k = -20; k <= 30; ++k) tau.push_back(std::pow(10.0, k / 10.0));
  return tau;
}

double haff(double tau) { return 1.0 / ((1.0 + tau) * (1.0 + tau)); }

// Haff's decay, then from sample `onset` a rise linear in log tau to `height` times the
// energy at onset, reached at sample `peak`, then Haff's decay again from there.
std::vector<double> decay_with_bump(const std::vector<double>& tau, std::size_t onset,
                                    std::size_t peak, double height) {
  std::vector<double> energy;
  const double base = 3000.0 * haff(tau[onset]);
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (i <= onset) {
      energy.push_back(3000.0 * haff(tau[i]));
    } else if (i <= peak) {
      const double f = std::log(tau[i] / tau[onset]) / std::log(tau[peak] / tau[onset]);
      energy.push_back(base * (1.0 + (height - 1.0) * f));
    } else {
      energy.push_back(base * height * haff(tau[i]) / haff(tau[peak]));
    }
  }
  return energy;
}

}  // namespace

TEST(EnergyBump, HaffsMonotoneDecayHasNone) {
  const auto tau = log_clock();
  std::vector<double> energy;
  for (double t : tau) energy.push_back(3000.0 * haff(t));
  const auto bump = fc::detect_energy_bump(tau, energy, {});
  EXPECT_FALSE(bump.found);
  EXPECT_EQ(bump.height, 1.0);
  EXPECT_EQ(bump.onset_tau, -1.0);
  EXPECT_EQ(bump.peak_tau, -1.0);
}

TEST(EnergyBump, NoiseBelowTheThresholdIsNoBump) {
  const auto tau = log_clock();
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  std::vector<double> energy;
  for (double t : tau) energy.push_back(3000.0 * haff(t) * (1.0 + noise(generator)));
  const auto bump = fc::detect_energy_bump(tau, energy, {});
  EXPECT_FALSE(bump.found);
  EXPECT_LE(bump.height, 1.01 / 0.99);
}

TEST(EnergyBump, RiseOfKnownHeightIsFoundWithItsOnsetAndPeak) {
  const auto tau = log_clock();
  const std::size_t onset = 21, peak = 26;  // tau = 1 and 10^0.5
  const auto energy = decay_with_bump(tau, onset, peak, 1.8);
  const auto bump = fc::detect_energy_bump(tau, energy, {});
  EXPECT_TRUE(bump.found);
  EXPECT_NEAR(bump.height, 1.8, 1e-12);
  EXPECT_DOUBLE_EQ(bump.onset_tau, 1.0);
  EXPECT_DOUBLE_EQ(bump.peak_tau, std::pow(10.0, 0.5));
}

TEST(EnergyBump, RiseInsideTheTransientOrBelowTheThresholdIsNotABump) {
  const auto tau = log_clock();
  // A 30% rise from tau = 0.01 to 0.05, all before after_tau = 0.1.
  const auto early = decay_with_bump(tau, 1, 8, 1.3);
  EXPECT_FALSE(fc::detect_energy_bump(tau, early, {}).found);
  EXPECT_TRUE(fc::detect_energy_bump(tau, early, {0.0, 0.05}).found);
  // A 3% rise after the transient: measured, but below the 5% threshold.
  const auto small = fc::detect_energy_bump(tau, decay_with_bump(tau, 21, 26, 1.03), {});
  EXPECT_FALSE(small.found);
  EXPECT_NEAR(small.height, 1.03, 1e-12);
  EXPECT_THROW(fc::detect_energy_bump({0.0, 1.0}, {1.0}, {}), std::invalid_argument);
}

TEST(EnergyBump, OfTwoRisesTheLargerRatioWins) {
  const auto tau = log_clock();
  auto energy = decay_with_bump(tau, 21, 26, 1.2);
  // A second rise from a deeper minimum later: x1.5 from tau = 100 to 10^2.5.
  const double base = energy[41];
  for (std::size_t i = 42; i < tau.size(); ++i)
    energy[i] = base * (i <= 46 ? 1.0 + 0.5 * (i - 41) / 5.0 : 1.5 * haff(tau[i]) / haff(tau[46]));
  const auto bump = fc::detect_energy_bump(tau, energy, {});
  EXPECT_NEAR(bump.height, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(bump.onset_tau, tau[41]);
}

TEST(EnergyBump, ALateRiseOfFewBondEnergiesIsNotABump) {
  const auto tau = log_clock();
  // After the gas has cooled by 1e-5 (energy 3000 -> ~0.03), a rise of 30% gains 0.01.
  const auto late = decay_with_bump(tau, 45, 48, 1.3);
  const double gain = late[48] - late[45];
  EXPECT_TRUE(fc::detect_energy_bump(tau, late, {}).found);
  fc::EnergyBumpOptions options;
  options.minimum_energy_rise = 2.0 * gain;
  const auto floored = fc::detect_energy_bump(tau, late, options);
  EXPECT_FALSE(floored.found);
  EXPECT_EQ(floored.height, 1.0);
  // An early rise of the same ratio gains thousands of times more and is still found.
  const auto early = decay_with_bump(tau, 21, 26, 1.3);
  const auto found = fc::detect_energy_bump(tau, early, options);
  EXPECT_TRUE(found.found);
  EXPECT_NEAR(found.height, 1.3, 1e-12);
}

TEST(EnergySeries, TheEnergyFloorIsOnePercentOfTheBondEnergy) {
  auto run_case = freecool::parse_case(small_case_text, "small.toml");
  const auto tau = log_clock();
  fc::SeriesTable table;
  table["tau"] = tau;
  table["kinetic_energy"] = decay_with_bump(tau, 21, 26, 1.8);
  const double bonds = double(run_case.system.particles) * std::abs(run_case.potential.phi);
  EXPECT_DOUBLE_EQ(fc::energy_series(table, run_case).options.minimum_energy_rise, 0.01 * bonds);
  EXPECT_TRUE(fc::energy_series(table, run_case).bump.found);
  // A 20% rise from tau = 10^2.7, where the energy is 3000 / 503^2: it gains 0.0024, below the
  // floor of 0.01 x 400 x 1e-3 = 0.004. A hard core has no floor.
  table["kinetic_energy"] = decay_with_bump(tau, 48, 50, 1.2);
  EXPECT_FALSE(fc::energy_series(table, run_case).bump.found);
  run_case.potential.phi = 0.0;
  EXPECT_EQ(fc::energy_series(table, run_case).options.minimum_energy_rise, 0.0);
  EXPECT_TRUE(fc::energy_series(table, run_case).bump.found);
}

TEST(EnergySeries, CarriesTheHardCorePressureOfTheCase) {
  const auto run_case = freecool::parse_case(small_case_text, "small.toml");
  const auto tau = log_clock();
  fc::SeriesTable table;
  table["tau"] = tau;
  table["kinetic_energy"] = decay_with_bump(tau, 21, 26, 1.8);
  table["potential_energy"] = std::vector<double>(tau.size(), -0.2);
  const auto energy = fc::energy_series(table, run_case);
  const double nu = 0.05, r = 0.9;
  // Z = 1 + (1 + r) nu g_2 with Henderson's g_2 = (1 - 7 nu/16)/(1 - nu)^2.
  EXPECT_NEAR(energy.hard_core_compressibility,
              1.0 + (1.0 + r) * nu * (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu)), 1e-14);
  EXPECT_NEAR(energy.number_density, nu / (std::acos(-1.0) / 4.0), 1e-14);
  EXPECT_TRUE(energy.bump.found);
  EXPECT_TRUE(energy.pressure.empty());
}
