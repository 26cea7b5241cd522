// The hydro checkpoint of hydro/checkpoint.hpp:
//  - every named scalar and the state come back as written (each scalar a distinct value,
//    so a dropped or swapped attribute fails);
//  - reading refuses a missing file, a checkpoint of other physics and one of another grid;
//  - a checkpoint with a flipped bit anywhere, or cut short, is refused as "corrupt
//    checkpoint FILE" (InputError), never read, never a crash;
//  - the hydro's physics keys (core/case_identity.hpp) ignore run.* and output.* keys and
//    see each physics key.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <cstring>
#include <fstream>
#include <iterator>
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

TEST(HydroCheckpoint, EveryNamedFieldRoundTrips) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  CheckpointScalars scalars;
  scalars.time = 1.25;
  scalars.steps = 7;
  scalars.rejected_steps = 3;
  scalars.energy_dissipated = 0.5;
  scalars.sink_total = 0.375;
  scalars.collisions_per_particle = 2.5;
  scalars.step_shrink = 0.625;
  scalars.next_target = 11;
  scalars.snapshot_counter = 4;
  scalars.wall_seconds = 9.75;
  scalars.samples = 13;
  std::vector<double> state(16 * 5);  // 4 x 4 cells, D + 3 = 5 dofs
  for (std::size_t i = 0; i < state.size(); ++i) state[i] = 0.125 * double(i) - 3.0;
  const auto path = scratch_file("roundtrip.h5");
  write_checkpoint(path, run_case.text, h5::GridBlock::whole({4, 4, 1}), 5, scalars, state);

  const Checkpoint read = read_checkpoint(path, run_case, {4, 4, 1});
  const CheckpointScalars& s = read.scalars;
  EXPECT_EQ(s.time, 1.25);
  EXPECT_EQ(s.steps, 7);
  EXPECT_EQ(s.rejected_steps, 3);
  EXPECT_EQ(s.energy_dissipated, 0.5);
  EXPECT_EQ(s.sink_total, 0.375);
  EXPECT_EQ(s.collisions_per_particle, 2.5);
  EXPECT_EQ(s.step_shrink, 0.625);
  EXPECT_EQ(s.next_target, 11);
  EXPECT_EQ(s.snapshot_counter, 4);
  EXPECT_EQ(s.wall_seconds, 9.75);
  EXPECT_EQ(s.samples, 13);
  EXPECT_EQ(read.state, state);
  fs::remove_all(path.parent_path());
}

TEST(HydroCheckpoint, RefusesMissingFileOtherPhysicsAndOtherGrid) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  const auto path = scratch_file("refuse.h5");
  EXPECT_THROW(read_checkpoint(path, run_case, {4, 4, 1}), InputError);
  write_checkpoint(path, run_case.text, h5::GridBlock::whole({4, 4, 1}), 5, {}, std::vector<double>(16 * 5, 1.0));
  EXPECT_NO_THROW(read_checkpoint(path, run_case, {4, 4, 1}));
  EXPECT_THROW(read_checkpoint(path, testing::make_case({"hydro.cells=4", "system.restitution=0.8"}),
                               {4, 4, 1}),
               InputError);
  EXPECT_THROW(read_checkpoint(path, run_case, {8, 4, 1}), InputError);
  fs::remove_all(path.parent_path());
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Outcomes of reading a damaged checkpoint, decided in a child process (so that a crash or a
// hang of the reader is an outcome too, not the end of the test).
enum Outcome { same = 0, refused_as_corrupt = 3, other_error = 4, different = 5 };  // or 100 + signal

int read_in_child(const fs::path& path, const Case& run_case, const Checkpoint& original) {
  const pid_t child = fork();
  if (child == 0) {
    alarm(20);
    try {
      const Checkpoint read = read_checkpoint(path, run_case, {4, 4, 1});
      const bool equal = read.state == original.state &&
                         std::memcmp(&read.scalars, &original.scalars, sizeof read.scalars) == 0;
      _exit(equal ? same : different);
    } catch (const InputError& error) {
      const std::string message = error.what();
      _exit(message.find("corrupt checkpoint " + path.string()) != std::string::npos
                ? refused_as_corrupt
                : other_error);
    } catch (...) {
      _exit(other_error);
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(HydroCheckpoint, CorruptOrTruncatedCheckpointIsRefusedNeverRead) {
  const Case run_case = testing::make_case({"hydro.cells=4"});
  CheckpointScalars scalars;
  scalars.time = 0.75;
  scalars.steps = 40;
  scalars.samples = 6;
  scalars.snapshot_counter = 2;
  std::vector<double> state(16 * 5);  // 4 x 4 cells, D + 3 = 5 dofs
  for (std::size_t i = 0; i < state.size(); ++i) state[i] = 1.0 + 0.01 * double(i);
  const auto path = scratch_file("corrupt.h5");
  write_checkpoint(path, run_case.text, h5::GridBlock::whole({4, 4, 1}), 5, scalars, state);
  const Checkpoint original = read_checkpoint(path, run_case, {4, 4, 1});
  const std::string bytes = read_bytes(path);
  ASSERT_GT(bytes.size(), 1000u);

  // One flipped bit per trial, at every 17th byte (bit 0..7 in turn), the seal included:
  // each is refused before HDF5 reads the file (an HDF5 reader crashes or hangs on some).
  for (std::size_t at = 0; at < bytes.size(); at += 17) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ (1 << (at % 8)));
    write_bytes(path, damaged);
    EXPECT_EQ(read_in_child(path, run_case, original), refused_as_corrupt)
        << "bit " << at % 8 << " of byte " << at << " of " << bytes.size();
  }
  // Every byte of the stored state, and the last byte.
  const auto state_bytes = std::string(reinterpret_cast<const char*>(state.data()),
                                       state.size() * sizeof(double));
  const auto state_at = bytes.find(state_bytes);
  ASSERT_NE(state_at, std::string::npos);
  for (std::size_t at : {state_at, state_at + state_bytes.size() / 2,
                         state_at + state_bytes.size() - 1, bytes.size() - 1}) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ 0x10);
    write_bytes(path, damaged);
    EXPECT_EQ(read_in_child(path, run_case, original), refused_as_corrupt) << "byte " << at;
  }
  // Cut short anywhere, and empty.
  for (std::size_t length : {std::size_t(0), std::size_t(1), std::size_t(100), bytes.size() / 2,
                             bytes.size() - 1}) {
    write_bytes(path, bytes.substr(0, length));
    EXPECT_EQ(read_in_child(path, run_case, original), refused_as_corrupt) << length << " bytes";
  }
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
