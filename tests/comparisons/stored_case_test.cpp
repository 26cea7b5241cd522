// The identity of a finished result: a result file's stored case against the requested one
// (core/case_identity.hpp result_differences, comparisons/stored_case.hpp). Every key that
// shapes a result counts (physics, stop conditions, seed, snapshots); the checkpoint interval
// and the order of the snapshot times do not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "comparisons/stored_case.hpp"
#include "core/h5.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;
using namespace freecool;

namespace {

Case small(const std::vector<std::string>& overrides = {}) {
  return parse_case(small_case_text, "small.toml", overrides);
}

std::vector<std::string> keys_of(const std::vector<KeyDifference>& differences) {
  std::vector<std::string> keys;
  for (const auto& d : differences) keys.push_back(d.key);
  return keys;
}

}  // namespace

TEST(ResultIdentity, TheSameCaseMatches) {
  EXPECT_TRUE(result_differences(small().text, small()).empty());
  // The snapshot times in another order, repeated: the same set.
  EXPECT_TRUE(result_differences(small({"output.snapshots_tau=[1.5, 0.0, 1.5]"}).text, small()).empty());
}

TEST(ResultIdentity, RunControlSeedAndSnapshotsAreOfTheResult) {
  const auto differences =
      result_differences(small().text, small({"run.stop_tau=5", "preparation.seed=7",
                                              "output.snapshots_tau=[0, 1]"}));
  EXPECT_EQ(keys_of(differences), (std::vector<std::string>{
                                      "output.snapshots_tau", "preparation.seed", "run.stop_tau"}));
  const auto message = describe(differences);
  EXPECT_NE(message.find("run.stop_tau was 2, is now 5"), std::string::npos) << message;
  EXPECT_NE(message.find("preparation.seed was 1, is now 7"), std::string::npos) << message;
  // A stop condition present in one case only.
  EXPECT_EQ(keys_of(result_differences(small().text, small({"run.stop_temperature=0.5"}))),
            std::vector<std::string>{"run.stop_temperature"});
  // Physics.
  EXPECT_EQ(keys_of(result_differences(small().text, small({"system.restitution=0.5"}))),
            std::vector<std::string>{"system.restitution"});
}

TEST(ResultIdentity, TheCheckpointIntervalIsNot) {
  EXPECT_TRUE(
      result_differences(small().text, small({"run.checkpoint_wall_seconds=10"})).empty());
}

TEST(ResultIdentity, UnreadableStoredTextDiffers) {
  EXPECT_EQ(keys_of(result_differences("[system\n", small())), std::vector<std::string>{"case"});
}

TEST(StoredCase, ReadsTheCaseOfAResultFile) {
  const auto directory =
      fs::temp_directory_path() / ("freecool_stored_case_" + std::to_string(getpid()));
  fs::create_directories(directory);
  {
    auto file = h5::File::create(directory / "result.h5", small().text);
    file.commit();
  }
  EXPECT_TRUE(comparisons::stored_case_differences(directory / "result.h5", small()).empty());
  EXPECT_EQ(keys_of(comparisons::stored_case_differences(directory / "result.h5",
                                                         small({"preparation.seed=7"}))),
            std::vector<std::string>{"preparation.seed"});
  // No file, or not an HDF5 file: not the requested case.
  EXPECT_EQ(keys_of(comparisons::stored_case_differences(directory / "none.h5", small())),
            std::vector<std::string>{"case"});
  fs::remove_all(directory);
}
