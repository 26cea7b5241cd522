// Navier-Stokes transport coefficients of a granular gas of inelastic hard disks/spheres
// (D = 2, 3), shared by the PETSc hydro solver and the linear stability analysis, so theory
// and hydro cannot drift apart. Formulas: docs/physics.md section 5 (Enskog elastic
// forms; Garzo & Dufty, PRE 59, 5895 (1999), inelastic set); sources next to each formula in
// core/transport.cpp. Units: d = 1, m = 1; n = number density, T = granular temperature.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

namespace freecool::transport {

// Which transport coefficients.
//  enskog:      elastic Enskog forms (inelasticity only in p and the sink I); what Luding's
//               papers use. mu_q = 0. Default.
//  garzo_dufty: inelastic Enskog (Garzo & Dufty 1999, first Sonine approximation), with
//               mu_q != 0 and a2(r) corrections. D = 3 only (GD99 is a hard-sphere theory);
//               D = 2 throws std::invalid_argument. Reduces to enskog at r = 1.
enum class TransportModel { enskog, garzo_dufty };

// Which pair correlation at contact g(nu).
//  standard: kinetic::contact_g (Henderson 2D / Carnahan-Starling 3D); finite for nu < 1 but
//            meaningless above freezing.
//  dense:    Torquato, PRE 51, 3170 (1995): standard form up to freezing nu_f, then
//            g(nu_f) (nu_c - nu_f)/(nu_c - nu) towards random close packing nu_c
//            (2D: nu_f = 0.69, nu_c = 0.82; 3D: nu_f = 0.49, nu_c = 0.64), capped at
//            nu_c - dense_cap_gap, beyond which g is held constant: finite for every nu < 1,
//            so the hydro can use it in clusters.
enum class ContactCorrelation { standard, dense };

inline constexpr double dense_cap_gap = 1e-3;

// "enskog" | "garzo-dufty" (the hydro.transport key); throws freecool::InputError otherwise,
// naming `key`.
TransportModel parse_transport_model(std::string_view text, std::string_view key = "hydro.transport");
std::string to_string(TransportModel model);

// g(nu) and nu d ln g / d nu for the chosen correlation. Throws std::invalid_argument for
// nu outside [0, 1) or a dimension other than 2, 3.
double contact_correlation(int dimension, double packing_fraction, ContactCorrelation correlation);
double contact_correlation_log_derivative(int dimension, double packing_fraction,
                                          ContactCorrelation correlation);

// A contact value and its log derivative, for callers that want their own g(nu).
struct ContactValue {
  double g = 1.0;              // g(nu)
  double log_derivative = 0.0;  // nu d ln g / d nu
};
ContactValue contact_value(int dimension, double packing_fraction, ContactCorrelation correlation);

struct TransportOptions {
  TransportModel model = TransportModel::enskog;
  ContactCorrelation correlation = ContactCorrelation::standard;
};

// The constitutive relations of physics.md section 5:
//   P_ij = p delta_ij - eta (d_i u_j + d_j u_i - (2/D) delta_ij div u) - gamma_b delta_ij div u
//   q    = -kappa grad T - mu_q grad n
//   I    = (D/2) n zeta T psi(|phi|/T)        (psi is applied by the caller)
// so that with psi = 1 the homogeneous gas follows dT/dt = -zeta T, i.e. the mean field
// dT/dt = -(1 - r^2) omega_E T / D (Enskog; Garzo-Dufty multiplies by 1 + 3 a2/16).
struct TransportCoefficients {
  double pressure = 0.0;                  // p
  double shear_viscosity = 0.0;           // eta
  double bulk_viscosity = 0.0;            // gamma_b
  double heat_conductivity = 0.0;         // kappa
  double density_heat_coefficient = 0.0;  // mu_q (heat flux per density gradient)
  double cooling_rate = 0.0;              // zeta (1/time), without psi
};

TransportCoefficients transport(int dimension, double packing_fraction,
                                double granular_temperature, double restitution,
                                const TransportOptions& options = {});

// Same, with the contact value supplied by the caller (g and nu d ln g/d nu; the latter is
// needed by the Garzo-Dufty mu_q).
TransportCoefficients transport_with_contact(int dimension, double packing_fraction,
                                             double granular_temperature, double restitution,
                                             ContactValue contact, TransportModel model);

// Derivatives for the linear analysis around the homogeneous cooling state (physics.md 6).
struct TransportDerivatives {
  double compressibility = 1.0;  // p* = p/(nT) = 1 + 2^(D-2) (1+r) nu g
  double pressure_density_log_derivative = 1.0;  // C_rho = d ln p / d ln n = 1 + nu d ln p*/d nu
  double pressure_temperature_log_derivative = 1.0;  // d ln p / d ln T (= 1)
  double cooling_density_log_derivative = 1.0;       // C_zeta = d ln zeta / d ln n = 1 + nu d ln g/d nu
  double cooling_temperature_log_derivative = 0.5;   // d ln zeta / d ln T (= 1/2, without psi)
};

TransportDerivatives transport_derivatives(int dimension, double packing_fraction,
                                           double restitution, const TransportOptions& options = {});
TransportDerivatives transport_derivatives_with_contact(int dimension, double packing_fraction,
                                                        double restitution, ContactValue contact);

// The coefficients of one gas (dimension, restitution, coefficient set, contact value) with
// everything that depends on those alone computed once at construction: the per-state work is
// then a few products, one square root of T and no std::pow, so the hydro can call it per cell
// and per face. The free functions above give the same values (to round-off) and check their
// arguments; these members do not (the caller passes admissible states, 0 <= nu < 1, T > 0).
class GasTransport {
 public:
  // Throws std::invalid_argument for a dimension other than 2, 3, r outside (0, 1], or
  // garzo_dufty with D = 2.
  GasTransport(int dimension, double restitution, TransportOptions options = {});

  int dimension() const { return dimension_; }
  double restitution() const { return restitution_; }
  const TransportOptions& options() const { return options_; }

  ContactValue contact(double packing_fraction) const;
  // The packing fraction from which the contact value is held constant: just below random
  // close packing for the dense correlation (where g diverges), 1 for the standard one.
  double contact_cap() const {
    return options_.correlation == ContactCorrelation::dense ? cap_ : 1.0;
  }
  double close_packing() const { return close_packing_; }  // Torquato's nu_c
  TransportCoefficients coefficients(double packing_fraction, double granular_temperature,
                                     ContactValue contact) const;
  TransportDerivatives derivatives(double packing_fraction, ContactValue contact) const;
  // p and the adiabatic sound speed c, c^2 = T p* (C_rho + (2/D) p*) (physics.md 5).
  void pressure_and_sound_speed(double packing_fraction, double granular_temperature,
                                ContactValue contact, double& pressure, double& sound_speed) const;

 private:
  TransportCoefficients garzo_dufty(double nu, double T, ContactValue contact) const;

  int dimension_;
  double restitution_;
  TransportOptions options_;
  double inverse_particle_volume_;  // n = nu / V_D
  double pressure_factor_;          // b = 2^(D-2) (1 + r): p* = 1 + b nu g
  double sound_factor_;             // 2/D
  double eta0_per_sqrt_T_;          // eta0 / sqrt(T)
  double kappa0_per_eta0_;          // D(D+2)/(2(D-1))
  double cooling_factor_;           // Enskog zeta / (nu g sqrt(T)) = (1 - r^2) 2^D / sqrt(pi)
  // Enskog: eta = eta0 (1/g + a nu + b nu^2 g), kappa = kappa0 (1/g + c nu + e nu^2 g),
  // gamma_b = eta0 f nu^2 g, with a..f of the dimension (transport.cpp).
  double shear_linear_, shear_quadratic_, heat_linear_, heat_quadratic_, bulk_quadratic_;
  // Torquato's dense contact value: freezing and close-packing fractions, the cap and g there.
  double freezing_, close_packing_, cap_, g_freezing_;
  // Garzo-Dufty: the brackets that depend on r alone (named after the quantity they scale).
  struct GarzoDuftyFactors {
    double c_star = 0.0;          // c* = 2 a2(r)
    double zeta = 0.0;            // zeta* / chi
    double nu_eta = 0.0;          // nu*_eta / chi
    double gamma = 0.0;           // gamma* / (phi^2 chi)
    double eta_k_collisional = 0.0;  // (2/5)(1+r)(1-3r)
    double nu_kappa = 0.0;        // nu*_kappa / chi
    double kappa_k_collisional = 0.0;  // (3/5)(1+r)^2 (2r - 1 + ((1+r)/2 - 5/(3(1+r))) c*)
    double kappa_collisional = 0.0;    // (256/(25 pi))(1+r)(1 + 7 c*/32)
    double mu_k_collisional = 0.0;     // (4/5)(1+r)(r(1-r) + (1/4)(4/3 + r(1-r)) c*)
  } gd_;
};

// Hot members, inline so that the hydro's cell and face loops can inline them.
inline ContactValue GasTransport::contact(double nu) const {
  const auto standard = [&] {
    // Henderson (2D) g = a/(1-nu)^2 with a = 1 - 7 nu/16, Carnahan-Starling (3D)
    // g = a/(1-nu)^3 with a = 1 - nu/2, as kinetic::contact_g; nu d ln g/d nu =
    // nu (D/(1-nu) - a'/a). One division: 1/(a (1-nu)) gives both 1/(1-nu) and 1/a.
    const double slope = dimension_ == 2 ? 7.0 / 16.0 : 0.5;  // -a'
    const double numerator = 1.0 - slope * nu, hole = 1.0 - nu;
    const double both = 1.0 / (numerator * hole);
    const double inverse_hole = numerator * both, inverse_numerator = hole * both;
    const double g = dimension_ == 2 ? numerator * inverse_hole * inverse_hole
                                     : numerator * inverse_hole * inverse_hole * inverse_hole;
    return ContactValue{g, nu * (dimension_ * inverse_hole - slope * inverse_numerator)};
  };
  if (options_.correlation == ContactCorrelation::standard || nu <= freezing_) return standard();
  if (nu >= cap_) return {g_freezing_ * (close_packing_ - freezing_) / dense_cap_gap, 0.0};
  const double gap = 1.0 / (close_packing_ - nu);
  return {g_freezing_ * (close_packing_ - freezing_) * gap, nu * gap};
}

inline TransportCoefficients GasTransport::coefficients(double nu, double T,
                                                        ContactValue contact) const {
  if (options_.model == TransportModel::garzo_dufty) return garzo_dufty(nu, T, contact);
  const double g = contact.g;
  const double sqrt_T = std::sqrt(T);
  const double eta0 = eta0_per_sqrt_T_ * sqrt_T;
  const double nu2g = nu * nu * g, inverse_g = 1.0 / g;
  TransportCoefficients c;
  c.pressure = nu * inverse_particle_volume_ * T * (1.0 + pressure_factor_ * nu * g);
  c.cooling_rate = cooling_factor_ * nu * g * sqrt_T;
  c.shear_viscosity = eta0 * (inverse_g + shear_linear_ * nu + shear_quadratic_ * nu2g);
  c.heat_conductivity =
      kappa0_per_eta0_ * eta0 * (inverse_g + heat_linear_ * nu + heat_quadratic_ * nu2g);
  c.bulk_viscosity = eta0 * bulk_quadratic_ * nu2g;
  c.density_heat_coefficient = 0.0;
  return c;
}

inline TransportDerivatives GasTransport::derivatives(double nu, ContactValue contact) const {
  TransportDerivatives d;
  const double collisional = pressure_factor_ * nu * contact.g;  // b nu g
  d.compressibility = 1.0 + collisional;
  // nu d ln p*/d nu = b nu g (1 + nu d ln g/d nu) / p*
  d.pressure_density_log_derivative =
      1.0 + collisional * (1.0 + contact.log_derivative) / d.compressibility;
  d.pressure_temperature_log_derivative = 1.0;
  // zeta ~ n g(n) sqrt(T): d ln zeta/d ln n = 1 + nu d ln g/d nu (both coefficient sets: a2
  // depends on r only).
  d.cooling_density_log_derivative = 1.0 + contact.log_derivative;
  d.cooling_temperature_log_derivative = 0.5;
  return d;
}

inline void GasTransport::pressure_and_sound_speed(double nu, double T, ContactValue contact,
                                                   double& pressure, double& sound_speed) const {
  const double collisional = pressure_factor_ * nu * contact.g;
  const double p_star = 1.0 + collisional;
  pressure = nu * inverse_particle_volume_ * T * p_star;
  // T p* (C_rho + (2/D) p*) with p* C_rho = p* + b nu g (1 + nu d ln g/d nu): no division.
  sound_speed = std::sqrt(T * (p_star + collisional * (1.0 + contact.log_derivative) +
                               sound_factor_ * p_star * p_star));
}

// The dilute (Boltzmann) viscosity and conductivity: eta0 = ((D+2)/8) Gamma(D/2)
// pi^(-(D-1)/2) sqrt(T) (2D: (1/2) sqrt(T/pi), 3D: (5/16) sqrt(T/pi));
// kappa0 = D(D+2)/(2(D-1)) eta0 (2D: 4 eta0, 3D: (15/4) eta0).
double dilute_shear_viscosity(int dimension, double granular_temperature);
double dilute_heat_conductivity(int dimension, double granular_temperature);

}  // namespace freecool::transport
