// The generator and the spectrum of the initial state (hydro/initial_state.hpp):
//  - splitmix64 gives the reference outputs of Vigna's splitmix64.c seeded with 0;
//  - uniform01 lies in [0, 1) with mean 1/2 and variance 1/12;
//  - random_modes lists every integer m with 0 < |m| <= 4 once up to sign: 24 in 2D (49
//    lattice points in the disk of radius 4), 128 in 3D (257 in the ball);
//  - on a grid fine enough for the modes to be discretely orthogonal, the random fields of
//    hydro.initial = "random" have the mean of the homogeneous state and unit RMS.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "core/transport.hpp"
#include "hydro/initial_state.hpp"
#include "hydro/petsc_support.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

TEST(HydroInitialState, SplitmixGivesTheReferenceStream) {
  const std::uint64_t gamma = 0x9e3779b97f4a7c15ULL;
  EXPECT_EQ(splitmix64(0 * gamma), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(1 * gamma), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64(2 * gamma), 0x06c45d188009454fULL);
  EXPECT_EQ(splitmix64(3 * gamma), 0xf88bb8a8724c81ecULL);
}

TEST(HydroInitialState, UniformHasTheMomentsOfTheUnitInterval) {
  const int count = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < count; ++i) {
    const double x = uniform01(42, std::uint64_t(i / 5), std::uint64_t(i % 5));
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / count, variance = sum2 / count - mean * mean;
  // Standard errors: sqrt(1/12 / count) ~ 6.5e-4, and ~ 2e-4 for the variance.
  EXPECT_NEAR(mean, 0.5, 3e-3);
  EXPECT_NEAR(variance, 1.0 / 12.0, 1e-3);
}

TEST(HydroInitialState, RandomModesCoverTheBallOnceUpToSign) {
  for (int dimension : {2, 3}) {
    const auto modes = random_modes(dimension, dimension + 2, 7);
    EXPECT_EQ(modes.size(), dimension == 2 ? 24u : 128u);
    std::set<std::tuple<int, int, int>> seen;
    for (const auto& mode : modes) {
      const int norm2 = mode.m[0] * mode.m[0] + mode.m[1] * mode.m[1] + mode.m[2] * mode.m[2];
      EXPECT_GT(norm2, 0);
      EXPECT_LE(norm2, 16);
      if (dimension == 2) {
        EXPECT_EQ(mode.m[2], 0);
      }
      EXPECT_TRUE(seen.insert({mode.m[0], mode.m[1], mode.m[2]}).second);
      EXPECT_FALSE(seen.count({-mode.m[0], -mode.m[1], -mode.m[2]}));
      for (int f = 0; f < dimension + 2; ++f)
        EXPECT_NEAR(std::hypot(mode.cos_phase[f], mode.sin_phase[f]), 1.0, 1e-15);
    }
  }
}

TEST(HydroInitialState, RandomFieldsHaveUnitRms) {
  ensure_petsc_initialized();
  const double amplitude = 1e-3, nu0 = 0.057;
  for (int dimension : {2, 3}) {
    const int cells = dimension == 2 ? 16 : 10;
    const Case run_case = testing::make_case(
        {"system.dimension=" + std::to_string(dimension), "hydro.initial=random",
         "hydro.cells=" + std::to_string(cells), "hydro.perturbation=1e-3"});
    const Grid grid(dimension, {cells, cells, cells}, run_case.box_side());
    const GranularGas gas(dimension, 0.9, 0.0,
                          {transport::TransportModel::enskog, transport::ContactCorrelation::dense});
    Vec U;
    check(DMCreateGlobalVector(grid.dm(), &U), "DMCreateGlobalVector");
    set_initial_state(run_case, RunOptions{}, grid, gas, U);
    const PetscScalar* u;
    check(VecGetArrayRead(U, &u), "VecGetArrayRead");
    double sum_nu = 0.0, sum_nu2 = 0.0, sum_T = 0.0, sum_T2 = 0.0;
    const std::size_t count = grid.owned_count();
    for (std::size_t c = 0; c < count; ++c) {
      CellState cell;
      ASSERT_TRUE(gas.primitive(&u[c * grid.dof()], cell));
      const double f_nu = (cell.n * gas.particle_volume() / nu0 - 1.0) / amplitude;
      const double f_T = (cell.T - 1.0) / amplitude;
      sum_nu += f_nu;
      sum_nu2 += f_nu * f_nu;
      sum_T += f_T;
      sum_T2 += f_T * f_T;
    }
    check(VecRestoreArrayRead(U, &u), "VecRestoreArrayRead");
    VecDestroy(&U);
    // Removing the mean flow keeps each cell's temperature.
    EXPECT_NEAR(sum_nu / count, 0.0, 1e-9) << "D = " << dimension;
    EXPECT_NEAR(std::sqrt(sum_nu2 / count), 1.0, 1e-9);
    EXPECT_NEAR(sum_T / count, 0.0, 1e-9);
    EXPECT_NEAR(std::sqrt(sum_T2 / count), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace freecool::hydro
