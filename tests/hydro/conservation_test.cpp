// Conservation laws of the finite-volume scheme (physics.md section 5 in conservation form):
// with periodic boundaries the particle number and the momentum are conserved to round-off;
// the energy changes only by the sink I, so E(t) + integral of I dt = E(0) (to the accuracy
// of the trapezoid quadrature of the sink, which must converge at second order in dt), and an
// elastic gas (r = 1, where I = 0) keeps its energy to round-off. 2D and 3D, random start,
// with the viscous and heat fluxes inside the explicit step, split off as RKL2 super-steps, and
// implicit in an IMEX step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "hydro_test_support.hpp"

namespace freecool::hydro {
namespace {

Summary run_random(int dimension, double restitution, double cfl, const std::string& diffusion) {
  std::vector<std::string> keys = {
      "system.dimension=" + std::to_string(dimension), "system.particles=2000",
      "system.restitution=" + std::to_string(restitution), "hydro.initial=random",
      "hydro.perturbation=0.05", "hydro.cells=" + std::to_string(dimension == 2 ? 16 : 8),
      "hydro.cfl=" + std::to_string(cfl), "potential.phi=-0.2"};
  if (restitution < 1.0)
    keys.push_back("run.stop_tau=1");
  else
    keys.push_back("run.stop_collisions_per_particle=5");
  auto options = testing::quiet_options();
  options.petsc_args = {"-hydro_diffusion", diffusion};
  return run_hydro(testing::make_case(keys), options);
}

class Conservation : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(Conservation, ParticlesAndMomentumToRoundOffEnergyBudgetCloses) {
  const auto [dimension, diffusion] = GetParam();
  const auto coarse = run_random(dimension, 0.9, 0.4, diffusion);
  const auto& s = coarse.timeseries;
  ASSERT_GT(s.size(), 10u);
  const double particles = s.particles.front();
  EXPECT_NEAR(particles, 2000.0, 1e-9);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.particles[i], particles, 1e-13 * particles);
    // Momentum in units of N sqrt(T0): zero at the start (mean flow removed) and after.
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.momentum[3 * i + a] / particles, 0.0, 1e-14);
  }
  // The flow is not trivial: the random start has kinetic energy ~ perturbation^2.
  EXPECT_GT(s.flow_kinetic_energy.front(), 1e-4);
  ASSERT_GT(coarse.granular_temperature, 0.0);

  // Energy budget: E(t) + Q(t) = E(0), Q = trapezoid integral of the sink.
  const auto residual = [](const Timeseries& t) {
    return std::abs(t.total_energy.back() + t.energy_dissipated.back() - t.total_energy.front());
  };
  const double lost = s.total_energy.front() - s.total_energy.back();
  EXPECT_GT(lost, 0.5 * s.total_energy.front());  // tau = 1: T falls to ~1/4
  const double coarse_residual = residual(s);
  // The stated tolerance at the default hydro.cfl (hydro/README.md): 1e-4 of the energy lost
  // with the explicit step, 5e-4 with the advective step of rkl2 and imex (2.5x longer).
  EXPECT_LT(coarse_residual, (diffusion == "explicit" ? 1e-4 : 5e-4) * lost);
  // The residual is the quadrature error, O(dt^2): half the step, a quarter of the residual.
  const auto fine = run_random(dimension, 0.9, 0.2, diffusion);
  const double fine_residual = residual(fine.timeseries);
  EXPECT_LT(fine_residual, 0.3 * coarse_residual)
      << "coarse " << coarse_residual << ", fine " << fine_residual;
}

TEST_P(Conservation, ElasticGasKeepsItsEnergyToRoundOff) {
  const auto [dimension, diffusion] = GetParam();
  const auto summary = run_random(dimension, 1.0, 0.4, diffusion);
  const auto& s = summary.timeseries;
  ASSERT_GT(s.size(), 10u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s.total_energy[i], s.total_energy.front(), 1e-13 * s.total_energy.front());
    EXPECT_EQ(s.energy_dissipated[i], 0.0);
  }
  // Viscosity turns flow into heat while the total stays: the flow energy must decay.
  EXPECT_LT(s.flow_kinetic_energy.back(), 0.5 * s.flow_kinetic_energy.front());
}

INSTANTIATE_TEST_SUITE_P(Hydro, Conservation,
                         ::testing::Combine(::testing::Values(2, 3),
                                            ::testing::Values("explicit", "rkl2", "imex")),
                         [](const auto& info) {
                           return std::to_string(std::get<0>(info.param)) + "D_" +
                                  std::get<1>(info.param);
                         });

}  // namespace
}  // namespace freecool::hydro
