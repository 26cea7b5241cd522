// Neighbour lists (Verlet lists on anchors, particles/engine.hpp) and the automatic layout that
// switches between cells and lists when a cooling run clusters: no pair is ever missed (no
// overlap, every pair within range listed, the step state right), energy is accounted for
// exactly (dissipated = loss of kinetic + potential energy), and a saved engine continues bit
// for bit, also across a change of layout.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "helpers.hpp"

namespace freecool::particles {
namespace {

using testing::make_case;

// Strongly inelastic disks with a well cluster within a few collisions per particle, so a
// scan of the (dilute-sized) cells soon meets many candidates.
Case clustering_case() { return make_case(2, 2000, 0.1, 0.6, -0.2, 1.5, 5.0, 5); }

double total_energy(const Engine<2>& e) { return e.kinetic_energy() + e.potential_energy(); }

TEST(AutomaticLayout, AClusteringRunSwitchesToListsAndKeepsEveryInvariant) {
  const Case c = clustering_case();
  auto engine = prepare_engine<2>(c);
  ASSERT_FALSE(engine.uses_neighbour_lists());  // a dilute gas starts on cells
  const double e0 = total_energy(engine);
  bool switched_to_lists = false;
  for (int block = 0; block < 40; ++block) {
    AdvanceLimits limits;
    limits.core_collisions = engine.counts().core + 10 * 2000;
    engine.advance(limits);
    switched_to_lists = switched_to_lists || engine.uses_neighbour_lists();
    const auto report = engine.check_invariants();
    ASSERT_TRUE(report.ok()) << "block " << block << ": " << report.describe();
    // Energy: what was dissipated is exactly what the system lost.
    EXPECT_NEAR((e0 - total_energy(engine)) / e0, engine.energy_dissipated() / e0, 1e-9);
  }
  EXPECT_TRUE(switched_to_lists);
  EXPECT_GE(engine.counts().layout_switches, 1);
  EXPECT_GT(engine.counts().list_updates, 0);
  EXPECT_LT(engine.granular_temperature(), 0.05);  // it really cooled and clustered
  std::cout << "layout switches " << engine.counts().layout_switches << ", list updates "
            << engine.counts().list_updates << ", T " << engine.granular_temperature() << "\n";
}

template <int D>
void expect_same_state(const Engine<D>& a, const Engine<D>& b) {
  std::vector<double> xa, xb, va, vb;
  a.positions_at(a.current_time(), xa);
  b.positions_at(b.current_time(), xb);
  a.velocities(va);
  b.velocities(vb);
  EXPECT_EQ(a.current_time(), b.current_time());
  EXPECT_EQ(xa, xb);
  EXPECT_EQ(va, vb);
  EXPECT_EQ(a.counts().core, b.counts().core);
  EXPECT_EQ(a.counts().list_updates, b.counts().list_updates);
  EXPECT_EQ(a.counts().layout_switches, b.counts().layout_switches);
}

// Runs the engine to `first` core collisions, copies it through its checkpoint serialisation,
// runs both to `then` and expects the same state; returns the restored copy.
template <int D>
Engine<D> continue_through_checkpoint(Engine<D>& engine, const Case& c, std::int64_t first,
                                      std::int64_t then) {
  AdvanceLimits limits;
  limits.core_collisions = first;
  engine.advance(limits);
  BinaryWriter writer;
  engine.save(writer);
  BinaryReader reader(writer.bytes());
  Engine<D> restored(engine_parameters(c), reader);
  limits.core_collisions = then;
  engine.advance(limits);
  restored.advance(limits);
  expect_same_state(engine, restored);
  return restored;
}

TEST(AutomaticLayout, ASavedEngineContinuesBitForBitAcrossLayoutSwitches) {
  const Case c = clustering_case();
  auto engine = prepare_engine<2>(c);
  AdvanceLimits limits;
  limits.core_collisions = 2 * 2000;
  engine.advance(limits);
  ASSERT_EQ(engine.counts().layout_switches, 0);  // saved on cells...
  continue_through_checkpoint(engine, c, 2 * 2000, 300 * 2000);
  EXPECT_GE(engine.counts().layout_switches, 1);  // ...continued across a switch
}

// A search meets the particles within the interaction range, so the layout follows the packing
// fraction of range spheres, nu omega^D: at 3D nu = 0.1 hard spheres stay on cells (0.1 < 0.25),
// while a well of width 3 (nu omega^3 = 2.7) or 1.5 (0.34) is on lists from the start.
TEST(AutomaticLayout, TheInteractionRangeSetsTheLayout) {
  const auto lists = [](double phi, double width) {
    return prepare_engine<3>(make_case(3, 1000, 0.1, 1.0, phi, width, 5.0, 9, ""))
        .uses_neighbour_lists();
  };
  EXPECT_FALSE(lists(0.0, 1.5));  // no step: the range is the core
  EXPECT_TRUE(lists(-0.1, 3.0));
  EXPECT_TRUE(lists(+0.1, 1.5));
  EXPECT_FALSE(lists(-0.1, 1.1));  // 0.1 x 1.331 = 0.13
}

// A wide well in a dense gas: each particle has tens of partners inside its step, so the list
// scans mark them (pair_search.hpp) instead of comparing. Elastic: energy is conserved, and the
// checker finds every pair's step state right and no overlap.
TEST(NeighbourLists, AWideWellWithTensOfPartnersKeepsEveryInvariant) {
  const Case c = make_case(3, 1000, 0.1, 1.0, -0.3, 3.0, 5.0, 9, "");
  auto engine = prepare_engine<3>(c);
  ASSERT_TRUE(engine.uses_neighbour_lists());
  const double e0 = engine.kinetic_energy() + engine.potential_energy();
  for (int block = 0; block < 5; ++block) {
    AdvanceLimits limits;
    limits.core_collisions = engine.counts().core + 2 * 1000;
    engine.advance(limits);
    const auto report = engine.check_invariants();
    ASSERT_TRUE(report.ok()) << "block " << block << ": " << report.describe();
  }
  const double e = engine.kinetic_energy() + engine.potential_energy();
  EXPECT_LT(std::abs(e - e0) / std::abs(e0), 1e-9);
  EXPECT_GT(engine.counts().capture, 10 * 1000);  // the step was really exercised
}

TEST(NeighbourLists, ASavedDenseEngineContinuesBitForBit) {
  const Case c = make_case(3, 1000, 0.45, 0.9, 0.0, 1.5, 5.0, 9, "");
  auto engine = prepare_engine<3>(c);
  ASSERT_TRUE(engine.uses_neighbour_lists());  // automatic at this density
  const auto restored = continue_through_checkpoint(engine, c, 5 * 1000, 40 * 1000);
  const auto report = restored.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
}

}  // namespace
}  // namespace freecool::particles
