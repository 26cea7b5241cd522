// Classifying a finished sweep again (comparisons/reclassification.hpp, `freecool sweep
// --collect` with criteria): with the default criteria the measures and states recomputed
// from the stored spectra are the stored ones bit for bit, and sweep.h5 holds the points'
// own states and persistent states; with other criteria the states follow the rule applied
// here by hand to the stored spectra (means over the modes computed in the test); a
// reclassification written elsewhere leaves the sweep's own sweep.h5 as it was; out-of-range
// criteria exit 2 naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "comparisons/reclassification.hpp"
#include "comparisons/state_history.hpp"
#include "core/case.hpp"
#include "core/h5.hpp"
#include "small_case.hpp"
#include "support/command.hpp"

namespace fs = std::filesystem;
namespace fc = freecool::comparisons;
using freecool::testing::run_freecool;

namespace {

// Two grid points of 400 disks to tau = 10: r = 0.3 clusters, r = 0.9 stays homogeneous.
class Reclassification : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = freecool::testing::scratch_directory("freecool_reclassification");
    std::ofstream(directory_ / "base.toml") << small_case_text;
    std::ofstream(directory_ / "sweep.toml")
        << "case = \"base.toml\"\nrestitution = [0.3, 0.9]\nphi = [0.0]\n"
           "snapshots_per_decade = 3\nset = [\"run.stop_tau=10\"]\n"
           "[diagram]\ntemperatures = [0.1, 0.01]\n";
    const auto result = run_freecool("sweep " + sweep() + " --no-draw --out " + out().string());
    ASSERT_EQ(result.status, 0) << result.output;
  }
  static void TearDownTestSuite() { fs::remove_all(directory_); }
  static std::string sweep() { return (directory_ / "sweep.toml").string(); }
  static fs::path out() { return directory_ / "out"; }
  static std::vector<fs::path> comparisons() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(out() / "points"))
      files.push_back(entry.path() / "comparison.h5");
    return files;
  }
  static fs::path directory_;
};
fs::path Reclassification::directory_;

std::string decide(double density, double shear, double anisotropy, double cluster_threshold,
                   double shear_threshold) {
  if (density >= cluster_threshold) return anisotropy >= 10.0 ? "SB" : "CL";
  return shear >= shear_threshold ? "SS" : "HC";
}

}  // namespace

TEST_F(Reclassification, DefaultCriteriaReproduceTheStoredMeasuresAndStates) {
  std::vector<std::string> seen;
  for (const auto& file : comparisons()) {
    const auto again = fc::reclassify_particles(file, {});
    freecool::h5::InputFile input(file);
    const auto stored = input.open_group("classification");
    std::vector<std::string> states;
    std::vector<double> density, shear, longitudinal, band, anisotropy;
    for (std::size_t i = 0; i < again.states.size(); ++i) {
      states.push_back(fc::state_label(again.states[i]));
      density.push_back(again.measures[i].density_enhancement);
      shear.push_back(again.measures[i].shear_enhancement);
      longitudinal.push_back(again.measures[i].longitudinal_enhancement);
      band.push_back(again.measures[i].band_fraction);
      anisotropy.push_back(again.measures[i].band_anisotropy);
    }
    EXPECT_EQ(states, stored.read_strings("state")) << file;
    EXPECT_EQ(density, stored.read_doubles("density_enhancement")) << file;
    EXPECT_EQ(shear, stored.read_doubles("shear_enhancement")) << file;
    EXPECT_EQ(longitudinal, stored.read_doubles("longitudinal_enhancement")) << file;
    EXPECT_EQ(band, stored.read_doubles("band_fraction")) << file;
    EXPECT_EQ(anisotropy, stored.read_doubles("band_anisotropy")) << file;
    const auto history = fc::state_history(again.tau, again.states);
    std::vector<std::string> persistent;
    for (const auto& p : history.persistent) persistent.push_back(fc::persistent_label(p));
    EXPECT_EQ(persistent, stored.read_strings("persistent_state")) << file;
    EXPECT_EQ(history.sequence_text(), stored.read_string_attribute("state_sequence")) << file;
    seen.insert(seen.end(), states.begin(), states.end());
  }
  EXPECT_NE(std::find(seen.begin(), seen.end(), "CL"), seen.end()) << "no clustered sample";
  EXPECT_NE(std::find(seen.begin(), seen.end(), "HC"), seen.end()) << "no homogeneous sample";

  // sweep.h5 holds each point's own states, persistent states and summary.
  freecool::h5::InputFile sweep(out() / "sweep.h5");
  const auto points = sweep.open_group("points");
  const auto names = points.read_strings("name");
  const auto final_state = points.read_strings("final_state");
  for (std::size_t p = 0; p < names.size(); ++p) {
    freecool::h5::InputFile comparison(out() / "points" / names[p] / "comparison.h5");
    const auto stored = comparison.open_group("classification");
    const auto point = points.open_group(names[p]);
    EXPECT_EQ(point.read_strings("state"), stored.read_strings("state")) << names[p];
    EXPECT_EQ(point.read_strings("persistent_state"), stored.read_strings("persistent_state"));
    EXPECT_EQ(final_state[p], comparison.read_string_attribute("final_state")) << names[p];
    EXPECT_EQ(point.read_string_attribute("state_sequence"),
              comparison.read_string_attribute("state_sequence"));
  }
}

TEST_F(Reclassification, OtherCriteriaFollowTheRuleOnTheStoredSpectra) {
  fc::ClassificationCriteria criteria;
  criteria.cluster_threshold = 2.0;
  criteria.shear_threshold = 1.5;
  criteria.modes = 4;
  for (const auto& file : comparisons()) {
    const auto again = fc::reclassify_particles(file, criteria);
    freecool::h5::InputFile input(file);
    const auto spectra = input.open_group("structure_factor/particles");
    const auto harmonic = spectra.read_doubles("harmonic");
    const auto density = spectra.read_doubles("density");
    const auto transverse = spectra.read_doubles("transverse");
    const double s_hom = input.open_group("classification")
                             .read_double_attribute("homogeneous_structure_factor");
    const std::size_t modes = harmonic.size() / 3;
    ASSERT_EQ(again.states.size(), density.size() / modes);
    for (std::size_t s = 0; s < again.states.size(); ++s) {
      double density_sum = 0.0, shear_sum = 0.0;
      int counted = 0;
      for (std::size_t m = 0; m < modes; ++m) {
        const double n2 = harmonic[3 * m] * harmonic[3 * m] +
                          harmonic[3 * m + 1] * harmonic[3 * m + 1] +
                          harmonic[3 * m + 2] * harmonic[3 * m + 2];
        if (n2 > 16.0) continue;
        density_sum += density[s * modes + m];
        shear_sum += transverse[s * modes + m];
        ++counted;
      }
      ASSERT_EQ(counted, 24);  // 2D: the half plane of 0 < |n| <= 4 holds 24 wave vectors
      const double d = density_sum / (counted * s_hom), t = shear_sum / counted;
      EXPECT_NEAR(again.measures[s].density_enhancement, d, 1e-12 * d);
      EXPECT_NEAR(again.measures[s].shear_enhancement, t, 1e-12 * t);
      EXPECT_EQ(fc::state_label(again.states[s]),
                decide(d, t, again.measures[s].band_anisotropy, 2.0, 1.5))
          << file << " sample " << s;
    }
  }
  criteria.modes = 9;
  EXPECT_THROW(fc::reclassify_particles(comparisons().front(), criteria), freecool::InputError);
}

TEST_F(Reclassification, CollectingElsewhereWithOtherCriteriaLeavesTheSweepAsItWas) {
  const auto own = out() / "sweep.h5";
  const auto written = fs::last_write_time(own);
  const auto other = directory_ / "strict" / "sweep.h5";
  const auto result = run_freecool("sweep " + sweep() + " --out " + out().string() +
                                   " --collect --no-draw --result " + other.string() +
                                   " --cluster-threshold 50 --persistence 0");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_EQ(fs::last_write_time(own), written);
  freecool::h5::InputFile sweep(other);
  const auto points = sweep.open_group("points");
  EXPECT_EQ(points.read_double_attribute("cluster_threshold"), 50.0);
  EXPECT_EQ(points.read_double_attribute("persistence_decades"), 0.0);
  fc::ClassificationCriteria criteria;
  criteria.cluster_threshold = 50.0;
  criteria.persistence_decades = 0.0;
  for (const auto& name : points.read_strings("name")) {
    const auto again =
        fc::reclassify_particles(out() / "points" / name / "comparison.h5", criteria);
    std::vector<std::string> states;
    for (const auto state : again.states) states.push_back(fc::state_label(state));
    EXPECT_EQ(points.open_group(name).read_strings("state"), states) << name;
    // Persistence 0: every sample's state is its persistent state.
    EXPECT_EQ(points.open_group(name).read_strings("persistent_state"), states) << name;
  }
  // The temperature lines of the sweep file: one state per line per point, and per grid point.
  EXPECT_EQ(sweep.open_group("grid/at_temperature").children().size(), 2u);
  EXPECT_EQ(sweep.open_group("grid/at_temperature/01").read_double_attribute("granular_temperature"),
            0.01);
}

TEST_F(Reclassification, OutOfRangeCriteriaExitTwoNamingTheOption) {
  for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
           {"--modes", "9"}, {"--modes", "0"}, {"--persistence", "-1"},
           {"--cluster-threshold", "0"}, {"--shear-threshold", "-2"}}) {
    const auto result = run_freecool("sweep " + sweep() + " --out " + out().string() +
                                     " --collect --no-draw --result " +
                                     (directory_ / "bad" / "sweep.h5").string() + " " + option +
                                     " " + value);
    EXPECT_EQ(result.status, 2) << option << " " << value << ": " << result.output;
    EXPECT_NE(result.output.find(option), std::string::npos) << result.output;
  }
  EXPECT_FALSE(fs::exists(directory_ / "bad" / "sweep.h5"));
  const auto listed = run_freecool("sweep " + sweep() + " --list --result " +
                                   (directory_ / "bad" / "sweep.h5").string());
  EXPECT_EQ(listed.status, 2) << listed.output;
  EXPECT_NE(listed.output.find("--result"), std::string::npos) << listed.output;
}
