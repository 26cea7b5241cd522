// The geometry of a case: the periodic box and the preparation lattice (physics.md section 2:
// square lattice in 2D, triangular where the square one cannot fit, FCC in 3D), with the one
// check that a case's particles fit in both. The particle preparation places its sites on this
// lattice; case validation uses the check.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool {

enum class LatticeKind { square, triangular, fcc };

// A lattice filling the periodic box of side L with `columns` cells along x and `rows` along y
// (and along z: FCC), spaced L / columns and L / rows. Square: k x k sites. Triangular:
// columns x rows sites, rows even, odd rows shifted by half a column. FCC: k^3 cubic cells of
// four sites.
struct Lattice {
  LatticeKind kind = LatticeKind::square;
  std::int64_t columns = 0;
  std::int64_t rows = 0;
  double box_side = 0.0;
  double nearest_distance = 0.0;  // over all sites, with the periodic images
  int dimension() const { return kind == LatticeKind::fcc ? 3 : 2; }
  std::int64_t sites() const;
  const char* name() const;  // "square", "triangular", "FCC"
};

// The smallest k^2 square lattice (2D) or 4 k^3 FCC lattice (3D) with at least N sites.
Lattice square_or_fcc_lattice(int dimension, std::int64_t particles, double box_side);
// The triangular lattice of at least N sites with the largest nearest-neighbour distance
// min(L / nx, sqrt((L / 2 nx)^2 + (L / ny)^2), 2 L / ny) over nx and even ny.
Lattice triangular_lattice(std::int64_t particles, double box_side);
// The lattice the preparation uses: square or FCC; in 2D the triangular one if the square one
// does not fit (nearest-neighbour distance at most one diameter) and it is wider.
Lattice preparation_lattice(int dimension, std::int64_t particles, double box_side);

// All sites of the lattice, x y (z) per site, rows in order of y, inside [0, L)^D.
std::vector<double> lattice_sites(const Lattice& lattice);

// The packing fraction at which this lattice of N particles has a nearest-neighbour distance
// of exactly one diameter: N v_D (nearest_distance / L)^D.
double lattice_packing_limit(const Lattice& lattice, std::int64_t particles);
// The packing fraction below which N particles can start on the preparation lattice.
double preparation_packing_limit(int dimension, std::int64_t particles);

// Why N particles at this packing fraction cannot start on their lattice (its nearest-neighbour
// distance must exceed one diameter), naming system.packing_fraction; empty if they can.
std::string lattice_fit_problem(const Lattice& lattice, std::int64_t particles,
                                double packing_fraction);
// Throws InputError with that reason if there is one.
void require_lattice_fits(const Lattice& lattice, std::int64_t particles,
                          double packing_fraction);

// Every geometric requirement of a case: the box side exceeds twice the step radius and the
// lattice fits. The first problem found, naming the key, or empty.
std::string geometry_problem(const Case& run_case);

}  // namespace freecool
