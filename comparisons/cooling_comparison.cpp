// Cooling curves and kurtosis of particles, hydro and theory compared (see cooling_comparison.hpp).
#include "comparisons/cooling_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinetic.hpp"

namespace freecool::comparisons {

const std::vector<double>& series(const SeriesTable& table, const std::string& name) {
  static const std::vector<double> empty;
  auto it = table.find(name);
  return it == table.end() ? empty : it->second;
}

std::vector<double> q_haff(const CoolingCurve& curve) {
  std::vector<double> q;
  for (std::size_t i = 0; i < curve.tau.size() && i < curve.temperature.size(); ++i)
    q.push_back(curve.temperature[i] / kinetic::haff_temperature(curve.tau[i]));
  return q;
}

double interpolate_temperature(const CoolingCurve& curve, double at) {
  const auto& tau = curve.tau;
  const auto& T = curve.temperature;
  if (tau.empty()) return 0.0;
  if (at <= tau.front()) return T.front();
  if (at >= tau.back()) return T.back();
  const auto upper = std::upper_bound(tau.begin(), tau.end(), at);
  const std::size_t j = std::size_t(upper - tau.begin());
  const double x0 = std::log1p(tau[j - 1]), x1 = std::log1p(tau[j]), x = std::log1p(at);
  const double f = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
  return std::exp(std::log(T[j - 1]) + f * (std::log(T[j]) - std::log(T[j - 1])));
}

double max_deviation(const CoolingCurve& particles, const CoolingCurve& other, double window_end,
                     double& compared_until) {
  compared_until = 0.0;
  const auto& tau = particles.tau;
  const auto& T = particles.temperature;
  if (other.tau.size() < 2 || tau.empty()) return -1.0;
  double worst = 0.0;
  int compared = 0;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (tau[i] > window_end || tau[i] > other.tau.back()) break;
    if (!(T[i] > 0.0)) continue;
    worst = std::max(worst, std::abs(interpolate_temperature(other, tau[i]) / T[i] - 1.0));
    if (tau[i] > 0.0) {
      ++compared;
      compared_until = tau[i];
    }
  }
  return compared >= 2 ? worst : -1.0;
}

double homogeneous_until(const std::vector<SampleAnalysis>& particle_samples) {
  for (const auto& s : particle_samples)
    if (s.state != CoolingState::homogeneous) return s.tau;
  return particle_samples.back().tau;
}

CoolingComparison compare_cooling(const CoolingCurve& particles, const CoolingCurve& hydro,
                                  const CoolingCurve& theory, double homogeneous_until_tau) {
  CoolingComparison c;
  c.particles_tau = particles.tau;
  c.particles_q_haff = q_haff(particles);
  c.theory_tau = theory.tau;
  c.theory_q_haff = q_haff(theory);
  c.hydro_tau = hydro.tau;
  c.hydro_q_haff = q_haff(hydro);
  c.homogeneous_until_tau = homogeneous_until_tau;
  c.hydro_max_relative_deviation =
      max_deviation(particles, hydro, homogeneous_until_tau, c.hydro_compared_until_tau);
  c.theory_max_relative_deviation =
      max_deviation(particles, theory, homogeneous_until_tau, c.theory_compared_until_tau);
  return c;
}

KurtosisSeries kurtosis_series(const SeriesTable& particle_series, const Case& run_case) {
  KurtosisSeries k;
  k.tau = series(particle_series, "tau");
  k.component = series(particle_series, "kurtosis_component");
  k.speed = series(particle_series, "kurtosis_speed");
  if (run_case.potential.phi != 0.0)
    for (double T : series(particle_series, "granular_temperature"))
      k.inverse_gamma.push_back(T / std::abs(run_case.potential.phi));
  k.maxwell_speed = kinetic::maxwell_speed_kurtosis(run_case.system.dimension);
  k.cooling_component = kinetic::component_kurtosis_cooling(run_case.system.dimension,
                                                            run_case.system.restitution);
  return k;
}

}  // namespace freecool::comparisons
