// RKL2 super-time-stepping (see super_time_stepping.hpp).
#include "hydro/super_time_stepping.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "hydro/petsc_support.hpp"

namespace freecool::hydro {

namespace {

// b_j of MBA 2014 eq. (16): b_0 = b_1 = b_2 = 1/3, b_j = (j^2 + j - 2) / (2 j (j + 1)).
double legendre_b(int j) { return j < 2 ? 1.0 / 3.0 : double(j * j + j - 2) / (2.0 * j * (j + 1)); }

}  // namespace

Rkl2Stage rkl2_stage(int stages, int j) {
  if (stages < 2 || j < 1 || j > stages)
    throw std::invalid_argument(fmt::format("rkl2_stage: stage {} of {} is not defined", j, stages));
  const double w1 = 4.0 / (double(stages) * stages + stages - 2.0);
  Rkl2Stage stage;
  if (j == 1) {
    stage.mu_tilde = legendre_b(1) * w1;
    return stage;
  }
  const double b = legendre_b(j);
  stage.mu = (2.0 * j - 1.0) / j * b / legendre_b(j - 1);
  stage.nu = -(j - 1.0) / j * b / legendre_b(j - 2);
  stage.mu_tilde = stage.mu * w1;
  stage.gamma_tilde = -(1.0 - legendre_b(j - 1)) * stage.mu_tilde;  // -a_{j-1} mu_tilde_j
  return stage;
}

int rkl2_stages(double dt, double explicit_limit) {
  if (!(dt >= 0.0) || !(explicit_limit > 0.0) || !std::isfinite(dt / explicit_limit))
    throw std::invalid_argument(
        fmt::format("rkl2_stages: step {} against the explicit limit {}", dt, explicit_limit));
  // (s^2 + s - 2)/4 >= ratio  <=>  s >= (sqrt(9 + 16 ratio) - 1)/2.
  const double ratio = dt / explicit_limit;
  int s = std::max(2, int(std::ceil(0.5 * (std::sqrt(9.0 + 16.0 * ratio) - 1.0))));
  while (0.25 * (double(s) * s + s - 2.0) < ratio) ++s;  // against rounding of the root
  return s;
}

SuperTimeStepper::SuperTimeStepper(Vec model) {
  for (Vec* v : {&y0_, &l0_, &previous_, &current_, &f_})
    check(VecDuplicate(model, v), "VecDuplicate");
}

SuperTimeStepper::~SuperTimeStepper() {
  for (Vec* v : {&y0_, &l0_, &previous_, &current_, &f_}) VecDestroy(v);
}

void SuperTimeStepper::step(Vec U, double dt, int stages, const Operator& L) {
  if (stages < 2) throw std::invalid_argument("SuperTimeStepper::step: fewer than 2 stages");
  check(VecCopy(U, y0_), "VecCopy");
  L(y0_, l0_);
  // Y_1 = Y_0 + mu_tilde_1 dt L(Y_0); Y_{j-2} starts as Y_0.
  check(VecCopy(y0_, previous_), "VecCopy");
  check(VecWAXPY(current_, rkl2_stage(stages, 1).mu_tilde * dt, l0_, y0_), "VecWAXPY");
  for (int j = 2; j <= stages; ++j) {
    const Rkl2Stage c = rkl2_stage(stages, j);
    L(current_, f_);
    // Y_j overwrites Y_{j-2}: nu Y_{j-2} + mu Y_{j-1} + (1 - mu - nu) Y_0 + dt (...).
    check(VecAXPBYPCZ(previous_, c.mu, 1.0 - c.mu - c.nu, c.nu, current_, y0_), "VecAXPBYPCZ");
    check(VecAXPBYPCZ(previous_, c.mu_tilde * dt, c.gamma_tilde * dt, 1.0, f_, l0_),
          "VecAXPBYPCZ");
    std::swap(previous_, current_);
  }
  check(VecCopy(current_, U), "VecCopy");
}

}  // namespace freecool::hydro
