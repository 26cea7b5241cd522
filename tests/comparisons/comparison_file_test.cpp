// The comparison.h5 writer: every name that its readers (report/make_report.py,
// report/phase_diagram.py and the sweep, listed here by hand from those readers) look up is
// written, the values come back as given, and make_report.py itself runs on the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "comparisons/compare.hpp"
#include "comparisons/comparison_file.hpp"
#include "core/h5.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;
using namespace freecool;
using namespace freecool::comparisons;

namespace {

SampleAnalysis sample(double tau, CoolingState state, double density, double shear) {
  SampleAnalysis s;
  s.tau = tau;
  s.time = 3.0 * tau;
  s.granular_temperature = 1.0 / ((1.0 + tau) * (1.0 + tau));
  s.state = state;
  s.measures.density_enhancement = density;
  s.measures.longitudinal_enhancement = 1.0;
  s.measures.shear_enhancement = shear;
  s.measures.band_fraction = 0.3;
  s.measures.band_anisotropy = 2.0;
  s.measures.shear_energy_fraction = 0.01;
  s.measures.homogeneous_structure_factor = 0.8;
  s.spectrum.box_side = 100.0;
  s.spectrum.modes = {WaveVectorMode{{1, 0, 0}, 0.0628, density, 1.0, shear, 0.0},
                      WaveVectorMode{{0, 1, 0}, 0.0628, density, 1.0, shear, 0.0},
                      WaveVectorMode{{1, 1, 0}, 0.0889, 1.0, 1.0, 1.0, 0.0}};
  s.density_kmin = density;
  s.longitudinal_kmin = 1.0;
  s.transverse_kmin = shear;
  s.clusters = 390;
  s.largest_cluster = 3;
  s.cluster_sizes = {{1.0, 2.0, 3.0}, {382.0, 7.0, 1.0}, {382.0 / 390.0, 389.0 / 390.0, 1.0},
                     {1.0 / 3.0, 2.0 / 3.0, 1.0}};
  // Shapes of three of the clusters (labels 0: a triangle, 1: a pair, 2: a single particle).
  s.cluster_size = {3, 2, 1};
  s.cluster_shapes.radius_of_gyration = {0.577, 0.5, 0.0};
  s.cluster_shapes.local_packing = {0.2, 0.1, 0.05};
  s.cluster_shapes.percolating = {0, 0, 0};
  s.cluster_shapes.by_size = {0, 1, 2};
  s.cluster_shapes.mean_local_packing = 0.06;
  return s;
}

ComparisonResults synthetic_results() {
  ComparisonResults r;
  r.particles = {sample(0.0, CoolingState::homogeneous, 1.0, 1.0),
                 sample(1.0, CoolingState::homogeneous, 2.0, 3.0),
                 sample(2.0, CoolingState::strong_shear, 2.5, 5.0)};
  r.hydro = {sample(0.0, CoolingState::homogeneous, 1.0, 1.0),
             sample(1.0, CoolingState::homogeneous, 1.5, 2.0),
             sample(2.0, CoolingState::homogeneous, 1.8, 3.0)};
  auto& p = r.prediction;
  p.tau = {0.0, 1.0, 2.0};
  p.collisions_per_particle = {0.0, 10.0, 15.0};
  p.density_kmin = p.transverse_kmin = p.density_enhancement = {1.0, 2.0, 3.0};
  p.shear_enhancement = {1.0, 3.0, 6.0};
  p.shear_rate_kmin = p.density_rate_kmin = {0.01, 0.02, 0.03};
  auto& c = r.cooling;
  c.particles_tau = c.theory_tau = c.hydro_tau = {0.0, 1.0, 2.0};
  c.particles_q_haff = c.theory_q_haff = c.hydro_q_haff = {1.0, 0.98, 0.95};
  c.homogeneous_until_tau = 2.0;
  c.hydro_max_relative_deviation = 0.02;
  c.theory_max_relative_deviation = 0.03;
  c.hydro_compared_until_tau = c.theory_compared_until_tau = 2.0;
  auto& k = r.kurtosis;
  k.tau = {0.0, 1.0, 2.0};
  k.component = {3.0, 3.01, 3.02};
  k.speed = {3.2, 3.21, 3.22};
  k.inverse_gamma = {1000.0, 250.0, 111.1};
  k.maxwell_speed = 3.2451;
  k.cooling_component = 3.01;
  r.onset.predicted = {1.5, -1.0};
  r.onset.particles = {1.4, -1.0};
  r.onset.hydro = {-1.0, -1.0};
  // Every run counts (persistence 0): the particles go HC>SS, the hydro stays HC.
  r.particle_history = state_history({0.0, 1.0, 2.0},
                                     {CoolingState::homogeneous, CoolingState::homogeneous,
                                      CoolingState::strong_shear}, 0.0);
  r.hydro_history = state_history({0.0, 1.0, 2.0}, std::vector<CoolingState>(3), 0.0);
  r.analysis.criteria.persistence_decades = 0.0;
  auto& e = r.energy;
  e.tau = {0.0, 1.0, 2.0};
  e.kinetic_energy = {400.0, 100.0, 150.0};
  e.potential_energy = {-1.0, -2.0, -40.0};
  e.pressure = {0.06, 0.02, 0.01};
  e.granular_temperature = {1.0, 0.25, 0.375};
  e.number_density = 0.064;
  e.hard_core_compressibility = 1.1;
  e.bump = {true, 1.5, 1.0, 2.0};
  return r;
}

fs::path fresh_directory() {
  const auto directory =
      fs::temp_directory_path() / ("freecool_comparison_file_" + std::to_string(getpid()));
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

}  // namespace

TEST(ComparisonFile, WritesEveryNameItsReadersUse) {
  const auto directory = fresh_directory();
  const Case run_case = parse_case(small_case_text, "small.toml");
  write_comparison_file(directory / "comparison.h5", run_case, synthetic_results());
  h5::InputFile file(directory / "comparison.h5");

  for (const char* attribute : {"case", "dimension", "box_side", "final_state", "state_sequence",
                                "particles", "packing_fraction", "restitution", "phi"})
    EXPECT_TRUE(file.has_attribute(attribute)) << attribute;
  const std::vector<std::pair<std::string, std::vector<std::string>>> datasets = {
      {"classification", {"tau", "time", "granular_temperature", "state", "density_enhancement",
                          "longitudinal_enhancement", "shear_enhancement", "band_fraction",
                          "band_anisotropy", "shear_energy_fraction", "persistent_state",
                          "sequence/state", "sequence/start_tau",
                          "temperature_lines/granular_temperature", "temperature_lines/state",
                          "temperature_lines/crossing_tau"}},
      {"hydro_classification", {"tau", "state", "persistent_state", "density_enhancement",
                                "shear_enhancement", "density_growth", "longitudinal_growth",
                                "shear_growth", "temperature_lines/state"}},
      {"structure_factor/particles", {"tau", "harmonic", "wave_number", "density", "longitudinal",
                                      "transverse", "density_kmin", "longitudinal_kmin",
                                      "transverse_kmin"}},
      {"structure_factor/hydro", {"tau", "density_kmin", "transverse_kmin"}},
      {"structure_factor/linear", {"tau", "collisions_per_particle", "density_kmin",
                                   "transverse_kmin", "density_enhancement", "shear_enhancement",
                                   "shear_rate_kmin", "density_rate_kmin"}},
      {"clusters", {"tau", "clusters", "largest", "largest_radius_of_gyration",
                    "largest_local_packing", "largest_percolating", "large_clusters_local_packing",
                    "mean_local_packing", "fractal_dimension", "fractal_minimum_size",
                    "fractal_maximum_size", "fractal_clusters", "fractal_bins"}},
      {"clusters/0002", {"size", "count", "cumulative", "normalised_size", "shape_size",
                         "radius_of_gyration", "local_packing", "percolating"}},
      {"energy", {"tau", "kinetic_energy", "potential_energy", "pressure", "granular_temperature"}},
      {"kurtosis", {"tau", "component", "speed", "inverse_gamma"}},
      {"cooling", {"particles_tau", "particles_q_haff", "theory_tau", "theory_q_haff",
                   "hydro_tau", "hydro_q_haff"}},
      {"onset", {"kind", "predicted_tau", "particles_tau", "hydro_tau"}}};
  for (const auto& [group, names] : datasets)
    for (const auto& name : names) EXPECT_TRUE(file.exists(group + "/" + name)) << group << "/" << name;
  const std::vector<std::pair<std::string, std::vector<std::string>>> attributes = {
      {"classification", {"homogeneous_structure_factor", "rule", "cluster_threshold",
                          "shear_threshold", "band_threshold", "persistence_decades",
                          "state_sequence", "final_state", "transient"}},
      {"hydro_classification", {"rule", "state_sequence", "final_state", "transient"}},
      {"clusters", {"contact_distance", "packing_inner_radius", "packing_radius", "minimum_size",
                    "largest_count"}},
      {"clusters/0000", {"tau", "granular_temperature", "fractal_dimension"}},
      {"energy", {"number_density", "hard_core_compressibility", "bump_found", "bump_height",
                  "bump_onset_tau", "bump_peak_tau", "bump_after_tau", "bump_minimum_rise"}},
      {"kurtosis", {"maxwell_speed", "cooling_component"}},
      {"cooling", {"homogeneous_until_tau", "hydro_max_relative_deviation",
                   "theory_max_relative_deviation", "hydro_compared_until_tau",
                   "theory_compared_until_tau"}},
      {"onset", {"definition"}}};
  for (const auto& [group, names] : attributes)
    for (const auto& name : names)
      EXPECT_TRUE(file.open_group(group).has_attribute(name)) << group << " @" << name;
  fs::remove_all(directory);
}

TEST(ComparisonFile, ValuesComeBackAsGiven) {
  const auto directory = fresh_directory();
  const Case run_case = parse_case(std::string(small_case_text) +
                                       "[stability]\ntemperatures = [0.5, 0.2, 1e-3]\n",
                                   "small.toml");
  write_comparison_file(directory / "comparison.h5", run_case, synthetic_results());
  h5::InputFile file(directory / "comparison.h5");
  EXPECT_EQ(file.read_string_attribute("case"), run_case.text);
  EXPECT_EQ(file.read_string_attribute("final_state"), "SS");
  EXPECT_EQ(file.read_string_attribute("state_sequence"), "HC>SS");
  EXPECT_EQ(file.read_integer_attribute("particles"), 400);
  EXPECT_DOUBLE_EQ(file.read_double_attribute("box_side"), run_case.box_side());
  const auto classification = file.open_group("classification");
  EXPECT_EQ(classification.read_doubles("tau"), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(classification.read_strings("state"), (std::vector<std::string>{"HC", "HC", "SS"}));
  EXPECT_EQ(classification.read_doubles("shear_enhancement"), (std::vector<double>{1.0, 3.0, 5.0}));
  EXPECT_EQ(classification.read_strings("persistent_state"),
            (std::vector<std::string>{"HC", "HC", "SS"}));
  EXPECT_EQ(classification.read_string_attribute("state_sequence"), "HC>SS");
  EXPECT_EQ(classification.read_strings("sequence/state"), (std::vector<std::string>{"HC", "SS"}));
  EXPECT_EQ(classification.read_doubles("sequence/start_tau"), (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(classification.read_integer_attribute("transient"), 0);
  EXPECT_EQ(classification.read_double_attribute("persistence_decades"), 0.0);
  // The case's stability.temperatures against T_g = 1, 1/4, 1/9: T_g < 0.5 first at tau = 1
  // (HC), < 0.2 at tau = 2 (SS), never below 1e-3.
  const auto lines = classification.open_group("temperature_lines");
  EXPECT_EQ(lines.read_doubles("granular_temperature"), (std::vector<double>{0.5, 0.2, 1e-3}));
  EXPECT_EQ(lines.read_strings("state"), (std::vector<std::string>{"HC", "SS", "none"}));
  EXPECT_EQ(lines.read_doubles("crossing_tau"), (std::vector<double>{1.0, 2.0, -1.0}));
  const auto hydro = file.open_group("hydro_classification");
  EXPECT_EQ(hydro.read_string_attribute("final_state"), "HC");
  EXPECT_NE(hydro.read_string_attribute("rule").find("density_growth >= cluster_threshold"),
            std::string::npos);
  // Spectra: samples x modes, row-major.
  const auto spectrum = file.open_group("structure_factor/particles");
  EXPECT_EQ(spectrum.shape("density"), (std::vector<hsize_t>{3, 3}));
  EXPECT_EQ(spectrum.read_doubles("density"),
            (std::vector<double>{1.0, 1.0, 1.0, 2.0, 2.0, 1.0, 2.5, 2.5, 1.0}));
  EXPECT_EQ(spectrum.read_doubles("harmonic"),
            (std::vector<double>{1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0}));
  EXPECT_EQ(file.open_group("clusters").read_doubles("largest"), (std::vector<double>(3, 3.0)));
  // Shapes: clusters of >= 2 particles, largest first; the series take the largest.
  const auto shapes = file.open_group("clusters/0001");
  EXPECT_EQ(shapes.read_doubles("shape_size"), (std::vector<double>{3.0, 2.0}));
  EXPECT_EQ(shapes.read_doubles("radius_of_gyration"), (std::vector<double>{0.577, 0.5}));
  EXPECT_EQ(file.open_group("clusters").read_doubles("largest_local_packing"),
            (std::vector<double>(3, 0.2)));
  const auto energy = file.open_group("energy");
  EXPECT_EQ(energy.read_doubles("kinetic_energy"), (std::vector<double>{400.0, 100.0, 150.0}));
  EXPECT_EQ(energy.read_integer_attribute("bump_found"), 1);
  EXPECT_DOUBLE_EQ(energy.read_double_attribute("bump_height"), 1.5);
  EXPECT_DOUBLE_EQ(energy.read_double_attribute("bump_onset_tau"), 1.0);
  const auto onset = file.open_group("onset");
  EXPECT_EQ(onset.read_strings("kind"), (std::vector<std::string>{"shear", "clustering"}));
  EXPECT_EQ(onset.read_doubles("predicted_tau"), (std::vector<double>{1.5, -1.0}));
  EXPECT_EQ(onset.read_doubles("particles_tau"), (std::vector<double>{1.4, -1.0}));
  EXPECT_DOUBLE_EQ(file.open_group("cooling").read_double_attribute("theory_max_relative_deviation"),
                   0.03);
  fs::remove_all(directory);
}

TEST(ComparisonFile, WithoutHydroTheHydroGroupsAreAbsent) {
  const auto directory = fresh_directory();
  auto results = synthetic_results();
  results.hydro.clear();
  results.cooling.hydro_tau.clear();
  results.cooling.hydro_q_haff.clear();
  write_comparison_file(directory / "comparison.h5", parse_case(small_case_text, "small.toml"), results);
  h5::InputFile file(directory / "comparison.h5");
  EXPECT_FALSE(file.exists("hydro_classification"));
  EXPECT_FALSE(file.exists("structure_factor/hydro"));
  EXPECT_FALSE(file.exists("cooling/hydro_tau"));
  EXPECT_EQ(file.open_group("onset").read_doubles("hydro_tau"), (std::vector<double>{-1.0, -1.0}));
  fs::remove_all(directory);
}

// The report script reads the file written here (particles.h5 and stability.h5 are optional
// to it): it fails on any name it looks up that the writer left out.
TEST(ComparisonFile, MakeReportRunsOnTheWrittenFile) {
  const auto directory = fresh_directory();
  write_comparison_file(directory / "comparison.h5", parse_case(small_case_text, "small.toml"),
                        synthetic_results());
  ASSERT_NO_THROW(run_report_script("make_report.py", {directory.string()}));
  EXPECT_TRUE(fs::exists(directory / "report" / "index.html"));
  fs::remove_all(directory);
}
