// Cold supersonic flow against a closed form: a sinusoidal velocity u = u0 sin(k x) in a gas
// with c << u0 (Mach 700 here) is pressureless to O(c^2 t / (u0 L)) and steepens along its
// characteristics, u(x, t) = u0 sin(k x0), x = x0 + t u0 sin(k x0), with a density
// n0 / (1 + k u0 t cos(k x0)) that becomes singular at the caustic t* = 1/(k u0). The test
// runs to 0.8 t*, where the compression is fivefold:
//  - with the dual-energy update (hydro/equations.hpp) the run keeps n, T > 0, its velocity
//    follows the characteristic solution and its densest cell is compressed;
//  - the total-energy update alone (-hydro_energy total) loses positivity before 0.8 t*, as
//    the internal energy is then the difference of two nearly equal numbers.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "hydro/sample_clock.hpp"
#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

constexpr double u0 = 1000.0;  // T = 1: c ~ 1.4, Mach ~ 700
constexpr double end_fraction = 0.8;

Case cold_case(double t_end) {
  // r = 0.99: the cooling over t_end ~ 0.4 changes T by ~0.1%, nothing for the flow; the
  // tau clock (sample_clock.hpp) makes the end time exact.
  const double tau_end = tau_of(testing::make_case({"system.restitution=0.99"}), t_end);
  return testing::make_case({"system.restitution=0.99", "hydro.initial=mode",
                             "hydro.mode=density", "hydro.perturbation=1e-12",
                             fmt::format("run.stop_tau={:.17g}", tau_end),
                             "output.samples_per_decade=5"});
}

Summary run_cold(const std::string& energy, int cells, double& t_star, double& L) {
  const Case probe = testing::make_case({});
  L = probe.box_side();
  const double k = 2.0 * std::numbers::pi / L;
  t_star = 1.0 / (k * u0);
  auto options = testing::quiet_options();
  options.cells = {cells, 4, 0};
  // The density mode of amplitude 1e-12 with a velocity ratio u0/A: u_x = u0 sin(k x),
  // nu = nu0 (1 + 1e-12 cos k x), T = 1.
  options.mode_velocity_ratio = u0 / 1e-12;
  options.petsc_args = {"-hydro_energy", energy};
  return run_hydro(cold_case(end_fraction * t_star), options);
}

// The characteristic solution at (x, t): solve x = x0 + t u0 sin(k x0) for x0 (Newton).
double characteristic_velocity(double x, double t, double k) {
  double x0 = x;
  for (int i = 0; i < 60; ++i) {
    const double g = x0 + t * u0 * std::sin(k * x0) - x;
    x0 -= g / (1.0 + t * u0 * k * std::cos(k * x0));
  }
  return u0 * std::sin(k * x0);
}

struct ColdResult {
  double error, densest, coldest;
};

ColdResult cold_result(int cells) {
  double t_star = 0.0, L = 0.0;
  const auto summary = run_cold("dual", cells, t_star, L);
  EXPECT_NEAR(summary.time, end_fraction * t_star, 1e-9 * t_star);
  const auto& f = summary.final_fields;
  const double k = 2.0 * std::numbers::pi / L;
  ColdResult result{0.0, 0.0, 1e300};
  for (int j = 0; j < f.cells[1]; ++j)
    for (int i = 0; i < f.cells[0]; ++i) {
      const std::size_t c = std::size_t(j) * f.cells[0] + i;
      const double x = (i + 0.5) * L / f.cells[0];
      const double exact = characteristic_velocity(x, summary.time, k);
      result.error += std::pow(f.velocity[2 * c] - exact, 2);
      result.densest = std::max(result.densest, f.packing_fraction[c]);
      result.coldest = std::min(result.coldest, f.granular_temperature[c]);
    }
  result.error = std::sqrt(result.error / f.size()) / u0;
  std::printf("cold flow at %.2f t*, %d cells: velocity L2 error / u0 %.3e, densest nu %.3f, "
              "min T %.3g\n",
              end_fraction, cells, result.error, result.densest, result.coldest);
  return result;
}

TEST(ColdFlow, DualEnergyFollowsTheCharacteristicsToNearTheCaustic) {
  const ColdResult coarse = cold_result(64), fine = cold_result(128);
  for (const auto& r : {coarse, fine}) EXPECT_GT(r.coldest, 0.0);
  // The error is the scheme's (limited slopes at the steepening front and the extrema): a few
  // per cent of u0, falling with the grid.
  EXPECT_LT(coarse.error, 0.025);
  EXPECT_LT(fine.error, 0.015);
  EXPECT_LT(fine.error, 0.85 * coarse.error);
  // Fivefold compression at the caustic in the exact solution; the cells average it.
  EXPECT_GT(fine.densest, 2.0 * 0.057);
}

TEST(ColdFlow, TotalEnergyUpdateAloneLosesPositivityBeforeTheCaustic) {
  double t_star = 0.0, L = 0.0;
  try {
    run_cold("total", 64, t_star, L);
    ADD_FAILURE() << "the total-energy update reached 0.8 t*";
  } catch (const InputError& error) {
    FAIL() << "refused as input: " << error.what();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("positivity lost"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace freecool::hydro
