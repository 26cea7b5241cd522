// A homogeneous hydro start must follow the mean-field cooling law of physics.md section 3,
// d theta/d tau = -2 psi(gamma0/theta) theta^(3/2): against the lead's CVODE integration
// (stability/cooling.hpp) to 1e-6 relative, and against the closed forms (Haff for psi = 1,
// the erfi form for a shoulder) computed here, in 2D and 3D, hard, repulsive and attractive.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/kinetic.hpp"
#include "hydro_test_support.hpp"
#include "stability/cooling.hpp"

namespace freecool::hydro {
namespace {

// erfi(x) = (2/sqrt(pi)) sum_n x^(2n+1) / (n! (2n+1)): all terms positive, so the series is
// accurate to round-off for the moderate x used here.
double erfi(double x) {
  double term = x, sum = 0.0;  // term = x^(2n+1)/n!
  for (int n = 0; n < 400; ++n) {
    sum += term / (2 * n + 1);
    term *= x * x / (n + 1);
    if (term < 1e-18 * sum) break;
  }
  return 2.0 / std::sqrt(std::numbers::pi) * sum;
}

// Repulsive case in closed form (physics.md 3):
// tau(theta) = (1/2) sqrt(pi/gamma0) [erfi(sqrt(gamma0/theta)) - erfi(sqrt(gamma0))].
double shoulder_tau(double theta, double gamma0) {
  return 0.5 * std::sqrt(std::numbers::pi / gamma0) *
         (erfi(std::sqrt(gamma0 / theta)) - erfi(std::sqrt(gamma0)));
}

struct CoolingCase {
  int dimension;
  double phi;
  std::string diffusion;  // -hydro_diffusion: the step differs, the state must not
};

std::string name_of(const ::testing::TestParamInfo<CoolingCase>& info) {
  const double phi = info.param.phi;
  return std::to_string(info.param.dimension) + "D_" +
         (phi == 0.0 ? "hard" : (phi > 0.0 ? "shoulder" : "well")) + "_" + info.param.diffusion;
}

class HomogeneousCooling : public ::testing::TestWithParam<CoolingCase> {};

TEST_P(HomogeneousCooling, FollowsMeanFieldOdeToOnePartPerMillion) {
  const auto [dimension, phi, diffusion] = GetParam();
  const Case run_case = testing::make_case(
      {"system.dimension=" + std::to_string(dimension), "potential.phi=" + std::to_string(phi),
       "run.stop_tau=10", "hydro.cells=4", "hydro.cfl=0.01",
       // A large box makes the cells wide, so the step is set by the sink (the cooling
       // itself) rather than by sound or diffusion across a (here empty) cell.
       "system.particles=1000000"});
  auto options = testing::quiet_options();
  options.petsc_args = {"-hydro_diffusion", diffusion};
  // The Euler part and the sink go through SSP RK3 (explicit, rkl2) or the explicit part of
  // ARKIMEX 2e (imex, second order): 1e-6 and 1e-5 at cfl = 0.01.
  const double tolerance = diffusion == "imex" ? 1e-5 : 1e-6;
  const auto summary = run_hydro(run_case, options);
  const auto& s = summary.timeseries;
  ASSERT_GT(s.size(), 20u);
  EXPECT_DOUBLE_EQ(s.tau.back(), 10.0);

  stability::CoolingParameters parameters;
  parameters.dimension = dimension;
  parameters.packing_fraction = run_case.system.packing_fraction;
  parameters.restitution = run_case.system.restitution;
  parameters.phi = phi;
  stability::CoolingStop stop;
  stop.tau = 10.0;
  const auto ode = stability::integrate_cooling(parameters, s.tau, stop);
  ASSERT_GE(ode.tau.size(), s.size());

  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_NEAR(ode.tau[i], s.tau[i], 1e-12 * (1.0 + s.tau[i]));
    const double relative =
        std::abs(s.granular_temperature[i] / ode.granular_temperature[i] - 1.0);
    worst = std::max(worst, relative);
    EXPECT_LT(relative, tolerance) << "tau = " << s.tau[i];
    // The field stays homogeneous: no flow appears.
    EXPECT_LT(s.flow_kinetic_energy[i], 1e-24);
  }
  // The cooling really happened (this is not a test of a frozen state); a shoulder stalls
  // it once T < phi (psi = exp(-phi/T)).
  EXPECT_LT(s.granular_temperature.back(), phi > 0.0 ? 0.2 : 0.05);

  // Independent closed forms.
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double theta = s.granular_temperature[i];
    if (phi == 0.0) {
      EXPECT_NEAR(theta / kinetic::haff_temperature(s.tau[i]), 1.0, tolerance)
          << "tau = " << s.tau[i];
    } else if (phi > 0.0) {
      EXPECT_NEAR(shoulder_tau(theta, phi) / s.tau[i], 1.0, tolerance) << "tau = " << s.tau[i];
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(HydroVersusMeanField, HomogeneousCooling,
                         ::testing::Values(CoolingCase{2, 0.0, "rkl2"}, CoolingCase{2, 0.3, "rkl2"},
                                           CoolingCase{2, -0.3, "rkl2"}, CoolingCase{3, 0.0, "rkl2"},
                                           CoolingCase{3, 0.3, "rkl2"}, CoolingCase{3, -0.3, "rkl2"},
                                           CoolingCase{2, -0.3, "explicit"},
                                           CoolingCase{3, 0.3, "explicit"},
                                           CoolingCase{2, 0.3, "imex"}, CoolingCase{3, -0.3, "imex"}),
                         name_of);

}  // namespace
}  // namespace freecool::hydro
