// Sweep files: every point's case is the base case with the sweep's `set` and the point's
// values as keys, resolved once; bad values are input errors naming the file, the key and the
// value: never rounded, never run twice.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "comparisons/sweep.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;
using namespace freecool;
using namespace freecool::comparisons;

namespace {

struct SweepFolder {
  fs::path directory =
      fs::temp_directory_path() / ("freecool_sweep_spec_" + std::to_string(getpid()));
  SweepFolder() {
    fs::create_directories(directory);
    std::ofstream(directory / "base.toml") << small_case_text;
  }
  ~SweepFolder() { fs::remove_all(directory); }
  fs::path write(const std::string& text) const {
    std::ofstream(directory / "sweep.toml") << text;
    return directory / "sweep.toml";
  }
};

// The InputError message of loading `text`, or "" if it loads.
std::string load_error(const SweepFolder& folder, const std::string& text) {
  try {
    load_sweep(folder.write(text), false);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

const std::string grid = "case = \"base.toml\"\nrestitution = [0.9]\nphi = [0.0]\n";

}  // namespace

TEST(SweepSpec, CountAxesAreIntegersNeverRounded) {
  SweepFolder folder;
  EXPECT_NE(load_error(folder, grid + "particles = [400.7]\n").find("particles = 400.7"),
            std::string::npos);
  EXPECT_NE(load_error(folder, grid + "dimension = [2.5]\n").find("dimension = 2.5"),
            std::string::npos);
  EXPECT_NE(load_error(folder, grid + "dimension = [4]\n").find("dimension = 4"),
            std::string::npos);
  EXPECT_EQ(load_error(folder, grid + "particles = [400, 900.0]\n"), "");
}

TEST(SweepSpec, DuplicatePointsAreAnInputError) {
  SweepFolder folder;
  const auto message = load_error(
      folder, "case = \"base.toml\"\nrestitution = [0.8, 0.9, 0.8]\nphi = [0.0]\n");
  EXPECT_NE(message.find("'restitution' lists 0.8 twice"), std::string::npos) << message;
  EXPECT_NE(load_error(folder, grid + "particles = [400, 400]\n").find("'particles' lists 400"),
            std::string::npos);
  EXPECT_NE(load_error(folder, "case = \"base.toml\"\nrestitution = [0.9]\nphi = [0, 0.0]\n")
                .find("'phi' lists 0 twice"),
            std::string::npos);
}

TEST(SweepSpec, DiagramTemperaturesArePositive) {
  SweepFolder folder;
  for (const char* temperatures : {"[-1]", "[0, 2]"})
    EXPECT_NE(load_error(folder, grid + "[diagram]\ntemperatures = " + temperatures + "\n")
                  .find("diagram.temperatures = "),
              std::string::npos)
        << temperatures;
  EXPECT_EQ(load_error(folder, grid + "[diagram]\ntemperatures = [1e-3, 2]\n"), "");
}

// What would fail only after the points have run fails at load.
TEST(SweepSpec, DiagramAndPointOptionsAreCheckedAtLoad) {
  SweepFolder folder;
  EXPECT_NE(load_error(folder, grid + "[diagram]\ngamma_critical_restitutions = [0.9, 2]\n")
                .find("diagram.gamma_critical_restitutions = 2"),
            std::string::npos);
  // The analysis has no Garzo-Dufty transport in 2D (the base case is 2D).
  const auto message = load_error(folder, grid + "set = [\"hydro.transport=garzo-dufty\"]\n");
  EXPECT_NE(message.find("point 0000_"), std::string::npos) << message;
  EXPECT_NE(message.find("garzo-dufty"), std::string::npos) << message;
  EXPECT_EQ(load_error(folder, grid + "set = [\"hydro.transport=enskog\"]\n"), "");
}

TEST(SweepSpec, PointCasesCarryTheSetAndTheAxes) {
  SweepFolder folder;
  const auto spec = load_sweep(folder.write(R"(case = "base.toml"
restitution = [0.7, 0.95]
phi = [-1e-4, 0.0, 2e-3]
particles = [900]
set = ["run.stop_tau=3", "preparation.seed=7"]
)"), false);
  ASSERT_EQ(spec.points.size(), 6u);
  const double r[] = {0.7, 0.7, 0.7, 0.95, 0.95, 0.95}, phi[] = {-1e-4, 0.0, 2e-3};
  for (std::size_t i = 0; i < spec.points.size(); ++i) {
    const auto& c = spec.points[i].run_case;
    EXPECT_EQ(c.system.restitution, r[i]) << i;
    EXPECT_EQ(c.potential.phi, phi[i % 3]) << i;
    EXPECT_EQ(c.system.particles, 900);
    EXPECT_EQ(c.run.stop_tau, 3.0);
    EXPECT_EQ(c.preparation.seed, 7u);
    EXPECT_EQ(c.system.packing_fraction, 0.05);  // from the base case
    // The text the point's compare run reads gives back the same case.
    EXPECT_EQ(parse_case(c.text, "point.toml").text, c.text);
  }
  EXPECT_EQ(spec.points[4].name, "0004_D2_N900_nu0.05_w1.5_r0.95_phi0");
}

TEST(SweepSpec, AnInvalidPointIsAnInputError) {
  SweepFolder folder;
  // A step radius beyond the allowed 1 < omega <= 10.
  EXPECT_THROW(load_sweep(folder.write("case = \"base.toml\"\nrestitution = [0.9]\nphi = [0.0]\n"
                                       "width = [20.0]\n"),
                          false),
               InputError);
  EXPECT_THROW(load_sweep(folder.write("case = \"base.toml\"\nrestitution = [1.5]\nphi = [0.0]\n"),
                          false),
               InputError);
}
