// Kinetic-theory formulas shared by every module: contact value of the pair correlation,
// Enskog collision time, Haff's law and the scaled time tau, psi(Gamma), pressure, a2.
// Units: diameter d = 1, mass m = 1. Equations: docs/physics.md sections 1, 3, 4, 7.
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace freecool::kinetic {

inline void require_dimension(int dimension) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("kinetic: dimension must be 2 or 3");
}

// Volume of one particle of unit diameter: pi/4 (disk), pi/6 (sphere).
inline double particle_volume(int dimension) {
  require_dimension(dimension);
  return dimension == 2 ? std::numbers::pi / 4.0 : std::numbers::pi / 6.0;
}

// Number density n = nu / V_D (physics.md section 1).
inline double number_density(int dimension, double packing_fraction) {
  return packing_fraction / particle_volume(dimension);
}

// Side L of the periodic square/cube holding N particles at packing fraction nu:
// nu = N pi/(4 L^2) (2D), nu = N pi/(6 L^3) (3D).
inline double box_side(int dimension, double particles, double packing_fraction) {
  const double volume = particles * particle_volume(dimension) / packing_fraction;
  return dimension == 2 ? std::sqrt(volume) : std::cbrt(volume);
}

// Pair correlation at contact. 2D: Henderson, Mol. Phys. 30, 971 (1975):
// g_2 = (1 - 7nu/16)/(1-nu)^2. 3D: Carnahan & Starling, J. Chem. Phys. 51, 635 (1969):
// g_3 = (1 - nu/2)/(1-nu)^3.
inline double contact_g(int dimension, double packing_fraction) {
  require_dimension(dimension);
  const double nu = packing_fraction;
  if (dimension == 2) return (1.0 - 7.0 * nu / 16.0) / ((1.0 - nu) * (1.0 - nu));
  return (1.0 - nu / 2.0) / ((1.0 - nu) * (1.0 - nu) * (1.0 - nu));
}

// nu d ln g / d nu for the g above (needed by C_zeta of physics.md section 6).
inline double contact_g_log_derivative(int dimension, double packing_fraction) {
  require_dimension(dimension);
  const double nu = packing_fraction;
  if (dimension == 2) return nu * (-7.0 / 16.0 / (1.0 - 7.0 * nu / 16.0) + 2.0 / (1.0 - nu));
  return nu * (-0.5 / (1.0 - nu / 2.0) + 3.0 / (1.0 - nu));
}

// Enskog collision frequency per particle, omega_E = 1/t_E with
// t_E = d sqrt(pi) / (2^D D nu g_D sqrt(T/m)) (physics.md section 3; the paper's eq. (2)):
// 2D: (8/sqrt(pi)) nu g_2 sqrt(T); 3D: (24/sqrt(pi)) nu g_3 sqrt(T).
inline double enskog_collision_frequency(int dimension, double packing_fraction,
                                         double granular_temperature) {
  require_dimension(dimension);
  const double prefactor = (dimension == 2 ? 8.0 : 24.0) / std::sqrt(std::numbers::pi);
  return prefactor * packing_fraction * contact_g(dimension, packing_fraction) *
         std::sqrt(granular_temperature);
}

// Mean speed of a Maxwellian at T (m = 1): 2D sqrt(pi T / 2), 3D sqrt(8 T / pi).
inline double mean_speed(int dimension, double granular_temperature) {
  require_dimension(dimension);
  const double pi = std::numbers::pi;
  return std::sqrt((dimension == 2 ? 0.5 * pi : 8.0 / pi) * granular_temperature);
}

// Enskog mean free path lambda = <|v|> / omega_E with the contact value g (Chapman & Cowling,
// The Mathematical Theory of Non-Uniform Gases, 3rd ed., sections 5.21 and 16.3: the Boltzmann
// 1/(sqrt(2) pi n d^2) shortened by 1/g): 2D pi/(8 sqrt(2) nu g) = 1/(2 sqrt(2) n d g),
// 3D 1/(6 sqrt(2) nu g) = 1/(sqrt(2) pi n d^2 g). Independent of T.
inline double mean_free_path(int dimension, double packing_fraction, double contact_value) {
  const double prefactor = dimension == 2 ? 8.0 : 24.0;  // omega_E sqrt(pi) / (nu g sqrt(T))
  return mean_speed(dimension, 1.0) * std::sqrt(std::numbers::pi) /
         (prefactor * packing_fraction * contact_value);
}

// The same with g of contact_g (Henderson 2D, Carnahan-Starling 3D).
inline double enskog_mean_free_path(int dimension, double packing_fraction) {
  return mean_free_path(dimension, packing_fraction, contact_g(dimension, packing_fraction));
}

inline double enskog_time(int dimension, double packing_fraction, double granular_temperature) {
  return 1.0 / enskog_collision_frequency(dimension, packing_fraction, granular_temperature);
}

// Scaled time of Haff's law: tau = (1 - r^2) t / (2 D t_E(T0)) (the paper, after its eq. (1)).
inline double tau_from_time(double time, int dimension, double packing_fraction,
                            double restitution, double initial_temperature = 1.0) {
  return (1.0 - restitution * restitution) * time /
         (2.0 * dimension * enskog_time(dimension, packing_fraction, initial_temperature));
}

inline double time_from_tau(double tau, int dimension, double packing_fraction,
                            double restitution, double initial_temperature = 1.0) {
  return tau * 2.0 * dimension * enskog_time(dimension, packing_fraction, initial_temperature) /
         (1.0 - restitution * restitution);
}

// Haff's law T/T0 = (1 + tau)^-2 (Haff, J. Fluid Mech. 134, 401 (1983)).
inline double haff_temperature(double tau) { return 1.0 / ((1.0 + tau) * (1.0 + tau)); }

// Haff in collisions per particle C: T/T0 = exp(-(1-r^2) C / D) (physics.md section 3).
inline double haff_temperature_from_collisions(double collisions_per_particle, int dimension,
                                               double restitution) {
  return std::exp(-(1.0 - restitution * restitution) * collisions_per_particle / dimension);
}

// Dissipation factor psi(Gamma), Gamma = |phi|/T (Muller & Luding, Math. Model. Nat. Phenom.
// 6, 118 (2011); the paper's eq. (7)): 1 for hard particles, exp(-Gamma) for a shoulder
// (phi > 0), 2 - exp(-Gamma) for a well (phi < 0).
inline double psi(double phi, double granular_temperature) {
  if (phi == 0.0) return 1.0;
  const double gamma = std::abs(phi) / granular_temperature;
  return phi > 0.0 ? std::exp(-gamma) : 2.0 - std::exp(-gamma);
}

// d ln psi / d ln T (used by the time-dependent stability analysis).
inline double psi_log_derivative(double phi, double granular_temperature) {
  if (phi == 0.0) return 0.0;
  const double gamma = std::abs(phi) / granular_temperature;
  if (phi > 0.0) return gamma;  // psi = e^-G, d ln psi/d ln T = G
  const double e = std::exp(-gamma);
  return -gamma * e / (2.0 - e);
}

// Compressibility factor p/(nT) = 1 + 2^(D-2) (1+r) nu g_D (physics.md section 5). For r = 1
// this is Henderson's (1 + nu^2/8)/(1-nu)^2 (2D) and Carnahan-Starling's
// (1 + nu + nu^2 - nu^3)/(1-nu)^3 (3D).
inline double compressibility(int dimension, double packing_fraction, double restitution = 1.0) {
  const double factor = dimension == 2 ? 1.0 : 2.0;
  return 1.0 + factor * (1.0 + restitution) * packing_fraction *
                   contact_g(dimension, packing_fraction);
}

inline double pressure(int dimension, double packing_fraction, double granular_temperature,
                       double restitution = 1.0) {
  return number_density(dimension, packing_fraction) * granular_temperature *
         compressibility(dimension, packing_fraction, restitution);
}

// Sonine coefficient of the homogeneous cooling state (van Noije & Ernst, Granular Matter 1,
// 57 (1998)): a2 = 16(1-r)(1-2r^2) / (9 + 24D - r(41-8D) + 30 r^2 (1-r)).
inline double sonine_a2(int dimension, double restitution) {
  const double r = restitution;
  return 16.0 * (1.0 - r) * (1.0 - 2.0 * r * r) /
         (9.0 + 24.0 * dimension - r * (41.0 - 8.0 * dimension) + 30.0 * r * r * (1.0 - r));
}

// Kurtosis of a velocity component in the cooling state: 3 (1 + a2) (physics.md section 4).
inline double component_kurtosis_cooling(int dimension, double restitution) {
  return 3.0 * (1.0 + sonine_a2(dimension, restitution));
}

// Kurtosis mu4/mu2^2 of the speed |v| for a Maxwellian: Rayleigh (2D) 3.2451, Maxwell (3D)
// 3.1082 (physics.md section 4; standard moments of the chi distribution with D dof).
inline double maxwell_speed_kurtosis(int dimension) {
  require_dimension(dimension);
  const double pi = std::numbers::pi;
  if (dimension == 2) return 3.0 - (6.0 * pi * pi - 24.0 * pi + 16.0) / ((4.0 - pi) * (4.0 - pi));
  return 3.0 + 4.0 * (-96.0 + 40.0 * pi - 3.0 * pi * pi) / ((3.0 * pi - 8.0) * (3.0 * pi - 8.0));
}

// Second virial coefficient of the square well/shoulder (physics.md section 7):
// B2 = (V_D d^D / 2) [1 + (omega^D - 1)(1 - exp(-phi/T))], V_2 = pi, V_3 = 4 pi/3.
inline double second_virial_square_step(int dimension, double phi, double width,
                                        double temperature) {
  require_dimension(dimension);
  const double unit_ball = dimension == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
  return 0.5 * unit_ball *
         (1.0 + (std::pow(width, dimension) - 1.0) * (1.0 - std::exp(-phi / temperature)));
}

}  // namespace freecool::kinetic
