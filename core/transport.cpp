// Navier-Stokes transport coefficients of inelastic hard disks/spheres (physics.md section 5):
// Enskog elastic forms and the Garzo-Dufty (PRE 59, 5895 (1999)) inelastic set, plus the dense
// contact value of Torquato (PRE 51, 3170 (1995)). Each formula names its source.
#include "core/transport.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/case.hpp"
#include "core/kinetic.hpp"

namespace freecool::transport {
namespace {

constexpr double pi = std::numbers::pi;

void require_packing_fraction(double nu) {
  if (!(nu >= 0.0 && nu < 1.0))
    throw std::invalid_argument(fmt::format("transport: packing fraction {} outside [0, 1)", nu));
}

// Freezing and random-close-packing fractions used by Torquato's dense form.
struct DenseLimits {
  double freezing, close_packing;
};
DenseLimits dense_limits(int dimension) {
  // Torquato 1995: 3D nu_f = 0.49, nu_c = 0.64; 2D nu_f = 0.69, nu_c = 0.82.
  return dimension == 2 ? DenseLimits{0.69, 0.82} : DenseLimits{0.49, 0.64};
}

// Sonine coefficient a2 of the cooling state (van Noije & Ernst 1998), = c*/2 of Garzo-Dufty.
double sonine(int dimension, double r) { return kinetic::sonine_a2(dimension, r); }

}  // namespace

TransportModel parse_transport_model(std::string_view text, std::string_view key) {
  if (text == "enskog") return TransportModel::enskog;
  if (text == "garzo-dufty") return TransportModel::garzo_dufty;
  throw InputError(fmt::format("{} = \"{}\": allowed values are \"enskog\" and \"garzo-dufty\"",
                               key, text));
}

std::string to_string(TransportModel model) {
  return model == TransportModel::enskog ? "enskog" : "garzo-dufty";
}

ContactValue contact_value(int dimension, double nu, ContactCorrelation correlation) {
  kinetic::require_dimension(dimension);
  require_packing_fraction(nu);
  if (correlation == ContactCorrelation::standard)
    return {kinetic::contact_g(dimension, nu), kinetic::contact_g_log_derivative(dimension, nu)};
  const auto [nu_f, nu_c] = dense_limits(dimension);
  if (nu <= nu_f)
    return {kinetic::contact_g(dimension, nu), kinetic::contact_g_log_derivative(dimension, nu)};
  // Torquato 1995, eq. (13)/(14): g = g_f (nu_c - nu_f)/(nu_c - nu) above freezing; the pole
  // at nu_c is capped at nu_c - dense_cap_gap (g constant beyond) so g stays finite for nu < 1.
  const double g_f = kinetic::contact_g(dimension, nu_f);
  const double nu_cap = nu_c - dense_cap_gap;
  if (nu >= nu_cap) return {g_f * (nu_c - nu_f) / dense_cap_gap, 0.0};
  return {g_f * (nu_c - nu_f) / (nu_c - nu), nu / (nu_c - nu)};
}

double contact_correlation(int dimension, double nu, ContactCorrelation correlation) {
  return contact_value(dimension, nu, correlation).g;
}

double contact_correlation_log_derivative(int dimension, double nu,
                                          ContactCorrelation correlation) {
  return contact_value(dimension, nu, correlation).log_derivative;
}

double dilute_shear_viscosity(int dimension, double T) {
  kinetic::require_dimension(dimension);
  // eta0 = ((D+2)/8) Gamma(D/2) pi^(-(D-1)/2) sqrt(m T) d^(1-D) (Chapman & Cowling; physics.md 5).
  // 2D: (4/8) Gamma(1) pi^-1/2 = 1/(2 sqrt(pi)); 3D: (5/8) Gamma(3/2) pi^-1 = 5/(16 sqrt(pi)).
  const double prefactor = dimension == 2 ? 0.5 / std::sqrt(pi) : 5.0 / (16.0 * std::sqrt(pi));
  return prefactor * std::sqrt(T);
}

double dilute_heat_conductivity(int dimension, double T) {
  const double D = dimension;
  return D * (D + 2.0) / (2.0 * (D - 1.0)) * dilute_shear_viscosity(dimension, T);
}

GasTransport::GasTransport(int dimension, double r, TransportOptions options)
    : dimension_(dimension), restitution_(r), options_(options) {
  kinetic::require_dimension(dimension);
  if (!(r > 0.0 && r <= 1.0)) throw std::invalid_argument("transport: restitution outside (0, 1]");
  if (options.model == TransportModel::garzo_dufty && dimension != 3)
    throw std::invalid_argument(
        "transport: the garzo-dufty set is implemented for D = 3 only (use enskog in 2D)");
  const double D = dimension;
  inverse_particle_volume_ = 1.0 / kinetic::particle_volume(dimension);
  const double two_to_D = dimension == 2 ? 4.0 : 8.0;
  // p* = 1 + 2^(D-2) (1+r) nu g (Garzo-Dufty 1999 eq. (17), general D: Garzo 2005).
  pressure_factor_ = 0.25 * two_to_D * (1.0 + r);
  sound_factor_ = 2.0 / D;
  eta0_per_sqrt_T_ = dilute_shear_viscosity(dimension, 1.0);
  kappa0_per_eta0_ = D * (D + 2.0) / (2.0 * (D - 1.0));
  // Enskog collision frequency omega_E = 2^D D nu g sqrt(T/pi) (physics.md 3), and zeta such
  // that dT/dt = -zeta T = -(1 - r^2) omega_E T / D (Haff; physics.md 3).
  cooling_factor_ = (1.0 - r * r) * two_to_D / std::sqrt(pi);
  if (dimension == 2) {
    // Enskog hard disks (Gass, J. Chem. Phys. 54, 1898 (1971); physics.md 5).
    shear_linear_ = 2.0;
    shear_quadratic_ = 1.0 + 8.0 / pi;
    heat_linear_ = 3.0;
    heat_quadratic_ = 9.0 / 4.0 + 4.0 / pi;
    bulk_quadratic_ = 16.0 / pi;
  } else {
    // Enskog hard spheres (Chapman & Cowling ch. 16; physics.md 5); the bulk viscosity
    // (4/9) n^2 d^4 g sqrt(pi m T) = eta0 (256/(5 pi)) nu^2 g.
    shear_linear_ = 16.0 / 5.0;
    shear_quadratic_ = 64.0 / 25.0 * (1.0 + 12.0 / pi);
    heat_linear_ = 24.0 / 5.0;
    heat_quadratic_ = 144.0 / 25.0 * (1.0 + 32.0 / (9.0 * pi));
    bulk_quadratic_ = 256.0 / (5.0 * pi);
  }
  const auto limits = dense_limits(dimension);
  freezing_ = limits.freezing;
  close_packing_ = limits.close_packing;
  cap_ = close_packing_ - dense_cap_gap;
  g_freezing_ = kinetic::contact_g(dimension, freezing_);
  // Garzo & Dufty, PRE 59, 5895 (1999): the factors of r in the formulas of garzo_dufty().
  const double cs = 2.0 * sonine(dimension, r);
  gd_.c_star = cs;
  gd_.zeta = 5.0 / 12.0 * (1.0 - r * r) * (1.0 + 3.0 * cs / 32.0);
  gd_.nu_eta = (1.0 - 0.25 * (1.0 - r) * (1.0 - r)) * (1.0 - cs / 64.0);
  gd_.gamma = 128.0 / (5.0 * pi) * (1.0 + r) * (1.0 - cs / 32.0);
  gd_.eta_k_collisional = 0.4 * (1.0 + r) * (1.0 - 3.0 * r);
  gd_.nu_kappa =
      (1.0 + r) / 3.0 * (1.0 + 33.0 / 16.0 * (1.0 - r) + (19.0 - 3.0 * r) * cs / 1024.0);
  gd_.kappa_k_collisional =
      0.6 * (1.0 + r) * (1.0 + r) * (2.0 * r - 1.0 + (0.5 * (1.0 + r) - 5.0 / (3.0 * (1.0 + r))) * cs);
  gd_.kappa_collisional = 256.0 / (25.0 * pi) * (1.0 + r) * (1.0 + 7.0 * cs / 32.0);
  gd_.mu_k_collisional = 0.8 * (1.0 + r) * (r * (1.0 - r) + 0.25 * (4.0 / 3.0 + r * (1.0 - r)) * cs);
}

TransportCoefficients GasTransport::garzo_dufty(double phi, double T, ContactValue contact) const {
  // Garzo & Dufty, PRE 59, 5895 (1999), first Sonine approximation, hard spheres (D = 3; the
  // same expressions as MFIX, model/calc_mu_s.f, GT_PDE_GD_99). c* = 2 a2 (van Noije-Ernst).
  // Reduced quantities: eta* = eta/eta0, kappa* = kappa/kappa0, frequencies in units of
  // nu0 = n T / eta0, mu_q = (T kappa0 / n) mu*. For r = 1 they reduce to the Enskog forms.
  const double g = contact.g, r = restitution_, cs = gd_.c_star;
  const double dlng = contact.log_derivative;  // phi d ln chi / d phi
  const double n = phi * inverse_particle_volume_;
  const double eta0 = eta0_per_sqrt_T_ * std::sqrt(T);
  const double kappa0 = kappa0_per_eta0_ * eta0;
  const double p_star = 1.0 + pressure_factor_ * phi * g;
  // zeta* = (5/12) chi (1 - r^2)(1 + 3 c*/32)                               [GD99 eq. (28)]
  const double zeta_star = gd_.zeta * g;
  // nu*_eta = chi (1 - (1-r)^2/4)(1 - c*/64)
  const double nu_eta = gd_.nu_eta * g;
  // gamma* = (128/(5 pi)) phi^2 chi (1+r)(1 - c*/32)
  const double gamma_star = gd_.gamma * phi * phi * g;
  // eta*_k = [1 - (2/5)(1+r)(1-3r) phi chi] / (nu*_eta - zeta*/2)
  const double eta_k = (1.0 - gd_.eta_k_collisional * phi * g) / (nu_eta - 0.5 * zeta_star);
  // eta* = eta*_k [1 + (4/5) phi chi (1+r)] + (3/5) gamma*
  const double eta_star = eta_k * (1.0 + 0.8 * phi * g * (1.0 + r)) + 0.6 * gamma_star;
  // nu*_kappa = (chi/3)(1+r)[1 + (33/16)(1-r) + (19-3r) c*/1024]
  const double nu_kappa = gd_.nu_kappa * g;
  // kappa*_k = (2/3)[1 + (1/2)(1+p*) c* + (3/5) phi chi (1+r)^2
  //             (2r - 1 + ((1+r)/2 - 5/(3(1+r))) c*)] / (nu*_kappa - 2 zeta*)
  const double kappa_k =
      2.0 / 3.0 * (1.0 + 0.5 * (1.0 + p_star) * cs + gd_.kappa_k_collisional * phi * g) /
      (nu_kappa - 2.0 * zeta_star);
  // kappa* = kappa*_k [1 + (6/5) phi chi (1+r)] + (256/(25 pi)) phi^2 chi (1+r)(1 + 7 c*/32)
  const double kappa_star =
      kappa_k * (1.0 + 1.2 * phi * g * (1.0 + r)) + gd_.kappa_collisional * phi * phi * g;
  // mu*_k = 2 [zeta* kappa*_k (1 + phi d ln chi/d phi) + (p*/3)(1 + phi d ln p*/d phi) c*
  //          - (4/5) phi chi (1 + (phi/2) d ln chi/d phi)(1+r)(r(1-r) + (1/4)(4/3 + r(1-r)) c*)]
  //         / (2 nu*_kappa - 3 zeta*)
  // The density derivatives are of ln chi: they come from n d/dn of zeta ~ n chi (C_zeta of
  // physics.md 6) and of the collisional flux ~ n^2 chi. (MFIX writes phi dchi/dphi there; the
  // two agree in the dilute limit.)
  const double phi_dlnp = 2.0 * (1.0 + r) * phi * g * (1.0 + dlng) / p_star;
  const double mu_k = 2.0 *
                      (zeta_star * kappa_k * (1.0 + dlng) + p_star / 3.0 * (1.0 + phi_dlnp) * cs -
                       gd_.mu_k_collisional * phi * g * (1.0 + 0.5 * dlng)) /
                      (2.0 * nu_kappa - 3.0 * zeta_star);
  // mu* = mu*_k [1 + (6/5) phi chi (1+r)]
  const double mu_star = mu_k * (1.0 + 1.2 * phi * g * (1.0 + r));

  TransportCoefficients c;
  c.pressure = n * T * p_star;
  const double nu0 = n * T / eta0;
  c.cooling_rate = zeta_star * nu0;
  c.shear_viscosity = eta_star * eta0;
  c.bulk_viscosity = gamma_star * eta0;
  c.heat_conductivity = kappa_star * kappa0;
  c.density_heat_coefficient = mu_star * T * kappa0 / n;
  return c;
}

TransportCoefficients transport(int dimension, double nu, double T, double r,
                                const TransportOptions& options) {
  return transport_with_contact(dimension, nu, T, r,
                                contact_value(dimension, nu, options.correlation), options.model);
}

TransportCoefficients transport_with_contact(int dimension, double nu, double T, double r,
                                             ContactValue contact, TransportModel model) {
  kinetic::require_dimension(dimension);
  require_packing_fraction(nu);
  if (!(T > 0.0)) throw std::invalid_argument("transport: temperature must be > 0");
  return GasTransport(dimension, r, {model, ContactCorrelation::standard})
      .coefficients(nu, T, contact);
}

TransportDerivatives transport_derivatives_with_contact(int dimension, double nu, double r,
                                                        ContactValue contact) {
  return GasTransport(dimension, r).derivatives(nu, contact);
}

TransportDerivatives transport_derivatives(int dimension, double nu, double r,
                                           const TransportOptions& options) {
  return transport_derivatives_with_contact(dimension, nu, r,
                                            contact_value(dimension, nu, options.correlation));
}

}  // namespace freecool::transport
