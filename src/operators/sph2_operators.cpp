#include "operators/sph2_operators.hpp"

#include "operators/basic_operators.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>

namespace isph2 {

void Sph2Settings::validate() const {
  if (!(min_M_rcond >= 0.0 && min_M_rcond < 1.0))
    throw std::invalid_argument("sph2: min_M_rcond = " + std::to_string(min_M_rcond) +
                                " must be in [0, 1)");
  if (!(min_stencil_dominance >= 0.0 && min_stencil_dominance < 1.0))
    throw std::invalid_argument("sph2: min_stencil_dominance = " +
                                std::to_string(min_stencil_dominance) + " must be in [0, 1)");
  if (!(eta2_factor > 0.0))
    throw std::invalid_argument("sph2: eta2_factor = " + std::to_string(eta2_factor) +
                                " must be positive");
}

namespace {

/// The Morris weight 2 V_j (r_ij . grad w_ij) / (|r_ij|^2 + eta^2) of pair k.
double morrisWeight(const Geometry& g, std::size_t k, double eta2) {
  return 2.0 * g.volume[g.neighbours.indices[k]] * g.r_ij[k].dot(g.grad_w[k]) /
         (g.r_ij[k].squaredNorm() + eta2);
}

/// M_i = sum_j V_j F_ij q_ij p_ij^T with p_ij = q_ij - G_i^T r_ij, in scalars: Eigen's
/// 3x3 outer-product update went through a stack temporary whose 16-byte reloads straddle
/// two 8-byte stores (store forwarding fails; perf put 63 % of rebuildSph2Geometry's samples
/// on the two adds after those reloads). The same products and sums in the same order: the
/// same bits as M += (V_j F_ij) q p^T.
Eigen::Matrix3d momentMatrix3(const Geometry& g, const Sph2Geometry& s, std::size_t i) {
  const auto& nl = g.neighbours;
  const Matrix23& G = s.G[i];
  double m[3][3] = {};
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
    const double x = g.r_ij[k].x(), y = g.r_ij[k].y();
    const double q[3] = {x * x, y * y, x * y};
    const double p[3] = {q[0] - (G(0, 0) * x + G(1, 0) * y), q[1] - (G(0, 1) * x + G(1, 1) * y),
                         q[2] - (G(0, 2) * x + G(1, 2) * y)};
    const double weight = g.volume[nl.indices[k]] * s.F_ij[k];
    const double t[3] = {weight * q[0], weight * q[1], weight * q[2]};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        m[a][b] += t[a] * p[b];
  }
  Eigen::Matrix3d M;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      M(a, b) = m[a][b];
  return M;
}

/// G_i = sum_j V_j grad~ w_ij q_ij^T and the weights F_ij of row i, in scalars (as
/// momentMatrix3, the same bits as G += (V_j grad~ w_ij) q_ij^T).
Matrix23 quadraticGradientMoments(const Geometry& g, Sph2Geometry& s, std::size_t i) {
  const auto& nl = g.neighbours;
  double G[2][3] = {};
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
    const double x = g.r_ij[k].x(), y = g.r_ij[k].y();
    const Vec2& gw = g.grad_w_corrected[k];
    const double r2 = x * x + y * y;
    // Coincident points carry no direction: they take no part in the second derivative.
    s.F_ij[k] = r2 > 0.0 ? (x * gw.x() + y * gw.y()) / (r2 * r2) : 0.0;
    const double volume = g.volume[nl.indices[k]];
    const double t[2] = {volume * gw.x(), volume * gw.y()};
    const double q[3] = {x * x, y * y, x * y};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b)
        G[a][b] += t[a] * q[b];
  }
  Matrix23 out;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 3; ++b)
      out(a, b) = G[a][b];
  return out;
}

/// M^-1 (by Eigen's partial-pivoting LU, as before: the same bits) into `inverse`; returns
/// the reciprocal condition number in the L1 norm, 1 / (|M|_1 |M^-1|_1), exactly from that
/// inverse (0 for a singular or non-finite M). Eigen's rcond() estimates |M^-1|_1 by
/// further solves with the factors: 5.5 % of a dam-break step in perf, for a value that the
/// inverse already gives. The estimate is a lower bound of |M^-1|_1, so the exact rcond
/// can only be smaller: a particle falls back no later than before.
double inverse3(const Eigen::Matrix3d& M, Eigen::Matrix3d& inverse) {
  if (!M.allFinite())
    return 0.0;
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(M);
  inverse = lu.inverse();
  const double norm = M.cwiseAbs().colwise().sum().maxCoeff();
  const double inverse_norm = inverse.cwiseAbs().colwise().sum().maxCoeff();
  const double rcond = 1.0 / (norm * inverse_norm);
  return std::isfinite(rcond) ? rcond : 0.0;
}

} // namespace

Sph2Geometry buildSph2Geometry(const Geometry& g, const Sph2Settings& settings) {
  Sph2Geometry s;
  rebuildSph2Geometry(s, g, settings);
  return s;
}

void rebuildSph2Geometry(Sph2Geometry& s, const Geometry& g, const Sph2Settings& settings) {
  settings.validate();
  s.settings = settings;
  const std::size_t n = g.particleCount();
  s.F_ij.resize(g.neighbours.pairCount());
  s.G.resize(n);
  s.M_inv.resize(n);
  s.fallback.resize(n);
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    s.G[i] = quadraticGradientMoments(g, s, static_cast<std::size_t>(i));
    const Eigen::Matrix3d M = momentMatrix3(g, s, static_cast<std::size_t>(i));
    Eigen::Matrix3d inverse;
    const double rcond = inverse3(M, inverse);
    const bool singular = !(rcond >= settings.min_M_rcond) || rcond == 0.0;
    s.M_inv[i] = singular ? Eigen::Matrix3d::Zero() : inverse;
    s.fallback[i] = singular ? 1 : 0;
    fallbacks += singular ? 1 : 0;
  }
  s.fallback_count = fallbacks;
}

Sph2Derivatives sph2Derivatives(const Geometry& g, const Sph2Geometry& s,
                                std::span<const double> phi) {
  checkFieldSize(g, phi.size(), "sph2Derivatives");
  const std::vector<Vec2> corrected = gradientCorrected(g, phi);
  const std::vector<double> morris = laplacianMorris(g, phi, s.settings.eta2_factor);
  const std::size_t n = g.particleCount();
  const auto& nl = g.neighbours;
  Sph2Derivatives d;
  d.gradient.resize(n);
  d.hessian.resize(n);
  d.laplacian.resize(n);
  d.fallback_count = s.fallback_count;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    if (s.fallback[i]) {
      d.laplacian[i] = morris[i];
      d.hessian[i] = Eigen::Vector3d(0.5 * morris[i], 0.5 * morris[i], 0.0);
      d.gradient[i] = corrected[i];
      continue;
    }
    // b_i = 2 sum_j V_j F_ij q_ij (phi_ij - r_ij . <grad phi>_i), h_i = M_i^-1 b_i.
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      const double remainder = phi[j] - phi[i] - g.r_ij[k].dot(corrected[i]);
      b += (2.0 * g.volume[j] * s.F_ij[k] * remainder) * quadraticMonomials(g.r_ij[k]);
    }
    const Eigen::Vector3d h = s.M_inv[i] * b; // (phi_xx, phi_yy, 2 phi_xy)
    d.hessian[i] = Eigen::Vector3d(h[0], h[1], 0.5 * h[2]);
    d.laplacian[i] = h[0] + h[1];
    // SPH(2) gradient: the corrected gradient with the quadratic Taylor term removed.
    Vec2 grad = Vec2::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      const double linear_part = phi[j] - phi[i] - 0.5 * quadraticMonomials(g.r_ij[k]).dot(h);
      grad += g.volume[j] * linear_part * g.grad_w_corrected[k];
    }
    d.gradient[i] = grad;
  }
  return d;
}

std::vector<double> laplacianSph2(const Geometry& g, const Sph2Geometry& s,
                                  std::span<const double> phi) {
  return sph2Derivatives(g, s, phi).laplacian;
}

PpeStencil ppeStencilSph2(const Geometry& g, const Sph2Geometry& s) {
  const std::size_t n = g.particleCount();
  const auto& nl = g.neighbours;
  const double eta2 = s.settings.eta2_factor * g.h * g.h;
  PpeStencil st;
  st.c.resize(nl.pairCount());
  st.weak_row.assign(n, 0);
  std::size_t weak = 0;
#pragma omp parallel for schedule(static) reduction(+ : weak)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    const auto morrisRow = [&] {
      for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
        st.c[k] = morrisWeight(g, k, eta2);
    };
    if (s.fallback[i]) {
      morrisRow();
      continue;
    }
    // a_i^T = (1,1,0) M_i^-1; beta_ij = 2 V_j F_ij a_i.q_ij; g_i = sum_j beta_ij r_ij;
    // c_ij = beta_ij - V_j g_i . grad~ w_ij.
    const Eigen::Vector3d a = s.M_inv[i].transpose() * Eigen::Vector3d(1.0, 1.0, 0.0);
    Vec2 gi = Vec2::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const double beta =
          2.0 * g.volume[nl.indices[k]] * s.F_ij[k] * a.dot(quadraticMonomials(g.r_ij[k]));
      st.c[k] = beta;
      gi += beta * g.r_ij[k];
    }
    double diagonal = 0.0, magnitude = 0.0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      st.c[k] -= g.volume[nl.indices[k]] * gi.dot(g.grad_w_corrected[k]);
      diagonal += st.c[k];
      magnitude += std::abs(st.c[k]);
    }
    if (s.settings.min_stencil_dominance > 0.0 &&
        diagonal < s.settings.min_stencil_dominance * magnitude) {
      morrisRow();
      st.weak_row[i] = 1;
      ++weak;
    }
  }
  st.fallback_count = s.fallback_count + weak;
  return st;
}

PpeStencil ppeStencilMorris(const Geometry& g, double eta2_factor) {
  const double eta2 = eta2_factor * g.h * g.h;
  PpeStencil st;
  st.c.resize(g.neighbours.pairCount());
  st.weak_row.assign(g.particleCount(), 0);
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k)
      st.c[k] = morrisWeight(g, k, eta2);
  return st;
}

std::vector<double> applyStencil(const Geometry& g, const PpeStencil& stencil,
                                 std::span<const double> phi) {
  checkFieldSize(g, phi.size(), "applyStencil");
  if (stencil.c.size() != g.neighbours.pairCount())
    throw std::invalid_argument("applyStencil: stencil does not match the neighbour list");
  const auto& nl = g.neighbours;
  std::vector<double> out(g.particleCount());
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      sum += stencil.c[k] * (phi[nl.indices[k]] - phi[i]);
    out[i] = sum;
  }
  return out;
}

} // namespace isph2
