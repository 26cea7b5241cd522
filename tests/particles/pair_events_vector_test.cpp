// The vector prediction (pair_events_vector.hpp) against the scalar predict_pair, lane by lane:
// random relative states of 2D and 3D pairs cover every branch (core hit and contact, capture
// inward, escape outward approaching / separating / past the rim, miss, resting), with and
// without a step; every lane must give predict_pair's kind and delay bit for bit, or be marked
// for predict_pair itself exactly on the branch left to it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "particles/pair_events.hpp"
#include "particles/pair_events_vector.hpp"

namespace freecool::particles {
namespace {

constexpr double width = 1.5, width2 = width * width;

struct RelativeState {
  double r2, approach, speed2;
  bool inside;
};

// predict_pair's branch for a state, from the event's definition (independent of both codes).
std::string branch(const RelativeState& s, bool has_step) {
  if (s.speed2 <= 0.0) return "resting";
  const double disc_core = s.approach * s.approach - s.speed2 * (s.r2 - 1.0);
  if (!has_step || s.inside) {
    if (s.approach < 0.0 && disc_core > 0.0) return s.r2 <= 1.0 ? "core contact" : "core";
    if (!has_step) return "miss";
    if (s.approach >= 0.0) return s.r2 >= width2 ? "outward past the rim" : "outward separating";
    return "outward approaching";
  }
  const double disc_in = s.approach * s.approach - s.speed2 * (s.r2 - width2);
  if (s.approach < 0.0 && disc_in > 0.0) return s.r2 <= width2 ? "inward contact" : "inward";
  return "miss";
}

// A pair of D-dimensional particles: |r| around the core and the step, Gaussian relative
// velocities (at times zero), the step state from |r| with flips near the rim (round-off).
template <int D>
RelativeState random_state(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  std::array<double, D> r, v;
  double norm2 = 0.0;
  for (int d = 0; d < D; ++d) {
    r[d] = normal(random);
    norm2 += r[d] * r[d];
  }
  const double u = uniform(random);
  const double distance = u < 0.1 ? 0.999 + 0.002 * uniform(random)
                        : u < 0.3 ? width + 2e-3 * (uniform(random) - 0.5)
                                  : 0.98 + 1.5 * uniform(random);
  const bool resting = uniform(random) < 0.03;
  RelativeState s{0.0, 0.0, 0.0, false};
  for (int d = 0; d < D; ++d) {
    r[d] *= distance / std::sqrt(norm2);
    v[d] = resting ? 0.0 : normal(random);
    s.r2 += r[d] * r[d];
    s.approach += r[d] * v[d];
    s.speed2 += v[d] * v[d];
  }
  s.inside = s.r2 < width2;
  if (std::abs(distance - width) < 2e-3 && uniform(random) < 0.5) s.inside = !s.inside;
  return s;
}

template <int D>
void check_lanes_against_scalar(bool has_step) {
  std::mt19937_64 random(has_step ? 11 + D : 23 + D);
  std::map<std::string, int> seen;
  for (int block = 0; block < 4000; ++block) {
    RelativeState state[pair_lanes];
    LaneDoubles r2, approach, speed2;
    LaneMask inside;
    for (int l = 0; l < pair_lanes; ++l) {
      state[l] = random_state<D>(random);
      r2[l] = state[l].r2;
      approach[l] = state[l].approach;
      speed2[l] = state[l].speed2;
      inside[l] = state[l].inside ? -1 : 0;
    }
    const LanePredictions predicted =
        predict_pair_lanes(r2, approach, speed2, inside, has_step, width2);
    for (int l = 0; l < pair_lanes; ++l) {
      const RelativeState& s = state[l];
      const std::string name = branch(s, has_step);
      ++seen[name];
      const PairPrediction expected =
          predict_pair(s.r2, s.approach, s.speed2, s.inside, has_step, width2);
      const bool scalar = (predicted.scalar[l] & 1) != 0;
      ASSERT_EQ(scalar, name == "outward past the rim") << name << " lane " << l;
      if (scalar) continue;
      const PairPrediction got = predicted.lane(l);
      ASSERT_EQ(int(got.kind), int(expected.kind)) << name << " lane " << l;
      if (expected.kind != PairEventKind::none) {
        ASSERT_EQ(got.delay, expected.delay) << name << " lane " << l << " r2 " << s.r2;
      }
    }
  }
  std::vector<std::string> branches = {"resting", "core", "core contact", "miss"};
  if (has_step)
    for (const char* b : {"outward past the rim", "outward separating", "outward approaching",
                          "inward", "inward contact"})
      branches.push_back(b);
  for (const auto& b : branches) EXPECT_GT(seen[b], 0) << "branch never met: " << b;
}

TEST(PairEventsVector, HardDisksMatchPredictPairLaneByLane) { check_lanes_against_scalar<2>(false); }
TEST(PairEventsVector, HardSpheresMatchPredictPairLaneByLane) { check_lanes_against_scalar<3>(false); }
TEST(PairEventsVector, SteppedDisksMatchPredictPairLaneByLane) { check_lanes_against_scalar<2>(true); }
TEST(PairEventsVector, SteppedSpheresMatchPredictPairLaneByLane) { check_lanes_against_scalar<3>(true); }

TEST(PairEventsVector, LaneBitsAndSquareRoots) {
  LaneDoubles x;
  for (int l = 0; l < pair_lanes; ++l) x[l] = 2.0 + l;
  LaneDoubles root = x;
  vector_sqrt(root);
  for (int l = 0; l < pair_lanes; ++l) EXPECT_EQ(root[l], std::sqrt(x[l]));
  const LaneMask above = x > 2.5;  // every lane but the first
  EXPECT_EQ(lane_bits(above), (1u << pair_lanes) - 2u);
  const LaneMask three = x == 3.0;
  EXPECT_EQ(lane_bits(three), 2u);
}

}  // namespace
}  // namespace freecool::particles
