// The cooling of the three runs side by side: T/T_Haff of particles, hydro and the mean-field
// theory, the largest relative deviation of hydro and theory from the particles while the
// particles are homogeneous, and the particles' velocity kurtosis against the Maxwell and
// homogeneous-cooling values (core/kinetic.hpp).
#pragma once

#include <vector>

#include "comparisons/analysis.hpp"
#include "comparisons/run_results.hpp"
#include "core/case.hpp"

namespace freecool::comparisons {

// T(tau) of one run (a /timeseries or /cooling table).
struct CoolingCurve {
  std::vector<double> tau, temperature;
};

struct CoolingComparison {
  std::vector<double> particles_tau, particles_q_haff;  // q = T/T_Haff(tau)
  std::vector<double> theory_tau, theory_q_haff;
  std::vector<double> hydro_tau, hydro_q_haff;          // empty without a hydro run
  double homogeneous_until_tau = 0.0;
  double hydro_max_relative_deviation = -1.0, theory_max_relative_deviation = -1.0;
  double hydro_compared_until_tau = 0.0, theory_compared_until_tau = 0.0;
};

// T/T_Haff(tau) sample by sample, T_Haff = (1 + tau)^-2.
std::vector<double> q_haff(const CoolingCurve& curve);

// Linear interpolation of ln T in ln(1 + tau); outside the range: the end values.
double interpolate_temperature(const CoolingCurve& curve, double tau);

// Max |T_other/T_particles - 1| over particle samples with 0 < tau <= window_end that the
// other run also covers; `compared_until` is the last tau compared. -1 when fewer than two
// samples with tau > 0 could be compared (e.g. a hydro run stopped by its wall-time limit).
double max_deviation(const CoolingCurve& particles, const CoolingCurve& other, double window_end,
                     double& compared_until);

// The first tau at which the particles leave HC (the last sample's tau if they never do).
double homogeneous_until(const std::vector<SampleAnalysis>& particle_samples);

CoolingComparison compare_cooling(const CoolingCurve& particles, const CoolingCurve& hydro,
                                  const CoolingCurve& theory, double homogeneous_until_tau);

// The particles' kurtosis series (/timeseries kurtosis_component, kurtosis_speed) against
// 1/Gamma = T/|phi| (only with phi != 0) and the reference values of the case.
struct KurtosisSeries {
  std::vector<double> tau, component, speed;  // component, speed: empty when not measured
  std::vector<double> inverse_gamma;          // empty when phi = 0
  double maxwell_speed = 0.0, cooling_component = 0.0;
};
KurtosisSeries kurtosis_series(const SeriesTable& particle_series, const Case& run_case);

// A series of a table, empty when the table lacks it.
const std::vector<double>& series(const SeriesTable& table, const std::string& name);

}  // namespace freecool::comparisons
