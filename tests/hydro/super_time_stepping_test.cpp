// RKL2 super-time-stepping (hydro/super_time_stepping.hpp) against its closed forms:
//  - on y' = lambda y the s-stage step is the stability polynomial of Meyer, Balsara & Aslam
//    (JCP 257, 594 (2014)): R_s(z) = a_s + b_s P_s(1 + w1 z), P_s from std::legendre,
//    a_s = 1 - b_s, b_s = (s^2 + s - 2)/(2 s (s + 1)), w1 = 4/(s^2 + s - 2), z = lambda dt;
//  - |R_s| <= 1 on the whole range [-(s^2 + s - 2)/2, 0], and R_s = e^z + O(z^3);
//  - on the periodic 1D heat equation the error against the exact decay of a discrete Fourier
//    mode falls as dt^2 (second order in time) at a fixed stage count;
//  - the stage count is the smallest s >= 2 that reaches the step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "hydro/petsc_support.hpp"
#include "hydro/solver.hpp"
#include "hydro/super_time_stepping.hpp"

namespace freecool::hydro {
namespace {

double legendre_polynomial_bound(int s, double z) {
  const double b = double(s * s + s - 2) / (2.0 * s * (s + 1));
  const double w1 = 4.0 / (s * s + s - 2.0);
  return (1.0 - b) + b * std::legendre(unsigned(s), 1.0 + w1 * z);
}

// A sequential vector of the given values.
Vec make_vector(const std::vector<double>& values) {
  Vec v;
  check(VecCreateSeq(PETSC_COMM_SELF, PetscInt(values.size()), &v), "VecCreateSeq");
  for (std::size_t i = 0; i < values.size(); ++i)
    check(VecSetValue(v, PetscInt(i), values[i], INSERT_VALUES), "VecSetValue");
  check(VecAssemblyBegin(v), "VecAssemblyBegin");
  check(VecAssemblyEnd(v), "VecAssemblyEnd");
  return v;
}

std::vector<double> values_of(Vec v) {
  PetscInt size;
  VecGetSize(v, &size);
  std::vector<double> out(size);
  const PetscScalar* a;
  VecGetArrayRead(v, &a);
  for (PetscInt i = 0; i < size; ++i) out[i] = a[i];
  VecRestoreArrayRead(v, &a);
  return out;
}

// One step of y_i' = lambda_i y_i from y = 1: the amplification factors R_s(lambda_i dt).
std::vector<double> amplification(int stages, const std::vector<double>& z) {
  ensure_petsc_initialized();
  Vec y = make_vector(std::vector<double>(z.size(), 1.0));
  SuperTimeStepper stepper(y);
  stepper.step(y, 1.0, stages, [&](Vec U, Vec F) {
    const PetscScalar* u;
    PetscScalar* f;
    VecGetArrayRead(U, &u);
    VecGetArray(F, &f);
    for (std::size_t i = 0; i < z.size(); ++i) f[i] = z[i] * u[i];
    VecRestoreArray(F, &f);
    VecRestoreArrayRead(U, &u);
  });
  auto result = values_of(y);
  VecDestroy(&y);
  return result;
}

TEST(Rkl2, OneStepIsTheLegendreStabilityPolynomial) {
  for (int s : {2, 3, 5, 8, 13, 20}) {
    const double beta = 0.5 * (s * s + s - 2.0);
    std::vector<double> z;
    for (int q = 0; q <= 200; ++q) z.push_back(-beta * q / 200.0);
    const auto R = amplification(s, z);
    for (std::size_t q = 0; q < z.size(); ++q) {
      EXPECT_NEAR(R[q], legendre_polynomial_bound(s, z[q]), 1e-11) << "s " << s << " z " << z[q];
      EXPECT_LE(std::abs(R[q]), 1.0 + 1e-12) << "s " << s << " z " << z[q];
    }
  }
}

TEST(Rkl2, OneStepMatchesTheExponentialToSecondOrder) {
  // |R_s(z) - e^z| ~ C z^3: halving z divides the error by about 8.
  for (int s : {2, 4, 9}) {
    const auto R = amplification(s, {-0.02, -0.01});
    const double e1 = std::abs(R[0] - std::exp(-0.02)), e2 = std::abs(R[1] - std::exp(-0.01));
    EXPECT_NEAR(std::log2(e1 / e2), 3.0, 0.1) << "s " << s;
  }
}

TEST(Rkl2, IsBeyondItsRangeUnstable) {
  // The range is sharp: just past z = -(s^2 + s - 2)/2 the factor leaves [-1, 1].
  const int s = 6;
  const auto R = amplification(s, {-0.5 * (s * s + s - 2.0) * 1.05});
  EXPECT_GT(std::abs(R[0]), 1.0);
}

// Periodic 1D heat equation u_t = D u_xx (second differences) from u = cos(k x): the exact
// discrete solution is exp(-4 D sin^2(k h / 2) t / h^2) cos(k x).
double heat_equation_error(int steps, int stages, double end_time) {
  ensure_petsc_initialized();
  const int N = 32;
  const double h = 1.0 / N, D = 1.0, k = 2.0 * std::numbers::pi;
  std::vector<double> initial(N);
  for (int i = 0; i < N; ++i) initial[i] = std::cos(k * (i + 0.5) * h);
  Vec u = make_vector(initial);
  SuperTimeStepper stepper(u);
  const auto laplacian = [&](Vec U, Vec F) {
    const PetscScalar* a;
    PetscScalar* f;
    VecGetArrayRead(U, &a);
    VecGetArray(F, &f);
    for (int i = 0; i < N; ++i)
      f[i] = D * (a[(i + 1) % N] - 2.0 * a[i] + a[(i + N - 1) % N]) / (h * h);
    VecRestoreArray(F, &f);
    VecRestoreArrayRead(U, &a);
  };
  for (int n = 0; n < steps; ++n) stepper.step(u, end_time / steps, stages, laplacian);
  const double decay =
      std::exp(-4.0 * D * std::pow(std::sin(0.5 * k * h), 2) * end_time / (h * h));
  const auto result = values_of(u);
  VecDestroy(&u);
  double error = 0.0;
  for (int i = 0; i < N; ++i) error = std::max(error, std::abs(result[i] - decay * initial[i]));
  return error / decay;
}

TEST(Rkl2, HeatEquationConvergesAtSecondOrderInTime) {
  // Forward-Euler limit h^2/(2D) = 4.9e-4; the steps are 10 and 5 times it (9 stages reach
  // 22 times it); the mode decays to e^-0.79.
  const double end_time = 0.02;
  const double coarse = heat_equation_error(4, 9, end_time);
  const double fine = heat_equation_error(8, 9, end_time);
  EXPECT_LT(coarse, 0.05);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.3) << coarse << " " << fine;
}

TEST(Rkl2, StageCountIsTheSmallestThatReachesTheStep) {
  for (double ratio : {0.0, 0.3, 1.0, 1.01, 2.5, 10.0, 27.5, 1000.0}) {
    const int s = rkl2_stages(ratio * 2.0, 2.0);
    EXPECT_GE(s, 2);
    EXPECT_GE(0.25 * (s * s + s - 2.0), ratio) << ratio;
    if (s > 2) {
      EXPECT_LT(0.25 * ((s - 1.0) * (s - 1.0) + (s - 1.0) - 2.0), ratio) << ratio;
    }
  }
  EXPECT_THROW(rkl2_stages(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rkl2_stage(1, 1), std::invalid_argument);
  EXPECT_THROW(rkl2_stage(4, 5), std::invalid_argument);
}

}  // namespace
}  // namespace freecool::hydro
