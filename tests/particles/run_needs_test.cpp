// A particle run too large for the machine is refused at load (exit 2) instead of dying with
// bad_alloc or a full disk later: the memory estimate against the available memory (naming
// system.particles), the first checkpoint's estimate against the output folder's free space.
// The estimates are checked against what a real run takes: the engine's own count of its
// bytes and the size of the checkpoint it writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "particles/run.hpp"
#include "particles/run_needs.hpp"
#include "support/command.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

std::string case_text(int dimension, long long particles, double nu) {
  return "[system]\ndimension = " + std::to_string(dimension) + "\nparticles = " +
         std::to_string(particles) + "\npacking_fraction = " + std::to_string(nu) +
         "\nrestitution = 0.9\n[preparation]\nequilibration_collisions = 1\n"
         "[run]\nstop_tau = 0.01\n";
}

fs::path scratch(const std::string& name) {
  const auto dir = freecool::testing::scratch_directory("freecool_run_needs_test") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Sets an environment variable for the life of the object.
struct ScopedEnvironment {
  const char* name;
  ScopedEnvironment(const char* n, const std::string& value) : name(n) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() { ::unsetenv(name); }
};

std::string refusal(const std::string& text, const fs::path& out) {
  try {
    RunOptions options;
    options.progress = false;
    run_particles(parse_case(text, "test"), out, options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(RunNeeds, EstimatesCoverTheEngineAndTheCheckpointOfARealRun) {
  for (int dimension : {2, 3})
    for (double nu : {0.05, 0.3}) {
      const auto out = scratch("real" + std::to_string(dimension) + std::to_string(nu));
      const Case c = parse_case(case_text(dimension, 20000, nu), "test");
      RunOptions options;
      options.progress = false;
      const auto summary = run_particles(c, out, options);
      const RunNeeds needs = estimate_run_needs(c);
      // The engine's own records are a part of the peak, which also holds the checkpoint.
      EXPECT_GT(needs.memory_bytes, summary.bytes_per_particle * 20000.0 +
                                        2.0 * double(fs::file_size(summary.checkpoint_file)));
      const double checkpoint = double(fs::file_size(summary.checkpoint_file));
      EXPECT_NEAR(needs.checkpoint_bytes / checkpoint, 1.0, 0.3) << dimension << "D nu " << nu;
    }
}

TEST(RunNeeds, RunLargerThanTheAvailableMemoryIsRefusedNamingTheEstimate) {
  const ScopedEnvironment memory("FREECOOL_AVAILABLE_MEMORY_BYTES", "16e9");
  const auto out = scratch("memory");
  const auto message = refusal(case_text(3, 100000000, 0.1), out);
  EXPECT_NE(message.find("key 'system.particles' = 100000000"), std::string::npos) << message;
  EXPECT_NE(message.find("about 79.5 GB"), std::string::npos) << message;  // 1e8 x 795 bytes
  EXPECT_NE(message.find("16 GB available"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(out / "particles.h5.partial"));
}

TEST(RunNeeds, OutputFolderWithoutRoomForTheFirstCheckpointIsRefused) {
  const ScopedEnvironment disk("FREECOOL_FREE_DISK_BYTES", "1000");
  const auto out = scratch("disk");
  const auto message = refusal(case_text(2, 10000, 0.1), out);
  EXPECT_NE(message.find("the output folder " + out.string() + " has 1 kB free"),
            std::string::npos) << message;
  EXPECT_NE(message.find("first checkpoint (particles.checkpoint) needs about 1.68 MB"),
            std::string::npos) << message;
}

TEST(RunNeeds, TheCommandExitsTwoForARunTooLargeForTheMachine) {
  const auto dir = scratch("command");
  const auto case_file =
      freecool::testing::write_text_file(dir / "case.toml", case_text(2, 100000000, 0.1));
  const auto result = freecool::testing::run_freecool_with(
      "FREECOOL_AVAILABLE_MEMORY_BYTES=4e9",
      "particles " + case_file.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("system.particles"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("4 GB available"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace freecool::particles
