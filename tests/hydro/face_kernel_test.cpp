// The row kernels of hydro/face_kernel.hpp against the scheme written out face by face in this
// test, on random admissible cell states of a small ghosted block, every face normal of 2D and
// 3D, every limiter and both Riemann solvers:
//  - Euler part: MUSCL face states of (n, u, T) with the limiter's slope (first order where a
//    face state is no admissible state), the equation of state p = n T (1 + 2^(D-2) (1+r) nu g)
//    with Henderson's (2D) or Carnahan-Starling's (3D) g, c^2 = T p* (C_rho + (2/D) p*), and the
//    HLL (Davis speeds) or Rusanov flux of U = (n, n u, E, e);
//  - Navier-Stokes part: tau_aj = eta (d_a u_j + d_j u_a - (2/D) delta_aj div u)
//    + gamma_b delta_aj div u, q_a = -kappa d_a T - mu_q d_a n, with normal gradients from the
//    two cells, transverse ones from the mean of their central differences, and coefficients
//    and velocity averaged over the two cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "hydro/face_kernel.hpp"

namespace freecool::hydro {
namespace {

constexpr double restitution = 0.9;
const transport::TransportOptions enskog_dense{transport::TransportModel::enskog,
                                               transport::ContactCorrelation::dense};

// A ghosted block of random cells, one array per quantity.
struct Block {
  int dimension = 2;
  std::array<int, 3> size{1, 1, 1};
  std::vector<double> n, u[3], T, eta, gamma_b, kappa, mu_q;
  std::array<double, 3> h{0.7, 1.1, 0.9};
  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * size[1] + j) * size[0] + i;
  }
  std::ptrdiff_t stride(int a) const {
    return a == 0 ? 1 : (a == 1 ? size[0] : std::ptrdiff_t(size[0]) * size[1]);
  }
  CellColumns columns() const {
    CellColumns c;
    c.n = n.data();
    for (int a = 0; a < 3; ++a) c.u[a] = u[a].data();
    c.T = T.data();
    c.eta = eta.data();
    c.gamma_b = gamma_b.data();
    c.kappa = kappa.data();
    c.mu_q = mu_q.data();
    return c;
  }
};

Block random_block(int dimension, double particle_volume, unsigned seed) {
  Block b;
  b.dimension = dimension;
  b.size = {11, 8, dimension == 3 ? 7 : 1};
  const std::size_t count = std::size_t(b.size[0]) * b.size[1] * b.size[2];
  std::mt19937_64 random(seed);
  const auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
  };
  for (auto* field : {&b.n, &b.u[0], &b.u[1], &b.u[2], &b.T, &b.eta, &b.gamma_b, &b.kappa,
                      &b.mu_q})
    field->resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    // A wide range of densities, so that unlimited slopes overshoot to n < 0 at some faces.
    b.n[c] = std::exp(uniform(std::log(0.002), std::log(0.35))) / particle_volume;
    for (int a = 0; a < 3; ++a) b.u[a][c] = a < dimension ? uniform(-1.0, 1.0) : 0.0;
    b.T[c] = uniform(0.3, 2.0);
    b.eta[c] = uniform(0.1, 1.0);
    b.gamma_b[c] = uniform(0.0, 0.5);
    b.kappa[c] = uniform(0.1, 2.0);
    b.mu_q[c] = uniform(-0.2, 0.2);
  }
  return b;
}

double slope(double backward, double forward, Limiter limiter) {
  if (limiter == Limiter::unlimited) return 0.5 * (backward + forward);
  if (backward * forward <= 0.0) return 0.0;
  const double sign = backward > 0.0 ? 1.0 : -1.0, b = std::abs(backward), f = std::abs(forward);
  switch (limiter) {
    case Limiter::minmod: return sign * std::min(b, f);
    case Limiter::monotonized_central: return sign * std::min({2.0 * b, 2.0 * f, 0.5 * (b + f)});
    default: return sign * 2.0 * b * f / (b + f);  // van Leer
  }
}

// One face state: (n, u, T) with its pressure, sound speed, conserved variables and flux.
struct FaceState {
  double n, u[3], T, p, c, U[6], F[6];
};

FaceState face_state(int D, int a, double particle_volume, const double* w) {
  FaceState s{};
  s.n = w[0];
  for (int j = 0; j < D; ++j) s.u[j] = w[1 + j];
  s.T = w[D + 1];
  const double nu = s.n * particle_volume, hole = 1.0 - nu;
  const double g = D == 2 ? (1.0 - 7.0 * nu / 16.0) / (hole * hole)
                          : (1.0 - 0.5 * nu) / (hole * hole * hole);
  const double dlng = D == 2 ? 2.0 / hole - (7.0 / 16.0) / (1.0 - 7.0 * nu / 16.0)
                             : 3.0 / hole - 0.5 / (1.0 - 0.5 * nu);  // d ln g / d nu
  const double collisional = std::pow(2.0, D - 2) * (1.0 + restitution) * nu * g;
  const double p_star = 1.0 + collisional;
  const double p_star_c_rho = p_star + collisional * (1.0 + nu * dlng);
  s.p = s.n * s.T * p_star;
  s.c = std::sqrt(s.T * (p_star_c_rho + 2.0 / D * p_star * p_star));
  double u2 = 0.0;
  for (int j = 0; j < D; ++j) u2 += s.u[j] * s.u[j];
  const double e = 0.5 * D * s.n * s.T, E = 0.5 * s.n * u2 + e;
  s.U[0] = s.n;
  s.F[0] = s.n * s.u[a];
  for (int j = 0; j < D; ++j) {
    s.U[1 + j] = s.n * s.u[j];
    s.F[1 + j] = s.n * s.u[a] * s.u[j] + (j == a ? s.p : 0.0);
  }
  s.U[D + 1] = E;
  s.F[D + 1] = (E + s.p) * s.u[a];
  s.U[D + 2] = e;
  s.F[D + 2] = e * s.u[a];
  return s;
}

bool admissible(double n, double T, double particle_volume) {
  return n > 0.0 && T > 0.0 && n * particle_volume < packing_fraction_limit;
}

// The Euler flux through the face between cells L and R = L + stride along a.
std::array<double, 6> euler_reference(const Block& b, int a, std::size_t R, Limiter limiter,
                                      RiemannSolver solver, double particle_volume,
                                      bool& first_order) {
  const int D = b.dimension, nw = D + 2;
  const std::ptrdiff_t s = b.stride(a);
  const std::size_t L = R - s;
  double wL[5], wR[5], cL[5], cR[5];
  for (int v = 0; v < nw; ++v) {
    const auto& field = v == 0 ? b.n : (v == nw - 1 ? b.T : b.u[v - 1]);
    cL[v] = field[L];
    cR[v] = field[R];
    wL[v] = field[L] + 0.5 * slope(field[L] - field[L - s], field[R] - field[L], limiter);
    wR[v] = field[R] - 0.5 * slope(field[R] - field[L], field[R + s] - field[R], limiter);
  }
  first_order = !admissible(wL[0], wL[nw - 1], particle_volume) ||
                !admissible(wR[0], wR[nw - 1], particle_volume);
  const FaceState l = face_state(D, a, particle_volume, first_order ? cL : wL);
  const FaceState r = face_state(D, a, particle_volume, first_order ? cR : wR);
  std::array<double, 6> flux{};
  const double sL = std::min(l.u[a] - l.c, r.u[a] - r.c);
  const double sR = std::max(l.u[a] + l.c, r.u[a] + r.c);
  const double speed = std::max(std::abs(l.u[a]) + l.c, std::abs(r.u[a]) + r.c);
  for (int v = 0; v < D + 3; ++v) {
    if (solver == RiemannSolver::rusanov)
      flux[v] = 0.5 * (l.F[v] + r.F[v]) - 0.5 * speed * (r.U[v] - l.U[v]);
    else if (sL >= 0.0)
      flux[v] = l.F[v];
    else if (sR <= 0.0)
      flux[v] = r.F[v];
    else
      flux[v] = (sR * l.F[v] - sL * r.F[v] + sL * sR * (r.U[v] - l.U[v])) / (sR - sL);
  }
  return flux;
}

std::array<double, 6> dissipative_reference(const Block& b, int a, std::size_t R) {
  const int D = b.dimension;
  const std::size_t L = R - b.stride(a);
  double grad[3][3] = {}, u[3] = {};
  for (int c = 0; c < D; ++c) {
    u[c] = 0.5 * (b.u[c][L] + b.u[c][R]);
    for (int d = 0; d < D; ++d) {
      const std::ptrdiff_t t = b.stride(d);
      grad[d][c] = d == a ? (b.u[c][R] - b.u[c][L]) / b.h[a]
                          : 0.5 * ((b.u[c][R + t] - b.u[c][R - t]) / (2.0 * b.h[d]) +
                                   (b.u[c][L + t] - b.u[c][L - t]) / (2.0 * b.h[d]));
    }
  }
  double divergence = 0.0;
  for (int c = 0; c < D; ++c) divergence += grad[c][c];
  const auto mean = [&](const std::vector<double>& q) { return 0.5 * (q[L] + q[R]); };
  std::array<double, 6> flux{};
  double work = 0.0;
  for (int j = 0; j < D; ++j) {
    const double tau = mean(b.eta) * (grad[a][j] + grad[j][a] - (j == a ? 2.0 / D * divergence : 0.0)) +
                       (j == a ? mean(b.gamma_b) * divergence : 0.0);
    flux[1 + j] = -tau;
    work += tau * u[j];
  }
  const double q = -mean(b.kappa) * (b.T[R] - b.T[L]) / b.h[a] - mean(b.mu_q) * (b.n[R] - b.n[L]) / b.h[a];
  flux[D + 1] = -work + q;
  flux[D + 2] = q;
  return flux;
}

// Every row of faces normal to a that the block's two ghost layers allow, through `check`.
template <class Check>
void for_each_row(const Block& b, int a, Check check) {
  const int D = b.dimension;
  const int k_begin = D == 3 ? 2 : 0, k_end = D == 3 ? b.size[2] - 2 : 1;
  for (int k = k_begin; k < k_end; ++k)
    for (int j = 2; j < b.size[1] - 2; ++j) {
      // Faces i = 2 .. size - 2 along x (L - 1 and R + 1 inside the block); cells 2 .. size - 3
      // of the row across it.
      const int count = a == 0 ? b.size[0] - 3 : b.size[0] - 4;
      check(b.index(2, j, k), count);
    }
}

FaceRow row_of(const Block& b, int a, std::size_t first, int count, std::vector<double>& storage) {
  FaceRow row;
  row.first = first;
  row.count = count;
  row.direction = a;
  for (int d = 0; d < 3; ++d) {
    row.stride[d] = b.stride(d);
    row.transverse_scale[d] = 0.25 / b.h[d];
  }
  row.inverse_h = 1.0 / b.h[a];
  storage.assign(std::size_t(max_dof) * count, 0.0);
  for (int v = 0; v < max_dof; ++v) row.flux[v] = &storage[std::size_t(v) * count];
  return row;
}

double tolerance(double reference) { return 1e-12 * (1.0 + std::abs(reference)); }

TEST(HydroFaceKernel, EulerRowsMatchTheFaceByFaceScheme) {
  int first_order_faces = 0, faces = 0;
  for (int D : {2, 3}) {
    const GranularGas gas(D, restitution, 0.0, enskog_dense);
    const Block b = random_block(D, gas.particle_volume(), 17 + D);
    for (int a = 0; a < D; ++a)
      for (auto limiter : {Limiter::minmod, Limiter::monotonized_central, Limiter::van_leer,
                           Limiter::unlimited})
        for (auto solver : {RiemannSolver::hll, RiemannSolver::rusanov})
          for_each_row(b, a, [&](std::size_t first, int count) {
            std::vector<double> storage;
            const FaceRow row = row_of(b, a, first, count, storage);
            euler_row_kernel(D, a, limiter, solver)(gas, b.columns(), row);
            for (int f = 0; f < count; ++f) {
              bool first_order = false;
              const auto reference = euler_reference(b, a, first + f, limiter, solver,
                                                     gas.particle_volume(), first_order);
              first_order_faces += first_order;
              ++faces;
              for (int v = 0; v < D + 3; ++v)
                ASSERT_NEAR(row.flux[v][f], reference[v], tolerance(reference[v]))
                    << "D = " << D << ", a = " << a << ", limiter " << to_string(limiter)
                    << ", " << to_string(solver) << ", face " << f << ", dof " << v;
            }
          });
  }
  // The random densities made the unlimited slopes fall back to first order at some faces.
  EXPECT_GT(first_order_faces, 0);
  EXPECT_LT(first_order_faces, faces);
}

TEST(HydroFaceKernel, DissipativeRowsAddTheFaceByFaceNavierStokesFlux) {
  for (int D : {2, 3}) {
    const GranularGas gas(D, restitution, 0.0, enskog_dense);
    const Block b = random_block(D, gas.particle_volume(), 5 + D);
    for (int a = 0; a < D; ++a)
      for_each_row(b, a, [&](std::size_t first, int count) {
        std::vector<double> storage;
        const FaceRow row = row_of(b, a, first, count, storage);
        // The kernel adds to what the row holds.
        for (int v = 0; v < max_dof; ++v)
          for (int f = 0; f < count; ++f) row.flux[v][f] = 0.25 * v - 0.5;
        dissipative_row_kernel(D, a)(b.columns(), row);
        for (int f = 0; f < count; ++f) {
          const auto reference = dissipative_reference(b, a, first + f);
          for (int v = 0; v < D + 3; ++v)
            ASSERT_NEAR(row.flux[v][f] - (0.25 * v - 0.5), reference[v], tolerance(reference[v]))
                << "D = " << D << ", a = " << a << ", face " << f << ", dof " << v;
        }
      });
  }
}

TEST(HydroFaceKernel, RefusesADimensionOrDirectionOutsideTheGrid) {
  EXPECT_THROW(euler_row_kernel(1, 0, Limiter::minmod, RiemannSolver::hll), std::invalid_argument);
  EXPECT_THROW(euler_row_kernel(2, 2, Limiter::minmod, RiemannSolver::hll), std::invalid_argument);
  EXPECT_THROW(dissipative_row_kernel(3, 3), std::invalid_argument);
  EXPECT_THROW(dissipative_row_kernel(2, -1), std::invalid_argument);
}

}  // namespace
}  // namespace freecool::hydro
