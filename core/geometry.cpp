// The preparation lattices (square, triangular, FCC) and the geometry check of a case
// (geometry.hpp).
#include "core/geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/kinetic.hpp"

namespace freecool {
namespace {

std::int64_t power(std::int64_t k, int dimension) { return dimension == 2 ? k * k : k * k * k; }

std::int64_t cells_per_side(int dimension, std::int64_t particles) {
  const std::int64_t per_cell = dimension == 2 ? 1 : 4;
  const double estimate = dimension == 2 ? std::sqrt(double(particles))
                                         : std::cbrt(double(particles) / 4.0);
  auto k = std::int64_t(std::ceil(estimate));
  while (per_cell * power(k, dimension) < particles) ++k;
  while (k > 1 && per_cell * power(k - 1, dimension) >= particles) --k;
  return k;
}

// The shortest vector of the lattice spanned by (c, 0) and (c / 2, r): |m a1 + n a2|^2 =
// c^2 (m + n/2)^2 + n^2 r^2 is smallest at (1, 0), (0, 1) or (-1, 2).
double triangular_nearest(std::int64_t columns, std::int64_t rows, double box_side) {
  const double c = box_side / double(columns);
  const double r = box_side / double(rows);
  return std::min({c, std::sqrt(0.25 * c * c + r * r), 2.0 * r});
}

std::string describe(const Lattice& lattice) {
  if (lattice.kind == LatticeKind::fcc)
    return fmt::format("FCC lattice of 4 x {}^3 sites", lattice.columns);
  return fmt::format("{} lattice of {} x {} sites", lattice.name(), lattice.columns, lattice.rows);
}

}  // namespace

std::int64_t Lattice::sites() const {
  return kind == LatticeKind::fcc ? 4 * power(columns, 3) : columns * rows;
}

const char* Lattice::name() const {
  switch (kind) {
    case LatticeKind::square: return "square";
    case LatticeKind::triangular: return "triangular";
    case LatticeKind::fcc: return "FCC";
  }
  return "";
}

Lattice square_or_fcc_lattice(int dimension, std::int64_t particles, double box_side) {
  Lattice lattice;
  lattice.kind = dimension == 2 ? LatticeKind::square : LatticeKind::fcc;
  lattice.columns = lattice.rows = cells_per_side(dimension, particles);
  lattice.box_side = box_side;
  const double cell = box_side / double(lattice.columns);
  lattice.nearest_distance = dimension == 2 ? cell : cell / std::sqrt(2.0);
  return lattice;
}

Lattice triangular_lattice(std::int64_t particles, double box_side) {
  Lattice best;
  best.kind = LatticeKind::triangular;
  best.box_side = box_side;
  best.nearest_distance = -1.0;
  // The nearest distance is at most L / nx, so no wider column count can do better. Rows
  // closer than half a column (ny > 2 nx) are skipped: that lattice turned by 90 degrees is
  // nx' = ny / 2, ny' = 2 nx, with the same sites and distances, and is searched.
  for (std::int64_t nx = 1; box_side / double(nx) > best.nearest_distance; ++nx) {
    const std::int64_t ny = 2 * ((particles + 2 * nx - 1) / (2 * nx));  // fewest even rows
    if (ny > 2 * nx) continue;
    const double nearest = triangular_nearest(nx, ny, box_side);
    if (nearest > best.nearest_distance) {
      best.columns = nx;
      best.rows = ny;
      best.nearest_distance = nearest;
    }
  }
  return best;
}

Lattice preparation_lattice(int dimension, std::int64_t particles, double box_side) {
  const Lattice square = square_or_fcc_lattice(dimension, particles, box_side);
  if (dimension != 2 || square.nearest_distance > 1.0) return square;
  const Lattice triangular = triangular_lattice(particles, box_side);
  return triangular.nearest_distance > square.nearest_distance ? triangular : square;
}

std::vector<double> lattice_sites(const Lattice& lattice) {
  const double column = lattice.box_side / double(lattice.columns);
  const double row = lattice.box_side / double(lattice.rows);
  std::vector<double> sites;
  sites.reserve(std::size_t(lattice.sites()) * std::size_t(lattice.dimension()));
  if (lattice.kind == LatticeKind::fcc) {
    const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
    for (std::int64_t z = 0; z < lattice.columns; ++z)
      for (std::int64_t y = 0; y < lattice.columns; ++y)
        for (std::int64_t x = 0; x < lattice.columns; ++x)
          for (const auto& b : basis) {
            sites.push_back((x + b[0] + 0.25) * column);
            sites.push_back((y + b[1] + 0.25) * column);
            sites.push_back((z + b[2] + 0.25) * column);
          }
    return sites;
  }
  const bool triangular = lattice.kind == LatticeKind::triangular;
  for (std::int64_t y = 0; y < lattice.rows; ++y) {
    // Square: cell centres; triangular: a quarter column in, odd rows half a column further.
    const double shift = !triangular ? 0.5 : y % 2 == 0 ? 0.25 : 0.75;
    for (std::int64_t x = 0; x < lattice.columns; ++x) {
      sites.push_back((x + shift) * column);
      sites.push_back((y + 0.5) * row);
    }
  }
  return sites;
}

double lattice_packing_limit(const Lattice& lattice, std::int64_t particles) {
  const double nearest_per_side = lattice.nearest_distance / lattice.box_side;
  return double(particles) * kinetic::particle_volume(lattice.dimension()) *
         std::pow(nearest_per_side, lattice.dimension());
}

double preparation_packing_limit(int dimension, std::int64_t particles) {
  const double square = lattice_packing_limit(square_or_fcc_lattice(dimension, particles, 1.0),
                                              particles);
  if (dimension != 2) return square;
  return std::max(square, lattice_packing_limit(triangular_lattice(particles, 1.0), particles));
}

std::string lattice_fit_problem(const Lattice& lattice, std::int64_t particles,
                                double packing_fraction) {
  if (lattice.nearest_distance > 1.0) return {};
  return fmt::format(
      "key 'system.packing_fraction' = {} is too large for the preparation lattice ({} for "
      "N = {}): nearest-neighbour distance {:.4g} must exceed one diameter (allowed: "
      "packing_fraction < {:.6g})",
      packing_fraction, describe(lattice), particles, lattice.nearest_distance,
      lattice_packing_limit(lattice, particles));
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
