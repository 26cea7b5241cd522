// Tests of stability/growth (CVODE integration of the linear modes along the mean-field
// cooling): with psi = 1 the amplitudes equal exp(eigenvalue x scaled time) (shear) and the
// matrix exponential of the longitudinal block (from its eigen-decomposition); the base state
// follows Haff's law in collisions, T = exp(-(1-r^2) C/D) and T = (1+tau)^-2; with a potential it
// matches the mean-field ODE of stability/cooling.hpp, and the growth window of the shear
// mode opens where psi(|phi|/T) reaches its closed-form critical value.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kinetic.hpp"
#include "stability/cooling.hpp"
#include "stability/growth.hpp"
#include "stability/lines.hpp"

namespace st = freecool::stability;

namespace {
std::vector<double> grid(double last, int n) {
  std::vector<double> s;
  for (int i = 0; i <= n; ++i) s.push_back(last * i / n);
  return s;
}
}  // namespace

TEST(ModeGrowth, HardParticlesGrowAsExpOfEigenvalueTimesCollisions) {
  const st::BaseState base{2, 0.057, 0.9, 0.0, 1.0, {}};
  const double k_min = st::minimum_wave_number(2, 6400, 0.057);
  const auto samples = grid(150.0, 30);
  const auto g = st::integrate_mode_growth(base, k_min, 3, samples, 10.0);
  const auto c = st::scaled_coefficients(base);
  ASSERT_EQ(g.collisions.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double s = samples[i], r = 0.9;
    // Base state: Haff in collisions and in tau.
    EXPECT_NEAR(g.granular_temperature[i], std::exp(-(1 - r * r) * s / 2), 1e-8);
    EXPECT_NEAR(g.granular_temperature[i], freecool::kinetic::haff_temperature(g.tau[i]), 1e-8);
    for (int h = 1; h <= 3; ++h) {
      const double k = h * k_min;
      const auto& shear = g.modes[h - 1];
      const double expected = std::exp(st::shear_eigenvalue(c, k) * s);
      EXPECT_NEAR(shear.amplification[i] / expected, 1.0, 1e-7) << "shear h=" << h << " s=" << s;
      // Longitudinal: rho(s) = [V exp(L s) V^-1]_{00} for rho(0) = 1.
      const Eigen::EigenSolver<Eigen::Matrix3d> eig(st::longitudinal_matrix(c, k));
      const Eigen::Matrix3cd V = eig.eigenvectors();
      const Eigen::Vector3cd lambda = eig.eigenvalues();
      const Eigen::Matrix3cd E = (lambda * s).array().exp().matrix().asDiagonal();
      const Eigen::Matrix3cd propagator = V * E * V.inverse();
      const double rho = propagator(0, 0).real();
      const auto& longitudinal = g.modes[3 + h - 1];
      EXPECT_NEAR(longitudinal.amplification[i], rho, 1e-7 * std::max(1.0, std::abs(rho)))
          << "longitudinal h=" << h << " s=" << s;
    }
  }
  // Onset of the fundamental shear mode: exp(lambda s) = 10 at s = ln 10/lambda.
  const double lambda = st::shear_eigenvalue(c, k_min);
  ASSERT_TRUE(g.modes[0].onset_reached);
  EXPECT_NEAR(g.modes[0].onset_collisions, std::log(10.0) / lambda, 1e-5);
  EXPECT_EQ(g.modes[0].window_start, 0.0);
  EXPECT_EQ(g.modes[0].window_end, -1.0);
  // The third harmonic is above k_perp here: it never grows, never reaches onset.
  ASSERT_LT(st::shear_eigenvalue(c, 3 * k_min), 0.0);
  EXPECT_EQ(g.modes[2].window_start, -1.0);
  EXPECT_FALSE(g.modes[2].onset_reached);
  EXPECT_EQ(g.modes[2].onset_tau, -1.0);
}

TEST(ModeGrowth, BaseStateMatchesTheMeanFieldCoolingWithPsi) {
  for (double phi : {-1e-2, 1e-2}) {
    const st::BaseState base{2, 0.1, 0.8, phi, 1.0, {}};
    st::CoolingParameters p{2, 0.1, 0.8, phi, 1e-11, 1e-14};
    std::vector<double> taus;
    for (double t = 0.1; t < 3e3; t *= 1.5) taus.push_back(t);
    const auto cooling = st::integrate_cooling(p, taus, st::CoolingStop{3e3, {}, {}});
    std::vector<double> samples;
    for (double c : cooling.collisions_per_particle)
      if (samples.empty() || c > samples.back()) samples.push_back(c);
    const auto g = st::integrate_mode_growth(base, 0.02, 1, samples, 10.0, 1e-10, 1e-13);
    ASSERT_EQ(g.granular_temperature.size(), cooling.granular_temperature.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_NEAR(g.granular_temperature[i] / cooling.granular_temperature[i], 1.0, 1e-6);
      EXPECT_NEAR(g.tau[i], cooling.tau[i], 1e-6 * (1 + cooling.tau[i])) << i;
    }
  }
}

TEST(ModeGrowth, WellOpensTheShearWindowWherePsiIsCritical) {
  // A box slightly below the shear threshold at T0: with a well psi grows from 1 to 2 as T falls,
  // so the shear rate zeta^ psi/2 - a k^2 turns positive where psi = 2 a k^2/zeta^_hard, i.e.
  // Gamma = -ln(2 - 2 a k^2/zeta^_hard) and T = |phi|/Gamma.
  const double nu = 0.057, r = 0.98, phi = -1e-3;
  const st::BaseState base{2, nu, r, phi, 1.0, {}};
  const auto hard = st::scaled_coefficients({2, nu, r, 0.0, 1.0, {}});
  const double k_perp = std::sqrt(0.5 * hard.zeta / hard.shear_diffusivity);
  const double k = 1.2 * k_perp;  // stable for hard particles, unstable once psi > 1.44
  const double psi_c = 2 * hard.shear_diffusivity * k * k / hard.zeta;
  const double T_open = std::abs(phi) / -std::log(2 - psi_c);
  const auto g = st::integrate_mode_growth(base, k, 1, grid(3000.0, 300), 10.0, 1e-10, 1e-13);
  const auto& shear = g.modes[0];
  ASSERT_GT(shear.window_start, 0.0);
  EXPECT_EQ(shear.window_end, -1.0);
  // Temperature at the window start: T = exp(-(1-r^2) int psi ds / D); compare via the samples.
  std::size_t i = 0;
  while (g.collisions[i + 1] < shear.window_start) ++i;
  EXPECT_GT(g.granular_temperature[i], T_open);
  EXPECT_LT(g.granular_temperature[i + 1], T_open);
  EXPECT_LT(shear.rate[i], 0.0);
  EXPECT_GT(shear.rate[i + 1], 0.0);
  EXPECT_GT(shear.final_amplification, 1.0);
}

TEST(ModeGrowth, WindowsOpenAndCloseOnThePapersTransitionLines) {
  // The paper's system at k_min: with a well and r_c < r < sqrt((1+r_c^2)/2) the shear mode starts
  // stable and turns unstable when Gamma = |phi|/T_g reaches |Gamma*_c| of the paper's eq.
  // (Gamma_ca); with a shoulder and r < r_c it starts unstable and stabilises at eq. (Gamma_cr).
  const double nu = 0.057, k_min = st::minimum_wave_number(2, 6400, nu);
  const double r_c = st::critical_restitution(st::Criterion::shear, {2, nu, 0.9, 0.0, 1.0, {}}, k_min);
  const double phi = 1e-3;
  {
    const double r = 0.99;
    const double T_line = phi / -st::paper_gamma_well(r, r_c);
    const auto g = st::integrate_mode_growth({2, nu, r, -phi, 1.0, {}}, k_min, 1, grid(5000.0, 50), 10.0);
    ASSERT_GT(g.modes[0].window_start, 0.0);
    EXPECT_NEAR(g.modes[0].window_start_temperature / T_line, 1.0, 1e-6);
  }
  {
    const double r = 0.95;
    const double T_line = phi / st::paper_gamma_shoulder(r, r_c);
    const auto g = st::integrate_mode_growth({2, nu, r, phi, 1.0, {}}, k_min, 1, grid(5000.0, 50), 10.0);
    EXPECT_EQ(g.modes[0].window_start, 0.0);
    ASSERT_GT(g.modes[0].window_end, 0.0);
    EXPECT_NEAR(g.modes[0].window_end_temperature / T_line, 1.0, 1e-6);
    EXPECT_GT(g.modes[0].window_growth_factor, 1.0);
  }
}

TEST(ModeGrowth, RejectsBadInput) {
  const st::BaseState base{2, 0.057, 0.9, 0.0, 1.0, {}};
  EXPECT_THROW(st::integrate_mode_growth(base, 0.02, 0, grid(1, 2), 10.0), std::invalid_argument);
  EXPECT_THROW(st::integrate_mode_growth(base, 0.02, 1, grid(1, 2), 1.0), std::invalid_argument);
  EXPECT_THROW(st::integrate_mode_growth({2, 0.057, 1.0, 0.0, 1.0, {}}, 0.02, 1, grid(1, 2), 10.0),
               std::invalid_argument);
  EXPECT_THROW(st::integrate_mode_growth(base, 0.02, 1, {2.0, 1.0}, 10.0), std::invalid_argument);
}
