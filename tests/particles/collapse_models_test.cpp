// The treatments of inelastic collapse beyond the plain TC model (physics.md, "Inelastic
// collapse"): the TC time counted in mean collision times (tc_true = tc t_E(1) / sqrt(T_g)),
// the TC model restricted to slow collisions (tc_speed), and the slow-collision cut
// (elastic_speed). Each decision is checked against a closed-form state: disks on one line,
// head-on, with two spectators that set T_g and never collide.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "particles/engine.hpp"

namespace freecool::particles {
namespace {

constexpr double box = 100.0;
constexpr double restitution = 0.5;
constexpr double spectator_speed = 1.0;  // two spectators along x at y = 20 and y = 80

// Disks at (x_k, 50) with velocities (u_k, 0), plus the spectators.
Engine<2> line_engine(const EngineParameters& physics, const std::vector<double>& x,
                      const std::vector<double>& u) {
  std::vector<double> positions, velocities;
  for (std::size_t k = 0; k < x.size(); ++k) {
    positions.insert(positions.end(), {x[k], 50.0});
    velocities.insert(velocities.end(), {u[k], 0.0});
  }
  positions.insert(positions.end(), {50.0, 20.0, 50.0, 80.0});
  velocities.insert(velocities.end(), {spectator_speed, 0.0, -spectator_speed, 0.0});
  EngineParameters p = physics;
  p.box_side = box;
  p.restitution = restitution;
  return Engine<2>(p, positions, velocities);
}

// T_g = sum v^2 / (D N) (m = 1).
double temperature(const std::vector<double>& u) {
  double sum = 2.0 * spectator_speed * spectator_speed;
  for (double v : u) sum += v * v;
  return sum / (2.0 * double(u.size() + 2));
}

std::int64_t made_elastic_after(const EngineParameters& physics, const std::vector<double>& x,
                                const std::vector<double>& u, double until) {
  Engine<2> engine = line_engine(physics, x, u);
  AdvanceLimits limits;
  limits.true_time = until;
  engine.advance(limits);
  return engine.counts().made_elastic;
}

// One head-on pair, approaching at v_n = 2 a: elastic iff 2 a < elastic_speed sqrt(T_g).
TEST(SlowCollisionCut, MakesACollisionElasticBelowItsSpeed) {
  const std::vector<double> x = {10.0, 12.0}, u = {0.1, -0.1};
  const double ratio = 0.2 / std::sqrt(temperature(u));  // v_n / sqrt(T_g)
  EngineParameters p;
  p.elastic_speed = 1.02 * ratio;
  EXPECT_EQ(made_elastic_after(p, x, u, 20.0), 1);
  p.elastic_speed = 0.98 * ratio;
  EXPECT_EQ(made_elastic_after(p, x, u, 20.0), 0);
  // The collision happened (at t = (2 - 1) / 0.2 = 5) in both cases.
  Engine<2> engine = line_engine(p, x, u);
  AdvanceLimits limits;
  limits.true_time = 20.0;
  engine.advance(limits);
  EXPECT_EQ(engine.counts().core, 1);
}

// Three disks: A (moving at 1) hits B at t1 = 1; B leaves at (1 + r) / 2 and hits C, a gap g
// further, at t2 = t1 + g / ((1 + r) / 2), with v_n = (1 + r) / 2. At t2, B's previous core
// collision is t2 - t1 ago, and T_g is that of the velocities after the first collision.
struct ThreeDisks {
  double gap = 0.05;
  std::vector<double> x = {10.0, 12.0, 13.0 + gap}, u = {1.0, 0.0, 0.0};
  double q = 0.5 * (1.0 + restitution);
  double since = gap / q;                                      // t2 - t1
  std::vector<double> after_first = {(1.0 - q) * 1.0, q, 0.0};  // A, B, C after t1
  double second_speed = q;                                     // v_n at t2
  double until = 1.0 + since + 0.5;
};

TEST(TcModel, InCollisionTimesUsesTheCurrentTemperature) {
  const ThreeDisks s;
  const double unit = 2.5;  // t_E at T_g = 1, as preparation takes from Enskog
  // Elastic iff since < tc unit / sqrt(T_g(t2)).
  const double critical = s.since * std::sqrt(temperature(s.after_first)) / unit;
  EngineParameters p;
  p.collision_time_unit = unit;
  p.tc = 1.03 * critical;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 1);
  p.tc = 0.97 * critical;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 0);
  // In true time units the same tc is compared with `since` directly.
  p.collision_time_unit = 0.0;
  p.tc = 1.03 * s.since;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 1);
  p.tc = 0.97 * s.since;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 0);
}

TEST(TcModel, RestrictedToSlowCollisionsSparesFastOnes) {
  const ThreeDisks s;
  EngineParameters p;
  // The TC condition holds at t2; A's later, slower collision with B (at t2 + 2 (t2 - t1)) is
  // outside it.
  p.tc = 1.5 * s.since;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 1);
  const double ratio = s.second_speed / std::sqrt(temperature(s.after_first));
  p.tc_speed = 0.97 * ratio;  // the collision is too fast for the TC model
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 0);
  p.tc_speed = 1.03 * ratio;
  EXPECT_EQ(made_elastic_after(p, s.x, s.u, s.until), 1);
}

// The regulariser in collision times is invariant under v -> lambda v (t -> t / lambda): a
// copy with velocities scaled by 2^-7 (exact in floating point) makes the same decisions until
// the engine first rescales it; with a true-time tc the same copy does not.
std::vector<double> dense_positions(int per_side, double spacing) {
  std::vector<double> x;
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j) x.insert(x.end(), {(i + 0.5) * spacing, (j + 0.5) * spacing});
  return x;
}

EventCounts counts_after(const EngineParameters& p, const std::vector<double>& x,
                         std::vector<double> v, double scale, std::int64_t pops) {
  for (double& c : v) c *= scale;
  Engine<2> engine(p, x, v);
  AdvanceLimits limits;
  limits.max_queue_pops = pops;
  engine.advance(limits);
  return engine.counts();
}

TEST(TcModel, InCollisionTimesIsScaleFree) {
  const int side = 20;
  const double spacing = 1.6;
  const std::vector<double> x = dense_positions(side, spacing);
  std::vector<double> v(x.size());
  std::uint64_t state = 12345;
  for (double& c : v) {  // a fixed pseudo-random set of velocities (LCG), mean zero is not needed
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    c = double(state >> 11) * 0x1.0p-53 - 0.5;
  }
  EngineParameters p;
  p.box_side = side * spacing;
  p.restitution = 0.3;
  p.tc = 0.05;
  p.collision_time_unit = 1.0;
  const std::int64_t pops = 40000;  // below the first maintenance (2^16 queue operations)
  const EventCounts a = counts_after(p, x, v, 1.0, pops);
  const EventCounts b = counts_after(p, x, v, 0x1.0p-7, pops);
  ASSERT_GT(a.made_elastic, 100);
  EXPECT_EQ(a.core, b.core);
  EXPECT_EQ(a.made_elastic, b.made_elastic);
  p.collision_time_unit = 0.0;  // true time: the slow copy sees tc as 2^7 times shorter
  const EventCounts c = counts_after(p, x, v, 1.0, pops);
  const EventCounts d = counts_after(p, x, v, 0x1.0p-7, pops);
  EXPECT_NE(c.made_elastic, d.made_elastic);
}

}  // namespace
}  // namespace freecool::particles
