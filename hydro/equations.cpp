// Names of the reconstruction limiters and Riemann solvers of hydro/equations.hpp, as given
// in the PETSc options -hydro_limiter and -hydro_riemann and written to hydro.h5 /solver.
#include "hydro/equations.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace freecool::hydro {

Limiter parse_limiter(const std::string& text) {
  if (text == "minmod") return Limiter::minmod;
  if (text == "mc") return Limiter::monotonized_central;
  if (text == "vanleer") return Limiter::van_leer;
  if (text == "none") return Limiter::unlimited;
  throw std::invalid_argument(fmt::format(
      "-hydro_limiter {}: allowed minmod, mc (default), vanleer, none", text));
}

RiemannSolver parse_riemann_solver(const std::string& text) {
  if (text == "hll") return RiemannSolver::hll;
  if (text == "rusanov") return RiemannSolver::rusanov;
  throw std::invalid_argument(
      fmt::format("-hydro_riemann {}: allowed hll (default), rusanov", text));
}

std::string to_string(Limiter limiter) {
  switch (limiter) {
    case Limiter::minmod: return "minmod";
    case Limiter::monotonized_central: return "mc";
    case Limiter::van_leer: return "vanleer";
    default: return "none";
  }
}

std::string to_string(RiemannSolver solver) {
  return solver == RiemannSolver::hll ? "hll" : "rusanov";
}

}  // namespace freecool::hydro
