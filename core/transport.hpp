// Navier-Stokes transport coefficients of a granular gas of inelastic hard disks/spheres
// (D = 2, 3), shared by the PETSc hydro solver and the linear stability analysis, so theory
// and hydro cannot drift apart. Formulas: docs/physics.md section 5 (Enskog elastic
// forms; Garzo & Dufty, PRE 59, 5895 (1999), inelastic set); sources next to each formula in
// core/transport.cpp. Units: d = 1, m = 1; n = number density, T = granular temperature.
#pragma once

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

// The dilute (Boltzmann) viscosity and conductivity: eta0 = ((D+2)/8) Gamma(D/2)
// pi^(-(D-1)/2) sqrt(T) (2D: (1/2) sqrt(T/pi), 3D: (5/16) sqrt(T/pi));
// kappa0 = D(D+2)/(2(D-1)) eta0 (2D: 4 eta0, 3D: (15/4) eta0).
double dilute_shear_viscosity(int dimension, double granular_temperature);
double dilute_heat_conductivity(int dimension, double granular_temperature);

}  // namespace freecool::transport
