#include "operators/sph2_operators.hpp"

#include "operators/basic_operators.hpp"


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

/// M_i = sum_j V_j F_ij q_ij p_ij^T with p_ij = q_ij - G_i^T r_ij.
Eigen::Matrix3d momentMatrix3(const Geometry& g, const Sph2Geometry& s, std::size_t i) {
  const auto& nl = g.neighbours;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
    const Eigen::Vector3d q = quadraticMonomials(g.r_ij[k]);
    const Eigen::Vector3d p = q - s.G[i].transpose() * g.r_ij[k];
    M += (g.volume[nl.indices[k]] * s.F_ij[k]) * q * p.transpose();
  }
  return M;
}

/// M^-1 by cofactors into `inverse`; returns the reciprocal condition number in the L1 norm,
/// 1 / (|M|_1 |M^-1|_1), exactly (0 for a singular or non-finite M). Eigen's PartialPivLU
/// with its rcond() estimate and inverse() (a generic triangular solve against the identity)
/// cost 8 % of a dam-break step (perf, docs/performance.md); this is a few dozen flops. The
/// estimate is a lower bound of |M^-1|_1, so the exact value can only be smaller: a particle
/// falls back no later than before.
double inverse3(const Eigen::Matrix3d& M, Eigen::Matrix3d& inverse) {
  if (!M.allFinite())
    return 0.0;
  // Cofactors of the first column give the determinant; the adjugate is their transpose.
  const double c00 = M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1);
  const double c10 = M(0, 2) * M(2, 1) - M(0, 1) * M(2, 2);
  const double c20 = M(0, 1) * M(1, 2) - M(0, 2) * M(1, 1);
  const double det = M(0, 0) * c00 + M(1, 0) * c10 + M(2, 0) * c20;
  if (!(det != 0.0) || !std::isfinite(det))
    return 0.0;
  const double r = 1.0 / det;
  inverse(0, 0) = c00 * r;
  inverse(0, 1) = c10 * r;
  inverse(0, 2) = c20 * r;
  inverse(1, 0) = (M(1, 2) * M(2, 0) - M(1, 0) * M(2, 2)) * r;
  inverse(1, 1) = (M(0, 0) * M(2, 2) - M(0, 2) * M(2, 0)) * r;
  inverse(1, 2) = (M(0, 2) * M(1, 0) - M(0, 0) * M(1, 2)) * r;
  inverse(2, 0) = (M(1, 0) * M(2, 1) - M(1, 1) * M(2, 0)) * r;
  inverse(2, 1) = (M(0, 1) * M(2, 0) - M(0, 0) * M(2, 1)) * r;
  inverse(2, 2) = (M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0)) * r;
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
  const auto& nl = g.neighbours;
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    Matrix23 G = Matrix23::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const double r2 = g.r_ij[k].squaredNorm();
      // Coincident points carry no direction: they take no part in the second derivative.
      s.F_ij[k] = r2 > 0.0 ? g.r_ij[k].dot(g.grad_w_corrected[k]) / (r2 * r2) : 0.0;
      G += g.volume[nl.indices[k]] * g.grad_w_corrected[k] *
           quadraticMonomials(g.r_ij[k]).transpose();
    }
    s.G[i] = G;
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
