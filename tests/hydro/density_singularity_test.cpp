// The density-singularity stop (hydro/README.md): the dense contact value diverges at random
// close packing nu_c = 0.82 (2D, Torquato) and is held finite from nu_c - 0.001, where the
// equations describe no gas of hard particles. A run whose densest cell gets there ends with
// stop reason "density_singularity" at that step, its samples intact; a run that stays below
// does not.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/h5.hpp"
#include "command_test_support.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

constexpr int nx = 32, ny = 4;

// A gas at rest, T = 1, with nu = mean + amplitude cos(2 pi x / L) along x.
std::filesystem::path write_dense_fields(const std::filesystem::path& dir, double mean,
                                         double amplitude) {
  std::vector<double> nu(nx * ny), u(2 * nx * ny, 0.0), T(nx * ny, 1.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      nu[j * nx + i] = mean + amplitude * std::cos(2.0 * std::numbers::pi * (i + 0.5) / nx);
  const auto path = dir / "dense.h5";
  auto file = h5::File::create(path, "");
  file.write("packing_fraction", nu);
  file.write("velocity", u, nx * ny, 2);
  file.write("granular_temperature", T);
  file.commit();
  return path;
}

Summary run_dense(double mean, double amplitude, const std::string& name) {
  const auto dir = testing::scratch("density_singularity", name);
  const auto file = write_dense_fields(dir, mean, amplitude);
  auto options = testing::quiet_options();
  options.cells = {nx, ny, 0};
  return run_hydro(testing::make_case({"hydro.initial=\"file\"",
                                       "hydro.initial_file=\"" + file.string() + "\"",
                                       "system.packing_fraction=" + std::to_string(mean),
                                       "run.stop_tau=0.01"}),
                   options);
}

TEST(DensitySingularity, ACellAtClosePackingStopsTheRunAndSaysSo) {
  // The densest cells start at 0.825 > 0.819: the first accepted step finds them there.
  ::testing::internal::CaptureStderr();
  const Summary summary = run_dense(0.70, 0.125, "past");
  const std::string message = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(summary.stop_reason, "density_singularity");
  EXPECT_EQ(summary.steps, 1);
  EXPECT_GT(summary.tau, 0.0);
  EXPECT_LT(summary.tau, 0.01);
  EXPECT_NE(message.find("density singularity at tau = "), std::string::npos) << message;
  EXPECT_NE(message.find("nu_c = 0.82"), std::string::npos) << message;
  // The samples up to the stop are kept and finite; the last is the state at the stop.
  const auto& s = summary.timeseries;
  ASSERT_GE(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.time.back(), summary.time);
  EXPECT_GE(s.max_packing_fraction.back(), 0.82 - 1e-3);
  for (double T : s.granular_temperature) EXPECT_TRUE(std::isfinite(T) && T > 0.0);
}

TEST(DensitySingularity, ADenseGasBelowClosePackingRunsToItsEnd) {
  // The same profile peaking at 0.815, below the cap: the pressure drives it apart.
  const Summary summary = run_dense(0.69, 0.125, "below");
  EXPECT_EQ(summary.stop_reason, "stop_tau");
  EXPECT_GT(summary.steps, 1);
  EXPECT_NEAR(summary.tau, 0.01, 1e-12);
  EXPECT_LT(summary.timeseries.max_packing_fraction.back(), 0.82 - 1e-3);
}

}  // namespace
}  // namespace freecool::hydro
