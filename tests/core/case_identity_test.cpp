// The same-physics check (core/case_identity.hpp): every physics key of a result kind that
// differs is caught and named with both values; the run-control keys are never physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/case_identity.hpp"

namespace freecool {
namespace {

const std::string base_text =
    "[system]\ndimension = 2\nparticles = 400\npacking_fraction = 0.05\nrestitution = 0.9\n"
    "[potential]\nphi = -1e-3\nwidth = 1.5\n[preparation]\nseed = 1\n"
    "equilibration_collisions = 10\n[run]\nstop_tau = 2\ntc = 1e-5\n"
    "[output]\nsamples_per_decade = 10\nsnapshots_tau = [0, 0.5]\n[hydro]\ncells = 16\n";

Case with(const std::string& assignment) { return parse_case(base_text, "case", {assignment}); }

// One changed value per key, each admissible by the schema.
const std::vector<std::pair<std::string, std::string>> changed = {
    {"system.dimension", "3"},
    {"system.particles", "500"},
    {"system.packing_fraction", "0.06"},
    {"system.restitution", "0.8"},
    {"potential.phi", "-2e-3"},
    {"potential.width", "1.4"},
    {"preparation.seed", "2"},
    {"preparation.equilibration_collisions", "11"},
    {"run.tc", "0"},
    {"run.tc_units", "\"time\""},
    {"run.tc_speed", "0.5"},
    {"run.elastic_speed", "1e-3"},
    {"output.samples_per_decade", "5"},
    {"output.first_tau", "0.02"},
    {"output.elastic_samples", "7"},
    {"output.snapshots_tau", "[0, 1]"},
    {"hydro.cells", "32"},
    {"hydro.initial", "\"homogeneous\""},
    {"hydro.perturbation", "0.01"},
    {"hydro.mode", "\"density\""},
    {"hydro.initial_file", "\"elsewhere.h5\""},
    {"hydro.transport", "\"garzo-dufty\""},
    {"hydro.cfl", "0.3"},
};

const std::vector<std::string> run_control = {
    "run.stop_tau=3", "run.stop_collisions_per_particle=50", "run.stop_temperature=1e-3",
    "run.stop_wall_seconds=10", "run.checkpoint_wall_seconds=1"};

bool contains(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

TEST(SamePhysics, EachDifferingPhysicsKeyIsCaughtAndNamedWithBothValues) {
  const Case saved = parse_case(base_text, "case");
  int checked = 0;
  for (ResultKind kind : {ResultKind::particles, ResultKind::hydro}) {
    const auto keys = physics_keys(kind);
    for (const auto& [key, value] : changed) {
      const Case now = with(key + "=" + value);
      const auto differences = physics_differences(saved, now, kind);
      if (!contains(keys, key)) {
        EXPECT_TRUE(differences.empty()) << key;
        EXPECT_NO_THROW(require_same_physics(saved, now, kind, "--resume", "it"));
        continue;
      }
      ++checked;
      ASSERT_EQ(differences.size(), 1u) << key;
      EXPECT_EQ(differences[0].key, key);
      EXPECT_NE(differences[0].saved, differences[0].now);
      try {
        require_same_physics(saved, now, kind, "--resume", "the checkpoint");
        ADD_FAILURE() << "no InputError for " << key;
      } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("--resume: the checkpoint"), std::string::npos) << message;
        EXPECT_NE(message.find(key + " was " + differences[0].saved + ", is now " +
                               differences[0].now),
                  std::string::npos)
            << message;
      }
    }
  }
  EXPECT_EQ(checked, 16 + 14);  // particles: 16 keys; hydro: 7 shared and 7 of [hydro]
}

TEST(SamePhysics, TheParticleAndHydroKeySets) {
  const auto particles = physics_keys(ResultKind::particles);
  const auto hydro = physics_keys(ResultKind::hydro);
  for (const char* key : {"system.dimension", "system.particles", "system.packing_fraction",
                          "system.restitution", "potential.phi", "potential.width",
                          "preparation.seed"}) {
    EXPECT_TRUE(contains(particles, key)) << key;
    EXPECT_TRUE(contains(hydro, key)) << key;
  }
  EXPECT_TRUE(contains(particles, "output.snapshots_tau"));
  EXPECT_FALSE(contains(hydro, "output.snapshots_tau"));  // the hydro continues on any clock
  EXPECT_TRUE(contains(hydro, "hydro.initial_file"));
  EXPECT_FALSE(contains(particles, "hydro.cells"));
}

TEST(SamePhysics, RunControlKeysAreNotPhysics) {
  const Case saved = parse_case(base_text, "case");
  for (const auto& assignment : run_control) {
    const Case now = with(assignment);
    for (ResultKind kind : {ResultKind::particles, ResultKind::hydro}) {
      EXPECT_TRUE(physics_differences(saved, now, kind).empty()) << assignment;
      const auto key = assignment.substr(0, assignment.find('='));
      EXPECT_FALSE(contains(physics_keys(kind), key)) << key;
    }
  }
}

TEST(SamePhysics, SnapshotTimesCompareAsASet) {
  const Case saved = parse_case(base_text, "case");
  EXPECT_TRUE(physics_differences(saved, with("output.snapshots_tau=[0.5, 0, 0.5]"),
                                  ResultKind::particles)
                  .empty());
}

TEST(SamePhysics, SeveralDifferencesAreAllNamed) {
  const Case saved = parse_case(base_text, "case");
  const Case now = parse_case(base_text, "case", {"system.restitution=0.8", "potential.phi=0"});
  const auto differences = physics_differences(saved, now, ResultKind::particles);
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_EQ(differences[0].key, "system.restitution");
  EXPECT_EQ(differences[0].saved, "0.9");
  EXPECT_EQ(differences[0].now, "0.8");
  EXPECT_EQ(differences[1].key, "potential.phi");
}

}  // namespace
}  // namespace freecool
