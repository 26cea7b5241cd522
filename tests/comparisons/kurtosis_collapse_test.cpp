// The collapse of kurtosis curves against 1/Gamma (comparisons/kurtosis_collapse.hpp) on
// constructed curves: functions of 1/Gamma = T/|phi| alone, sampled on Haff's cooling for
// different phi, have a spread ~0 against 1/Gamma and a large one against tau; functions of
// tau alone the reverse; the spread of two constant curves is half their distance.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "comparisons/kurtosis_collapse.hpp"

namespace fc = freecool::comparisons;

namespace {

struct Family {
  std::vector<fc::Curve> against_inverse_gamma, against_tau;
};

// Runs cooling by Haff's law, one per phi, sampled 20 times per decade in tau, with a
// kurtosis given as a function of (1/Gamma, tau).
Family family(const std::vector<double>& phis,
              const std::function<double(double, double, double)>& kurtosis) {
  Family f;
  for (double phi : phis) {
    fc::Curve gamma_curve, tau_curve;
    for (int k = -40; k <= 80; ++k) {
      const double tau = std::pow(10.0, k / 20.0);
      const double inverse_gamma = 1.0 / ((1.0 + tau) * (1.0 + tau) * std::abs(phi));
      const double y = kurtosis(inverse_gamma, tau, phi);
      gamma_curve.x.push_back(inverse_gamma);
      gamma_curve.y.push_back(y);
      tau_curve.x.push_back(tau);
      tau_curve.y.push_back(y);
    }
    f.against_inverse_gamma.push_back(gamma_curve);
    f.against_tau.push_back(tau_curve);
  }
  return f;
}

}  // namespace

TEST(KurtosisCollapse, FunctionsOfInverseGammaCollapse) {
  // Kurtosis rising as the well acts (1/Gamma < 1), as in the paper's fig. 5 at r = 0.99.
  const auto f =
      family({-1e-3, -1e-4, -1e-5}, [](double x, double, double) { return 3.1 + 2.0 / (1.0 + x); });
  const auto collapse = fc::kurtosis_collapse(f.against_inverse_gamma, f.against_tau);
  EXPECT_EQ(collapse.inverse_gamma.curves, 3u);
  EXPECT_LT(collapse.inverse_gamma.spread, 2e-3);
  EXPECT_GT(collapse.tau.spread, 0.2);
  EXPECT_LT(collapse.ratio, 0.01);
  // The common range of 1/Gamma: from the largest phi's start to the smallest phi's end.
  EXPECT_NEAR(collapse.inverse_gamma.high, 1.0 / (std::pow(1.0 + 0.01, 2) * 1e-3), 1e-6);
  EXPECT_NEAR(collapse.inverse_gamma.low, 1.0 / (std::pow(1.0 + 1e4, 2) * 1e-5), 1e-9);
}

TEST(KurtosisCollapse, FunctionsOfTauDoNot) {
  // Inelastic clusters at a fixed time whatever phi (the paper's upper line at r = 0.6).
  const auto in_time = family(
      {-1e-3, -1e-4}, [](double, double tau, double) { return 3.1 + 2.0 * tau / (10.0 + tau); });
  const auto exact = fc::kurtosis_collapse(in_time.against_inverse_gamma, in_time.against_tau);
  EXPECT_LT(exact.tau.spread, 1e-12);
  EXPECT_GT(exact.inverse_gamma.spread, 0.1);
  EXPECT_EQ(exact.ratio, -1.0);  // nothing to compare with: the curves coincide in tau
  // With an offset of 0.01 per decade of phi: spread 0.005 against tau.
  const auto offset = family({-1e-3, -1e-4}, [](double, double tau, double phi) {
    return 3.1 + 2.0 * tau / (10.0 + tau) + 0.01 * std::log10(std::abs(phi));
  });
  const auto collapse = fc::kurtosis_collapse(offset.against_inverse_gamma, offset.against_tau);
  EXPECT_NEAR(collapse.tau.spread, 0.005, 1e-12);
  EXPECT_GT(collapse.ratio, 10.0);
}

TEST(CurveSpread, TwoConstantCurvesSpreadByHalfTheirDistance) {
  const fc::Curve a{{1.0, 10.0, 100.0}, {3.0, 3.0, 3.0}}, b{{100.0, 2.0, 50.0}, {3.4, 3.4, 3.4}};
  const auto spread = fc::curve_spread({a, b}, 20);
  EXPECT_NEAR(spread.spread, 0.2, 1e-14);
  EXPECT_DOUBLE_EQ(spread.low, 2.0);
  EXPECT_DOUBLE_EQ(spread.high, 100.0);
}

TEST(CurveSpread, UndefinedWithoutTwoOverlappingCurves) {
  const fc::Curve a{{1.0, 10.0}, {3.0, 3.0}}, b{{20.0, 200.0}, {3.0, 3.0}};
  EXPECT_EQ(fc::curve_spread({a}).spread, -1.0);
  EXPECT_EQ(fc::curve_spread({a, b}).spread, -1.0);      // ranges do not meet
  const fc::Curve c{{0.0, -1.0, 5.0}, {3.0, 3.0, 3.0}};  // one usable sample
  EXPECT_EQ(fc::curve_spread({a, c}).spread, -1.0);
  EXPECT_EQ(fc::kurtosis_collapse({a}, {a, a}).ratio, -1.0);
}
