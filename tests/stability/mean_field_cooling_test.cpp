// The mean-field cooling ODE (stability/cooling.hpp, CVODE) against independent references
// (physics.md section 3): Haff's law, the closed form of the repulsive case, the late-time
// law and a quadrature of the attractive case, and the t <-> tau conversion with the
// Enskog time in 2D and 3D.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/case.hpp"
#include "stability/cooling.hpp"

using namespace freecool;
using stability::CoolingParameters;
using stability::CoolingStop;
using stability::integrate_cooling;

namespace {
constexpr double pi = std::numbers::pi;

std::vector<double> log_grid(double first, double last, int per_decade) {
  std::vector<double> taus;
  for (double x = std::log10(first); x <= std::log10(last) + 1e-12; x += 1.0 / per_decade)
    taus.push_back(std::pow(10.0, x));
  return taus;
}

// erfi(x) = 2/sqrt(pi) sum x^(2n+1) / (n! (2n+1)); every term is positive, so the sum has
// no cancellation (valid to x ~ 25 in double precision).
double erfi(double x) {
  double power = x, sum = x;  // power = x^(2n+1)/n!
  for (int n = 1; n < 5000; ++n) {
    power *= x * x / n;
    const double term = power / (2 * n + 1);
    sum += term;
    if (term < 1e-18 * sum) break;
  }
  return 2.0 / std::sqrt(pi) * sum;
}

// tau(theta) = integral_theta^1 dtheta' / (2 psi theta'^(3/2)), with theta' = e^u,
// composite Simpson in u (independent of CVODE).
double tau_by_quadrature(double theta, double phi) {
  const int n = 20000;
  const double a = std::log(theta), h = -a / n;
  auto f = [&](double u) {
    const double t = std::exp(u);
    const double gamma = std::abs(phi) / t;
    const double psi = phi < 0 ? 2.0 - std::exp(-gamma) : (phi > 0 ? std::exp(-gamma) : 1.0);
    return 1.0 / (2.0 * psi * std::sqrt(t));
  };
  double sum = f(a) + f(0.0);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}
}  // namespace

TEST(HaffLaw, PsiOneReproducesHaffToOneInTenToTheEight) {
  for (int D : {2, 3}) {
    CoolingParameters p{D, 0.1, 0.9, 0.0, 1e-10, 1e-14};
    CoolingStop stop;
    stop.tau = 1e4;
    const auto solution = integrate_cooling(p, log_grid(1e-3, 1e4, 20), stop);
    ASSERT_GT(solution.tau.size(), 100u);
    EXPECT_DOUBLE_EQ(solution.tau.back(), 1e4);
    for (std::size_t i = 0; i < solution.tau.size(); ++i) {
      const double tau = solution.tau[i];
      const double haff = 1.0 / ((1.0 + tau) * (1.0 + tau));
      EXPECT_NEAR(solution.granular_temperature[i] / haff, 1.0, 1e-8) << "tau " << tau;
      // Collisions per particle C = (2D/(1-r^2)) ln(1+tau).
      const double collisions = 2.0 * D / (1 - 0.81) * std::log1p(tau);
      EXPECT_NEAR(solution.collisions_per_particle[i], collisions, 1e-8 * (1 + collisions));
    }
  }
}

TEST(RepulsiveCooling, MatchesTheClosedFormWithErfi) {
  for (double gamma0 : {1e-3, 1e-2, 0.1}) {
    CoolingParameters p{2, 0.0578, 0.9, gamma0, 1e-11, 1e-15};
    CoolingStop stop;
    // Down to Gamma = gamma0/theta = 100, where tau ~ e^Gamma: the gas has all but stopped
    // cooling, and erfi is still representable.
    stop.temperature = gamma0 / 100.0;
    stop.tau_limit = 1e80;
    const auto solution = integrate_cooling(p, log_grid(1e-3, 1e80, 10), stop);
    EXPECT_EQ(solution.stop_reason, "run.stop_temperature reached");
    EXPECT_NEAR(solution.granular_temperature.back(), gamma0 / 100.0, 1e-9 * gamma0 / 100.0);
    for (std::size_t i = 1; i < solution.tau.size(); ++i) {
      const double theta = solution.granular_temperature[i];
      const double closed = 0.5 * std::sqrt(pi / gamma0) *
                            (erfi(std::sqrt(gamma0 / theta)) - erfi(std::sqrt(gamma0)));
      EXPECT_NEAR(solution.tau[i] / closed, 1.0, 1e-6) << "gamma0 " << gamma0 << " theta " << theta;
    }
  }
}

TEST(AttractiveCooling, ApproachesTwiceHaffDissipationAndMatchesQuadrature) {
  const double phi = -1e-3;
  CoolingParameters p{2, 0.0578, 0.99, phi, 1e-11, 1e-15};
  CoolingStop stop;
  stop.tau = 1e7;
  const auto solution = integrate_cooling(p, log_grid(1e-3, 1e7, 10), stop);
  for (std::size_t i = 1; i < solution.tau.size(); ++i) {
    const double theta = solution.granular_temperature[i];
    EXPECT_NEAR(solution.tau[i] / tau_by_quadrature(theta, phi), 1.0, 1e-6) << "theta " << theta;
  }
  // Late times: psi -> 2, theta -> 1/(4 tau^2).
  const double tau = solution.tau.back(), theta = solution.granular_temperature.back();
  EXPECT_NEAR(4.0 * tau * tau * theta, 1.0, 1e-4);
}

TEST(EnskogTimeConversion, TimeIsTauTimesTwoDEnskogTimeOverOneMinusRSquared) {
  for (int D : {2, 3}) {
    const double nu = D == 2 ? 0.0578 : 0.0052, r = 0.9;
    const std::string text = "[system]\ndimension = " + std::to_string(D) +
                             "\nparticles = 8000\npacking_fraction = " + std::to_string(nu) +
                             "\nrestitution = 0.9\n[potential]\nphi = 1e-3\n[run]\nstop_tau = 100.0\n";
    const auto c = parse_case(text, "x.toml");
    const auto solution = integrate_cooling(c);
    // t_E = sqrt(pi) / (2^D D nu g sqrt(T0)), g: Henderson (2D), Carnahan-Starling (3D).
    const double g = D == 2 ? (1 - 7 * nu / 16) / std::pow(1 - nu, 2) : (1 - nu / 2) / std::pow(1 - nu, 3);
    const double enskog_time = std::sqrt(pi) / (std::pow(2.0, D) * D * nu * g);
    ASSERT_EQ(solution.tau.back(), 100.0);
    for (std::size_t i = 0; i < solution.tau.size(); ++i)
      EXPECT_NEAR(solution.time[i], solution.tau[i] * 2 * D * enskog_time / (1 - r * r),
                  1e-12 * (1 + solution.time[i]));
  }
}

TEST(StopConditions, TemperatureAndCollisionRootsAreHit) {
  CoolingParameters p{3, 0.2, 0.8, 0.0, 1e-10, 1e-14};
  CoolingStop by_temperature;
  by_temperature.temperature = 1e-4;
  auto s = integrate_cooling(p, log_grid(1e-2, 1e6, 5), by_temperature);
  EXPECT_EQ(s.stop_reason, "run.stop_temperature reached");
  EXPECT_NEAR(s.granular_temperature.back(), 1e-4, 1e-12);
  EXPECT_NEAR(s.tau.back(), 99.0, 1e-6);  // Haff: (1 + tau)^-2 = 1e-4
  CoolingStop by_collisions;
  by_collisions.collisions_per_particle = 50.0;
  s = integrate_cooling(p, log_grid(1e-2, 1e6, 5), by_collisions);
  EXPECT_NEAR(s.collisions_per_particle.back(), 50.0, 1e-8);
  // T/T0 = exp(-(1 - r^2) C / D), independent of g and t_E.
  EXPECT_NEAR(s.granular_temperature.back(), std::exp(-(1 - 0.64) * 50.0 / 3.0), 1e-9);
}

TEST(StopConditions, ElasticCaseIsRejected) {
  CoolingParameters p{2, 0.1, 1.0, 0.0};
  EXPECT_THROW(integrate_cooling(p, {1.0}, CoolingStop{1.0, {}, {}, 1e30}), InputError);
}
