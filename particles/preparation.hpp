// Preparation of the initial state as in the paper's "Initial Conditions" (physics.md section 2):
// square lattice (2D; triangular if the square one cannot fit) or FCC lattice (3D), uniform
// random velocities with zero total momentum, elastic equilibration with the potential on,
// rescaling to T_g = 1, then t = 0.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "particles/engine.hpp"

namespace freecool::particles {

// Engine parameters of a case (box from N and nu, r, phi, omega, tc) and the layout tuning.
EngineParameters engine_parameters(const Case& run_case, const EngineTuning& tuning = {});

// Sites of the preparation lattice (core/geometry.hpp) filling the periodic box of side L:
// square (2D; triangular if the square one cannot fit), FCC (3D); when N is not a full lattice
// the vacancies are spread evenly. Throws InputError naming
// system.packing_fraction if the nearest-neighbour distance would be below one diameter.
std::vector<double> lattice_positions(int dimension, std::int64_t particles, double box_side);

// Uniform random velocities in [-1, 1]^D (std::mt19937_64, seed), total momentum zero, T_g = 1.
std::vector<double> random_velocities(int dimension, std::int64_t particles, std::uint64_t seed);

// Validates the geometry of a case for the engine (throws InputError naming the key).
void validate_particle_case(const Case& run_case);

// Validates the layout tuning (--cell-side, --neighbour-skin) against the box of the case: the
// engine needs 3 cells across it (throws InputError naming the option, value and range).
void validate_engine_tuning(const Case& run_case, const EngineTuning& tuning);

// Where the equilibration stands, passed to PreparationControl between batches of events.
struct PreparationProgress {
  double collisions_per_particle = 0.0;  // done so far (2 x core collisions / N)
  double wanted = 0.0;                   // preparation.equilibration_collisions
  std::int64_t events = 0;
};

// Called between batches of equilibration events (at most 2^15 queue operations each) to show
// progress and to stop the preparation: a non-empty reason (e.g. "SIGTERM") stops it with
// PreparationStopped.
using PreparationControl = std::function<std::string(const PreparationProgress&)>;

// A preparation stopped before its equilibration finished: the message says how far it came
// and why it may never finish.
struct PreparationStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole preparation: lattice, velocities, elastic equilibration (r = 1, potential on) for
// preparation.equilibration_collisions collisions per particle (2 x core collisions / N), then
// T_g = 1, t = 0, counters cleared and the case's restitution switched on. `control` (if set)
// is asked between batches of events whether to stop.
template <int D>
Engine<D> prepare_engine(const Case& run_case, const EngineTuning& tuning = {},
                         const PreparationControl& control = {});

extern template Engine<2> prepare_engine<2>(const Case&, const EngineTuning&,
                                            const PreparationControl&);
extern template Engine<3> prepare_engine<3>(const Case&, const EngineTuning&,
                                            const PreparationControl&);

}  // namespace freecool::particles
