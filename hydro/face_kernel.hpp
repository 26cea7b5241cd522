// Rows of faces of the finite-volume scheme (physics.md section 5): the Euler (Riemann) flux of
// the limited MUSCL face states and the Navier-Stokes flux of central face gradients, for a row
// of faces along x at once. The cell fields are one array per quantity (structure of arrays)
// and the dimension, the face normal, the limiter and the Riemann solver are compile-time
// constants, so that the loop along the row vectorises; the formulas are those of
// hydro/equations.hpp, face by face.
#pragma once

#include <cstddef>

#include "hydro/equations.hpp"

namespace freecool::hydro {

// The ghosted block's cell fields, one array per quantity.
struct CellColumns {
  const double* n = nullptr;
  const double* u[max_dimension] = {nullptr, nullptr, nullptr};
  const double* T = nullptr;
  const double* eta = nullptr;
  const double* gamma_b = nullptr;
  const double* kappa = nullptr;
  const double* mu_q = nullptr;
};

// A row of `count` faces normal to `direction`, consecutive along x: face f lies between the
// ghosted cells first + f - stride[direction] (L) and first + f (R).
struct FaceRow {
  std::size_t first = 0;
  int count = 0;
  int direction = 0;
  std::ptrdiff_t stride[max_dimension] = {1, 0, 0};  // ghosted neighbours along each direction
  double inverse_h = 1.0;                           // 1 / h along the normal
  double transverse_scale[max_dimension] = {};      // 1 / (4 h_b): mean of two central differences
  double* flux[max_dof] = {};                       // flux[v][f], the dof v through face f
};

// Fills row.flux with the Euler flux of the terms: HLL or Rusanov between the limited MUSCL
// states of (n, u, T), first order at a face whose limited states are not admissible.
// (Flattened: everything the row calls is inlined into its loop, which then vectorises.)
template <int D, int A, Limiter limiter, RiemannSolver solver>
[[gnu::flatten]] void euler_face_row(const GranularGas& gas, const CellColumns& cells, const FaceRow& row) {
  constexpr int nw = D + 2;  // reconstructed: n, u_1..u_D, T
  const std::ptrdiff_t s = row.stride[A];
  const double* w[nw];
  w[0] = cells.n;
  for (int a = 0; a < D; ++a) w[1 + a] = cells.u[a];
  w[nw - 1] = cells.T;
  double* const* out = row.flux;
#pragma GCC ivdep
  for (int f = 0; f < row.count; ++f) {
    const std::ptrdiff_t R = std::ptrdiff_t(row.first) + f, L = R - s;
    double cL[nw], cR[nw], wL[nw], wR[nw];
    #pragma GCC unroll 8
    for (int v = 0; v < nw; ++v) {
      const double l = w[v][L], r = w[v][R];
      cL[v] = l;
      cR[v] = r;
      wL[v] = l + 0.5 * limited_slope(l - w[v][L - s], r - l, limiter);
      wR[v] = r - 0.5 * limited_slope(r - l, w[v][R + s] - r, limiter);
    }
    // Only possible with the unlimited slope: first order at this face.
    const bool first_order = !gas.admissible(wL[0], wL[nw - 1]) | !gas.admissible(wR[0], wR[nw - 1]);
    #pragma GCC unroll 8
    for (int v = 0; v < nw; ++v) {
      wL[v] = first_order ? cL[v] : wL[v];
      wR[v] = first_order ? cR[v] : wR[v];
    }
    double flux[dof_count(D)];
    gas.riemann_flux_of<D, solver>(A, wL[0], &wL[1], wL[nw - 1], wR[0], &wR[1], wR[nw - 1],
                                   flux);
        for (int v = 0; v < dof_count(D); ++v) out[v][f] = flux[v];
  }
}

// Adds to row.flux the viscous and heat flux: normal gradients from the two cells, transverse
// gradients from the mean of the two cells' central differences, coefficients and velocity
// averaged over the two cells.
template <int D, int A>
[[gnu::flatten]] void add_dissipative_face_row(const CellColumns& cells, const FaceRow& row) {
  const std::ptrdiff_t s = row.stride[A];
  const double inverse_h = row.inverse_h;
  double* const* out = row.flux;
#pragma GCC ivdep
  for (int f = 0; f < row.count; ++f) {
    const std::ptrdiff_t R = std::ptrdiff_t(row.first) + f, L = R - s;
    double grad_u[max_dimension][max_dimension] = {};
    double u_face[max_dimension] = {0.0, 0.0, 0.0};
    #pragma GCC unroll 8
    for (int c = 0; c < D; ++c) {
      grad_u[A][c] = (cells.u[c][R] - cells.u[c][L]) * inverse_h;
      u_face[c] = 0.5 * (cells.u[c][L] + cells.u[c][R]);
    }
    #pragma GCC unroll 8
    for (int b = 0; b < D; ++b) {
      if (b == A) continue;
      const std::ptrdiff_t t = row.stride[b];
      #pragma GCC unroll 8
      for (int c = 0; c < D; ++c) {
        const double* u = cells.u[c];
        grad_u[b][c] = (u[R + t] - u[R - t] + u[L + t] - u[L - t]) * row.transverse_scale[b];
      }
    }
    double flux[dof_count(D)];
        for (int v = 0; v < dof_count(D); ++v) flux[v] = out[v][f];
    GranularGas::add_dissipative_flux_of<D>(
        A, grad_u, (cells.T[R] - cells.T[L]) * inverse_h, (cells.n[R] - cells.n[L]) * inverse_h,
        u_face, 0.5 * (cells.eta[L] + cells.eta[R]), 0.5 * (cells.gamma_b[L] + cells.gamma_b[R]),
        0.5 * (cells.kappa[L] + cells.kappa[R]), 0.5 * (cells.mu_q[L] + cells.mu_q[R]), flux);
        for (int v = 0; v < dof_count(D); ++v) out[v][f] = flux[v];
  }
}

// The kernels for a dimension, face normal, limiter and Riemann solver chosen at run time
// (once per row). Throws std::invalid_argument for a dimension other than 2 or 3 or a
// direction outside it.
using EulerRowKernel = void (*)(const GranularGas&, const CellColumns&, const FaceRow&);
using DissipativeRowKernel = void (*)(const CellColumns&, const FaceRow&);
EulerRowKernel euler_row_kernel(int dimension, int direction, Limiter limiter,
                                RiemannSolver solver);
DissipativeRowKernel dissipative_row_kernel(int dimension, int direction);

}  // namespace freecool::hydro
