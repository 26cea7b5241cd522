// The sampling clock of hydro/sample_clock.hpp against its definition:
//  - dissipative: tau = 0, then first_tau 10^(k / samples_per_decade) below stop_tau, then
//    stop_tau; t = tau 2 D t_E / (1 - r^2) with the Enskog time of the Henderson contact value;
//    snapshots at tau = 0, every decade and the end, or exactly at output.snapshots_tau;
//    extra taus join as plain samples, beyond stop_tau they are dropped;
//  - elastic: output.elastic_samples even steps up to stop_collisions_per_particle t_E, tau = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hydro/sample_clock.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

// Enskog time of the 2D gas at T = 1: t_E = sqrt(pi) / (8 nu g_2), g_2 = (1 - 7nu/16)/(1-nu)^2.
double enskog_time_2d(double nu) {
  const double g = (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu));
  return std::sqrt(std::numbers::pi) / (8.0 * nu * g);
}

TEST(HydroSampleClock, LogClockWithDecadeSnapshots) {
  const Case run_case = testing::make_case({});  // first_tau 0.01, 10 per decade, stop_tau 1
  const auto targets = sample_clock(run_case, {});
  ASSERT_EQ(targets.size(), 22u);
  const double t_per_tau = 2.0 * 2 * enskog_time_2d(0.057) / (1.0 - 0.9 * 0.9);
  int snapshots = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double tau = k == 0 ? 0.0 : (k == 21 ? 1.0 : 0.01 * std::pow(10.0, (k - 1) / 10.0));
    EXPECT_NEAR(targets[k].tau, tau, 1e-15) << k;
    EXPECT_NEAR(targets[k].time, tau * t_per_tau, 1e-12 * t_per_tau) << k;
    EXPECT_NEAR(tau_of(run_case, targets[k].time), targets[k].tau, 1e-14) << k;
    const bool decade = k == 0 || k == 1 || k == 11 || k == 21;
    EXPECT_EQ(targets[k].snapshot, decade) << k;
    snapshots += targets[k].snapshot;
    if (k > 0) {
      EXPECT_GT(targets[k].time, targets[k - 1].time);
    }
  }
  EXPECT_EQ(snapshots, 4);
}

TEST(HydroSampleClock, ExplicitSnapshotsAndExtraTaus) {
  const Case run_case = testing::make_case({"output.snapshots_tau=[0, 0.3, 1]"});
  const auto targets = sample_clock(run_case, {0.5, 2.0});
  ASSERT_EQ(targets.size(), 22u + 2u);  // + 0.3 and 0.5; 2 is beyond stop_tau
  std::vector<double> snapshot_taus;
  bool has_half = false;
  for (const auto& target : targets) {
    if (target.snapshot) snapshot_taus.push_back(target.tau);
    if (target.tau == 0.5) has_half = !target.snapshot;
  }
  EXPECT_EQ(snapshot_taus, (std::vector<double>{0.0, 0.3, 1.0}));
  EXPECT_TRUE(has_half);
}

TEST(HydroSampleClock, ElasticGasSamplesEvenlyInTime) {
  const Case run_case = parse_case(R"(
[system]
dimension = 2
particles = 6400
packing_fraction = 0.057
restitution = 1.0
[run]
stop_collisions_per_particle = 10.0
[output]
elastic_samples = 5
[hydro]
cells = 8
)", "elastic test case");
  const auto targets = sample_clock(run_case, {0.5});
  ASSERT_EQ(targets.size(), 6u);
  const double spacing = 10.0 * enskog_time_2d(0.057) / 5;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    EXPECT_NEAR(targets[k].time, k * spacing, 1e-12 * spacing) << k;
    EXPECT_EQ(targets[k].tau, 0.0);
    EXPECT_EQ(targets[k].snapshot, k == 0 || k == 5) << k;
  }
  EXPECT_EQ(tau_of(run_case, 3.0), 0.0);
}

}  // namespace
}  // namespace freecool::hydro
