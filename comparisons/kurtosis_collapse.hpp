// Whether the kurtosis curves of runs that differ only in phi collapse on one curve against
// 1/Gamma = T_g/|phi| (the paper's figs. gammaKurtosisAtt and gammaKurtosisRep: "different phi
// collapse on the same curve as long as the coefficient of restitution is large enough").
//
// The spread of a family of curves y_c(x): on `grid_points` values of x, logarithmically
// spaced over the range every curve covers (x > 0), each curve interpolated linearly in
// log x; the spread is the root mean square over the grid of the standard deviation across
// the curves (0 for identical curves; for two curves a constant |y_1 - y_2|/2). The collapse
// compares the spread against 1/Gamma with the spread of the same runs against tau: curves
// that depend on time through 1/Gamma only give a ratio << 1, curves that do not give ~1 or
// more. Both spreads include the curves' sampling noise (finite N), so a ratio near 1 with
// both spreads at the noise level says only that nothing developed.
#pragma once

#include <cstddef>
#include <vector>

namespace freecool::comparisons {

struct Curve {
  std::vector<double> x, y;  // any order; samples with x <= 0 are left out
};

struct CurveSpread {
  double spread = -1.0;          // -1: fewer than two curves, or no common range
  double low = 0.0, high = 0.0;  // the common range of x
  std::size_t curves = 0;
};
CurveSpread curve_spread(const std::vector<Curve>& curves, std::size_t grid_points = 50);

struct KurtosisCollapse {
  CurveSpread inverse_gamma, tau;
  double ratio = -1.0;  // spread against 1/Gamma over spread against tau; -1 when undefined
};
// The same runs, in the same order, against 1/Gamma and against tau.
KurtosisCollapse kurtosis_collapse(const std::vector<Curve>& against_inverse_gamma,
                                   const std::vector<Curve>& against_tau,
                                   std::size_t grid_points = 50);

}  // namespace freecool::comparisons
