// The preparation lattice and the geometry check of a case (geometry.hpp).
#include "core/geometry.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/kinetic.hpp"

namespace freecool {
namespace {

std::int64_t power(std::int64_t k, int dimension) { return dimension == 2 ? k * k : k * k * k; }

// (L / k) / L_nearest: 1 on the square lattice, sqrt 2 on FCC.
double cell_per_nearest(int dimension) { return dimension == 2 ? 1.0 : std::sqrt(2.0); }

std::int64_t cells_per_side(int dimension, std::int64_t particles) {
  const std::int64_t per_cell = dimension == 2 ? 1 : 4;
  const double estimate = dimension == 2 ? std::sqrt(double(particles))
                                         : std::cbrt(double(particles) / 4.0);
  auto k = std::int64_t(std::ceil(estimate));
  while (per_cell * power(k, dimension) < particles) ++k;
  while (k > 1 && per_cell * power(k - 1, dimension) >= particles) --k;
  return k;
}

}  // namespace

std::int64_t Lattice::sites() const { return sites_per_cell() * power(cells_per_side, dimension); }

Lattice preparation_lattice(int dimension, std::int64_t particles, double box_side) {
  Lattice lattice;
  lattice.dimension = dimension;
  lattice.cells_per_side = cells_per_side(dimension, particles);
  lattice.cell_side = box_side / double(lattice.cells_per_side);
  lattice.nearest_distance = lattice.cell_side / cell_per_nearest(dimension);
  return lattice;
}

double lattice_packing_limit(int dimension, std::int64_t particles) {
  const double side = double(cells_per_side(dimension, particles)) * cell_per_nearest(dimension);
  return double(particles) * kinetic::particle_volume(dimension) / std::pow(side, dimension);
}

std::string lattice_fit_problem(const Lattice& lattice, std::int64_t particles,
                                double packing_fraction) {
  const int dimension = lattice.dimension;
  if (lattice.nearest_distance > 1.0) return {};
  return fmt::format(
      "key 'system.packing_fraction' = {} is too large for the preparation lattice ({} with "
      "N = {}): nearest-neighbour distance {:.4g} must exceed one diameter (allowed: "
      "packing_fraction < {:.6g})",
      packing_fraction, dimension == 2 ? "square" : "FCC", particles, lattice.nearest_distance,
      lattice_packing_limit(dimension, particles));
}

void require_lattice_fits(const Lattice& lattice, std::int64_t particles,
                          double packing_fraction) {
  if (auto problem = lattice_fit_problem(lattice, particles, packing_fraction); !problem.empty())
    throw InputError(std::move(problem));
}

std::string geometry_problem(const Case& c) {
  const double side = c.box_side();
  const double width = c.potential.width;
  if (!(side > 2.0 * width))
    return fmt::format(
        "key 'system.packing_fraction' = {}: the box side L = {:.4g} from N = {} must exceed "
        "twice the step radius (2 omega = {}); use more particles or a lower packing fraction",
        c.system.packing_fraction, side, c.system.particles, 2.0 * width);
  const Lattice lattice = preparation_lattice(c.system.dimension, c.system.particles, side);
  return lattice_fit_problem(lattice, c.system.particles, c.system.packing_fraction);
}

}  // namespace freecool
