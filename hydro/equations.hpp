// The physics of one cell and one face of the finite-volume scheme (physics.md section 5):
// equation of state and transport coefficients (from core/transport, shared with stability/),
// the Euler flux with an HLL or Rusanov Riemann solver, the limited MUSCL slopes, and the
// Navier-Stokes stress and heat flux. Pure functions of cell values: no PETSc, no grid.
// Units d = m = 1. Conserved: U = (n, n u_1..n u_D, E, e), E = n|u|^2/2 + (D/2) n T, and the
// internal energy e = (D/2) n T carried beside E (dual energy; Bryan et al., ApJ 452, 715
// (1995)): T comes from E - n|u|^2/2 where that difference holds more than a fraction
// dual_energy_switch of E, and from e in cold supersonic flow, where the difference of two
// nearly equal numbers would leave no significant digits.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "core/kinetic.hpp"
#include "core/transport.hpp"

namespace freecool::hydro {

// The conserved fields per cell: density, D momenta, total and internal energy.
constexpr int dof_count(int dimension) { return dimension + 3; }
inline constexpr int max_dimension = 3;
inline constexpr int max_dof = dof_count(max_dimension);

// Below this share of E the internal energy E - n|u|^2/2 is taken from e instead.
inline constexpr double dual_energy_switch = 0.1;

// Packing fractions at or above this are no state of hard particles: the solver treats them
// like a negative density (the step is retried with a smaller dt).
inline constexpr double packing_fraction_limit = 0.999;

enum class Limiter { minmod, monotonized_central, van_leer, unlimited };
enum class RiemannSolver { hll, rusanov };

Limiter parse_limiter(const std::string& text);          // minmod | mc | vanleer | none
RiemannSolver parse_riemann_solver(const std::string& text);  // hll | rusanov
std::string to_string(Limiter limiter);
std::string to_string(RiemannSolver solver);

// Limited slope (as a difference per cell) from the backward and forward differences.
// minmod/MC/van Leer keep the face values between the neighbouring cell values, which keeps
// reconstructed n and T positive; "unlimited" is Fromm's central slope (smooth tests only).
// Branch-free: (sign(b) + sign(f))/2 is +-1 where the differences agree and 0 where they
// differ (or one vanishes), which is the limiters' "0 at an extremum".
inline double limited_slope(double backward, double forward, Limiter limiter) {
  if (limiter == Limiter::unlimited) return 0.5 * (backward + forward);
  const double agree = 0.5 * (std::copysign(1.0, backward) + std::copysign(1.0, forward));
  const double b = std::abs(backward), f = std::abs(forward);
  switch (limiter) {
    case Limiter::minmod: return agree * std::min(b, f);
    case Limiter::monotonized_central:
      return agree * std::min(std::min(2.0 * b, 2.0 * f), 0.5 * (b + f));
    case Limiter::van_leer: return backward * forward > 0.0 ? agree * 2.0 * b * f / (b + f) : 0.0;
    default: return 0.0;
  }
}

// Everything a face needs from a cell centre (primitive state + coefficients).
struct CellState {
  double n = 0.0;            // number density
  double u[max_dimension] = {0.0, 0.0, 0.0};
  double T = 0.0;            // granular temperature
  double p = 0.0;            // pressure
  double c = 0.0;            // adiabatic sound speed
  double eta = 0.0, gamma_b = 0.0, kappa = 0.0, mu_q = 0.0;
  double sink = 0.0;         // I = (D/2) n zeta T psi(|phi|/T)
  double diffusivity = 0.0;  // max((2 eta + gamma_b)/n, 2 kappa/(D n)): explicit step bound
};

// The granular gas: dimension, restitution, step height (for psi) and coefficient choice.
class GranularGas {
 public:
  // Throws std::invalid_argument for what transport::GasTransport refuses.
  GranularGas(int dimension, double restitution, double phi, transport::TransportOptions options)
      : dimension_(dimension), phi_(phi), transport_(dimension, restitution, options),
        particle_volume_(kinetic::particle_volume(dimension)) {}

  int dimension() const { return dimension_; }
  double particle_volume() const { return particle_volume_; }
  // Conserved variables per cell: n, n u_1..n u_D, E, e.
  int dof() const { return dof_count(dimension_); }
  // With false, T always comes from E - n|u|^2/2 (the total-energy update alone; e is still
  // carried). PETSc option -hydro_energy dual (default) | total.
  void set_dual_energy(bool dual) { dual_energy_ = dual; }
  bool dual_energy() const { return dual_energy_; }
  int energy_index() const { return dimension_ + 1; }
  int internal_energy_index() const { return dimension_ + 2; }

  // The packing fraction at which the dense contact value stops following its divergence at
  // random close packing (core/transport.hpp): a cell there is a density singularity of the
  // equations, not a state they describe.
  double contact_cap() const { return transport_.contact_cap(); }
  double close_packing() const { return transport_.close_packing(); }

  // Enskog mean free path at packing fraction nu with the gas's contact value
  // (core/kinetic.hpp mean_free_path).
  double mean_free_path(double packing_fraction) const {
    return kinetic::mean_free_path(dimension_, packing_fraction,
                                   transport_.contact(packing_fraction).g);
  }

  // True if (n, T) is a state the constitutive relations accept.
  // (Without short-circuits, so that a row of faces vectorises.)
  bool admissible(double n, double T) const {
    return std::isfinite(n) & std::isfinite(T) & (n > 0.0) & (T > 0.0) &
           (n * particle_volume_ < packing_fraction_limit);
  }

  // Equation of state: p = n T p*(nu) (physics.md 5) and the adiabatic sound speed of a gas
  // with c_v = D/2 per particle: c^2 = dp/dn|_T + (2/D)(T/n^2)(dp/dT)^2
  //                                  = T p* (C_rho + (2/D) p*),   C_rho = d ln p / d ln n.
  void equation_of_state(double n, double T, double& p, double& c) const {
    const double nu = n * particle_volume_;
    transport_.pressure_and_sound_speed(nu, T, transport_.contact(nu), p, c);
  }

  // What a cell holds besides (n, u, T), from n and T (assumed admissible); the sink without
  // its factor psi (fill() multiplies it last).
  struct Coefficients {
    double p = 0.0, c = 0.0, eta = 0.0, gamma_b = 0.0, kappa = 0.0, mu_q = 0.0;
    double sink_without_psi = 0.0;  // (D/2) n zeta T
  };
  Coefficients coefficients(double n, double T) const {
    const double nu = n * particle_volume_;
    const auto contact = transport_.contact(nu);
    const auto coefficients = transport_.coefficients(nu, T, contact);
    Coefficients k;
    transport_.pressure_and_sound_speed(nu, T, contact, k.p, k.c);
    k.eta = coefficients.shear_viscosity;
    k.gamma_b = coefficients.bulk_viscosity;
    k.kappa = coefficients.heat_conductivity;
    k.mu_q = coefficients.density_heat_coefficient;
    k.sink_without_psi = 0.5 * dimension_ * n * coefficients.cooling_rate * T;
    return k;
  }
  // physics.md 5: I = (D/2) n zeta T psi(|phi|/T); psi modifies only the sink.
  bool has_potential() const { return phi_ != 0.0; }
  double psi(double T) const { return phi_ == 0.0 ? 1.0 : kinetic::psi(phi_, T); }

  // Fills every field of `cell` from (n, u, T) (assumed admissible).
  void fill(CellState& cell) const {
    const Coefficients k = coefficients(cell.n, cell.T);
    cell.p = k.p;
    cell.c = k.c;
    cell.eta = k.eta;
    cell.gamma_b = k.gamma_b;
    cell.kappa = k.kappa;
    cell.mu_q = k.mu_q;
    cell.sink = k.sink_without_psi * psi(cell.T);
    const double inverse_n = 1.0 / cell.n;
    cell.diffusivity = std::max((2.0 * cell.eta + cell.gamma_b) * inverse_n,
                                2.0 / dimension_ * cell.kappa * inverse_n);
  }

  // Primitive (n, u, T) from conserved U; returns false if the state is not admissible.
  bool primitive(const double* U, CellState& cell) const {
    return dimension_ == 2 ? primitive_of<2>(U, cell) : primitive_of<3>(U, cell);
  }
  template <int D>
  bool primitive_of(const double* U, CellState& cell) const {
    cell.n = U[0];
    const double inverse_n = 1.0 / U[0];
    double kinetic = 0.0;
#pragma GCC unroll 8
    for (int a = 0; a < D; ++a) {
      cell.u[a] = U[0] != 0.0 ? U[1 + a] * inverse_n : 0.0;
      kinetic += 0.5 * U[1 + a] * cell.u[a];
    }
    cell.T = internal_energy_of<D>(U, kinetic) * (2.0 / D) * inverse_n;
    return admissible(cell.n, cell.T);
  }

  // The internal energy density of U whose flow energy is `kinetic` (see the file comment).
  double internal_energy(const double* U, double kinetic) const {
    return dimension_ == 2 ? internal_energy_of<2>(U, kinetic) : internal_energy_of<3>(U, kinetic);
  }
  template <int D>
  double internal_energy_of(const double* U, double kinetic) const {
    const double E = U[D + 1], e = U[D + 2];
    const double from_total = E - kinetic;
    return !dual_energy_ | (from_total > dual_energy_switch * E) ? from_total : e;
  }

  // After a step: e = E - n|u|^2/2 wherever that difference is resolved, so that e follows the
  // conservative energy (shock heating included) and is used only in cold supersonic flow.
  void synchronise(double* U) const {
    double kinetic = 0.0;
    for (int a = 0; a < dimension_; ++a) kinetic += 0.5 * U[1 + a] * U[1 + a] / U[0];
    const double from_total = U[energy_index()] - kinetic;
    if (from_total > dual_energy_switch * U[energy_index()])
      U[internal_energy_index()] = from_total;
  }

  // Euler flux along direction a of the state (n, u, T, p).
  void euler_flux(int a, double n, const double* u, double T, double p, double* flux) const {
    if (dimension_ == 2)
      euler_flux_of<2>(a, n, u, T, p, flux);
    else
      euler_flux_of<3>(a, n, u, T, p, flux);
  }

  // Approximate Riemann flux between the reconstructed left and right states along a
  // (Harten-Lax-van Leer with Davis wave-speed bounds, or Rusanov's local Lax-Friedrichs).
  void riemann_flux(int a, RiemannSolver solver, double nL, const double* uL, double TL,
                    double nR, const double* uR, double TR, double* flux) const {
    const auto along = [&]<int D>() {
      if (solver == RiemannSolver::hll)
        riemann_flux_of<D, RiemannSolver::hll>(a, nL, uL, TL, nR, uR, TR, flux);
      else
        riemann_flux_of<D, RiemannSolver::rusanov>(a, nL, uL, TL, nR, uR, TR, flux);
    };
    if (dimension_ == 2)
      along.template operator()<2>();
    else
      along.template operator()<3>();
  }

  void conserved(double n, const double* u, double T, double* U) const {
    if (dimension_ == 2)
      conserved_of<2>(n, u, T, U);
    else
      conserved_of<3>(n, u, T, U);
  }

  // Adds the Navier-Stokes part of the flux along a at a face (physics.md 5):
  //   momentum: -tau_aj,  energy: -tau_aj u_j + q_a,  internal energy: q_a (its viscous
  //   heating tau : grad u is a cell source),
  //   tau_aj = eta (d_a u_j + d_j u_a - (2/D) delta_aj div u) + gamma_b delta_aj div u,
  //   q_a = -kappa d_a T - mu_q d_a n.
  // grad_u[b][c] = d_b u_c at the face; coefficients and u are face values.
  void add_dissipative_flux(int a, const double grad_u[max_dimension][max_dimension],
                            double dT, double dn, const double* u, double eta, double gamma_b,
                            double kappa, double mu_q, double* flux) const {
    if (dimension_ == 2)
      add_dissipative_flux_of<2>(a, grad_u, dT, dn, u, eta, gamma_b, kappa, mu_q, flux);
    else
      add_dissipative_flux_of<3>(a, grad_u, dT, dn, u, eta, gamma_b, kappa, mu_q, flux);
  }

  // The internal energy's cell sources other than the sink, from cell-centred gradients
  // grad_u[b][c] = d_b u_c (physics.md 5: the energy equation less the work of the flow):
  // the pressure work -p div u (with the Euler part) and the viscous heating tau : grad u
  // (with the parabolic part).
  double pressure_work(const CellState& cell,
                       const double grad_u[max_dimension][max_dimension]) const {
    return dimension_ == 2 ? pressure_work_of<2>(cell.p, grad_u)
                           : pressure_work_of<3>(cell.p, grad_u);
  }
  double viscous_heating(const CellState& cell,
                         const double grad_u[max_dimension][max_dimension]) const {
    return dimension_ == 2 ? viscous_heating_of<2>(cell.eta, cell.gamma_b, grad_u)
                           : viscous_heating_of<3>(cell.eta, cell.gamma_b, grad_u);
  }

  // The members above for a dimension (and Riemann solver) known at compile time, so that the
  // loops over components unroll and a row of faces or cells vectorises (face_kernel.hpp).
  template <int D>
  static double pressure_work_of(double p, const double grad_u[max_dimension][max_dimension]) {
    double divergence = 0.0;
    #pragma GCC unroll 8
    for (int c = 0; c < D; ++c) divergence += grad_u[c][c];
    return -p * divergence;
  }
  template <int D>
  static double viscous_heating_of(double eta, double gamma_b,
                                   const double grad_u[max_dimension][max_dimension]) {
    double divergence = 0.0, heating = 0.0;
#pragma GCC unroll 8
    for (int a = 0; a < D; ++a) {
      divergence += grad_u[a][a];
      #pragma GCC unroll 8
      for (int b = 0; b < D; ++b) heating += (grad_u[a][b] + grad_u[b][a]) * grad_u[a][b];
    }
    return eta * (heating - 2.0 / D * divergence * divergence) + gamma_b * divergence * divergence;
  }

  template <int D>
  static void euler_flux_of(int a, double n, const double* u, double T, double p, double* flux) {
    double u2 = 0.0;
    #pragma GCC unroll 8
    for (int j = 0; j < D; ++j) u2 += u[j] * u[j];
    const double energy = 0.5 * n * u2 + 0.5 * D * n * T;
    flux[0] = n * u[a];
    #pragma GCC unroll 8
    for (int j = 0; j < D; ++j) flux[1 + j] = n * u[a] * u[j] + (j == a ? p : 0.0);
    flux[D + 1] = (energy + p) * u[a];
    flux[D + 2] = 0.5 * D * n * T * u[a];  // e u; -p div u is a cell source
  }

  template <int D>
  static void conserved_of(double n, const double* u, double T, double* U) {
    double u2 = 0.0;
    U[0] = n;
    #pragma GCC unroll 8
    for (int j = 0; j < D; ++j) {
      U[1 + j] = n * u[j];
      u2 += u[j] * u[j];
    }
    U[D + 1] = 0.5 * n * u2 + 0.5 * D * n * T;
    U[D + 2] = 0.5 * D * n * T;
  }

  // Branch-free (the HLL flux picks FL, FR or the star flux by the signs of the wave
  // speeds), so that a row of faces vectorises.
  template <int D, RiemannSolver solver>
  void riemann_flux_of(int a, double nL, const double* uL, double TL, double nR,
                       const double* uR, double TR, double* flux) const {
    constexpr int dof = dof_count(D);
    double pL, cL, pR, cR;
    equation_of_state(nL, TL, pL, cL);
    equation_of_state(nR, TR, pR, cR);
    double FL[dof], FR[dof], UL[dof], UR[dof];
    euler_flux_of<D>(a, nL, uL, TL, pL, FL);
    euler_flux_of<D>(a, nR, uR, TR, pR, FR);
    conserved_of<D>(nL, uL, TL, UL);
    conserved_of<D>(nR, uR, TR, UR);
    if constexpr (solver == RiemannSolver::rusanov) {
      const double s = std::max(std::abs(uL[a]) + cL, std::abs(uR[a]) + cR);
      #pragma GCC unroll 8
      for (int v = 0; v < dof; ++v) flux[v] = 0.5 * (FL[v] + FR[v]) - 0.5 * s * (UR[v] - UL[v]);
    } else {
      // sR - sL >= cL + cR > 0: the star flux is finite even where it is not taken.
      const double sL = std::min(uL[a] - cL, uR[a] - cR);
      const double sR = std::max(uL[a] + cL, uR[a] + cR);
      const double inverse = 1.0 / (sR - sL);
      #pragma GCC unroll 8
      for (int v = 0; v < dof; ++v) {
        const double star = (sR * FL[v] - sL * FR[v] + sL * sR * (UR[v] - UL[v])) * inverse;
        flux[v] = sL >= 0.0 ? FL[v] : (sR <= 0.0 ? FR[v] : star);
      }
    }
  }

  template <int D>
  static void add_dissipative_flux_of(int a, const double grad_u[max_dimension][max_dimension],
                                      double dT, double dn, const double* u, double eta,
                                      double gamma_b, double kappa, double mu_q, double* flux) {
    double divergence = 0.0;
    #pragma GCC unroll 8
    for (int c = 0; c < D; ++c) divergence += grad_u[c][c];
    double work = 0.0;
    #pragma GCC unroll 8
    for (int j = 0; j < D; ++j) {
      double stress = eta * (grad_u[a][j] + grad_u[j][a]);
      if (j == a) stress += (gamma_b - 2.0 / D * eta) * divergence;
      flux[1 + j] -= stress;
      work += stress * u[j];
    }
    flux[D + 1] += -work - kappa * dT - mu_q * dn;
    flux[D + 2] += -kappa * dT - mu_q * dn;
  }

 private:
  int dimension_;
  double phi_;
  transport::GasTransport transport_;
  double particle_volume_;
  bool dual_energy_ = true;
};

}  // namespace freecool::hydro
