// The convergence study of docs/collapse.md in small: a dense 2D gas that clusters within
// tau ~ 10 (N = 1000, nu = 0.25, r = 0.5), cooled to tau = 20 over 16 seeds, with the default
// TC time (1e-3 mean collision times) and one ten times shorter. The means of T (1+tau)^2 and
// of the component kurtosis must agree within two standard errors of their difference; the
// same statistic must tell a TC time that does change the physics (0.3 collision times: a
// large share of the gas's collisions made elastic) from the default.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/kinetic.hpp"
#include "particles/preparation.hpp"

namespace freecool::particles {
namespace {

constexpr double tau_end = 20.0, nu = 0.25, restitution = 0.5;

struct Sample {
  double scaled_temperature, kurtosis;
};

Sample cool(std::uint64_t seed, double tc) {
  const std::string text =
      "[system]\ndimension = 2\nparticles = 1000\npacking_fraction = 0.25\nrestitution = 0.5\n"
      "[potential]\nphi = 0.0\nwidth = 1.5\n[preparation]\nequilibration_collisions = 20\n"
      "[run]\nstop_tau = 20.0\n";
  const Case c = parse_case(text, "small clustered case",
                            {"preparation.seed=" + std::to_string(seed),
                             "run.tc=" + std::to_string(tc)});
  EXPECT_EQ(c.run.tc_units, "collision_time");  // the default units
  Engine<2> engine = prepare_engine<2>(c);
  AdvanceLimits limits;
  limits.true_time = kinetic::time_from_tau(tau_end, 2, nu, restitution);
  EXPECT_EQ(engine.advance(limits), AdvanceResult::time_reached);
  const double T = engine.granular_temperature();
  return {T * (1 + tau_end) * (1 + tau_end), engine.velocity_moments().kurtosis_component};
}

struct Estimate {
  double mean, standard_error;
};

template <class Get>
Estimate estimate(const std::vector<Sample>& samples, Get get) {
  double sum = 0.0, sum2 = 0.0;
  for (const Sample& s : samples) sum += get(s);
  const double n = double(samples.size()), mean = sum / n;
  for (const Sample& s : samples) sum2 += (get(s) - mean) * (get(s) - mean);
  return {mean, std::sqrt(sum2 / (n - 1) / n)};
}

std::vector<Sample> rung(double tc) {
  std::vector<Sample> out;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) out.push_back(cool(seed, tc));
  return out;
}

// |difference of means| in units of its standard error.
template <class Get>
double separation(const std::vector<Sample>& a, const std::vector<Sample>& b, Get get) {
  const Estimate x = estimate(a, get), y = estimate(b, get);
  return std::abs(x.mean - y.mean) / std::hypot(x.standard_error, y.standard_error);
}

TEST(CollapseConvergence, DefaultTcAgreesWithATenTimesShorterOne) {
  const auto temperature = [](const Sample& s) { return s.scaled_temperature; };
  const auto kurtosis = [](const Sample& s) { return s.kurtosis; };
  const std::vector<Sample> standard = rung(1e-3), shorter = rung(1e-4), longer = rung(0.3);
  const Estimate t = estimate(standard, temperature);
  std::cout << "T (1+tau)^2 at tau 20: " << t.mean << " +- " << t.standard_error
            << " (tc 1e-3), " << estimate(shorter, temperature).mean << " (1e-4), "
            << estimate(longer, temperature).mean << " (0.3)\n";
  EXPECT_LT(separation(standard, shorter, temperature), 2.0);
  EXPECT_LT(separation(standard, shorter, kurtosis), 2.0);
  EXPECT_LT(t.standard_error, 0.1 * t.mean);  // the seeds resolve a 10% effect
  EXPECT_GT(separation(standard, longer, temperature), 3.0);
}

}  // namespace
}  // namespace freecool::particles
