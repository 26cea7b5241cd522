// The sweep's figure observables (comparisons/sweep_observables.hpp): points group into phi
// families by everything but phi; sweep.h5 gets every point's bump as its comparison.h5
// says, and the kurtosis collapse of each family from the points' kurtosis curves
// (constructed here as functions of 1/Gamma on Haff's cooling: they collapse).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "comparisons/comparison_file.hpp"
#include "comparisons/state_history.hpp"
#include "comparisons/sweep_observables.hpp"
#include "core/h5.hpp"
#include "small_case.hpp"

namespace fs = std::filesystem;
using namespace freecool;
using namespace freecool::comparisons;

namespace {

SweepPoint point(std::size_t index, double r, double phi, std::uint64_t seed = 1) {
  SweepPoint p;
  p.index = index;
  p.name = "point" + std::to_string(index);
  p.restitution = r;
  p.phi = phi;
  p.seed = seed;
  p.particles = 400;
  p.packing_fraction = 0.05;
  return p;
}

// A finished point: comparison.h5 with a kurtosis of 1/Gamma alone and the given bump.
void write_point(const fs::path& points_dir, const SweepPoint& p, double bump_height) {
  ComparisonResults results;
  results.particles.resize(1);  // one sample at tau = 0, HC
  results.particle_history = state_history({0.0}, {CoolingState::homogeneous}, 0.25);
  for (int k = -20; k <= 30; ++k) {
    const double tau = std::pow(10.0, k / 10.0);
    const double inverse_gamma = 1.0 / ((1.0 + tau) * (1.0 + tau) * std::abs(p.phi));
    results.kurtosis.tau.push_back(tau);
    results.kurtosis.inverse_gamma.push_back(inverse_gamma);
    results.kurtosis.speed.push_back(3.2 + 1.5 / (1.0 + inverse_gamma));
  }
  results.energy.bump = {bump_height > 1.05, bump_height, bump_height > 1.05 ? 2.0 : -1.0,
                         bump_height > 1.05 ? 5.0 : -1.0};
  fs::create_directories(points_dir / p.name);
  write_comparison_file(points_dir / p.name / "comparison.h5",
                        parse_case(small_case_text, "small.toml"), results);
}

}  // namespace

TEST(SweepObservables, PhiFamiliesShareEverythingButPhi) {
  const std::vector<SweepPoint> points = {
      point(0, 0.9, -1e-4), point(1, 0.9, 0.0),      point(2, 0.9, -1e-3), point(3, 0.9, 1e-3),
      point(4, 0.6, -1e-3), point(5, 0.9, -1e-2, 2), point(6, 0.6, -1e-2)};
  const auto families = phi_families(points);
  ASSERT_EQ(families.size(), 2u);  // wells at r = 0.9 seed 1; wells at r = 0.6
  EXPECT_EQ(families[0], (std::vector<std::size_t>{0, 2}));  // by |phi|
  EXPECT_EQ(families[1], (std::vector<std::size_t>{4, 6}));
}

TEST(SweepObservables, BumpsAndKurtosisCollapseGoToTheSweepFile) {
  const auto directory =
      fs::temp_directory_path() / ("freecool_observables_" + std::to_string(getpid()));
  fs::remove_all(directory);
  SweepSpec spec;
  spec.points = {point(0, 0.99, -1e-3), point(1, 0.99, -1e-4), point(2, 0.99, -1e-5)};
  write_point(directory / "points", spec.points[0], 1.0);
  write_point(directory / "points", spec.points[1], 1.3);  // the third never finished
  {
    auto file = h5::File::create(directory / "sweep.h5", "");
    file.create_group("points");
    write_sweep_observables(file, spec, directory / "points");
    file.commit();
  }
  h5::InputFile file(directory / "sweep.h5");
  const auto points = file.open_group("points");
  EXPECT_EQ(points.read_integers("bump_found"), (std::vector<std::int64_t>{0, 1, 0}));
  EXPECT_EQ(points.read_doubles("bump_height"), (std::vector<double>{1.0, 1.3, -1.0}));
  EXPECT_EQ(points.read_doubles("bump_onset_tau"), (std::vector<double>{-1.0, 2.0, -1.0}));
  const auto collapse = file.open_group("kurtosis_collapse");
  EXPECT_EQ(collapse.read_doubles("curves"), (std::vector<double>{2.0}));
  EXPECT_EQ(collapse.read_strings("points"),
            (std::vector<std::string>{"point1 point0"}));  // by |phi|
  EXPECT_EQ(collapse.read_doubles("phi_sign"), (std::vector<double>{-1.0}));
  EXPECT_LT(collapse.read_doubles("spread_inverse_gamma")[0], 1e-3);
  EXPECT_GT(collapse.read_doubles("spread_tau")[0], 0.1);
  EXPECT_LT(collapse.read_doubles("ratio")[0], 0.01);
  fs::remove_all(directory);
}
