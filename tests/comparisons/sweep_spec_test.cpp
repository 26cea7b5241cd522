// Sweep files: every point's case is the base case with the sweep's `set` and the point's
// values as keys, resolved once; bad values are input errors naming the file, the key and the
// value: never rounded, never run twice.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "comparisons/point_name.hpp"
#include "core/case_identity.hpp"
#include "comparisons/point_needs.hpp"
#include "comparisons/sweep.hpp"
#include "comparisons/sweep_collect.hpp"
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
  EXPECT_NE(message.find("point 0 (system.restitution=0.9 potential.phi=0)"), std::string::npos)
      << message;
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
  const auto& name = spec.points[4].name;  // <10 hex digits of the case hash>_<stem>
  EXPECT_EQ(name.substr(10), "_D2_N900_nu0.05_w1.5_r0.95_phi0_seed7") << name;
  EXPECT_EQ(name.find_first_not_of("0123456789abcdef"), 10u) << name;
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

// The published FNV-1a 64-bit test vectors (Fowler, Noll, Vo; draft-eastlake-fnv).
TEST(SweepPointName, HashIsFnv1a64) {
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ull);
}

namespace {

// name of every point, by its keys (e.g. "system.restitution=0.9 potential.phi=0").
std::map<std::string, std::string> names_by_keys(const SweepSpec& spec) {
  std::map<std::string, std::string> names;
  for (const auto& p : spec.points) {
    std::string keys;
    for (const auto& k : p.keys) keys += k + " ";
    names[keys] = p.name;
  }
  return names;
}

}  // namespace

TEST(SweepPointName, InsertingGridValuesRenamesNoExistingPoint) {
  SweepFolder folder;
  const auto before = names_by_keys(load_sweep(
      folder.write("case = \"base.toml\"\nrestitution = [0.7, 0.9]\nphi = [-1e-3, 1e-3]\n"), false));
  const auto after = names_by_keys(load_sweep(
      folder.write("case = \"base.toml\"\nrestitution = [0.6, 0.7, 0.8, 0.9]\n"
                   "phi = [-1e-3, 0.0, 1e-3]\n"), false));
  ASSERT_EQ(before.size(), 4u);
  ASSERT_EQ(after.size(), 12u);
  for (const auto& [keys, name] : before) {
    ASSERT_TRUE(after.count(keys)) << keys;
    EXPECT_EQ(after.at(keys), name) << keys;
  }
  std::set<std::string> distinct;
  for (const auto& [keys, name] : after) distinct.insert(name);
  EXPECT_EQ(distinct.size(), after.size());
}

// The name follows the result identity (core/case_identity.hpp): every key that can change a
// result renames the point; run.checkpoint_wall_seconds, which cannot, does not.
TEST(SweepPointName, FollowsTheResultIdentityOfThePointsCase) {
  SweepFolder folder;
  auto name_with = [&](const std::string& set) {
    return load_sweep(folder.write(grid + "set = [" + set + "]\n"), false).points.at(0).name;
  };
  const auto plain = name_with("\"run.stop_tau=2\"");
  EXPECT_EQ(name_with("\"run.stop_tau=2\", \"run.checkpoint_wall_seconds=60\""), plain);
  EXPECT_NE(name_with("\"run.stop_tau=3\""), plain);
  EXPECT_NE(name_with("\"run.stop_tau=2\", \"run.tc=1e-4\""), plain);
  // The analysis clock is part of the point's compare case.
  EXPECT_NE(load_sweep(folder.write(grid + "set = [\"run.stop_tau=2\"]\nsnapshots_per_decade = 3\n"),
                       false).points.at(0).name, plain);
}

TEST(SweepSeeds, ACountOrValuesGiveRealisationsOfEachGridPoint) {
  SweepFolder folder;
  const auto counted = load_sweep(
      folder.write("case = \"base.toml\"\nrestitution = [0.8, 0.9]\nphi = [0.0]\nseeds = 3\n"
                   "set = [\"preparation.seed=10\"]\n"), false);
  ASSERT_EQ(counted.points.size(), 6u);
  EXPECT_EQ(counted.grid_points, 2u);
  EXPECT_EQ(counted.seeds_per_point, 3u);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& p = counted.points[i];
    EXPECT_EQ(p.grid_index, i / 3) << i;
    EXPECT_EQ(p.seed, 10u + i % 3) << i;  // the base case's seed and the next ones
    EXPECT_EQ(p.run_case.preparation.seed, p.seed) << i;
    EXPECT_EQ(p.run_case.system.restitution, i < 3 ? 0.8 : 0.9) << i;
  }
  const auto listed = load_sweep(folder.write(grid + "seeds = [5, 0, 9]\n"), false);
  ASSERT_EQ(listed.points.size(), 3u);
  EXPECT_EQ(listed.points[1].seed, 0u);
  EXPECT_EQ(listed.points[2].run_case.preparation.seed, 9u);
  EXPECT_NE(listed.points[0].name, listed.points[2].name);
}

TEST(SweepSeeds, BadSeedsAreAnInputErrorNamingTheKey) {
  SweepFolder folder;
  for (const char* seeds : {"0", "-2", "20000", "[]", "[1, 1]", "[-1]", "[1.5]", "\"x\"", "2.5"}) {
    const auto message = load_error(folder, grid + "seeds = " + seeds + "\n");
    EXPECT_NE(message.find("seeds"), std::string::npos) << seeds << ": " << message;
    EXPECT_NE(message.find("allowed"), std::string::npos) << seeds << ": " << message;
  }
}

// The state probabilities of a grid point, against a count by hand.
TEST(SweepSeeds, StateProbabilitiesCountTheClassifiedRealisations) {
  const auto summary = state_probabilities({"HC", "CL", "none", "HC", "SB", "HC"});
  EXPECT_EQ(summary.realisations, 6u);
  EXPECT_EQ(summary.classified, 5u);
  EXPECT_DOUBLE_EQ(summary.probability[0], 3.0 / 5.0);  // HC
  EXPECT_DOUBLE_EQ(summary.probability[1], 1.0 / 5.0);  // CL
  EXPECT_DOUBLE_EQ(summary.probability[2], 0.0);        // SS
  EXPECT_DOUBLE_EQ(summary.probability[3], 1.0 / 5.0);  // SB
  EXPECT_EQ(summary.most_probable, "HC");
  EXPECT_EQ(state_probabilities({"SS", "CL"}).most_probable, "CL");  // a tie: the earlier
  const auto none = state_probabilities({"none", "none"});
  EXPECT_EQ(none.classified, 0u);
  EXPECT_EQ(none.most_probable, "none");
  EXPECT_DOUBLE_EQ(none.probability[0], 0.0);
}

// Collisions per particle of homogeneous cooling, C(tau) = (2D / (1 - r^2)) ln(1 + tau)
// (Haff's law in collision counts), to the first stop the case reaches.
TEST(SweepPointNeeds, CollisionsFollowHaffsLawToTheFirstStop) {
  auto with_run = [](const std::string& run) {
    return parse_case("[system]\ndimension = 2\nparticles = 4000\npacking_fraction = 0.05\n"
                      "restitution = 0.995\n[preparation]\nequilibration_collisions = 5\n[run]\n" +
                          run,
                      "needs.toml");
  };
  const double per_tau = 4.0 / (1.0 - 0.995 * 0.995);
  EXPECT_NEAR(estimated_collisions_per_particle(with_run("stop_tau = 100\n")),
              per_tau * std::log(101.0), 1e-9 * per_tau);
  // T = (1 + tau)^-2: T = 1e-4 is tau = 99.
  EXPECT_NEAR(estimated_collisions_per_particle(with_run("stop_temperature = 1e-4\n")),
              per_tau * std::log(100.0), 1e-9 * per_tau);
  EXPECT_DOUBLE_EQ(estimated_collisions_per_particle(
                       with_run("stop_tau = 100\nstop_collisions_per_particle = 50\n")), 50.0);
  const auto c = with_run("stop_collisions_per_particle = 95\n");
  EXPECT_DOUBLE_EQ(estimated_particle_seconds(c),
                   0.5 * 4000 * (95.0 + 5.0) / estimated_collisions_per_second);
  EXPECT_DOUBLE_EQ(estimated_particle_seconds(with_run("stop_tau = 1e6\nstop_wall_seconds = 3\n")), 3.0);
}

// particle_runs = false (the hydro alone) is another result of each point's case: every point
// gets a folder of its own, never the one of its particle run.
TEST(SweepSpec, HydroAlonePointsHaveFoldersOfTheirOwn) {
  SweepFolder folder;
  const std::string two = "case = \"base.toml\"\nrestitution = [0.8, 0.9]\nphi = [0.0]\n";
  const auto particles = load_sweep(folder.write(two), false);
  const auto alone = load_sweep(folder.write(two + "particle_runs = false\n"), false);
  const auto flag = load_sweep(folder.write(two), false, false);  // sweep --no-particles
  ASSERT_EQ(alone.points.size(), 2u);
  EXPECT_TRUE(particles.particle_runs);
  EXPECT_FALSE(alone.particle_runs);
  EXPECT_TRUE(alone.hydro);  // the hydro alone runs the hydro
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& name = alone.points[i].name;
    EXPECT_EQ(name.substr(name.size() - 6), "_hydro") << name;
    EXPECT_NE(name.substr(0, 10), particles.points[i].name.substr(0, 10)) << "same hash";
    EXPECT_EQ(flag.points[i].name, name);
    EXPECT_EQ(result_identity(alone.points[i].run_case),
              result_identity(particles.points[i].run_case));  // the same case
  }
}

TEST(SweepSpec, ParticleRunsKeyIsChecked) {
  SweepFolder folder;
  const auto wrong_type = load_error(folder, grid + "particle_runs = \"no\"\n");
  EXPECT_NE(wrong_type.find("particle_runs = \"no\": allowed true or false"), std::string::npos)
      << wrong_type;
  const auto nothing = load_error(folder, grid + "particle_runs = false\nhydro = false\n");
  EXPECT_NE(nothing.find("particle_runs = false with hydro = false"), std::string::npos)
      << nothing;
  const auto homogeneous =
      load_error(folder, grid + "particle_runs = false\nset = [\"hydro.initial=homogeneous\"]\n");
  EXPECT_NE(homogeneous.find("hydro.initial = \"homogeneous\""), std::string::npos)
      << homogeneous;
  EXPECT_EQ(load_error(folder, grid + "particle_runs = true\nset = [\"hydro.initial=homogeneous\"]\n"),
            "");
}
