// The layout options --cell-side and --neighbour-skin (validate_engine_tuning): a value the
// box cannot hold (fewer than 3 cells across it) is bad input naming the option, the value and
// the allowed range; a value at the limit is one the engine really uses (not dropped).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/kinetic.hpp"
#include "helpers.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

// 2D, N = 400, nu = 0.05, hard disks: L = sqrt(N pi / (4 nu)), range 1.
const Case hard_case = testing::make_case(2, 400, 0.05, 0.9, 0.0, 1.5, 1.0);
const double side = std::sqrt(400.0 * M_PI / (4.0 * 0.05));

std::string message_of(const EngineTuning& tuning) {
  try {
    validate_engine_tuning(hard_case, tuning);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(EngineTuningLimits, TheBoxSideIsTheClosedForm) {
  EXPECT_NEAR(kinetic::box_side(2, 400.0, 0.05), side, 1e-9 * side);
}

TEST(EngineTuningLimits, ASkinTooLargeForListsIsRefusedNamingOptionValueAndRange) {
  const std::string message = message_of({0.0, 50.0});
  EXPECT_NE(message.find("--neighbour-skin = 50"), std::string::npos) << message;
  EXPECT_NE(message.find(fmt::format("{:.6g}", side / 3.0 - 1.0)), std::string::npos) << message;
  EXPECT_NE(message_of({0.0, side / 3.0 - 1.0 + 1e-6}), "");
  EXPECT_EQ(message_of({0.0, 0.0}), "");
  EXPECT_EQ(message_of({0.0, -1.0}), "");
}

TEST(EngineTuningLimits, ACellSideAboveAThirdOfTheBoxIsRefusedNamingOptionValueAndRange) {
  const std::string message = message_of({1e9, -1.0});
  EXPECT_NE(message.find("--cell-side = 1e+09"), std::string::npos) << message;
  EXPECT_NE(message.find(fmt::format("{:.6g}", side / 3.0)), std::string::npos) << message;
  EXPECT_EQ(message.find("box side"), std::string::npos) << message;
  EXPECT_NE(message_of({side / 3.0 * (1.0 + 1e-9), -1.0}), "");
}

TEST(EngineTuningLimits, ValuesAtTheLimitAreTheOnesTheEngineUses) {
  const double skin = (side / 3.0 - 1.0) * (1.0 - 1e-9);
  const auto listed = prepare_engine<2>(hard_case, {0.0, skin});
  EXPECT_EQ(listed.neighbour_skin(), skin);
  const auto wide = prepare_engine<2>(hard_case, {side / 3.0 * (1.0 - 1e-9), 0.0});
  EXPECT_EQ(wide.cells_per_side(), 3);
}

TEST(EngineTuningLimits, TheCommandExitsWith2NamingTheOption) {
  const fs::path dir =
      fs::temp_directory_path() / ("freecool_engine_tuning_limits_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << "[system]\ndimension = 2\nparticles = 400\n"
                                      "packing_fraction = 0.05\nrestitution = 0.9\n"
                                      "[run]\nstop_tau = 0.1\n";
  for (const std::string option : {"--neighbour-skin 50", "--cell-side 1e9"}) {
    const std::string command = std::string(FREECOOL_EXECUTABLE) + " particles " +
                                (dir / "case.toml").string() + " --quiet " + option + " --out " +
                                (dir / "run").string() + " > /dev/null 2> " + (dir / "err").string();
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << option;
    std::ifstream in(dir / "err");
    const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(err.find(option.substr(0, option.find(' ')) + " = "), std::string::npos) << err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace freecool::particles
