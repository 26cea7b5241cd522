// The "auto" hydro grid (comparisons/hydro_grid.hpp) against closed forms written here: the
// Enskog mean free path lambda = 1/(2 sqrt(2) n g) (2D, Henderson g) and 1/(sqrt(2) pi n g)
// (3D, Carnahan-Starling g) sets cells of m lambda; the shear mode's k_perp^2 = n zeta/(2 eta)
// with the Enskog coefficients sets the refinement where the gas is unstable in its box.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "comparisons/comparison_case.hpp"
#include "comparisons/hydro_grid.hpp"
#include "core/case.hpp"

using namespace freecool;
using namespace freecool::comparisons;

namespace {

constexpr double pi = std::numbers::pi;

Case gas(int dimension, long particles, double nu, double r, const std::string& extra = "") {
  const std::string text = "[system]\ndimension = " + std::to_string(dimension) +
                           "\nparticles = " + std::to_string(particles) +
                           "\npacking_fraction = " + std::to_string(nu) +
                           "\nrestitution = " + std::to_string(r) +
                           "\n[run]\nstop_tau = 10.0\n[hydro]\ncells = \"auto\"\n" + extra;
  return parse_case(text, "grid.toml");
}

double henderson(double nu) { return (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu)); }
double carnahan_starling(double nu) { return (1.0 - nu / 2.0) / std::pow(1.0 - nu, 3); }

}  // namespace

// The paper's 2D system at r = 0.99 is stable in its box, so lambda alone sets the cells.
TEST(AutoHydroGrid, CellsOfOneAndTwoMeanFreePathsIn2D) {
  const double nu = 0.057, N = 6400;
  const double n = 4.0 * nu / pi, L = std::sqrt(N * pi / (4.0 * nu));
  const double lambda = 1.0 / (2.0 * std::sqrt(2.0) * n * henderson(nu));
  EXPECT_NEAR(lambda, 4.443, 1e-3);
  for (double m : {1.0, 2.0}) {
    const auto c = gas(2, 6400, nu, 0.99, "mean_free_paths_per_cell = " + std::to_string(m));
    const HydroGrid grid = auto_hydro_grid(c);
    EXPECT_NEAR(grid.mean_free_path, lambda, 1e-12 * lambda);
    EXPECT_EQ(grid.cells, int(std::floor(L / (m * lambda)))) << "m = " << m;
    EXPECT_GE(grid.cell_size, m * lambda);
    EXPECT_FALSE(grid.limited_by_instability);
    EXPECT_DOUBLE_EQ(grid.unstable_wavelength, L);  // no unstable mode fits: the box
  }
  EXPECT_EQ(auto_hydro_grid(gas(2, 6400, nu, 0.99)).cells, 66);
}

TEST(AutoHydroGrid, ThreeDimensionalMeanFreePath) {
  const double nu = 0.157, N = 8000;
  const double n = 6.0 * nu / pi, L = std::cbrt(N * pi / (6.0 * nu));
  const double lambda = 1.0 / (std::sqrt(2.0) * pi * n * carnahan_starling(nu));
  const HydroGrid grid = auto_hydro_grid(gas(3, 8000, nu, 0.99));
  EXPECT_NEAR(grid.mean_free_path, lambda, 1e-12 * lambda);
  EXPECT_EQ(grid.cells, std::max(8, int(std::floor(L / lambda))));
}

// r = 0.3 in a large box: the shear mode is unstable below 2 pi/k_perp, with
// k_perp^2 = n zeta / (2 eta), zeta = (1 - r^2) omega_E / D, eta the Enskog 2D viscosity;
// the grid keeps at least 8 cells per 2 pi/k_c with k_c >= k_perp, finer than lambda.
TEST(AutoHydroGrid, ResolvesTheShortestUnstableWavelength) {
  const double nu = 0.2, r = 0.3, T = 1.0;
  const auto c = gas(2, 100000, nu, r, "mean_free_paths_per_cell = 4.0");
  const double g = henderson(nu), n = 4.0 * nu / pi, L = c.box_side();
  const double omega = 8.0 / std::sqrt(pi) * nu * g * std::sqrt(T);
  const double zeta = (1.0 - r * r) * omega / 2.0;
  const double eta = 0.5 * std::sqrt(T / pi) * (1.0 / g + 2.0 * nu + (1.0 + 8.0 / pi) * nu * nu * g);
  const double k_perp = std::sqrt(n * zeta / (2.0 * eta));
  ASSERT_GT(k_perp, 2.0 * pi / L);
  const HydroGrid grid = auto_hydro_grid(c);
  EXPECT_TRUE(grid.limited_by_instability);
  EXPECT_LE(grid.unstable_wavelength, 2.0 * pi / k_perp * (1.0 + 1e-9));
  EXPECT_GE(grid.cells, int(std::ceil(8.0 * L * k_perp / (2.0 * pi))));
  EXPECT_EQ(grid.cells, int(std::ceil(8.0 * L / grid.unstable_wavelength - 1e-9)));
  EXPECT_LT(grid.cell_size, 4.0 * grid.mean_free_path);
}

TEST(AutoHydroGrid, ResolvedCaseCarriesTheCount) {
  const auto c = gas(2, 6400, 0.057, 0.99);
  const Case resolved = with_resolved_cells(c);
  EXPECT_EQ(resolved.hydro.cells, 66);
  EXPECT_NE(resolved.text.find("cells = 66"), std::string::npos);
  EXPECT_EQ(parse_case(resolved.text, "again.toml").hydro.cells, 66);
  const Case given = with_resolved_cells(parse_case(resolved.text, "x.toml", {"hydro.cells=40"}));
  EXPECT_EQ(given.hydro.cells, 40);  // an integer stays
}

TEST(AutoHydroGrid, MoreThan4096CellsIsAnInputError) {
  // 10^8 disks at nu = 0.5: L ~ 12500, lambda ~ 0.18.
  const auto c = gas(2, 100000000, 0.5, 0.9);
  try {
    auto_hydro_grid(c);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("hydro.mean_free_paths_per_cell"), std::string::npos);
  }
}

TEST(CaseKeys, HydroCellsTakesAnIntegerOrAuto) {
  EXPECT_TRUE(gas(2, 6400, 0.057, 0.9).hydro.auto_cells());
  EXPECT_EQ(parse_case("[system]\ndimension = 2\nparticles = 6400\npacking_fraction = 0.057\n"
                       "restitution = 0.9\n[run]\nstop_tau = 1.0\n[hydro]\ncells = 32\n",
                       "int.toml")
                .hydro.cells,
            32);
  for (const std::string bad : {"cells = 0", "cells = 3", "cells = \"automatic\"", "cells = 1.5",
                                "mean_free_paths_per_cell = 0.5"}) {
    const std::string text = "[system]\ndimension = 2\nparticles = 6400\npacking_fraction = 0.057\n"
                             "restitution = 0.9\n[run]\nstop_tau = 1.0\n[hydro]\n" + bad + "\n";
    try {
      parse_case(text, "bad.toml");
      ADD_FAILURE() << bad;
    } catch (const InputError& error) {
      const std::string key = bad.substr(0, bad.find(' '));
      EXPECT_NE(std::string(error.what()).find("hydro." + key), std::string::npos) << error.what();
    }
  }
}

// A comparison's case (what its stages and a sweep's finished-point check read) holds the count.
TEST(AutoHydroGrid, ComparisonCaseResolvesAuto) {
  const Case resolved = comparison_case(gas(2, 6400, 0.057, 0.99), 5);
  EXPECT_EQ(resolved.hydro.cells, 66);
  const Case given = parse_case(gas(2, 6400, 0.057, 0.99).text, "x.toml", {"hydro.cells=40"});
  EXPECT_EQ(comparison_case(given, 5).hydro.cells, 40);
}
