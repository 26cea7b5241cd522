// Inelastic collapse and the TC model (Luding & McNamara, Granular Matter 1, 113 (1998)):
// three disks in 1D alignment collapse for r < 7 - 4 sqrt(3) (McNamara & Young, Phys. Fluids A
// 4, 496 (1992)) against an exact 1D reference; the TC model ends the sequence; the energy
// balance of a dense inelastic system with collisions made elastic, with and without a well;
// tc stays a true time across the engine's velocity rescalings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numbers>
#include <vector>

#include "particles/engine.hpp"
#include "particles/preparation.hpp"

namespace freecool::particles {
namespace {

// Three equal unit disks on a line, x0 < x1 < x2, colliding head-on; pair k is (k, k+1).
// Before the pair (k, k+1) collides with restitution e its approach rate is u = v_k - v_{k+1};
// afterwards v_k -= (1+e)/2 u, v_{k+1} += (1+e)/2 u. Once one pair has collided it separates,
// so the other pair collides next: the pairs alternate. Write the state right after a
// collision as (s, c): s the separation rate of the pair that has just collided, c the approach
// rate of the other one, G the other one's gap. The other pair collides after tau = G / c; by
// then the first pair's gap has opened to s tau, and with q = (1+r)/2
//   (s, c) -> (r c, q c - s),   G -> s G / c,
// a linear map with eigenvalues lambda^2 - q lambda + r = 0. They are real iff
// q^2 >= 4 r, i.e. r^2 - 14 r + 1 >= 0, i.e. r <= 7 - 4 sqrt(3). Then x = s / c maps as
// x -> r / (q - x), whose fixed point x = lambda_- = r / lambda_+ attracts every x < lambda_+:
// the sequence never ends and the intervals shrink by tau_{n+1} / tau_n = s_n / c_{n+1}
// -> r / lambda_+^2 = lambda_- / lambda_+ < 1, so infinitely many collisions happen before a
// finite collapse time. For r above the threshold the eigenvalues are complex, x turns until
// q c - s < 0, and the sequence ends after a finite number of collisions.
double interval_ratio(double r) {
  const double q = 0.5 * (1.0 + r);
  const double root = std::sqrt(q * q - 4.0 * r);
  return (q - root) / (q + root);
}

// The exact collision sequence of the three disks from their gaps and velocities, in long
// double, with the TC rule (elastic if either partner's last core collision is less than tc
// ago): an independent reference for the engine.
struct LineReference {
  std::vector<long double> times;      // collision times
  std::vector<long double> intervals;  // from the previous collision (from 0 for the first)
  std::int64_t made_elastic = 0;
  long double smallest_tc_margin = std::numeric_limits<long double>::infinity();  // |dt - tc| / tc
};

LineReference line_reference(double gap01, double gap12, const double (&velocity)[3], double r,
                             double tc, std::size_t max_collisions) {
  LineReference out;
  long double gap[2] = {gap01, gap12};
  long double v[3] = {velocity[0], velocity[1], velocity[2]};
  long double last[3] = {-INFINITY, -INFINITY, -INFINITY};
  long double now = 0.0L;
  while (out.times.size() < max_collisions) {
    long double dt[2];
    for (int k = 0; k < 2; ++k) {
      const long double approach = v[k] - v[k + 1];
      dt[k] = approach > 0.0L ? gap[k] / approach : INFINITY;
    }
    const int k = dt[0] <= dt[1] ? 0 : 1;
    if (!std::isfinite(dt[k])) break;
    now += dt[k];
    for (int m = 0; m < 2; ++m) gap[m] -= (v[m] - v[m + 1]) * dt[k];
    gap[k] = 0.0L;
    long double e = r;
    if (tc > 0.0) {
      const long double since = std::min(now - last[k], now - last[k + 1]);
      if (std::isfinite(since)) out.smallest_tc_margin = std::min(out.smallest_tc_margin, std::abs(since - tc) / tc);
      if (since < tc) {
        e = 1.0L;
        ++out.made_elastic;
      }
    }
    const long double change = 0.5L * (1.0L + e) * (v[k] - v[k + 1]);
    v[k] -= change;
    v[k + 1] += change;
    last[k] = last[k + 1] = now;
    out.times.push_back(now);
    out.intervals.push_back(dt[k]);
  }
  return out;
}

// The engine's disks: in a big periodic box, along y = L/2, velocities (1, 0, -1) along x
// (zero total momentum), gaps 0.5 and 1, so that the pair (0, 1) collides first.
constexpr double line_box = 100.0, line_gap01 = 0.5, line_gap12 = 1.0;
constexpr double line_velocity[3] = {1.0, 0.0, -1.0};
// Before the outer disks can meet through the periodic images (they separate at speeds <= 1).
constexpr double line_end_time = 30.0;

Engine<2> line_engine(double r, double tc) {
  EngineParameters parameters;
  parameters.box_side = line_box;
  parameters.restitution = r;
  parameters.tc = tc;
  const double y = 0.5 * line_box, x0 = 40.0;
  const std::vector<double> positions = {x0, y, x0 + 1.0 + line_gap01, y,
                                         x0 + 2.0 + line_gap01 + line_gap12, y};
  const std::vector<double> velocities = {line_velocity[0], 0.0, line_velocity[1], 0.0,
                                          line_velocity[2], 0.0};
  return Engine<2>(parameters, positions, velocities);
}

TEST(InelasticCollapse, ThresholdAndIntervalRatioOfTheThreeBodyMap) {
  const double threshold = 7.0 - 4.0 * std::sqrt(3.0);
  const double q = 0.5 * (1.0 + threshold);
  EXPECT_NEAR(q * q - 4.0 * threshold, 0.0, 1e-14);
  // The reference's intervals shrink by the ratio of the eigenvalues (r = 0.05: lambda_+ = 0.4,
  // lambda_- = 0.125, ratio 0.3125).
  EXPECT_NEAR(interval_ratio(0.05), 0.3125, 1e-15);
  const LineReference ref = line_reference(line_gap01, line_gap12, line_velocity, 0.05, 0.0, 40);
  ASSERT_EQ(ref.times.size(), 40u);
  EXPECT_NEAR(double(ref.intervals[39] / ref.intervals[38]), 0.3125, 1e-9);
}

TEST(InelasticCollapse, ThreeDisksBelowThresholdCollideWithoutEndBeforeTheCollapseTime) {
  const double r = 0.05;
  const LineReference ref = line_reference(line_gap01, line_gap12, line_velocity, r, 0.0, 60);
  ASSERT_EQ(ref.times.size(), 60u);  // never ends
  const double rho = interval_ratio(r);
  const double collapse_time = double(ref.times[59] + ref.intervals[59] * rho / (1.0 - rho));
  auto engine = line_engine(r, 0.0);
  // The engine follows the sequence while the intervals are well above its round-off
  // (positions near x = 50 carry ~1e-14 absolute): after k collisions, half-way to the next.
  for (std::size_t k = 1; k <= 15; ++k) {
    AdvanceLimits limits;
    limits.true_time = double(0.5L * (ref.times[k - 1] + ref.times[k]));
    engine.advance(limits);
    ASSERT_EQ(engine.counts().core, std::int64_t(k)) << "t = " << limits.true_time;
  }
  // Deeper, the gaps fall below the round-off of the positions and the engine goes on
  // colliding at the collapse time; every collision scales the velocities (zero total momentum)
  // by lambda_+ = 0.4. Whether the sequence goes on until a budget is spent or stops where the
  // velocities underflow (0.4^n ~ 1e-160, n ~ 400, when T underflows to 0 before a velocity
  // rescaling comes round), it must have collided far more often than any finite sequence
  // (6 collisions or fewer for r >= 0.1, below) and never after the collapse time.
  AdvanceLimits limits;
  limits.true_time = collapse_time * (1.0 + 1e-12);
  limits.max_queue_pops = 1'000'000;
  const AdvanceResult result = engine.advance(limits);
  const std::int64_t before_collapse = engine.counts().core;
  EXPECT_GT(before_collapse, 300);
  std::cout << before_collapse << " collisions up to the collapse time " << collapse_time << "\n";
  if (result == AdvanceResult::budget_spent) {
    EXPECT_LE(engine.current_time(), limits.true_time);
  } else {
    limits.true_time = line_end_time;
    engine.advance(limits);
    EXPECT_EQ(engine.counts().core, before_collapse) << "collisions after the collapse time";
  }
  EXPECT_EQ(engine.counts().made_elastic, 0);
}

// Runs the engine's three disks to line_end_time and compares with the reference.
void check_finite_sequence(double r, double tc) {
  const LineReference ref = line_reference(line_gap01, line_gap12, line_velocity, r, tc, 10'000);
  ASSERT_LT(ref.times.size(), 10'000u) << "the reference sequence does not end";
  ASSERT_GT(ref.smallest_tc_margin, 1e-6) << "an interval too close to tc: ill-posed check";
  auto engine = line_engine(r, tc);
  AdvanceLimits limits;
  limits.true_time = line_end_time;
  limits.max_queue_pops = 1'000'000;
  EXPECT_EQ(engine.advance(limits), AdvanceResult::time_reached);
  EXPECT_EQ(engine.counts().core, std::int64_t(ref.times.size()));
  EXPECT_EQ(engine.counts().made_elastic, ref.made_elastic);
  std::cout << "r = " << r << ", tc = " << tc << ": " << ref.times.size() << " collisions, "
            << ref.made_elastic << " made elastic\n";
  // Separated: no pair approaches any more.
  std::vector<double> v;
  engine.velocities(v);
  EXPECT_LE(v[0], v[2]);
  EXPECT_LE(v[2], v[4]);
}

TEST(InelasticCollapse, TcModelEndsTheSequenceBelowThreshold) {
  // Intervals fall below tc = 1e-4 after ~7 collisions; the collisions made elastic end it.
  const LineReference ref = line_reference(line_gap01, line_gap12, line_velocity, 0.05, 1e-4, 10'000);
  EXPECT_GT(ref.made_elastic, 0);
  EXPECT_LT(ref.times.size(), 30u);
  check_finite_sequence(0.05, 1e-4);
}

TEST(InelasticCollapse, ThreeDisksAboveThresholdCollideFinitelyOften) {
  for (double r : {0.1, 0.2, 0.5}) {
    // Complex eigenvalues sqrt(r) exp(+-i theta), cos theta = q / (2 sqrt r): x = s/c turns by
    // about theta per collision, so the sequence lasts no more than ~pi / theta collisions.
    const double q = 0.5 * (1.0 + r), theta = std::acos(q / (2.0 * std::sqrt(r)));
    const LineReference ref = line_reference(line_gap01, line_gap12, line_velocity, r, 0.0, 10'000);
    EXPECT_LE(double(ref.times.size()), std::numbers::pi / theta + 2.0) << "r = " << r;
    check_finite_sequence(r, 0.0);
  }
}

// Dense inelastic disks on a square lattice (N = 400, nu = 0.3) with uniform random velocities
// (T_g = speed^2).
Engine<2> dense_engine(double r, double tc, double phi, double speed = 1.0) {
  const std::int64_t N = 400;
  const double nu = 0.3;
  EngineParameters parameters;
  parameters.box_side = std::sqrt(double(N) * std::numbers::pi / 4.0 / nu);
  parameters.restitution = r;
  parameters.tc = tc;
  parameters.phi = phi;
  parameters.width = 1.5;
  std::vector<double> velocities = random_velocities(2, N, 7);
  for (double& v : velocities) v *= speed;
  return Engine<2>(parameters, lattice_positions(2, N, parameters.box_side), velocities);
}

// Every event changes the energies by round-off, eps ~ 1e-16 of the energy it moves: a pair's
// kinetic energy (~E0 / 200 here) or |phi|. Even if the errors of the 4e4 collisions and 3e4
// captures added up coherently that is ~1e-13 of E0 + |U0|; velocity rescalings add eps each:
// 1e-10 is a wide margin above round-off and far below any missed event's energy.
void check_energy_balance(double tc, double phi) {
  auto engine = dense_engine(0.5, tc, phi);
  const double e0 = engine.kinetic_energy() + engine.potential_energy();
  const double scale = engine.kinetic_energy() + std::abs(engine.potential_energy());
  AdvanceLimits limits;
  limits.core_collisions = 100 * 400;
  limits.max_queue_pops = 20'000'000;
  EXPECT_EQ(engine.advance(limits), AdvanceResult::collisions_reached);
  const EventCounts& n = engine.counts();
  EXPECT_GT(double(n.made_elastic), 0.2 * double(n.core));
  EXPECT_GT(engine.energy_dissipated(), 0.5 * e0);
  if (phi != 0.0) {
    EXPECT_GT(n.capture, 1000);
  }
  const double e = engine.kinetic_energy() + engine.potential_energy();
  const double residual = (e0 - e - engine.energy_dissipated()) / scale;
  EXPECT_NEAR(residual, 0.0, 1e-10);
  std::cout << "tc = " << tc << ", phi = " << phi << ": made elastic "
            << double(n.made_elastic) / double(n.core) << " of " << n.core
            << ", energy residual " << residual << "\n";
  const auto report = engine.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
}

// tc is chosen so that a sizable share of the collisions is made elastic (the well's
// clusters collide far more often than the hard disks as they cool).
TEST(EnergyBalanceWithTc, DissipatedEqualsLossOfKineticEnergy) { check_energy_balance(0.5, 0.0); }

TEST(EnergyBalanceWithTc, DissipatedEqualsLossOfTotalEnergyWithAWell) {
  check_energy_balance(0.05, -0.5);
}

TEST(EnergyBalanceWithTc, CollisionsMadeElasticDissipateNothing) {
  // With a huge tc a core collision is inelastic only between two disks that have never
  // collided before (at most N/2 of them); once all have, nothing is dissipated any more.
  auto engine = dense_engine(0.5, 1e30, 0.0);
  AdvanceLimits limits;
  limits.core_collisions = 50 * 400;
  engine.advance(limits);
  const EventCounts first = engine.counts();
  EXPECT_LE(first.core - first.made_elastic, 200);
  EXPECT_GT(first.made_elastic, 0);
  const double dissipated = engine.energy_dissipated(), kinetic = engine.kinetic_energy();
  EXPECT_GT(dissipated, 0.0);
  limits.core_collisions = 100 * 400;
  engine.advance(limits);
  const EventCounts& n = engine.counts();
  EXPECT_EQ(n.made_elastic - first.made_elastic, n.core - first.core);
  EXPECT_EQ(engine.energy_dissipated(), dissipated);
  EXPECT_NEAR(engine.kinetic_energy() / kinetic - 1.0, 0.0, 1e-12);
}

TEST(TcModel, TcIsATrueTimeAcrossVelocityRescalings) {
  // Copies of one system with velocities 2^-7 and 2^-14 times the unit system's, tc 2^7 and
  // 2^14 times its tc: scaling by powers of two is exact, so those two runs are the same bit
  // for bit with times 2^7 apart. Both start far below the engine's range of internal
  // temperatures, so both rescale their velocities at the same maintenance (after 2^16 queue
  // operations), by factors 2^7 apart, to the same internal velocities.
  const double tc = 0.5, a = 0x1.0p-7, b = 0x1.0p-14;
  auto unit = dense_engine(0.5, tc, 0.0);
  auto fast = dense_engine(0.5, tc / a, 0.0, a), slow = dense_engine(0.5, tc / b, 0.0, b);
  AdvanceLimits limits;
  limits.max_queue_pops = 60'000;  // before the first rescaling
  EventCounts unit_first, slow_first;
  for (int phase = 0; phase < 2; ++phase) {
    unit.advance(limits);
    fast.advance(limits);
    slow.advance(limits);
    EXPECT_EQ(slow.counts().core, fast.counts().core);
    EXPECT_EQ(slow.counts().made_elastic, fast.counts().made_elastic);
    EXPECT_EQ(slow.counts().rescales, fast.counts().rescales);
    EXPECT_EQ(slow.current_time(), fast.current_time() * (a / b));
    if (phase == 0) {
      unit_first = unit.counts();
      slow_first = slow.counts();
      EXPECT_EQ(slow_first.made_elastic, unit_first.made_elastic);
    }
    limits.max_queue_pops = std::numeric_limits<std::int64_t>::max();
    limits.core_collisions = 100 * 400;
  }
  EXPECT_GE(slow.counts().rescales, 1);
  // After the rescalings tc must still be the same true time in all three: the share of the
  // collisions made elastic since then stays alike whether or not round-off has made the
  // realizations differ, and it is smaller than before (the gas has cooled, so in true time
  // its collisions are rarer), while a wrong internal tc makes nearly all of them elastic.
  auto share = [](const EventCounts& now, const EventCounts& before) {
    return double(now.made_elastic - before.made_elastic) / double(now.core - before.core);
  };
  const double share_unit = share(unit.counts(), unit_first);
  const double share_slow = share(slow.counts(), slow_first);
  EXPECT_GT(share_unit, 0.05);
  EXPECT_LT(share_unit, double(unit_first.made_elastic) / double(unit_first.core));
  EXPECT_NEAR(share_slow / share_unit, 1.0, 0.2);
  std::cout << "made elastic after the first 60000 events: " << share_unit << " (unit speed), "
            << share_slow << " (speed 2^-14, " << slow.counts().rescales << " rescalings)\n";
}

}  // namespace
}  // namespace freecool::particles
