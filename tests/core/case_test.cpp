// Case loading: defaults, overrides, the stored case text, derived quantities, and the
// validation errors (each names the key, the value and what is allowed).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/case.hpp"

using freecool::InputError;
using freecool::parse_case;

namespace {
const std::string minimal = R"(
[system]
dimension = 2
particles = 6400
packing_fraction = 0.0578
restitution = 0.99
[run]
stop_tau = 100.0
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_case(text, "test.toml", overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}
}  // namespace

TEST(Case, DefaultsAreFilledIn) {
  const auto c = parse_case(minimal, "cases/paper.toml");
  EXPECT_EQ(c.system.dimension, 2);
  EXPECT_EQ(c.system.particles, 6400);
  EXPECT_DOUBLE_EQ(c.potential.width, 1.5);
  EXPECT_DOUBLE_EQ(c.potential.phi, 0.0);
  EXPECT_EQ(c.preparation.equilibration_collisions, 100.0);
  EXPECT_EQ(c.output.samples_per_decade, 20);
  EXPECT_DOUBLE_EQ(c.run.tc, 1e-3);  // docs/collapse.md: the TC time in mean collision times
  EXPECT_EQ(c.run.tc_units, "collision_time");
  EXPECT_DOUBLE_EQ(c.run.tc_speed, 0.0);
  EXPECT_DOUBLE_EQ(c.run.elastic_speed, 0.0);
  ASSERT_TRUE(c.run.stop_tau.has_value());
  EXPECT_FALSE(c.run.stop_temperature.has_value());
  EXPECT_EQ(c.name, "paper");
  // Box from N and nu: nu = N pi / (4 L^2).
  EXPECT_NEAR(6400 * std::numbers::pi / 4 / (c.box_side() * c.box_side()), 0.0578, 1e-14);
}

TEST(Case, OverridesAndTheStoredTextRoundTrip) {
  const auto c = parse_case(minimal, "a.toml",
                            {"system.restitution=0.9", "potential.phi=-1e-3", "hydro.initial=mode",
                             "output.snapshots_tau=[0, 1.5, 10]"});
  EXPECT_DOUBLE_EQ(c.system.restitution, 0.9);
  EXPECT_DOUBLE_EQ(c.potential.phi, -1e-3);
  EXPECT_EQ(c.hydro.initial, "mode");  // a bare word is a string
  ASSERT_EQ(c.output.snapshots_tau.size(), 3u);
  EXPECT_DOUBLE_EQ(c.output.snapshots_tau[1], 1.5);
  // The stored text is a complete case: parsing it again gives the same case.
  const auto again = parse_case(c.text, "a.toml");
  EXPECT_EQ(again.text, c.text);
  EXPECT_DOUBLE_EQ(again.system.restitution, 0.9);
  EXPECT_DOUBLE_EQ(again.potential.width, 1.5);
}

TEST(Case, IntegerAcceptedWhereANumberIsExpected) {
  const auto c = parse_case(minimal, "a.toml", {"system.restitution=1", "run.stop_collisions_per_particle=10"});
  EXPECT_DOUBLE_EQ(c.system.restitution, 1.0);
}

struct BadInput {
  std::vector<std::string> overrides;
  std::string must_mention;
};

class CaseValidation : public ::testing::TestWithParam<BadInput> {};

TEST_P(CaseValidation, ErrorNamesTheKeyAndTheAllowedRange) {
  const auto message = error_of(minimal, GetParam().overrides);
  ASSERT_FALSE(message.empty()) << "no error for " << GetParam().overrides.front();
  EXPECT_NE(message.find(GetParam().must_mention), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    WrongValues, CaseValidation,
    ::testing::Values(
        BadInput{{"system.dimension=4"}, "system.dimension"},
        BadInput{{"system.dimension=4"}, "2 or 3"},
        BadInput{{"system.restitution=1.5"}, "0 < r <= 1"},
        BadInput{{"system.restitution=0"}, "system.restitution"},
        BadInput{{"system.restitution=nan"}, "not a finite number"},
        BadInput{{"system.restitution=\"high\""}, "wrong type"},
        BadInput{{"system.particles=1"}, "system.particles"},
        BadInput{{"system.particles=100.5"}, "an integer"},
        BadInput{{"system.packing_fraction=-0.1"}, "system.packing_fraction"},
        BadInput{{"system.packing_fraction=0.9"}, "lattice"},
        BadInput{{"potential.width=0.9"}, "potential.width"},
        BadInput{{"potential.phi=inf"}, "potential.phi"},
        BadInput{{"system.particls=3"}, "unknown key 'system.particls'"},
        BadInput{{"nosection.key=3"}, "unknown key"},
        BadInput{{"system.restitution"}, "KEY=VALUE"},
        BadInput{{"hydro.initial=fancy"}, "hydro.initial"},
        BadInput{{"hydro.initial=file"}, "hydro.initial_file"},
        BadInput{{"hydro.initial=file", "hydro.initial_file=/nonexistent.h5"}, "no such file"},
        BadInput{{"output.snapshots_tau=[1, -1]"}, "output.snapshots_tau"},
        BadInput{{"output.samples_per_decade=0"}, "output.samples_per_decade"},
        BadInput{{"run.stop_temperature=2"}, "run.stop_temperature"},
        BadInput{{"run.tc=-1e-3"}, "run.tc"},
        BadInput{{"run.tc_units=\"seconds\""}, "\"time\" or \"collision_time\""},
        BadInput{{"run.tc_speed=-1"}, "run.tc_speed"},
        BadInput{{"run.tc_speed=11"}, "0 <= speed <= 10"},
        BadInput{{"run.elastic_speed=2"}, "run.elastic_speed"},
        BadInput{{"run.elastic_speed=-0.1"}, "0 <= speed <= 1"},
        BadInput{{"system.restitution=1"}, "elastic"},
        BadInput{{"system.particles=4", "system.packing_fraction=0.5"}, "twice the step radius"}));

TEST(CaseValidation, UnknownKeyInTheFileNamesItsLine) {
  const auto message = error_of(minimal + "[potential]\nphi = -1e-3\nwidht = 2\n");
  EXPECT_NE(message.find("potential.widht"), std::string::npos) << message;
  EXPECT_NE(message.find("line 11"), std::string::npos) << message;
}

TEST(CaseValidation, SyntaxErrorNamesTheLine) {
  const auto message = error_of("[system]\ndimension = 2\nparticles = = 3\n");
  EXPECT_NE(message.find("syntax error at line 3"), std::string::npos) << message;
}

TEST(CaseValidation, MissingRequiredKey) {
  const auto message = error_of("[system]\ndimension = 2\n[run]\nstop_tau = 1.0\n");
  EXPECT_NE(message.find("missing key 'system.particles'"), std::string::npos) << message;
}

TEST(CaseValidation, NoStopCondition) {
  const auto message = error_of(
      "[system]\ndimension = 3\nparticles = 500\npacking_fraction = 0.1\nrestitution = 0.9\n");
  EXPECT_NE(message.find("run.stop_tau"), std::string::npos) << message;
}

TEST(CaseValidation, MissingFile) {
  EXPECT_THROW(freecool::load_case("/nonexistent/case.toml"), InputError);
}

TEST(Case, LatticeLimit3D) {
  // FCC with N = 4 n^3 fills the box exactly; close packing pi/(3 sqrt 2) = 0.7405.
  const std::string text =
      "[system]\ndimension = 3\nparticles = 500\npacking_fraction = 0.7\nrestitution = 0.9\n"
      "[run]\nstop_tau = 1.0\n";
  const auto c = parse_case(text, "x.toml");
  EXPECT_GT(c.lattice_nearest_distance(), 1.0);
  EXPECT_NEAR(c.lattice_nearest_distance(), std::cbrt(0.74048 / 0.7), 1e-4);
  EXPECT_FALSE(error_of(text, {"system.packing_fraction=0.745"}).empty());
}

// The admissible hydro.perturbation: a single mode needs A < 1 (and, as a density mode,
// nu0 (1 + A) < 0.999); the range the schema states is what the initial states admit.
TEST(CaseValidation, HydroPerturbationRangeIsWhatTheInitialStateAdmits) {
  const std::vector<std::string> mode = {"hydro.initial=mode", "hydro.mode=density"};
  auto with = [&](std::vector<std::string> overrides, const std::string& amplitude) {
    overrides.push_back("hydro.perturbation=" + amplitude);
    return error_of(minimal, overrides);
  };
  // nu0 = 0.0578: 0.8 keeps every cell in (0, 0.999).
  EXPECT_EQ(with(mode, "0.8"), "");
  const auto at_one = with(mode, "1.0");
  EXPECT_NE(at_one.find("hydro.perturbation"), std::string::npos) << at_one;
  EXPECT_NE(at_one.find("0 <= A < 1"), std::string::npos) << at_one;
  auto dense = mode;
  dense.push_back("system.packing_fraction=0.6");
  const auto too_dense = with(dense, "0.7");
  EXPECT_NE(too_dense.find("key 'hydro.perturbation' = 0.7"), std::string::npos) << too_dense;
  EXPECT_NE(too_dense.find("nu0 (1 + A) = 1.02"), std::string::npos) << too_dense;
  EXPECT_NE(too_dense.find("allowed A < 0.665"), std::string::npos) << too_dense;
  EXPECT_EQ(with(dense, "0.6"), "");
  // The stated random bounds are 1/sqrt(2M) for the M = 24 (2D) and 128 (3D) modes.
  const auto random = with({}, "1.5");
  EXPECT_NE(random.find("0.144 (2D, M = 24 modes) or 0.0625 (3D, M = 128)"), std::string::npos)
      << random;
}
