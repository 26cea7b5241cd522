// The instantiations of the row kernels of hydro/face_kernel.hpp and their choice at run time.
#include "hydro/face_kernel.hpp"

#include <stdexcept>

namespace freecool::hydro {
namespace {

template <int D, int A, RiemannSolver solver>
EulerRowKernel euler_of_limiter(Limiter limiter) {
  switch (limiter) {
    case Limiter::minmod: return &euler_face_row<D, A, Limiter::minmod, solver>;
    case Limiter::monotonized_central:
      return &euler_face_row<D, A, Limiter::monotonized_central, solver>;
    case Limiter::van_leer: return &euler_face_row<D, A, Limiter::van_leer, solver>;
    default: return &euler_face_row<D, A, Limiter::unlimited, solver>;
  }
}

template <int D, int A>
EulerRowKernel euler_of_direction(Limiter limiter, RiemannSolver solver) {
  return solver == RiemannSolver::hll ? euler_of_limiter<D, A, RiemannSolver::hll>(limiter)
                                      : euler_of_limiter<D, A, RiemannSolver::rusanov>(limiter);
}

void check_direction(int dimension, int direction) {
  if ((dimension != 2 && dimension != 3) || direction < 0 || direction >= dimension)
    throw std::invalid_argument("face row kernel: dimension 2 or 3 and a direction inside it");
}

}  // namespace

EulerRowKernel euler_row_kernel(int dimension, int direction, Limiter limiter,
                                RiemannSolver solver) {
  check_direction(dimension, direction);
  if (dimension == 2)
    return direction == 0 ? euler_of_direction<2, 0>(limiter, solver)
                          : euler_of_direction<2, 1>(limiter, solver);
  switch (direction) {
    case 0: return euler_of_direction<3, 0>(limiter, solver);
    case 1: return euler_of_direction<3, 1>(limiter, solver);
    default: return euler_of_direction<3, 2>(limiter, solver);
  }
}

DissipativeRowKernel dissipative_row_kernel(int dimension, int direction) {
  check_direction(dimension, direction);
  if (dimension == 2)
    return direction == 0 ? &add_dissipative_face_row<2, 0> : &add_dissipative_face_row<2, 1>;
  switch (direction) {
    case 0: return &add_dissipative_face_row<3, 0>;
    case 1: return &add_dissipative_face_row<3, 1>;
    default: return &add_dissipative_face_row<3, 2>;
  }
}

}  // namespace freecool::hydro
