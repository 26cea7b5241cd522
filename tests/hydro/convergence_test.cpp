// Grid convergence of the finite-volume scheme toward solutions of the linearised equations of
// physics.md section 5, in an elastic gas (r = 1: the base state is stationary):
//  - a decaying shear wave u_y = A cos(k x) exp(-eta k^2 t / n), with the 2D Enskog viscosity
//    eta = eta0 [1/g + 2 nu + (1 + 8/pi) nu^2 g] written out here;
//  - a sound wave started as a density wave, against exp(M s) of the stability module's
//    longitudinal matrix (stability/linear.hpp, built independently of hydro/).
// The error at cells 16, 32, 64 along x must fall at about second order (observed order > 1.8),
// with the viscous and heat fluxes in the explicit step, as RKL2 super-steps and implicit (IMEX).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>
#include <string>

#include "core/kinetic.hpp"
#include "hydro_test_support.hpp"
#include "stability/linear.hpp"

namespace freecool::hydro {
namespace {

constexpr double amplitude = 1e-4;
constexpr double nu0 = 0.057;

Case elastic_mode_case(const std::string& mode) {
  return testing::make_case({"system.restitution=1", "system.particles=400",
                             "run.stop_collisions_per_particle=10", "output.elastic_samples=10",
                             "hydro.initial=mode", "hydro.mode=" + mode,
                             "hydro.perturbation=" + std::to_string(amplitude)});
}

Summary run_on_grid(const Case& run_case, int cells_x, const std::vector<std::string>& petsc) {
  auto options = testing::quiet_options();
  options.cells = {cells_x, 4, 0};
  options.petsc_args = petsc;
  return run_hydro(run_case, options);
}

double observed_order(double coarse_error, double fine_error) {
  return std::log2(coarse_error / fine_error);
}

class GridConvergence : public ::testing::TestWithParam<std::string> {
 protected:
  std::vector<std::string> petsc() const { return {"-hydro_diffusion", GetParam()}; }
};

TEST_P(GridConvergence, DecayingShearWaveIsSecondOrder) {
  const Case run_case = elastic_mode_case("shear");
  const double L = run_case.box_side();
  const double k = 2.0 * std::numbers::pi / L;
  const double g = kinetic::contact_g(2, nu0);
  const double eta0 = 0.5 / std::sqrt(std::numbers::pi);  // (1/2) sqrt(m T / pi), T = 1
  const double eta = eta0 * (1.0 / g + 2.0 * nu0 + (1.0 + 8.0 / std::numbers::pi) * nu0 * nu0 * g);
  const double n = kinetic::number_density(2, nu0);
  std::vector<double> errors;
  double decay = 0.0;
  for (int cells : {16, 32, 64}) {
    const auto summary = run_on_grid(run_case, cells, petsc());
    const auto& f = summary.final_fields;
    const double t = summary.time;
    decay = std::exp(-eta * k * k * t / n);
    double sum = 0.0;
    for (int j = 0; j < f.cells[1]; ++j)
      for (int i = 0; i < f.cells[0]; ++i) {
        const std::size_t c = std::size_t(j) * f.cells[0] + i;
        const double x = (i + 0.5) * L / f.cells[0];
        const double exact = amplitude * std::cos(k * x) * decay;
        sum += std::pow(f.velocity[2 * c + 1] - exact, 2);
      }
    errors.push_back(std::sqrt(sum / f.size()) / amplitude);
  }
  std::printf("shear wave: L2 errors/A at 16, 32, 64 cells: %.3e %.3e %.3e (decay %.3f)\n",
              errors[0], errors[1], errors[2], decay);
  // The wave has decayed measurably (the test sees the viscosity, not just advection of zero).
  EXPECT_LT(decay, 0.8);
  EXPECT_LT(errors.back(), 0.01 * decay);
  EXPECT_GT(observed_order(errors[0], errors[1]), 1.8)
      << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_GT(observed_order(errors[1], errors[2]), 1.8)
      << errors[0] << " " << errors[1] << " " << errors[2];
}

TEST_P(GridConvergence, SoundWaveIsSecondOrder) {
  const Case run_case = elastic_mode_case("density");
  const double L = run_case.box_side();
  const double k = 2.0 * std::numbers::pi / L;
  stability::BaseState base;
  base.dimension = 2;
  base.packing_fraction = nu0;
  base.restitution = 1.0;
  const auto coefficients = stability::scaled_coefficients(base);
  const Eigen::Matrix3d M = stability::longitudinal_matrix(coefficients, k);
  Eigen::EigenSolver<Eigen::Matrix3d> eigen(M);
  const Eigen::Matrix3cd V = eigen.eigenvectors();
  const Eigen::Vector3cd lambda = eigen.eigenvalues();
  // The sound modes are complex: the test really follows an oscillation.
  ASSERT_GT(std::abs(lambda.imag().maxCoeff()), 1e-3);
  std::vector<double> errors;
  for (int cells : {16, 32, 64}) {
    const auto summary = run_on_grid(run_case, cells, petsc());
    const auto& f = summary.final_fields;
    // s = collisions per particle = omega_E(T0) t (T stays T0 to O(A^2) in an elastic gas).
    const double s = summary.time * coefficients.collision_frequency;
    Eigen::Vector3cd exponent;
    for (int q = 0; q < 3; ++q) exponent[q] = std::exp(lambda[q] * s);
    const Eigen::Vector3cd y0(amplitude, 0.0, 0.0);  // (rho, theta, v): density wave at rest
    const Eigen::Vector3cd y = V * exponent.asDiagonal() * V.inverse() * y0;
    ASSERT_LT(y.imag().norm(), 1e-12);
    // Fields: nu = nu0 (1 + rho cos kx), T = 1 + theta cos kx, u_x = -v sin kx (w = i sqrt(T) v).
    double sum = 0.0;
    for (int j = 0; j < f.cells[1]; ++j)
      for (int i = 0; i < f.cells[0]; ++i) {
        const std::size_t c = std::size_t(j) * f.cells[0] + i;
        const double x = (i + 0.5) * L / f.cells[0];
        const double d_rho = f.packing_fraction[c] / nu0 - 1.0 - y[0].real() * std::cos(k * x);
        const double d_theta = f.granular_temperature[c] - 1.0 - y[1].real() * std::cos(k * x);
        const double d_v = f.velocity[2 * c] + y[2].real() * std::sin(k * x);
        sum += d_rho * d_rho + d_theta * d_theta + d_v * d_v;
      }
    errors.push_back(std::sqrt(sum / f.size()) / amplitude);
  }
  std::printf("sound wave: L2 errors/A at 16, 32, 64 cells: %.3e %.3e %.3e\n", errors[0],
              errors[1], errors[2]);
  EXPECT_LT(errors.back(), 0.01);
  EXPECT_GT(observed_order(errors[0], errors[1]), 1.8)
      << errors[0] << " " << errors[1] << " " << errors[2];
  EXPECT_GT(observed_order(errors[1], errors[2]), 1.8)
      << errors[0] << " " << errors[1] << " " << errors[2];
}

INSTANTIATE_TEST_SUITE_P(Hydro, GridConvergence, ::testing::Values("explicit", "rkl2", "imex"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace freecool::hydro
