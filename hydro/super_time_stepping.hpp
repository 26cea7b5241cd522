// Runge-Kutta-Legendre super-time-stepping of second order (RKL2; Meyer, Balsara & Aslam,
// J. Comput. Phys. 257, 594 (2014), section 3): s explicit stages of the parabolic operator
// alone advance dU/dt = L(U) over a step up to (s^2 + s - 2)/4 times the forward-Euler limit.
// Its stability polynomial is R_s(z) = a_s + b_s P_s(1 + w1 z) (P_s the Legendre polynomial),
// bounded by 1 on [-(s^2 + s - 2)/2, 0], and second order: R_s(z) = 1 + z + z^2/2 + O(z^3).
#pragma once

#include <petscvec.h>

#include <functional>

namespace freecool::hydro {

// The weights of stage j (1 <= j <= s) of an s-stage RKL2 step (MBA 2014, eq. (17)-(18)):
//   Y_1 = Y_0 + mu_tilde_1 dt L(Y_0),
//   Y_j = mu_j Y_{j-1} + nu_j Y_{j-2} + (1 - mu_j - nu_j) Y_0
//         + mu_tilde_j dt L(Y_{j-1}) + gamma_tilde_j dt L(Y_0)   (j >= 2).
struct Rkl2Stage {
  double mu = 0.0, nu = 0.0, mu_tilde = 0.0, gamma_tilde = 0.0;
};
// Throws std::invalid_argument unless 2 <= stages and 1 <= j <= stages.
Rkl2Stage rkl2_stage(int stages, int j);

// The smallest stage count s >= 2 whose step (s^2 + s - 2)/4 * explicit_limit reaches dt.
int rkl2_stages(double dt, double explicit_limit);

// One RKL2 step on PETSc vectors: the work vectors are duplicates of `model`.
class SuperTimeStepper {
 public:
  explicit SuperTimeStepper(Vec model);
  ~SuperTimeStepper();
  SuperTimeStepper(const SuperTimeStepper&) = delete;
  SuperTimeStepper& operator=(const SuperTimeStepper&) = delete;

  // The parabolic operator: F = L(U).
  using Operator = std::function<void(Vec U, Vec F)>;
  // Advances U by dt in `stages` stages of L (stages >= 2; one evaluation each).
  void step(Vec U, double dt, int stages, const Operator& L);

 private:
  Vec y0_ = nullptr, l0_ = nullptr, previous_ = nullptr, current_ = nullptr, f_ = nullptr;
};

}  // namespace freecool::hydro
