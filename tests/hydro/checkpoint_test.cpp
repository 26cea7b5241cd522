// The hydro checkpoint of hydro/checkpoint.hpp:
//  - every named scalar, the state, the time series and the snapshots come back as written
//    (each scalar a distinct value, so a dropped or swapped attribute fails);
//  - reading refuses a missing file, a checkpoint of other physics and one of another grid;
//  - the hydro's physics keys (core/case_identity.hpp) ignore run.* and output.* keys and
//    see each physics key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/case_identity.hpp"
#include "hydro/checkpoint.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

namespace fs = std::filesystem;

fs::path scratch_file(const std::string& name) {
  const auto directory =
      fs::temp_directory_path() / ("freecool_hydro_checkpoint_" + std::to_string(getpid()));
  fs::create_directories(directory);
  return directory / name;
}

// Two rows with a distinct value in every slot of every column.
Timeseries two_rows() {
  Timeseries s;
  double value = 0.5;
  for (const auto& field : timeseries_fields().fields()) {
    auto& values = s.*std::get<std::vector<double> Timeseries::*>(field.column);
    for (std::size_t i = 0; i < 2 * field.width; ++i) values.push_back(value += 0.25);
  }
  return s;
}

Snapshot small_snapshot() {
  Snapshot snapshot;
  snapshot.index = 3;
  snapshot.time = 1.5;
  snapshot.tau = 0.75;
  snapshot.fields.cells = {4, 4, 1};
  snapshot.fields.dimension = 2;
  for (int c = 0; c < 16; ++c) {
    snapshot.fields.packing_fraction.push_back(0.05 + 0.001 * c);
    snapshot.fields.velocity.push_back(0.01 * c);
    snapshot.fields.velocity.push_back(-0.02 * c);
    snapshot.fields.granular_temperature.push_back(1.0 + 0.1 * c);
  }
  return snapshot;
}

TEST(HydroCheckpoint, EveryNamedFieldRoundTrips) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  CheckpointScalars scalars;
  scalars.time = 1.25;
  scalars.steps = 7;
  scalars.rejected_steps = 3;
  scalars.energy_dissipated = 0.5;
  scalars.sink_total = 0.375;
  scalars.collisions_per_particle = 2.5;
  scalars.next_target = 11;
  scalars.snapshot_counter = 4;
  scalars.wall_seconds = 9.75;
  std::vector<double> state(16 * 4);
  for (std::size_t i = 0; i < state.size(); ++i) state[i] = 0.125 * double(i) - 3.0;
  const Timeseries series = two_rows();
  const std::vector<Snapshot> snapshots{small_snapshot()};
  const auto path = scratch_file("roundtrip.h5");
  write_checkpoint(path, run_case.text, {4, 4, 1}, scalars, state, series, snapshots);

  const Checkpoint read = read_checkpoint(path, run_case, {4, 4, 1});
  const CheckpointScalars& s = read.scalars;
  EXPECT_EQ(s.time, 1.25);
  EXPECT_EQ(s.steps, 7);
  EXPECT_EQ(s.rejected_steps, 3);
  EXPECT_EQ(s.energy_dissipated, 0.5);
  EXPECT_EQ(s.sink_total, 0.375);
  EXPECT_EQ(s.collisions_per_particle, 2.5);
  EXPECT_EQ(s.next_target, 11);
  EXPECT_EQ(s.snapshot_counter, 4);
  EXPECT_EQ(s.wall_seconds, 9.75);
  EXPECT_EQ(read.state, state);
  for (const auto& field : timeseries_fields().fields()) {
    const auto member = std::get<std::vector<double> Timeseries::*>(field.column);
    EXPECT_EQ(read.series.*member, series.*member) << field.name;
  }
  ASSERT_EQ(read.snapshots.size(), 1u);
  EXPECT_EQ(read.snapshots[0].index, 3);
  EXPECT_EQ(read.snapshots[0].time, 1.5);
  EXPECT_EQ(read.snapshots[0].tau, 0.75);
  EXPECT_EQ(read.snapshots[0].fields.packing_fraction, snapshots[0].fields.packing_fraction);
  EXPECT_EQ(read.snapshots[0].fields.velocity, snapshots[0].fields.velocity);
  EXPECT_EQ(read.snapshots[0].fields.granular_temperature,
            snapshots[0].fields.granular_temperature);
  fs::remove_all(path.parent_path());
}

TEST(HydroCheckpoint, RefusesMissingFileOtherPhysicsAndOtherGrid) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  const auto path = scratch_file("refuse.h5");
  EXPECT_THROW(read_checkpoint(path, run_case, {4, 4, 1}), InputError);
  write_checkpoint(path, run_case.text, {4, 4, 1}, {}, std::vector<double>(64, 1.0), {}, {});
  EXPECT_NO_THROW(read_checkpoint(path, run_case, {4, 4, 1}));
  EXPECT_THROW(read_checkpoint(path, testing::make_case({"hydro.cells=4", "system.restitution=0.8"}),
                               {4, 4, 1}),
               InputError);
  EXPECT_THROW(read_checkpoint(path, run_case, {8, 4, 1}), InputError);
  fs::remove_all(path.parent_path());
}

TEST(HydroCheckpoint, SamePhysicsIgnoresRunAndOutputKeysOnly) {
  const Case base = testing::make_case({});
  for (const std::string key : {"run.stop_tau=5", "run.stop_wall_seconds=10",
                                "run.checkpoint_wall_seconds=3", "output.samples_per_decade=4",
                                "output.first_tau=0.1"})
    EXPECT_TRUE(physics_differences(base, testing::make_case({key}), ResultKind::hydro).empty())
        << key;
  for (const std::string key :
       {"system.dimension=3", "system.particles=6000", "system.packing_fraction=0.06",
        "hydro.mode=density", "hydro.initial_file=\"fields.h5\"",
        "system.restitution=0.8", "potential.phi=0.01", "potential.width=1.2",
        "preparation.seed=9", "hydro.cells=16", "hydro.initial=random",
        "hydro.perturbation=0.01", "hydro.cfl=0.3", "hydro.transport=garzo-dufty"})
    EXPECT_FALSE(physics_differences(base, testing::make_case({key}), ResultKind::hydro).empty())
        << key;
}

}  // namespace
}  // namespace freecool::hydro
