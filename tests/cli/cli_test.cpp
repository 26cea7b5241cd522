// End-to-end tests of the freecool command: help and version, the theory subcommand's
// result file (names of interface.md), and bad input — each wrong case file or override
// exits with status 2 and names the key on stderr.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

#include "core/h5.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;

namespace {
using freecool::testing::run_freecool;

fs::path scratch() { return freecool::testing::scratch_directory("freecool_cli_test"); }

fs::path write_case(const std::string& name, const std::string& text) {
  return freecool::testing::write_text_file(scratch() / name, text);
}

const std::string demo = std::string(FREECOOL_SOURCE_DIR) + "/cases/demo.toml";
const std::string valid =
    "[system]\ndimension = 3\nparticles = 4000\npacking_fraction = 0.1\nrestitution = 0.9\n"
    "[potential]\nphi = 1e-3\n[run]\nstop_tau = 100.0\n";
}  // namespace

TEST(Cli, HelpAndVersion) {
  auto r = run_freecool("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("theory"), std::string::npos);
  r = run_freecool("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("freecool 0."), std::string::npos);
  r = run_freecool("theory --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--set"), std::string::npos);
  EXPECT_EQ(run_freecool("").status, 2);  // a subcommand is required
  EXPECT_EQ(run_freecool("nonsense").status, 2);
}

TEST(Cli, TheoryWritesTheCoolingGroupWithProvenance) {
  const auto out = scratch() / "theory_run";
  const auto r = run_freecool("theory " + write_case("valid.toml", valid).string() + " --out " + out.string() +
                     " --set system.restitution=0.95");
  ASSERT_EQ(r.status, 0) << r.output;
  freecool::h5::InputFile file(out / "theory.h5");
  EXPECT_NE(file.read_string_attribute("case").find("restitution = 0.95"), std::string::npos);
  EXPECT_TRUE(file.has_attribute("freecool_version"));
  EXPECT_TRUE(file.has_attribute("created"));
  auto cooling = file.open_group("cooling");
  const auto tau = cooling.read_doubles("tau");
  const auto T = cooling.read_doubles("granular_temperature");
  const auto q = cooling.read_doubles("q_haff");
  const auto inverse_gamma = cooling.read_doubles("inverse_gamma");
  ASSERT_EQ(tau.size(), T.size());
  ASSERT_EQ(tau.size(), cooling.read_doubles("time").size());
  ASSERT_EQ(tau.size(), inverse_gamma.size());
  EXPECT_EQ(tau.front(), 0.0);
  EXPECT_EQ(tau.back(), 100.0);
  for (std::size_t i = 0; i < tau.size(); ++i) {
    EXPECT_NEAR(q[i], T[i] * (1 + tau[i]) * (1 + tau[i]), 1e-12 * q[i]);
    EXPECT_NEAR(inverse_gamma[i], T[i] / 1e-3, 1e-9 * inverse_gamma[i]);
    if (i > 0) {
      EXPECT_GT(tau[i], tau[i - 1]);
    }
  }
  EXPECT_GT(cooling.read_integer_attribute("steps"), 0);
  EXPECT_EQ(cooling.read_double_attribute("relative_tolerance"), 1e-10);
}

TEST(Cli, DemoCaseRuns) {
  const auto r = run_freecool("theory " + demo + " --out " + (scratch() / "demo").string());
  EXPECT_EQ(r.status, 0) << r.output;
}

struct Bad {
  std::string description, case_text, arguments, must_mention;
};

class CliBadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(CliBadInput, ExitsWithStatusTwoAndNamesTheKey) {
  const auto& bad = GetParam();
  std::string arguments = "theory ";
  if (!bad.case_text.empty())
    arguments += write_case(bad.description + ".toml", bad.case_text).string() + " ";
  arguments += bad.arguments + " --out " + (scratch() / "bad").string();
  const auto r = run_freecool(arguments);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(bad.must_mention), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("run failed"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        Bad{"wrong_type", valid, "--set system.particles=many", "system.particles"},
        Bad{"out_of_range", valid, "--set system.restitution=1.2", "system.restitution"},
        Bad{"unknown_key_override", valid, "--set system.temperature=1", "system.temperature"},
        Bad{"unknown_key_file", valid + "colour = 3\n", "", "run.colour"},
        Bad{"unknown_section", valid + "[plot]\nx = 1\n", "", "[plot]"},
        Bad{"syntax_error", "[system\ndimension = 2\n", "", "line 1"},
        Bad{"missing_file", "", "/nonexistent/case.toml", "/nonexistent/case.toml"},
        Bad{"lattice_too_dense", valid, "--set system.packing_fraction=0.75", "system.packing_fraction"},
        Bad{"dimension_four", valid, "--set system.dimension=4", "system.dimension"},
        Bad{"nan", valid, "--set potential.phi=nan", "potential.phi"},
        Bad{"negative_width", valid, "--set potential.width=-2", "potential.width"},
        Bad{"string_for_number", valid, "--set system.packing_fraction=\\\"dense\\\"", "system.packing_fraction"},
        Bad{"malformed_set", valid, "--set restitution", "KEY=VALUE"},
        Bad{"missing_required", "[system]\ndimension = 2\n[run]\nstop_tau = 1.0\n", "", "system.particles"},
        Bad{"elastic_theory", valid, "--set system.restitution=1 --set run.stop_collisions_per_particle=5", "system.restitution"},
        Bad{"bad_enum", valid, "--set hydro.initial=wavy", "hydro.initial"}),
    [](const auto& info) { return info.param.description; });

// A resume keeps the checkpoint's cells and lists (bit-identical): engine tuning given with
// --resume is refused by name instead of being ignored.
TEST(Cli, EngineTuningWithResumeIsRefusedByName) {
  const auto out = scratch() / "tuning_resume";
  fs::remove_all(out);
  const auto case_file = write_case(
      "tuning_resume.toml",
      "[system]\ndimension = 2\nparticles = 100\npacking_fraction = 0.1\nrestitution = 0.9\n"
      "[preparation]\nequilibration_collisions = 2\n[run]\nstop_tau = 0.5\n");
  const std::string run = "particles " + case_file.string() + " --quiet --out " + out.string();
  ASSERT_EQ(run_freecool(run).status, 0);
  for (const std::string option : {"--neighbour-skin 0.5", "--cell-side 3"}) {
    const auto r = run_freecool(run + " --resume --set run.stop_tau=1 " + option);
    EXPECT_EQ(r.status, 2) << option << ": " << r.output;
    const std::string name = option.substr(0, option.find(' '));
    EXPECT_NE(r.output.find(name + " with --resume"), std::string::npos) << r.output;
  }
  EXPECT_EQ(run_freecool(run + " --resume --set run.stop_tau=1").status, 0);
}
