// The geometry of a case: the periodic box and the preparation lattice (physics.md section 2:
// square lattice in 2D, FCC in 3D), with the one check that a case's particles fit in both.
// The particle preparation places its sites on this lattice; case validation uses the check.
#pragma once

#include <cstdint>
#include <string>

#include "core/case.hpp"

namespace freecool {

// The smallest lattice of k^D cubic cells (one site per cell in 2D, four in 3D) with at least
// N sites, filling the periodic box of side L.
struct Lattice {
  int dimension = 2;
  std::int64_t cells_per_side = 0;  // k
  double cell_side = 0.0;           // L / k
  double nearest_distance = 0.0;    // L / k (square), L / (k sqrt 2) (FCC)
  std::int64_t sites_per_cell() const { return dimension == 2 ? 1 : 4; }
  std::int64_t sites() const;
};

Lattice preparation_lattice(int dimension, std::int64_t particles, double box_side);

// The packing fraction at which the lattice of N particles has a nearest-neighbour distance of
// exactly one diameter: N v_D / L^D with L = k (square) or k sqrt 2 (FCC).
double lattice_packing_limit(int dimension, std::int64_t particles);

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
