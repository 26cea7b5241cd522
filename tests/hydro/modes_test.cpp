// Growth and decay of single small modes at k_min in the hydro, against the linear stability
// of the homogeneous cooling state (stability/linear.hpp: the shear eigenvalue and the heat
// (clustering) eigenvalue of the longitudinal matrix), within 2%, on both sides of each mode's
// threshold, for the paper's 2D system (N = 6400, nu = 0.057), hard particles (psi = 1).
// Time is s = collisions per particle, which for psi = 1 is (2D/(1-r^2)) ln(1 + tau) (Haff,
// physics.md 3); the shear amplitude is measured in units of the thermal speed sqrt(T(t)).
// With a shoulder or a well, psi(|phi|/T) changes as the gas cools, so the rate changes in time:
// there the hydro's shear amplification and its density response (heat and sound modes from a
// density wave) are compared with the stability module's CVODE integration of the linear
// modes along the mean-field cooling (stability/growth.hpp).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/kinetic.hpp"
#include "hydro_test_support.hpp"
#include "stability/growth.hpp"
#include "stability/linear.hpp"

namespace freecool::hydro {
namespace {

constexpr double nu0 = 0.057;
constexpr int dimension = 2;

double collisions_per_particle(double tau, double r) {
  return 2.0 * dimension / (1.0 - r * r) * std::log1p(tau);
}

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

std::string fmt_double(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

struct ModeRun {
  std::vector<double> s, log_amplitude;
};

// Runs a single mode until s_end collisions per particle, sampled evenly in s.
ModeRun run_mode(const std::string& mode, double r, double s_end, double temperature_ratio,
                 double velocity_ratio, const std::string& diffusion) {
  const double tau_end = std::expm1(s_end * (1.0 - r * r) / (2.0 * dimension));
  const Case run_case = testing::make_case(
      {"system.restitution=" + std::to_string(r), "hydro.initial=mode", "hydro.mode=" + mode,
       "hydro.perturbation=1e-5", "run.stop_tau=" + std::to_string(tau_end),
       "output.samples_per_decade=2"});
  auto options = testing::quiet_options();
  options.cells = {64, 4, 0};
  options.petsc_args = {"-hydro_diffusion", diffusion};
  options.mode_temperature_ratio = temperature_ratio;
  options.mode_velocity_ratio = velocity_ratio;
  for (int q = 1; q <= 40; ++q)
    options.extra_sample_taus.push_back(std::expm1(q / 40.0 * s_end * (1.0 - r * r) / 4.0));
  const auto summary = run_hydro(run_case, options);
  const auto& t = summary.timeseries;
  ModeRun result;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = collisions_per_particle(t.tau[i], r);
    if (s < 0.1 * s_end) continue;  // let any start-up transient pass
    result.s.push_back(s);
    result.log_amplitude.push_back(
        mode == "shear" ? std::log(t.shear_mode_amplitude[i] / std::sqrt(t.granular_temperature[i]))
                        : std::log(t.density_mode_amplitude[i]));
  }
  return result;
}

struct ModeCase {
  double restitution;
  bool grows;
  std::string diffusion;  // -hydro_diffusion
};

// A growing and a decaying case (restitutions on either side of the threshold) with each
// -hydro_diffusion integrator.
std::vector<ModeCase> mode_cases(double growing, double decaying) {
  std::vector<ModeCase> cases;
  for (const char* diffusion : {"explicit", "rkl2", "imex"}) {
    cases.push_back({growing, true, diffusion});
    cases.push_back({decaying, false, diffusion});
  }
  return cases;
}

std::string mode_case_name(const ::testing::TestParamInfo<ModeCase>& info) {
  return std::string(info.param.grows ? "Grows_" : "Decays_") + info.param.diffusion;
}

class ShearMode : public ::testing::TestWithParam<ModeCase> {};

TEST_P(ShearMode, RateMatchesStabilityEigenvalueWithinTwoPercent) {
  const auto [r, grows, diffusion] = GetParam();
  const double L = kinetic::box_side(dimension, 6400, nu0);
  const double k = 2.0 * std::numbers::pi / L;
  const auto expected = stability::mode_eigenvalues(dimension, nu0, r, 0.0, 1.0, k);
  ASSERT_EQ(expected.shear > 0.0, grows) << "the case is on the wrong side of k_perp";
  const double s_end = 3.0 / std::abs(expected.shear);  // e^3 growth or decay
  const auto run = run_mode("shear", r, s_end, 0.0, 0.0, diffusion);
  ASSERT_GT(run.s.size(), 20u);
  const double measured = slope(run.s, run.log_amplitude);
  std::printf("shear mode r = %.3f: hydro %.6e, stability %.6e per collision\n", r, measured,
              expected.shear);
  EXPECT_NEAR(measured / expected.shear, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Hydro, ShearMode, ::testing::ValuesIn(mode_cases(0.9, 0.995)),
                         mode_case_name);

class HeatMode : public ::testing::TestWithParam<ModeCase> {};

TEST_P(HeatMode, RateMatchesStabilityEigenvalueWithinTwoPercent) {
  const auto [r, grows, diffusion] = GetParam();
  const double L = kinetic::box_side(dimension, 6400, nu0);
  const double k = 2.0 * std::numbers::pi / L;
  stability::BaseState base;
  base.dimension = dimension;
  base.packing_fraction = nu0;
  base.restitution = r;
  const Eigen::Matrix3d M =
      stability::longitudinal_matrix(stability::scaled_coefficients(base), k);
  Eigen::EigenSolver<Eigen::Matrix3d> eigen(M);
  // The heat mode: the real eigenvalue with the largest real part (the other two are the
  // complex-conjugate sound pair).
  int heat = -1;
  for (int q = 0; q < 3; ++q)
    if (std::abs(eigen.eigenvalues()[q].imag()) < 1e-12 &&
        (heat < 0 || eigen.eigenvalues()[q].real() > eigen.eigenvalues()[heat].real()))
      heat = q;
  ASSERT_GE(heat, 0);
  const double lambda = eigen.eigenvalues()[heat].real();
  ASSERT_EQ(lambda > 0.0, grows) << "the case is on the wrong side of k_par";
  const Eigen::Vector3d vector = eigen.eigenvectors().col(heat).real();
  // Start on the eigenvector: rho = A cos kx, theta = (theta/rho) A cos kx,
  // u_x = -(v/rho) A sin kx (w_par = i sqrt(T) v).
  const double s_end = 3.0 / std::abs(lambda);
  const auto run = run_mode("density", r, s_end, vector[1] / vector[0], -vector[2] / vector[0],
                            diffusion);
  ASSERT_GT(run.s.size(), 20u);
  const double measured = slope(run.s, run.log_amplitude);
  std::printf("heat mode r = %.3f: hydro %.6e, stability %.6e per collision\n", r, measured,
              lambda);
  EXPECT_NEAR(measured / lambda, 1.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Hydro, HeatMode, ::testing::ValuesIn(mode_cases(0.9, 0.99)),
                         mode_case_name);

class ShearModeWithPotential : public ::testing::TestWithParam<double> {};

TEST_P(ShearModeWithPotential, AmplificationFollowsTimeDependentLinearTheory) {
  const double phi = GetParam(), r = 0.97;
  const double k = 2.0 * std::numbers::pi / kinetic::box_side(dimension, 6400, nu0);
  stability::BaseState base;
  base.dimension = dimension;
  base.packing_fraction = nu0;
  base.restitution = r;
  base.phi = phi;
  std::vector<double> collisions;
  // The shoulder weakens the dissipation as T falls: the mode first grows, then decays
  // (its growth window closes); follow it long enough to see both.
  const double s_end = phi > 0.0 ? 600.0 : 150.0;
  for (int q = 0; q <= 30; ++q) collisions.push_back(s_end * q / 30.0);
  const auto theory = stability::integrate_mode_growth(base, k, 1, collisions, 10.0);
  const auto& shear = theory.modes.front();
  ASSERT_EQ(shear.kind, stability::ModeKind::shear);
  const Case run_case = testing::make_case(
      {"system.restitution=0.97", "potential.phi=" + std::to_string(phi), "hydro.initial=mode",
       "hydro.mode=shear", "hydro.perturbation=1e-5",
       "run.stop_tau=" + fmt_double(theory.tau.back()), "output.samples_per_decade=1"});
  auto options = testing::quiet_options();
  options.cells = {64, 4, 0};
  options.extra_sample_taus.assign(theory.tau.begin() + 1, theory.tau.end());
  const auto summary = run_hydro(run_case, options);
  const auto& t = summary.timeseries;
  const double initial = t.shear_mode_amplitude.front() / std::sqrt(t.granular_temperature.front());
  double largest_log = 0.0;
  for (double a : shear.amplification) largest_log = std::max(largest_log, std::abs(std::log(a)));
  ASSERT_GT(largest_log, 0.5);  // the mode changes measurably
  std::size_t compared = 0;
  for (std::size_t i = 1; i < theory.tau.size(); ++i)
    for (std::size_t j = 0; j < t.size(); ++j)
      if (std::abs(t.tau[j] - theory.tau[i]) <= 1e-9 * theory.tau[i]) {
        ++compared;
        // The base state: the hydro's mean temperature is the mean-field one.
        EXPECT_NEAR(t.granular_temperature[j] / theory.granular_temperature[i], 1.0, 1e-5);
        const double hydro =
            t.shear_mode_amplitude[j] / std::sqrt(t.granular_temperature[j]) / initial;
        EXPECT_NEAR(std::log(hydro), std::log(shear.amplification[i]), 0.02 * largest_log)
            << "s = " << collisions[i];
      }
  EXPECT_EQ(compared, theory.tau.size() - 1);
  std::printf("shear mode, phi = %+.2f: amplification hydro %.5f, theory %.5f at s = %.0f "
              "(growth window s = %.1f .. %.1f)\n",
              phi, t.shear_mode_amplitude.back() / std::sqrt(t.granular_temperature.back()) / initial,
              shear.amplification.back(), s_end, shear.window_start, shear.window_end);
  // Both sides of the threshold: a well keeps the mode growing; a shoulder ends its growth.
  if (phi > 0.0) {
    EXPECT_GT(shear.window_end, 0.0);
    EXPECT_LT(shear.amplification.back(), shear.max_amplification);
  }
}

INSTANTIATE_TEST_SUITE_P(Hydro, ShearModeWithPotential, ::testing::Values(0.5, -0.5),
                         [](const auto& info) { return info.param > 0 ? "Shoulder" : "Well"; });

class LongitudinalModeWithPotential : public ::testing::TestWithParam<double> {};

TEST_P(LongitudinalModeWithPotential, DensityResponseFollowsTimeDependentLinearTheory) {
  // r = 0.9: the heat mode at k_min grows (HeatMode above); a density wave at rest excites it
  // and the sound pair, as the stability module's (rho, theta, v) = (1, 0, 0) start does.
  const double phi = GetParam(), r = 0.9, A = 1e-5;
  const double k = 2.0 * std::numbers::pi / kinetic::box_side(dimension, 6400, nu0);
  stability::BaseState base;
  base.dimension = dimension;
  base.packing_fraction = nu0;
  base.restitution = r;
  base.phi = phi;
  // The well drives the growth faster as T falls: stop while A rho is still linear (< 1e-2).
  const double s_end = phi > 0.0 ? 250.0 : 150.0;
  std::vector<double> collisions;
  for (int q = 0; q <= 25; ++q) collisions.push_back(s_end * q / 25.0);
  const auto theory = stability::integrate_mode_growth(base, k, 1, collisions, 10.0);
  const auto& density = theory.modes.back();
  ASSERT_EQ(density.kind, stability::ModeKind::longitudinal);
  const Case run_case = testing::make_case(
      {"system.restitution=0.9", "potential.phi=" + std::to_string(phi), "hydro.initial=mode",
       "hydro.mode=density", "hydro.perturbation=" + fmt_double(A),
       "run.stop_tau=" + fmt_double(theory.tau.back()), "output.samples_per_decade=1"});
  auto options = testing::quiet_options();
  options.cells = {64, 4, 0};
  options.extra_sample_taus.assign(theory.tau.begin() + 1, theory.tau.end());
  const auto summary = run_hydro(run_case, options);
  const auto& t = summary.timeseries;
  double largest_log = 0.0;
  for (double a : density.amplification)
    largest_log = std::max(largest_log, std::abs(std::log(std::abs(a))));
  ASSERT_GT(largest_log, 0.5);  // the response changes measurably
  std::size_t compared = 0;
  for (std::size_t i = 1; i < theory.tau.size(); ++i) {
    // Away from a node of the response (where a log has no meaning).
    if (std::abs(density.amplification[i]) < 1e-3) continue;
    for (std::size_t j = 0; j < t.size(); ++j)
      if (std::abs(t.tau[j] - theory.tau[i]) <= 1e-9 * theory.tau[i]) {
        ++compared;
        // A wave nu0 A cos(k x) has the amplitude nu0 A / 2 (hydro/README.md).
        const double hydro = t.density_mode_amplitude[j] / (0.5 * nu0 * A);
        EXPECT_NEAR(std::log(hydro), std::log(std::abs(density.amplification[i])),
                    0.02 * largest_log)
            << "s = " << collisions[i];
      }
  }
  EXPECT_GT(compared, 15u);
  std::printf("density response, phi = %+.2f: hydro %.5f, theory %.5f at s = %.0f\n", phi,
              t.density_mode_amplitude.back() / (0.5 * nu0 * A), density.amplification.back(),
              s_end);
}

INSTANTIATE_TEST_SUITE_P(Hydro, LongitudinalModeWithPotential, ::testing::Values(0.5, -0.5),
                         [](const auto& info) { return info.param > 0 ? "Shoulder" : "Well"; });

}  // namespace
}  // namespace freecool::hydro
