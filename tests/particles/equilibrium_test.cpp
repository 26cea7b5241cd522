// Elastic equilibrium physics of the engine against independent references (physics.md
// section 7): virial pressure vs Henderson (2D) / Carnahan-Starling (3D) within 1%, collision
// rate vs Enskog within 2%, energy conservation with a well and a shoulder (1e-9 relative over
// 300 collisions per particle), zero momentum, the shoulder bounce fraction 1 - exp(-phi/T)
// and the second-virial pressure of a dilute square-step gas; the invariant checker throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/kinetic.hpp"
#include "helpers.hpp"

namespace freecool::particles {
namespace {

using testing::make_case;

struct EquilibriumMeasurement {
  double collision_frequency;  // collisions per particle per unit time
  double compressibility;      // p / (n T)
  double temperature;
};

template <int D>
EquilibriumMeasurement measure(Engine<D>& engine, double collisions_per_particle, int blocks) {
  const auto N = double(engine.particles());
  const double volume = std::pow(engine.box_side(), D);
  double start_time = engine.current_time();
  engine.take_pressure(start_time);
  const auto core0 = engine.counts().core;
  double pressure_time_sum = 0.0, temperature_time_sum = 0.0;
  double last = start_time;
  for (int b = 0; b < blocks; ++b) {
    AdvanceLimits limits;
    limits.core_collisions =
        engine.counts().core + std::int64_t(0.5 * collisions_per_particle / blocks * N);
    engine.advance(limits);
    const double now = engine.current_time();
    pressure_time_sum += engine.take_pressure(now) * (now - last);
    temperature_time_sum += engine.granular_temperature() * (now - last);
    last = now;
    const auto report = engine.check_invariants();
    EXPECT_TRUE(report.ok()) << report.describe();
  }
  const double elapsed = last - start_time;
  EquilibriumMeasurement m;
  m.collision_frequency = 2.0 * double(engine.counts().core - core0) / (N * elapsed);
  m.temperature = temperature_time_sum / elapsed;
  m.compressibility = pressure_time_sum / elapsed / (N / volume * m.temperature);
  return m;
}

// (dimension, packing fraction, neighbour skin: < 0 automatic, 0 cells, > 0 lists; whether
// the engine must then use neighbour lists).
class HardEquilibrium
    : public ::testing::TestWithParam<std::tuple<int, double, double, bool>> {};

TEST_P(HardEquilibrium, PressureMatchesEquationOfStateAndRateMatchesEnskog) {
  const auto [dimension, nu, skin, lists] = GetParam();
  const long N = dimension == 2 ? 2500 : 2000;
  const Case c = make_case(dimension, N, nu, 1.0, 0.0, 1.5, 30.0, 3);
  const EngineTuning tuning{0.0, skin};
  EquilibriumMeasurement m;
  if (dimension == 2) {
    auto engine = prepare_engine<2>(c, tuning);
    EXPECT_EQ(engine.uses_neighbour_lists(), lists);
    m = measure(engine, 300.0, 10);
  } else {
    auto engine = prepare_engine<3>(c, tuning);
    EXPECT_EQ(engine.uses_neighbour_lists(), lists);
    m = measure(engine, 300.0, 10);
  }
  // Independent references: Henderson / Carnahan-Starling Z and the Enskog frequency.
  const double z = kinetic::compressibility(dimension, nu, 1.0);
  const double enskog = kinetic::enskog_collision_frequency(dimension, nu, m.temperature);
  EXPECT_NEAR(m.compressibility / z, 1.0, 0.01) << "Z measured " << m.compressibility << " vs " << z;
  EXPECT_NEAR(m.collision_frequency / enskog, 1.0, 0.02)
      << "rate measured " << m.collision_frequency << " vs Enskog " << enskog;
  std::cout << "D=" << dimension << " nu=" << nu << (lists ? " (neighbour lists)" : " (cells)")
            << ": Z/Z_ref = " << m.compressibility / z
            << ", rate/Enskog = " << m.collision_frequency / enskog << "\n";
}

INSTANTIATE_TEST_SUITE_P(DisksAndSpheres, HardEquilibrium,
                         ::testing::Values(std::make_tuple(2, 0.05, -1.0, false),
                                           std::make_tuple(2, 0.2, -1.0, false),
                                           std::make_tuple(3, 0.05, -1.0, false),
                                           std::make_tuple(3, 0.2, -1.0, false),
                                           // Neighbour lists, forced and automatic (dense 3D).
                                           std::make_tuple(2, 0.4, 0.4, true),
                                           std::make_tuple(3, 0.3, 0.3, true),
                                           std::make_tuple(3, 0.45, -1.0, true)));

template <int D>
void check_energy_conservation(double phi, double skin = 0.0) {  // 0: cells only
  const Case c = make_case(D, D == 2 ? 400 : 500, 0.1, 1.0, phi, 1.5, 5.0, 11);
  auto engine = prepare_engine<D>(c, EngineTuning{0.0, skin});
  ASSERT_EQ(engine.uses_neighbour_lists(), skin > 0.0);
  const double e0 = engine.kinetic_energy() + engine.potential_energy();
  double worst = 0.0;
  for (int block = 0; block < 30; ++block) {
    AdvanceLimits limits;
    limits.core_collisions = engine.counts().core + std::int64_t(0.5 * 10.0 * double(engine.particles()));
    engine.advance(limits);
    const double e = engine.kinetic_energy() + engine.potential_energy();
    worst = std::max(worst, std::abs(e - e0) / std::abs(e0));
    const auto report = engine.check_invariants();
    ASSERT_TRUE(report.ok()) << report.describe();
    const auto momentum = engine.total_momentum();
    for (double p : momentum) EXPECT_LT(std::abs(p), 1e-10 * double(engine.particles()));
  }
  EXPECT_LT(worst, 1e-9);
  // The step was really exercised.
  EXPECT_GT(engine.counts().capture, engine.particles());
  EXPECT_GT(engine.counts().escape, engine.particles());
  EXPECT_GT(engine.counts().bounce, 0);
}

TEST(EnergyConservation, WellAndShoulderKeepTotalEnergyOver300CollisionsPerParticle2D) {
  check_energy_conservation<2>(-0.5);
  check_energy_conservation<2>(+0.5);
}

TEST(EnergyConservation, WellAndShoulderKeepTotalEnergyOver300CollisionsPerParticle3D) {
  check_energy_conservation<3>(-0.5);
  check_energy_conservation<3>(+0.5);
}

TEST(EnergyConservation, WellAndShoulderWithNeighbourLists) {
  check_energy_conservation<2>(-0.5, 0.4);
  check_energy_conservation<2>(+0.5, 0.4);
  check_energy_conservation<3>(-0.5, 0.3);
  check_energy_conservation<3>(+0.5, 0.3);
}

// Equilibrium with a shoulder: an approach to the step from outside bounces with probability
// 1 - exp(-phi/T) (physics.md section 7). For an equilibrium flux of pairs crossing a surface
// the normal kinetic energy mu v_n^2/2 is exponentially distributed with mean T, so the
// fraction of approaches with mu v_n^2/2 < phi is 1 - exp(-phi/T).
TEST(ShoulderEquilibrium, BounceFractionIsOneMinusBoltzmannFactor) {
  const double phi = 0.7;
  const Case c = make_case(3, 1000, 0.05, 1.0, phi, 1.5, 10.0, 5);
  auto engine = prepare_engine<3>(c);
  AdvanceLimits limits;
  limits.core_collisions = std::int64_t(0.5 * 200.0 * 1000);
  engine.advance(limits);
  const auto& n = engine.counts();
  const double temperature = engine.granular_temperature();
  // Approaches from outside = captures (entries) + outside bounces. Inside bounces do not
  // occur for a shoulder (leaving always gains energy), so every bounce is an outside one.
  const double bounce_fraction = double(n.bounce) / double(n.bounce + n.capture);
  const double expected = 1.0 - std::exp(-phi / temperature);
  std::cout << "bounce fraction " << bounce_fraction << " vs 1 - exp(-phi/T) = " << expected << "\n";
  EXPECT_NEAR(bounce_fraction / expected, 1.0, 0.02)
      << "bounces " << n.bounce << " captures " << n.capture << " T " << temperature;
}

// Dilute square-step gas: Z = 1 + B2 n with B2 of physics.md section 7, for a well and a shoulder.
TEST(SecondVirial, DiluteSquareStepPressureMatchesB2) {
  for (double phi : {-0.5, 0.5}) {
    const double nu = 0.005;
    const Case c = make_case(3, 1000, nu, 1.0, phi, 1.5, 20.0, 9);
    auto engine = prepare_engine<3>(c);
    const auto m = measure(engine, 300.0, 6);
    const double n = kinetic::number_density(3, nu);
    const double z = 1.0 + n * kinetic::second_virial_square_step(3, phi, 1.5, m.temperature);
    // Z - 1 - B2 n = B3 n^2 + ...: B3 is at most omega^6 times the hard-sphere value
    // 5 pi^2/18 (~85), so below 8e-3 at n = 0.0095, ~1e-3 in practice; statistics ~5e-4.
    // Measured: 1.8e-3 (shoulder), 4e-4 (well). The hard-sphere Z differs by 2e-2 and 3e-2.
    EXPECT_NEAR(m.compressibility, z, 0.004) << "phi " << phi;
    std::cout << "phi " << phi << ": Z = " << m.compressibility << ", 1 + B2 n = " << z
              << " (hard spheres: " << 1.0 + n * kinetic::second_virial_square_step(3, 0.0, 1.5, 1.0)
              << ")\n";
  }
}

}  // namespace
}  // namespace freecool::particles

namespace freecool::particles {
namespace {

// Large systems are renumbered along the cells at each maintenance step (memory locality):
// the output must keep each particle's identity, and the physics must not notice. With more
// than 65536 particles the engine also prefetches the data of the coming events (a cursor
// walking the queue ahead of it, across queue rebuilds and renumberings): hints that must
// neither read out of bounds (sanitizer build) nor change anything.
TEST(LargeSystems, RenumberingKeepsParticleIdentityAndInvariants) {
  constexpr std::int64_t n = 70000;
  const Case c = make_case(2, n, 0.1, 1.0, -0.3, 1.5, 0.0, 17);
  auto engine = prepare_engine<2>(c);
  const double e0 = engine.kinetic_energy() + engine.potential_energy();
  // Past two maintenance steps (every 8 N queue operations).
  AdvanceLimits limits;
  limits.max_queue_pops = 8 * n * 2 + 1234;
  engine.advance(limits);
  std::vector<double> before, after, velocities;
  const double t0 = engine.current_time();
  engine.positions_at(t0, before);
  engine.velocities(velocities);
  double vmax = 0.0;
  for (double v : velocities) vmax = std::max(vmax, std::abs(v));
  limits.max_queue_pops = 8 * n + 10;  // crosses one more renumbering
  engine.advance(limits);
  const double t1 = engine.current_time();
  engine.positions_at(t1, after);
  // Each particle (by input index) moved at most vmax (t1 - t0) per coordinate (mod L).
  const double L = engine.box_side();
  double worst = 0.0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    double dx = std::abs(after[k] - before[k]);
    dx = std::min(dx, L - dx);
    worst = std::max(worst, dx);
  }
  EXPECT_LE(worst, vmax * (t1 - t0) * (1 + 1e-9) + 1e-12);
  EXPECT_LT(vmax * (t1 - t0), 0.5 * L);  // the check has teeth: a mix-up would show
  const auto report = engine.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
  EXPECT_NEAR((engine.kinetic_energy() + engine.potential_energy()) / e0, 1.0, 1e-10);
}

TEST(LargeSystems, DenseLargeSystemOnNeighbourListsKeepsInvariants) {
  // N > 65536 on neighbour lists (3D, nu = 0.3): the deferred queue insertions and the
  // prefetch lanes of large systems, with list updates instead of cell crossings.
  constexpr std::int64_t n = 70000;
  const Case c = make_case(3, n, 0.3, 1.0, 0.0, 1.5, 0.0, 23);
  auto engine = prepare_engine<3>(c);
  ASSERT_TRUE(engine.uses_neighbour_lists());
  const double e0 = engine.kinetic_energy();
  AdvanceLimits limits;
  limits.max_queue_pops = 3 * n;
  engine.advance(limits);
  EXPECT_GT(engine.counts().core, n);  // about two collisions per particle
  const auto report = engine.check_invariants();
  EXPECT_TRUE(report.ok()) << report.describe();
  EXPECT_NEAR(engine.kinetic_energy() / e0, 1.0, 1e-10);
  const auto p = engine.total_momentum();
  for (double component : p) EXPECT_NEAR(component, 0.0, 1e-9 * std::sqrt(2.0 * e0));
}

}  // namespace

}  // namespace freecool::particles
