// The stability analysis of one case, as `freecool stability` and the comparisons module use it:
// critical wave numbers and restitutions (linear.hpp), transition lines (lines.hpp), dispersion
// relations, and the CVODE mode growth along the mean-field cooling (growth.hpp), plus the
// writer of stability.h5 (names: docs/interface.md; layout documented in
// write_stability below).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/h5.hpp"
#include "stability/growth.hpp"
#include "stability/lines.hpp"
#include "stability/linear.hpp"

namespace freecool::stability {

// Critical restitution for one criterion at k_min: unstable for r < r_c. r_c = 0 when the mode
// is stable for every r (box too small), 1 when it is unstable for every r < 1.
struct CriticalRestitution {
  double value = 0.0;
  bool found = false;        // a root in (0, 1) exists
  std::string note;          // why not, when not found
};

struct CriticalValues {
  double k_min = 0.0;                // 2 pi / L
  double k_perp = 0.0, k_par = 0.0;  // at the case's r, hard particles (psi = 1)
  double k_perp_initial = 0.0, k_par_initial = 0.0;  // at the case's r with psi(phi/T0)
  CriticalRestitution r_c_shear, r_c_heat;           // from k_min, hard particles
  // Critical sizes at the case's r (hard particles); +infinity if stable at every size.
  double L_c_shear = 0.0, N_c_shear = 0.0, L_c_heat = 0.0, N_c_heat = 0.0;
  double alpha_shear = 0.0;  // the paper's alpha: 1 - r_c^2 = alpha k_min^2 (shear)
};

struct NamedLine {
  std::string path;  // e.g. "paper/theory/shoulder", "linear/heat/user/well"
  TransitionLine line;
  double critical_restitution = 0.0;
  double reference_wave_number = 0.0;  // linear lines only (0 for the paper's closed forms)
};

struct Dispersion {
  std::vector<double> wave_number, shear;
  std::vector<double> longitudinal_real, longitudinal_imag;  // rows = k, 3 columns each
};

struct StabilityAnalysis {
  BaseState base;  // the case's state at T0 = 1 (with phi)
  CriticalValues critical;
  std::vector<NamedLine> lines;
  std::vector<double> temperatures;  // stability.temperatures (for phi_c = Gamma*_c T_g)
  Dispersion dispersion;             // at T0 with psi(phi/T0)
  std::optional<ModeGrowth> growth;  // absent for an elastic case
  std::vector<std::string> notes;    // what was skipped and why
};

// Throws InputError for a transport set that does not exist in this dimension.
BaseState base_state(const Case& run_case);
StabilityAnalysis analyse_stability(const Case& run_case);

// stability.h5 layout (sentinel -1 where a value does not exist; never NaN or inf):
//   /critical (attributes) r_c_shear, r_c_heat, r_c_shear_found, r_c_heat_found, k_perp, k_par,
//       k_min, k_perp_initial, k_par_initial, L_c_shear, N_c_shear, L_c_heat, N_c_heat
//       (-1 = stable at every size), alpha_shear, transport, criterion_of_paper_r_c
//   /lines/temperatures; /lines/<path>/{restitution, gamma_star, phi_c [temperatures x points]}
//       with attributes critical_restitution, reference_wave_number, range_first, range_last
//   /modes/dispersion/{wave_number, shear, longitudinal_real, longitudinal_imag [k x 3]}
//   /modes/growth/{collisions, tau, time, granular_temperature};
//   /modes/growth/<shear|longitudinal>_<h>/{amplification, rate} with attributes wave_number,
//       window_start, window_end (collisions), window_start_temperature, window_end_temperature,
//       window_growth_factor, max_amplification,
//       final_amplification, onset_reached, onset_collisions, onset_tau, onset_time
void write_stability(const StabilityAnalysis& analysis, h5::File& file);

}  // namespace freecool::stability
