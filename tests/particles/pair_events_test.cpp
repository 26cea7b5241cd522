// Two-body events (physics.md section 1): prediction of core and step events, including
// grazing approaches and pairs starting exactly at contact or at the step; core collisions for
// several r; capture, escape, bounce off a shoulder and at the rim of a well; all checked
// against hand-solved kinematics of a head-on or oblique pair, both through the pure functions
// of pair_events.hpp and through the full engine with two particles in a periodic box.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "particles/engine.hpp"
#include "particles/pair_events.hpp"

namespace freecool::particles {
namespace {

constexpr double width = 1.5, width2 = width * width;

TEST(PairPrediction, HeadOnCoreContactTime) {
  // |r| = 3, closing at speed 2: contact (|r| = 1) after exactly 1.
  const auto p = predict_pair(9.0, -6.0, 4.0, false, false, width2);
  EXPECT_EQ(p.kind, PairEventKind::core);
  EXPECT_DOUBLE_EQ(p.delay, 1.0);
}

TEST(PairPrediction, SeparatingOrRestingPairsHaveNoEvent) {
  EXPECT_EQ(predict_pair(9.0, 6.0, 4.0, false, false, width2).kind, PairEventKind::none);
  EXPECT_EQ(predict_pair(9.0, 0.0, 0.0, false, true, width2).kind, PairEventKind::none);
  EXPECT_EQ(predict_pair(9.0, 6.0, 4.0, false, true, width2).kind, PairEventKind::none);
}

TEST(PairPrediction, GrazingCoreMissAndHit) {
  // Relative velocity (-1, 0) from r = (3, b): a core hit iff the impact parameter b < 1.
  for (double b : {0.999, 1.001}) {
    const double r2 = 9.0 + b * b, approach = -3.0, speed2 = 1.0;
    const auto p = predict_pair(r2, approach, speed2, false, false, width2);
    if (b < 1.0) {
      EXPECT_EQ(p.kind, PairEventKind::core);
      EXPECT_NEAR(p.delay, 3.0 - std::sqrt(1.0 - b * b), 1e-12);
    } else {
      EXPECT_EQ(p.kind, PairEventKind::none);
    }
  }
}

TEST(PairPrediction, GrazingInsideAStepMissesTheCoreAndLeavesAlongTheChord) {
  // Inside the step at r = (1.2, 1.05), moving (-1, 0): misses the core (b = 1.05 > 1) and
  // meets omega again at x = -sqrt(omega^2 - b^2).
  const double x = 1.2, b = 1.05;
  const auto p = predict_pair(x * x + b * b, -x, 1.0, true, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_outward);
  EXPECT_NEAR(p.delay, x + std::sqrt(width2 - b * b), 1e-12);
}

TEST(PairPrediction, StartingExactlyAtContactOrAtTheStep) {
  // At contact and approaching: collide now. At contact and separating: nothing (hard).
  EXPECT_EQ(predict_pair(1.0, -0.5, 1.0, true, true, width2).delay, 0.0);
  EXPECT_EQ(predict_pair(1.0, -0.5, 1.0, false, false, width2).kind, PairEventKind::core);
  EXPECT_EQ(predict_pair(1.0, 0.5, 1.0, false, false, width2).kind, PairEventKind::none);
  // At the step from outside, approaching: cross now; separating: nothing.
  auto p = predict_pair(width2, -0.5, 1.0, false, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_inward);
  EXPECT_EQ(p.delay, 0.0);
  EXPECT_EQ(predict_pair(width2, 0.5, 1.0, false, true, width2).kind, PairEventKind::none);
  // At the step from inside, separating: leave now; approaching: travel inward first.
  p = predict_pair(width2, 0.5, 1.0, true, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_outward);
  EXPECT_EQ(p.delay, 0.0);
  p = predict_pair(width2, -1.5, 1.0, true, true, width2);  // head-on, |v| = 1
  EXPECT_EQ(p.kind, PairEventKind::core);
  EXPECT_NEAR(p.delay, 0.5, 1e-15);
}

TEST(PairPrediction, RoundOffPastABoundaryIsHandledNowNotMissed) {
  // Overlapping by round-off and approaching: core now.
  auto p = predict_pair(1.0 - 1e-15, -0.3, 1.0, false, false, width2);
  EXPECT_EQ(p.kind, PairEventKind::core);
  EXPECT_EQ(p.delay, 0.0);
  // Inside, a hair outside omega, separating: escape/bounce now.
  p = predict_pair(width2 * (1 + 1e-15), 0.3, 1.0, true, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_outward);
  EXPECT_EQ(p.delay, 0.0);
  // Outside, a hair inside omega, approaching: capture/bounce now.
  p = predict_pair(width2 * (1 - 1e-15), -0.3, 1.0, false, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_inward);
  EXPECT_EQ(p.delay, 0.0);
  // Inside and exactly tangent at the rim: a tiny positive delay, never NaN, never a loop.
  p = predict_pair(width2 * (1 + 1e-15), 0.0, 1.0, true, true, width2);
  EXPECT_EQ(p.kind, PairEventKind::step_outward);
  EXPECT_GT(p.delay, 0.0);
  EXPECT_LT(p.delay, 1e-12);
}

TEST(CoreCollision, NormalVelocityReversedTimesRestitutionAndEnergyLoss) {
  for (double r : {1.0, 0.9, 0.5, 0.1}) {
    const double vn = -1.7;
    const auto res = resolve_core(vn, r);
    EXPECT_EQ(res.outcome, PairOutcome::core);
    EXPECT_NEAR(vn + res.normal_velocity_change, -r * vn, 1e-15);
    // (mu/2)(1 - r^2) v_n^2 with mu = 1/2.
    EXPECT_NEAR(-res.kinetic_energy_change, 0.25 * (1 - r * r) * vn * vn, 1e-15);
  }
  EXPECT_EQ(resolve_core(+0.1, 0.9).outcome, PairOutcome::none);  // not approaching
}

TEST(StepCrossing, CaptureEscapeAndBounceConserveEnergy) {
  const double vn = 0.8;
  // Entering a well (phi < 0): always captured, faster, KE + |phi|.
  auto res = resolve_step(-vn, true, -0.1);
  EXPECT_EQ(res.outcome, PairOutcome::capture);
  EXPECT_TRUE(res.toggles_state);
  const double after = -vn + res.normal_velocity_change;
  EXPECT_NEAR(after, -std::sqrt(vn * vn + 0.4), 1e-15);
  EXPECT_NEAR(0.25 * (after * after - vn * vn), 0.1, 1e-15);
  // Leaving a well with enough normal energy: escape, slower.
  res = resolve_step(vn, false, -0.1);
  EXPECT_EQ(res.outcome, PairOutcome::escape);
  EXPECT_NEAR(vn + res.normal_velocity_change, std::sqrt(vn * vn - 0.4), 1e-15);
  // At the rim of a well without enough energy (v_n^2 < 4|phi|): bounce back inside.
  res = resolve_step(vn, false, -0.2);
  EXPECT_EQ(res.outcome, PairOutcome::bounce);
  EXPECT_FALSE(res.toggles_state);
  EXPECT_DOUBLE_EQ(vn + res.normal_velocity_change, -vn);
  // Off a shoulder (phi > 0) from outside: bounce if v_n^2 < 4 phi, enter otherwise.
  res = resolve_step(-vn, true, 0.2);
  EXPECT_EQ(res.outcome, PairOutcome::bounce);
  EXPECT_DOUBLE_EQ(-vn + res.normal_velocity_change, vn);
  res = resolve_step(-vn, true, 0.1);
  EXPECT_EQ(res.outcome, PairOutcome::capture);
  EXPECT_NEAR(-vn + res.normal_velocity_change, -std::sqrt(vn * vn - 0.4), 1e-15);
  // Leaving a shoulder always succeeds and gains phi.
  res = resolve_step(0.01, false, 0.2);
  EXPECT_EQ(res.outcome, PairOutcome::escape);
  EXPECT_NEAR(0.01 + res.normal_velocity_change, std::sqrt(1e-4 + 0.8), 1e-15);
  // Exactly the threshold v_n^2 = 4 phi: crosses with v_n' = 0 and no division by zero.
  res = resolve_step(-1.0, true, 0.25);
  EXPECT_EQ(res.outcome, PairOutcome::capture);
  EXPECT_TRUE(std::isfinite(res.normal_velocity_change));
  EXPECT_DOUBLE_EQ(res.normal_velocity_change, 1.0);
}

TEST(StepCrossing, RationalisedUpdateIsAccurateForTinySteps) {
  // phi/v_n^2 = 1e-12: the naive sqrt(v^2 + 4 dK) - v loses ~4 digits, the rationalised form none.
  const double vn = 1.0, phi = -1e-12;
  const auto res = resolve_step(-vn, true, phi);
  const double exact = -4e-12 / (1.0 + std::sqrt(1.0 + 4e-12));  // = -2e-12 + 2e-24 - ...
  EXPECT_NEAR(res.normal_velocity_change / exact, 1.0, 1e-15);
  const double naive = -std::sqrt(vn * vn + 4e-12) + vn;
  EXPECT_GT(std::abs(naive / exact - 1.0), 1e-6);  // what the rationalised form avoids
}

// ---- through the engine: two particles in a big periodic box ---------------------------

struct TwoBody {
  Engine<3> engine;
  // skin 0: cells; > 0: neighbour lists (their scans predict in vector form, cells in scalar).
  TwoBody(double skin, double phi, double restitution, std::vector<double> x,
          std::vector<double> v)
      : engine(make(skin, phi, restitution), x, v) {}
  static EngineParameters make(double skin, double phi, double restitution) {
    EngineParameters p;
    p.box_side = 20.0;
    p.phi = phi;
    p.width = width;
    p.restitution = restitution;
    p.neighbour_skin = skin;
    return p;
  }
  void run_to(double t) {
    AdvanceLimits limits;
    limits.true_time = t;
    engine.advance(limits);
  }
  double vx(int i) {
    std::vector<double> v;
    engine.velocities(v);
    return v[3 * i];
  }
};

// Every two-body case on cells and on neighbour lists: the two layouts predict through
// different code (scalar, and a vector form of the same expressions).
class TwoBodyEngine : public testing::TestWithParam<double> {};
INSTANTIATE_TEST_SUITE_P(Layouts, TwoBodyEngine, testing::Values(0.0, 1.5),
                         [](const testing::TestParamInfo<double>& info) {
                           return info.param > 0.0 ? "lists" : "cells";
                         });

TEST_P(TwoBodyEngine, HeadOnCoreCollisionForSeveralRestitutions) {
  for (double r : {1.0, 0.8, 0.3}) {
    // Closing speed 1 from a gap of 3: contact at t = 2.
    TwoBody pair(GetParam(), 0.0, r, {5, 5, 5, 8, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
    EXPECT_EQ(pair.engine.uses_neighbour_lists(), GetParam() > 0.0);
    pair.run_to(1.999);
    EXPECT_EQ(pair.engine.counts().core, 0);
    pair.run_to(2.001);
    ASSERT_EQ(pair.engine.counts().core, 1);
    EXPECT_NEAR(pair.vx(0), -0.5 * r, 1e-14);
    EXPECT_NEAR(pair.vx(1), 0.5 * r, 1e-14);
    EXPECT_NEAR(pair.engine.energy_dissipated(), 0.25 * (1 - r * r), 1e-14);
    pair.run_to(6.0);
    EXPECT_EQ(pair.engine.counts().core, 1);
  }
}

TEST_P(TwoBodyEngine, ObliqueCollisionKeepsTheTangentialVelocity) {
  // 2D-like oblique hit: impact parameter 0.6 -> n = (-0.8, -0.6) at contact.
  TwoBody pair(GetParam(), 0.0, 0.5, {5, 5.6, 5, 8, 5, 5}, {1.0, 0, 0, 0, 0, 0});
  pair.run_to(3.0);
  ASSERT_EQ(pair.engine.counts().core, 1);
  std::vector<double> v;
  pair.engine.velocities(v);
  // v_rel = (1,0,0), n = (-0.8, 0.6): v_n = -0.8, v_t = (0.36, 0.48) along t = v - v_n n.
  const double vn = -0.8, dvn = 1.5 * 0.8;
  EXPECT_NEAR(v[0], 1.0 + 0.5 * dvn * -0.8, 1e-12);
  EXPECT_NEAR(v[1], 0.5 * dvn * 0.6, 1e-12);
  EXPECT_NEAR(v[3], -0.5 * dvn * -0.8, 1e-12);
  EXPECT_NEAR(v[4], -0.5 * dvn * 0.6, 1e-12);
  (void)vn;
  EXPECT_NEAR(v[0] + v[3], 1.0, 1e-15);  // momentum
}

TEST_P(TwoBodyEngine, CaptureCoreEscapeInAWell) {
  // Well phi = -0.1: capture at |r| = 1.5 (t = 1.5), speed sqrt(1 + 0.4); elastic core at
  // t = 1.5 + 0.5/sqrt(1.4); escape 0.5/sqrt(1.4) later with the initial speeds back.
  TwoBody pair(GetParam(), -0.1, 1.0, {5, 5, 5, 8, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  const double inner = 0.5 / std::sqrt(1.4);
  pair.run_to(1.5 - 1e-9);
  EXPECT_EQ(pair.engine.counts().capture, 0);
  pair.run_to(1.5 + 1e-9);
  EXPECT_EQ(pair.engine.counts().capture, 1);
  EXPECT_EQ(pair.engine.inside_pairs(), 1);
  EXPECT_NEAR(pair.vx(0), 0.5 * std::sqrt(1.4), 1e-14);
  EXPECT_NEAR(pair.engine.potential_energy(), -0.1, 1e-15);
  pair.run_to(1.5 + inner - 1e-9);
  EXPECT_EQ(pair.engine.counts().core, 0);
  pair.run_to(1.5 + inner + 1e-9);
  EXPECT_EQ(pair.engine.counts().core, 1);
  pair.run_to(1.5 + 2 * inner + 1e-9);
  EXPECT_EQ(pair.engine.counts().escape, 1);
  EXPECT_EQ(pair.engine.inside_pairs(), 0);
  EXPECT_NEAR(pair.vx(0), -0.5, 1e-14);
  EXPECT_NEAR(pair.vx(1), 0.5, 1e-14);
}

TEST_P(TwoBodyEngine, PassageThroughAWellOnAChordThatMissesTheCore) {
  // r = x1 - x0 = (3, 1.2, 0), v = (-1, 0, 0): captured at r = (0.9, 1.2, 0) (t = 2.1), n =
  // (0.6, 0.8, 0), v_n = -0.6 -> -sqrt(0.36 + 4 |phi|) = -sqrt(0.76) (reduced mass 1/2), v_t
  // kept: |v'|^2 = 1.4, r.v' = -1.5 sqrt(0.76). Closest approach^2 = 2.25 - (r.v')^2 / 1.4 =
  // 1.0286 > 1: no core; the pair leaves the well at the other end of the chord, -2 r.v' / 1.4
  // after the capture, approaching all the way to the middle of the chord.
  TwoBody pair(GetParam(), -0.1, 1.0, {5, 5, 5, 8, 6.2, 5}, {0.5, 0, 0, -0.5, 0, 0});
  const double capture = 2.1, escape = capture + 2.0 * 1.5 * std::sqrt(0.76) / 1.4;
  pair.run_to(capture - 1e-9);
  EXPECT_EQ(pair.engine.counts().capture, 0);
  pair.run_to(capture + 1e-9);
  EXPECT_EQ(pair.engine.counts().capture, 1);
  pair.run_to(escape - 1e-9);
  EXPECT_EQ(pair.engine.counts().escape, 0);
  EXPECT_EQ(pair.engine.inside_pairs(), 1);
  pair.run_to(escape + 1e-9);
  EXPECT_EQ(pair.engine.counts().escape, 1);
  EXPECT_EQ(pair.engine.inside_pairs(), 0);
  pair.run_to(8.0);
  EXPECT_EQ(pair.engine.counts().core, 0);
  EXPECT_EQ(pair.engine.counts().pair_events(), 2);
  EXPECT_NEAR(pair.engine.kinetic_energy(), 0.25, 1e-14);  // back outside: the initial energy
}

TEST_P(TwoBodyEngine, InelasticPairIsBoundByTheRimOfAWell) {
  // r = 0.5: after the core the normal speed is 0.5 sqrt(1.4); 0.35 < 4|phi| = 0.4, so the pair
  // bounces at the rim and stays bound, bouncing between core and rim; energy balance holds.
  TwoBody pair(GetParam(), -0.1, 0.5, {5, 5, 5, 8, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  const double e0 = pair.engine.kinetic_energy() + pair.engine.potential_energy();
  pair.run_to(3.5);  // capture 1.5, core 1.92, rim 2.77, core again 3.61
  EXPECT_EQ(pair.engine.counts().capture, 1);
  EXPECT_GE(pair.engine.counts().bounce, 1);
  EXPECT_EQ(pair.engine.counts().escape, 0);
  EXPECT_EQ(pair.engine.inside_pairs(), 1);
  const double e = pair.engine.kinetic_energy() + pair.engine.potential_energy() +
                   pair.engine.energy_dissipated();
  EXPECT_NEAR(e, e0, 1e-14);
  EXPECT_TRUE(pair.engine.check_invariants().ok());
}

TEST_P(TwoBodyEngine, BounceOffAShoulder) {
  // phi = 0.3 > v_n^2/4 = 0.25: bounce at |r| = 1.5, t = 1.5, velocities reversed, no core.
  TwoBody pair(GetParam(), 0.3, 1.0, {5, 5, 5, 8, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  pair.run_to(1.5 + 1e-9);
  EXPECT_EQ(pair.engine.counts().bounce, 1);
  EXPECT_EQ(pair.engine.inside_pairs(), 0);
  EXPECT_NEAR(pair.vx(0), -0.5, 1e-15);
  pair.run_to(5.0);
  EXPECT_EQ(pair.engine.counts().core, 0);
  // phi = 0.1 < 0.25: the pair climbs the shoulder (slower), hits the core and leaves.
  TwoBody over(GetParam(), 0.1, 1.0, {5, 5, 5, 8, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  over.run_to(1.5 + 1e-9);
  EXPECT_EQ(over.engine.counts().capture, 1);
  EXPECT_NEAR(over.vx(0), 0.5 * std::sqrt(0.6), 1e-14);
  over.run_to(5.0);
  EXPECT_EQ(over.engine.counts().core, 1);
  EXPECT_EQ(over.engine.counts().escape, 1);
  EXPECT_NEAR(over.vx(0), -0.5, 1e-14);
}

TEST_P(TwoBodyEngine, StartingAtContactAndAtTheStep) {
  // At contact, approaching: the collision happens at t = 0.
  TwoBody contact(GetParam(), 0.0, 1.0, {5, 5, 5, 6, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  contact.run_to(1e-12);
  EXPECT_EQ(contact.engine.counts().core, 1);
  EXPECT_NEAR(contact.vx(0), -0.5, 1e-15);
  // Exactly at the step (|r| = 1.5 = omega), outside by the geometry (|r| < omega is inside),
  // approaching a well: captured at t = 0.
  TwoBody step(GetParam(), -0.1, 1.0, {5, 5, 5, 6.5, 5, 5}, {0.5, 0, 0, -0.5, 0, 0});
  EXPECT_EQ(step.engine.inside_pairs(), 0);
  step.run_to(1e-12);
  EXPECT_EQ(step.engine.counts().capture, 1);
  EXPECT_EQ(step.engine.inside_pairs(), 1);
  // Exactly at the step, separating from a shoulder: nothing happens.
  TwoBody away(GetParam(), 0.1, 1.0, {5, 5, 5, 6.5, 5, 5}, {-0.5, 0, 0, 0.5, 0, 0});
  away.run_to(3.0);
  EXPECT_EQ(away.engine.counts().pair_events(), 0);
}

TEST_P(TwoBodyEngine, GrazingPassesAcrossPeriodicBoundaries) {
  // A pair meeting across the periodic boundary (x = 19.5 and x = 0.5 are 1 apart through it).
  TwoBody across(GetParam(), 0.0, 1.0, {18.0, 5, 5, 1.0, 5.999, 5}, {0.5, 0, 0, -0.5, 0, 0});
  across.run_to(4.0);
  EXPECT_EQ(across.engine.counts().core, 1);  // impact parameter 0.999 < 1
  TwoBody miss(GetParam(), 0.0, 1.0, {18.0, 5, 5, 1.0, 6.001, 5}, {0.5, 0, 0, -0.5, 0, 0});
  miss.run_to(4.0);
  EXPECT_EQ(miss.engine.counts().core, 0);
  if (GetParam() > 0.0)
    EXPECT_GT(miss.engine.counts().list_updates, 0);
  else
    EXPECT_GT(miss.engine.counts().cell_crossing, 0);
}

TEST_P(TwoBodyEngine, PairSkimmingTheRimOfAWellKeepsMovingInTime) {
  // A bound pair one ulp inside the rim, moving tangentially: it meets the rim at an angle of
  // ~1e-8 rad, where reversing v_n ~ 1e-8 |v| (and later ~1e-17 |v|) is lost in round-off and
  // exact whispering-gallery bounces would need ~1e7 events per unit time. Grazing bounces are
  // reflected at the minimum angle grazing_bounce_floor = 1e-5 instead: about
  // |v| / (2 omega 1e-5) = 3.3e4 bounces per unit time, energy and the bound state kept.
  TwoBody pair(GetParam(), -0.1, 1.0, {5, 5, 5, std::nextafter(6.5, 0.0), 5, 5},
               {0, 0.5, 0, 0, -0.5, 0});
  ASSERT_EQ(pair.engine.inside_pairs(), 1);
  const double e0 = pair.engine.kinetic_energy() + pair.engine.potential_energy();
  AdvanceLimits limits;
  limits.true_time = 1.0;
  limits.max_queue_pops = 1000000;
  EXPECT_EQ(pair.engine.advance(limits), AdvanceResult::time_reached);
  EXPECT_GT(pair.engine.counts().bounce, 1000);
  EXPECT_LT(pair.engine.counts().bounce, 100000);
  EXPECT_EQ(pair.engine.counts().escape, 0);
  EXPECT_EQ(pair.engine.counts().core, 0);
  EXPECT_EQ(pair.engine.inside_pairs(), 1);
  EXPECT_NEAR(pair.engine.kinetic_energy() + pair.engine.potential_energy(), e0, 1e-13);
  const auto momentum = pair.engine.total_momentum();
  for (double m : momentum) EXPECT_NEAR(m, 0.0, 1e-15);
  EXPECT_TRUE(pair.engine.check_invariants().ok()) << pair.engine.check_invariants().describe();
}

}  // namespace
}  // namespace freecool::particles
