// Transition lines of the (r, Gamma*) and (r, phi) phase diagrams (physics.md section 6; the
// paper, eqs. (10) and (11)). With psi the effective dissipation is (1 - r^2) psi:
//   shoulder (phi > 0): Gamma*_c = ln[(1 - r^2)/(1 - r_c^2)],            valid 0 <= r <= r_c
//   well (phi < 0):     Gamma*_c = -ln[(1 - r^2)/(1 - 2 r^2 + r_c^2)],    valid r_c <= r < sqrt((1 + r_c^2)/2)
// (Gamma* carries the sign of phi; at the upper end of the well's range |Gamma*| -> infinity),
// and phi_c = Gamma*_c T_g sweeps towards smaller |phi| as the gas cools.
// The same lines from the linear analysis (stability/linear.hpp): for each r, the Gamma at
// which k_c(r, psi(Gamma), s_psi(Gamma)) = k_ref, with k_ref = k_min (theory r_c) or the wave
// number at which that criterion gives the user's r_c. Lines hold only points where they exist:
// never NaN, never extrapolated.
#pragma once

#include <string>
#include <vector>

#include "stability/linear.hpp"

namespace freecool::stability {

enum class PotentialSign { shoulder, well };  // phi > 0 (repulsive), phi < 0 (attractive)
const char* to_string(PotentialSign sign);

// The paper's closed forms. Return Gamma*_c (> 0 shoulder, < 0 well); throw std::domain_error
// outside the validity range above (r_c in (0, 1)).
double paper_gamma_shoulder(double restitution, double critical_restitution);
double paper_gamma_well(double restitution, double critical_restitution);
// Validity range [first, last) or [first, last] of the closed form.
struct RestitutionRange {
  double first = 0.0, last = 0.0;
  bool last_included = true;
};
RestitutionRange paper_validity(PotentialSign sign, double critical_restitution);

struct TransitionLine {
  PotentialSign sign = PotentialSign::shoulder;
  std::vector<double> restitution;  // increasing
  std::vector<double> gamma_star;   // signed Gamma*_c at each restitution
  RestitutionRange sampled;         // the r interval that was sampled
};

// `points` values of r spread over the validity range (the well's open end is approached as
// r_j = r_c + (r_max - r_c) j / points, j < points, so |Gamma*| stays finite).
TransitionLine paper_line(PotentialSign sign, double critical_restitution, int points);

// Linear-analysis line for a criterion: r sampled like the paper's line for r_c (shoulder:
// [0, r_c]; well: [r_c, 1) in `points` steps), Gamma in [0, gamma_limit]. `base` gives D, nu
// and the transport options (its restitution and phi are ignored).
TransitionLine linear_line(Criterion criterion, PotentialSign sign, const BaseState& base,
                           double reference_wave_number, double critical_restitution, int points,
                           double gamma_limit = 60.0);

// phi_c = Gamma*_c T_g for each temperature: rows = temperatures, columns = line points.
std::vector<double> swept_phi(const TransitionLine& line, const std::vector<double>& temperatures);

// The wave number at which `criterion` gives critical restitution r_c (hard particles):
// k_c(r_c) of that criterion, used to redraw the lines for a user-given r_c.
double reference_wave_number(Criterion criterion, const BaseState& base, double critical_restitution);

}  // namespace freecool::stability
