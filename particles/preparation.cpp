// Lattice start, random velocities and elastic equilibration (physics.md section 2).
#include "particles/preparation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/geometry.hpp"
#include "core/kinetic.hpp"

namespace freecool::particles {

EngineParameters engine_parameters(const Case& run_case, const EngineTuning& tuning) {
  EngineParameters p;
  p.box_side = kinetic::box_side(run_case.system.dimension, double(run_case.system.particles),
                                 run_case.system.packing_fraction);
  p.restitution = run_case.system.restitution;
  p.phi = run_case.potential.phi;
  p.width = run_case.potential.width;
  p.tc = run_case.run.tc;
  if (run_case.run.tc_units == "collision_time")
    p.collision_time_unit =
        kinetic::enskog_time(run_case.system.dimension, run_case.system.packing_fraction, 1.0);
  p.tc_speed = run_case.run.tc_speed;
  p.elastic_speed = run_case.run.elastic_speed;
  p.cell_side = tuning.cell_side;
  p.neighbour_skin = tuning.neighbour_skin;
  return p;
}

std::vector<double> lattice_positions(int dimension, std::int64_t particles, double box_side) {
  const Lattice lattice = preparation_lattice(dimension, particles, box_side);
  const double packing_fraction =
      kinetic::particle_volume(dimension) * double(particles) / std::pow(box_side, dimension);
  require_lattice_fits(lattice, particles, packing_fraction);
  const std::vector<double> sites = lattice_sites(lattice);
  const std::int64_t available = std::int64_t(sites.size()) / dimension;
  std::vector<double> positions;
  positions.reserve(std::size_t(particles) * dimension);
  for (std::int64_t k = 0; k < particles; ++k) {
    // Even spread of the vacancies: site floor(k * available / N).
    const std::int64_t site = std::int64_t((__int128)k * available / particles);
    for (int d = 0; d < dimension; ++d) positions.push_back(sites[site * dimension + d]);
  }
  return positions;
}

std::vector<double> random_velocities(int dimension, std::int64_t particles, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::vector<double> v(std::size_t(particles) * dimension);
  // 53 random bits -> [0, 1): the same numbers on every platform (unlike std distributions).
  for (double& c : v) c = 2.0 * double(generator() >> 11) * 0x1.0p-53 - 1.0;
  for (int d = 0; d < dimension; ++d) {
    double mean = 0.0;
    for (std::int64_t i = 0; i < particles; ++i) mean += v[i * dimension + d];
    mean /= double(particles);
    for (std::int64_t i = 0; i < particles; ++i) v[i * dimension + d] -= mean;
  }
  double sum = 0.0;
  for (double c : v) sum += c * c;
  const double scale = std::sqrt(dimension * double(particles) / sum);
  for (double& c : v) c *= scale;
  return v;
}

void validate_particle_case(const Case& run_case) {
  const auto& s = run_case.system;
  if (s.particles > std::numeric_limits<std::int32_t>::max() / 2)
    throw InputError(fmt::format("system.particles = {}: the particle engine allows at most {}",
                                 s.particles, std::numeric_limits<std::int32_t>::max() / 2));
  const double side = kinetic::box_side(s.dimension, double(s.particles), s.packing_fraction);
  const double range = run_case.potential.phi != 0.0 ? run_case.potential.width : 1.0;
  if (side < 3.0 * range)
    throw InputError(fmt::format(
        "system.particles = {}: the periodic box (side {:.4g} at packing_fraction {}) must be at "
        "least 3 interaction ranges ({:.4g}) wide; use more particles{}",
        s.particles, side, s.packing_fraction, 3.0 * range,
        run_case.potential.phi != 0.0 ? " or a smaller potential.width" : ""));
  require_lattice_fits(preparation_lattice(s.dimension, s.particles, side), s.particles,
                       s.packing_fraction);
}

void validate_engine_tuning(const Case& run_case, const EngineTuning& tuning) {
  const auto& s = run_case.system;
  const double side = kinetic::box_side(s.dimension, double(s.particles), s.packing_fraction);
  const double range = run_case.potential.phi != 0.0 ? run_case.potential.width : 1.0;
  // The engine needs at least 3 cells across the box: cells of the requested side (raised to
  // the range), in list mode cells of range + skin.
  const std::string box = fmt::format("the box of this case (side {:.6g} diameters, interaction "
                                      "range {:.6g})", side, range);
  if (tuning.cell_side > 0.0 && std::floor(side / std::max(tuning.cell_side, range)) < 3.0)
    throw InputError(fmt::format(
        "--cell-side = {:g}: the engine needs 3 cells across {}; allowed: 0 (automatic) or up to "
        "{:.6g} (values below the range are raised to it)",
        tuning.cell_side, box, side / 3.0));
  const double largest_skin = side / 3.0 - range;
  if (tuning.neighbour_skin > 0.0 && std::floor(side / (range + tuning.neighbour_skin)) < 3.0)
    throw InputError(
        largest_skin > 0.0
            ? fmt::format("--neighbour-skin = {:g}: neighbour lists need 3 cells of side range + "
                          "skin across {}; allowed: 0 (cells only) or a skin in (0, {:.6g}]",
                          tuning.neighbour_skin, box, largest_skin)
            : fmt::format("--neighbour-skin = {:g}: {} is too small for neighbour lists (3 cells "
                          "of side range + skin); allowed: 0 (cells only)",
                          tuning.neighbour_skin, box));
}

namespace {
// Why an equilibration may not finish: it counts core collisions, which a high shoulder makes
// rare (a pair passes it with probability ~ exp(-phi) at T = 1).
std::string why_preparation_may_not_finish(const Case& run_case) {
  const double phi = run_case.potential.phi;
  if (phi >= 3.0)
    return fmt::format(
        "equilibration counts core collisions, which a shoulder of potential.phi = {} T0 makes "
        "rare (at T = 1 a pair passes it with probability ~ exp(-{}) = {:.2g}), so it may take "
        "very long or never relax: lower potential.phi or preparation.equilibration_collisions",
        phi, phi, std::exp(-phi));
  return "raise run.stop_wall_seconds or lower preparation.equilibration_collisions";
}

template <int D>
void equilibrate(Engine<D>& engine, const Case& run_case, const PreparationControl& control) {
  const double wanted = run_case.preparation.equilibration_collisions;
  const double particles = double(run_case.system.particles);
  AdvanceLimits limits;
  limits.core_collisions = std::int64_t(std::ceil(0.5 * wanted * particles));
  limits.max_queue_pops = 1 << 15;  // batches only; the trajectory does not depend on them
  while (engine.advance(limits) == AdvanceResult::budget_spent) {
    if (!control) continue;
    const PreparationProgress progress{2.0 * double(engine.counts().core) / particles, wanted,
                                       engine.counts().events()};
    const std::string reason = control(progress);
    if (!reason.empty())
      throw PreparationStopped(fmt::format(
          "preparation did not finish ({}): {:.4g} of {} equilibration collisions per particle "
          "after {} events; nothing was written. It may not finish: {}",
          reason, progress.collisions_per_particle, wanted, progress.events,
          why_preparation_may_not_finish(run_case)));
  }
}
}  // namespace

template <int D>
Engine<D> prepare_engine(const Case& run_case, const EngineTuning& tuning,
                         const PreparationControl& control) {
  validate_particle_case(run_case);
  validate_engine_tuning(run_case, tuning);
  EngineParameters parameters = engine_parameters(run_case, tuning);
  const auto positions = lattice_positions(D, run_case.system.particles, parameters.box_side);
  const auto velocities =
      random_velocities(D, run_case.system.particles, run_case.preparation.seed);
  const double restitution = parameters.restitution;
  parameters.restitution = 1.0;  // equilibration is elastic, with the potential on
  Engine<D> engine(parameters, positions, velocities);
  if (run_case.preparation.equilibration_collisions > 0.0) equilibrate(engine, run_case, control);
  engine.set_restitution(restitution);
  engine.restart_clock(1.0);
  return engine;
}

template Engine<2> prepare_engine<2>(const Case&, const EngineTuning&, const PreparationControl&);
template Engine<3> prepare_engine<3>(const Case&, const EngineTuning&, const PreparationControl&);

}  // namespace freecool::particles
