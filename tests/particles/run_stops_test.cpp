// Runs that would never end are stopped: a preparation that cannot equilibrate (a high
// shoulder) at run.stop_wall_seconds and on SIGTERM, with a message saying why it may not
// finish; a cooling run in inelastic collapse (events at a frozen time) by stall detection,
// its samples so far kept in the partial result file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/h5.hpp"
#include "particles/preparation.hpp"
#include "particles/run.hpp"

namespace freecool::particles {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("freecool_run_stops_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 400 disks with a shoulder of 10 T0: equilibration (counting core collisions) crawls.
const std::string shoulder_case =
    "[system]\ndimension = 2\nparticles = 400\npacking_fraction = 0.2\nrestitution = 0.9\n"
    "[potential]\nphi = 10.0\nwidth = 1.5\n[run]\nstop_tau = 1\n";

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(PreparationStop, AControlStopsTheEquilibrationBetweenBatches) {
  const Case c = parse_case(shoulder_case, "test");
  int calls = 0;
  try {
    prepare_engine<2>(c, {}, [&](const PreparationProgress& p) -> std::string {
      EXPECT_EQ(p.wanted, c.preparation.equilibration_collisions);
      EXPECT_LT(p.collisions_per_particle, p.wanted);
      return ++calls == 3 ? "test stop" : "";
    });
    FAIL() << "the preparation was not stopped";
  } catch (const PreparationStopped& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("preparation did not finish (test stop)"), std::string::npos) << message;
    EXPECT_NE(message.find("potential.phi = 10"), std::string::npos) << message;
  }
  EXPECT_EQ(calls, 3);
}

TEST(PreparationStop, StopWallSecondsEndsAPreparationThatCannotRelax) {
  const auto dir = scratch("wall");
  std::ofstream(dir / "case.toml") << shoulder_case;
  const auto start = std::chrono::steady_clock::now();
  const std::string command = std::string(FREECOOL_EXECUTABLE) + " particles " +
                              (dir / "case.toml").string() +
                              " --set run.stop_wall_seconds=1 --out " + (dir / "run").string() +
                              " > /dev/null 2> " + (dir / "err").string();
  const int status = std::system(command.c_str());
  EXPECT_LT(seconds_since(start), 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = read_all(dir / "err");
  EXPECT_NE(err.find("preparation did not finish (run.stop_wall_seconds = 1 reached; at this rate it needs "),
            std::string::npos) << err;
  EXPECT_NE(err.find("particles: preparing"), std::string::npos) << err;  // progress shown
  fs::remove_all(dir);
}

TEST(PreparationStop, SigtermEndsThePreparation) {
  const auto dir = scratch("sigterm");
  std::ofstream(dir / "case.toml") << shoulder_case;
  const auto start = std::chrono::steady_clock::now();
  const std::string command = "timeout --preserve-status -s TERM 1 " +
                              std::string(FREECOOL_EXECUTABLE) + " particles " +
                              (dir / "case.toml").string() + " --quiet --out " +
                              (dir / "run").string() + " > /dev/null 2> " + (dir / "err").string();
  const int status = std::system(command.c_str());
  EXPECT_LT(seconds_since(start), 10.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(read_all(dir / "err").find("preparation did not finish (SIGTERM)"), std::string::npos);
  fs::remove_all(dir);
}

TEST(StallDetection, InelasticCollapseStopsTheRunNamingTheCauseAndKeepsTheSamples) {
  const auto dir = scratch("stall");
  const Case c = parse_case(
      "[system]\ndimension = 2\nparticles = 100\npacking_fraction = 0.1\nrestitution = 0.1\n"
      "[preparation]\nequilibration_collisions = 2\n[run]\nstop_tau = 100\ntc = 0\n"
      "[output]\nsamples_per_decade = 20\n",
      "test");
  RunOptions options;
  options.progress = false;
  options.handle_signals = false;
  try {
    run_particles(c, dir, options);
    FAIL() << "the collapsing run was not stopped";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("stalled"), std::string::npos) << message;
    EXPECT_NE(message.find("inelastic collapse"), std::string::npos) << message;
    EXPECT_NE(message.find("run.tc > 0"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(dir / "particles.h5"));
  ASSERT_TRUE(fs::exists(dir / "particles.h5.partial"));
  h5::InputFile file(dir / "particles.h5.partial");
  EXPECT_GT(file.open_group("timeseries").read_doubles("tau").size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace freecool::particles
