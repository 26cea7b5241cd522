// The hydro alone (compare --no-particles, a sweep's particle_runs = false) end to end: a 2 x 1
// sweep runs no particles, its point folders are its own, sweep.h5 holds each point's hydro
// states as its comparison.h5 decided them, the hydro cools by Haff's law while homogeneous,
// the figures of the hydro are drawn, and the same grid with particles finds none of its
// points finished; bad input exits 2 naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/h5.hpp"
#include "small_case.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;
using freecool::testing::run_freecool;

namespace {

const std::string grid =
    "case = \"base.toml\"\nrestitution = [0.6, 0.9]\nphi = [0.0]\nsnapshots_per_decade = 4\n"
    "set = [\"run.stop_tau=1\", \"hydro.cells=8\"]\n";

fs::path write_sweep(const fs::path& directory, const std::string& name, const std::string& text) {
  std::ofstream(directory / "base.toml") << small_case_text;
  std::ofstream(directory / name) << text;
  return directory / name;
}

}  // namespace

TEST(HydroSweep, RunsTheHydroAloneAndCollectsItsStates) {
  const auto directory = freecool::testing::scratch_directory("hydro_sweep");
  const auto sweep = write_sweep(directory, "sweep.toml", grid + "particle_runs = false\n");
  const auto out = directory / "out";
  const auto run = run_freecool("sweep " + sweep.string() + " --out " + out.string());
  ASSERT_EQ(run.status, 0) << run.output;
  freecool::h5::InputFile result(out / "sweep.h5");
  EXPECT_EQ(result.read_integer_attribute("particle_runs"), 0);
  const auto points = result.open_group("points");
  const auto names = points.read_strings("name");
  ASSERT_EQ(names.size(), 2u);
  for (double finished : points.read_doubles("finished")) EXPECT_EQ(finished, 1.0);
  const auto final_states = points.read_strings("hydro_final_state");
  for (std::size_t p = 0; p < names.size(); ++p) {
    const auto folder = out / "points" / names[p];
    EXPECT_EQ(names[p].substr(names[p].size() - 6), "_hydro");
    EXPECT_FALSE(fs::exists(folder / "particles.h5")) << "particles ran";
    freecool::h5::InputFile comparison(folder / "comparison.h5");
    EXPECT_FALSE(comparison.exists("classification"));
    const auto stored = comparison.open_group("hydro_classification");
    const auto hydro = points.open_group(names[p] + "/hydro");
    EXPECT_EQ(hydro.read_strings("state"), stored.read_strings("state"));
    EXPECT_EQ(final_states[p], hydro.read_string_attribute("final_state"));
    // phi = 0, perturbation 1e-3: homogeneous cooling T = (1 + tau)^-2 (tau's definition,
    // Haff's law), while the hydro is still HC; flow energy ~1e-6 of T.
    const auto tau = hydro.read_doubles("tau");
    const auto temperature = hydro.read_doubles("granular_temperature");
    const auto states = hydro.read_strings("state");
    for (std::size_t i = 0; i < tau.size() && states[i] == "HC" && tau[i] <= 0.5; ++i)
      EXPECT_NEAR(temperature[i] * (1.0 + tau[i]) * (1.0 + tau[i]), 1.0, 2e-3) << "tau " << tau[i];
  }
  EXPECT_TRUE(fs::exists(out / "phase_diagram_hydro.png"));
  EXPECT_FALSE(fs::exists(out / "phase_diagram_r_phi.png")) << "a particle diagram without particles";
  // The same grid with the particles: no point of it is finished in this folder.
  const auto particle_sweep = write_sweep(directory, "particles.toml", grid);
  const auto collect = run_freecool("sweep " + particle_sweep.string() + " --collect --no-draw --out " +
                                    out.string() + " --result " + (directory / "p.h5").string());
  ASSERT_EQ(collect.status, 0) << collect.output;
  EXPECT_NE(collect.output.find("0 finished before"), std::string::npos) << collect.output;
  fs::remove_all(directory);
}

TEST(HydroSweep, BadInputExitsTwoNamingTheKey) {
  const auto directory = freecool::testing::scratch_directory("hydro_sweep_bad");
  const auto bad = write_sweep(directory, "bad.toml", grid + "particle_runs = 0\n");
  const auto run = run_freecool("sweep " + bad.string() + " --list");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_NE(run.output.find("particle_runs = 0: allowed true or false"), std::string::npos)
      << run.output;
  const auto homogeneous = run_freecool("compare " + (directory / "base.toml").string() +
                                        " --no-particles --out " + (directory / "c").string() +
                                        " --set hydro.initial=homogeneous");
  EXPECT_EQ(homogeneous.status, 2) << homogeneous.output;
  EXPECT_NE(homogeneous.output.find("hydro.initial = \"homogeneous\""), std::string::npos)
      << homogeneous.output;
  const auto nothing = run_freecool("compare " + (directory / "base.toml").string() +
                                    " --no-particles --no-hydro --out " + (directory / "c").string());
  EXPECT_EQ(nothing.status, 2) << nothing.output;
  EXPECT_NE(nothing.output.find("--no-particles with --no-hydro"), std::string::npos)
      << nothing.output;
  fs::remove_all(directory);
}
