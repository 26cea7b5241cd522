// `freecool particles` on a full disk, made by the LD_PRELOAD injector of
// support/fail_writes_preload.c: a periodic checkpoint that cannot be written is a warning
// naming the file and the OS error, its temporary is removed and the run finishes its result;
// a result file that cannot be written is exit 1 naming the OS error, with no file under the
// final name, no temporary checkpoint left and a --resume that continues once there is room.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/command.hpp"

namespace fs = std::filesystem;

namespace {

const std::string small_case =
    "[system]\ndimension = 2\nparticles = 400\npacking_fraction = 0.1\nrestitution = 0.9\n"
    "[preparation]\nequilibration_collisions = 5\n"
    "[run]\nstop_tau = 20\ncheckpoint_wall_seconds = 0.001\n"
    "[output]\nsamples_per_decade = 40\nsnapshots_tau = [0, 1, 10]\n";

// Under AddressSanitizer the injector is preloaded before its runtime, which it allows so.
constexpr const char* asan_with_preload =
    "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0 ";

fs::path scratch(const std::string& name) {
  const auto dir = freecool::testing::scratch_directory("freecool_full_disk_test") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `freecool particles CASE --out OUT --quiet EXTRA`, writes below OUT failing as `injector` says.
freecool::testing::CommandResult run_particles(const fs::path& case_file, const fs::path& out,
                                               const std::string& injector,
                                               const std::string& extra = "") {
  return freecool::testing::run_freecool_with(
      injector.empty() ? ""
                       : std::string(asan_with_preload) + "LD_PRELOAD=" + FREECOOL_FAIL_WRITES_LIBRARY +
                             " FREECOOL_FAIL_WRITES_UNDER=" + out.string() + " " + injector,
      "particles " + case_file.string() + " --out " + out.string() + " --quiet " + extra);
}

void expect_no_temporary_checkpoint(const fs::path& out) {
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find("checkpoint.partial"), std::string::npos)
        << entry.path();
}

}  // namespace

TEST(ParticlesFullDisk, FailedPeriodicCheckpointWarnsWithTheOsErrorAndTheRunFinishes) {
  const auto dir = scratch("checkpoint");
  const auto case_file = freecool::testing::write_text_file(dir / "case.toml", small_case);
  const auto out = dir / "out";
  const auto result = run_particles(
      case_file, out,
      "FREECOOL_FAIL_WRITES_MATCHING=particles.checkpoint FREECOOL_FAIL_WRITES_AFTER_BYTES=0");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("warning: write to " + (out / "particles.checkpoint.partial").string() +
                               " failed: No space left on device"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("tries again"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::exists(out / "particles.h5")) << result.output;
  EXPECT_FALSE(fs::exists(out / "particles.h5.partial"));
  expect_no_temporary_checkpoint(out);
}

TEST(ParticlesFullDisk, FailedResultWriteExitsOneWithTheOsErrorAndNoFinalFile) {
  const auto dir = scratch("result");
  const auto case_file = freecool::testing::write_text_file(dir / "case.toml", small_case);
  // Small limits fail the first result writes, larger ones a snapshot or the end.
  bool resumed = false;
  for (long long limit : {2000LL, 60000LL, 200000LL, 400000LL, 800000LL}) {
    const auto out = dir / ("out" + std::to_string(limit));
    fs::create_directories(out);
    const auto result = run_particles(
        case_file, out, "FREECOOL_FAIL_WRITES_AFTER_BYTES=" + std::to_string(limit));
    ASSERT_EQ(result.status, 1) << limit << ": " << result.output;
    EXPECT_NE(result.output.find("failed: No space left on device"), std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("particles.h5.partial"), std::string::npos) << result.output;
    EXPECT_FALSE(fs::exists(out / "particles.h5")) << result.output;
    expect_no_temporary_checkpoint(out);
    if (result.output.find("is kept") == std::string::npos) continue;
    // A checkpoint written before the disk filled up: the run continues from it.
    const auto resume = run_particles(case_file, out, "", "--resume");
    EXPECT_EQ(resume.status, 0) << resume.output;
    EXPECT_TRUE(fs::exists(out / "particles.h5"));
    resumed = true;
  }
  EXPECT_TRUE(resumed) << "no limit left a checkpoint to resume from";
}
