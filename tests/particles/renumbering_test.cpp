// Renumbering along the cells in Z order (engine_layout.cpp, systems of N >= 16384, at each
// maintenance step) is a permutation that keeps every particle's identity: a lattice of
// particles moving with one common velocity never collides, only crosses cells, so after
// the renumbering each particle must still be at x0 + v t in its input slot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "particles/engine.hpp"
#include "particles/layout_policy.hpp"

namespace freecool::particles {
namespace {

TEST(Renumbering, EveryParticleKeepsItsInputSlot) {
  constexpr int per_side = 150;
  constexpr std::int64_t count = std::int64_t(per_side) * per_side;
  static_assert(count >= reorder_threshold);
  EngineParameters p;
  p.box_side = 600.0;
  p.neighbour_skin = 0.0;  // cells
  const double spacing = p.box_side / per_side, vx = 1.0, vy = 0.375;
  std::vector<double> x, v;
  for (int j = 0; j < per_side; ++j)
    for (int i = 0; i < per_side; ++i) {
      x.insert(x.end(), {(i + 0.5) * spacing, (j + 0.5) * spacing});
      v.insert(v.end(), {vx, vy});
    }
  Engine<2> engine(p, x, v);
  // One maintenance step (renumbering) is due after max(8 N, 65536) queue pops.
  AdvanceLimits limits;
  limits.max_queue_pops = 8 * count + 10000;
  ASSERT_EQ(engine.advance(limits), AdvanceResult::budget_spent);
  EXPECT_EQ(engine.counts().pair_events(), 0);
  EXPECT_GT(engine.counts().cell_crossing, 8 * count);
  const double t = engine.current_time();
  std::vector<double> now;
  engine.positions_at(t, now);
  ASSERT_EQ(now.size(), x.size());
  for (std::int64_t k = 0; k < count; ++k) {
    const double velocity[2] = {vx, vy};
    for (int d = 0; d < 2; ++d) {
      double expected = std::fmod(x[2 * k + d] + velocity[d] * t, p.box_side);
      double gap = std::abs(now[2 * k + d] - expected);
      gap = std::min(gap, p.box_side - gap);
      ASSERT_LT(gap, 1e-8) << "particle " << k << " axis " << d;
    }
  }
  std::vector<double> velocities;
  engine.velocities(velocities);
  for (std::int64_t k = 0; k < count; ++k) {
    ASSERT_EQ(velocities[2 * k], vx);
    ASSERT_EQ(velocities[2 * k + 1], vy);
  }
  EXPECT_TRUE(engine.check_invariants().ok()) << engine.check_invariants().describe();
}

}  // namespace
}  // namespace freecool::particles
