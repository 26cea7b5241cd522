// Mean-field homogeneous cooling with the psi(Gamma) dissipation (physics.md section 3;
// Muller & Luding 2011; the paper's eqs. (1) and (7)):
//   d theta / d tau = -2 psi(gamma0/theta) theta^(3/2),  theta = T_g/T0, gamma0 = |phi|/T0,
// integrated with SUNDIALS CVODE (BDF, dense Newton) in the variables s = ln(1 + tau),
// y = (ln theta, C), where C is the number of collisions per particle:
//   dC/dtau = 2 D sqrt(theta) / (1 - r^2)   (omega_E(T) dt/dtau).
// In these variables Haff's law is a straight line, so accuracy does not degrade over decades.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace freecool::stability {

// Right-hand side d theta / d tau of the scaled mean-field cooling ODE (T0 = 1).
double scaled_cooling_rate(double theta, double phi);

struct CoolingParameters {
  int dimension = 2;
  double packing_fraction = 0.1;
  double restitution = 0.9;  // < 1
  double phi = 0.0;          // step height / T0; only its sign and size enter psi
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-14;
};

struct CoolingStop {
  std::optional<double> tau;
  std::optional<double> temperature;
  std::optional<double> collisions_per_particle;
  double tau_limit = 1e30;  // safety bound: a repulsive gas may never reach a low temperature
};

struct SolverStatistics {
  long steps = 0, rhs_evaluations = 0, error_test_failures = 0, nonlinear_iterations = 0,
       nonlinear_convergence_failures = 0, jacobian_evaluations = 0;
  double last_step = 0.0;
};

// Reads the statistics of a CVODE integration (steps, evaluations, failures, last step).
SolverStatistics cvode_statistics(void* cvode_memory);

struct CoolingSolution {
  std::vector<double> tau, time, granular_temperature, collisions_per_particle;
  std::string stop_reason;  // which stop condition ended the integration
  SolverStatistics statistics;
};

// Integrates from tau = 0 and returns the solution at every tau of `taus` (increasing) that
// precedes the stop, plus the stop point itself (a root of T or C, or the stop tau).
CoolingSolution integrate_cooling(const CoolingParameters& parameters,
                                  const std::vector<double>& taus, const CoolingStop& stop);

// The case's integration: its LogClock (output.first_tau, output.samples_per_decade) up to
// its stop condition (run.stop_tau / stop_temperature / stop_collisions_per_particle).
// Throws InputError for an elastic case (r = 1: no cooling to integrate).
CoolingSolution integrate_cooling(const Case& run_case);

}  // namespace freecool::stability
