#include "operators/compatible_kernel.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isph2 {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

/// Constraint rows of fluid particle k: 0-3 the moment sum_j V_j K_kj r_kj^T (row-major),
/// 4-5 the sum sum_j V_j K_kj (pressure unknowns only). Unknowns: one correction vector
/// d_p per unordered pair p (two components), K_kj = K0_kj + s d_p / h with s = +1 in the
/// row of the pair's lower index and -1 in the other, so K stays antisymmetric.
struct Layout {
  std::vector<std::int64_t> row;  ///< per particle: first constraint row, or -1
  std::vector<std::int64_t> pair; ///< per neighbour-list entry: its unordered pair
  std::int64_t rows = 0, pairs = 0;
};

Layout layout(const Geometry& g, std::span<const Kind> kind, std::span<const std::uint8_t> surface,
              double reach) {
  Layout l;
  const auto& nl = g.neighbours;
  l.row.assign(kind.size(), -1);
  for (std::size_t k = 0; k < kind.size(); ++k)
    if (kind[k] == Kind::Fluid) {
      l.row[k] = l.rows;
      l.rows += surface[k] ? 4 : 6;
    }
  // Pair numbers from the lower index's row; the higher index finds them by search.
  l.pair.assign(nl.pairCount(), -1);
  for (std::size_t k = 0; k < kind.size(); ++k)
    for (std::size_t p = nl.offsets[k]; p < nl.offsets[k + 1]; ++p)
      if (nl.indices[p] > k && (l.row[k] >= 0 || l.row[nl.indices[p]] >= 0) &&
          g.r_ij[p].norm() < reach)
        l.pair[p] = l.pairs++;
  for (std::size_t k = 0; k < kind.size(); ++k)
    for (std::size_t p = nl.offsets[k]; p < nl.offsets[k + 1]; ++p) {
      const std::uint32_t j = nl.indices[p];
      if (j >= k || l.row[k] < 0)
        continue;
      for (std::size_t q = nl.offsets[j]; q < nl.offsets[j + 1]; ++q)
        if (nl.indices[q] == k) {
          l.pair[p] = l.pair[q];
          break;
        }
    }
  return l;
}

} // namespace

namespace {

/// The least-norm corrections on the pairs closer than reach * support; false when the
/// constraints cannot all be met with those pairs (singular system).
bool solveCorrections(const Geometry& g, std::span<const Kind> kind,
                      std::span<const std::uint8_t> free_surface, double reach,
                      CompatibleKernel& out) {
  const auto& nl = g.neighbours;
  const Layout l = layout(g, kind, free_surface, reach * g.support);
  const double h = g.h;
  // K0: the symmetrised corrected gradient (L_k^-1 + L_j^-1) grad w_kj / 2, antisymmetric.
  out.K.resize(nl.pairCount());
  for (std::size_t k = 0; k < kind.size(); ++k)
    for (std::size_t p = nl.offsets[k]; p < nl.offsets[k + 1]; ++p)
      out.K[p] = 0.5 * (g.L_inv[k] + g.L_inv[nl.indices[p]]) * g.grad_w[p];
  // C d = r: the constraints' residuals at K0, rows scaled to be dimensionless.
  Triplets t;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(l.rows);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(2 * l.pairs);
  for (std::size_t k = 0; k < kind.size(); ++k) {
    if (l.row[k] < 0)
      continue;
    const auto r0 = l.row[k];
    const bool sum_rows = !free_surface[k];
    r.segment<4>(r0) << 1.0, 0.0, 0.0, 1.0;
    for (std::size_t p = nl.offsets[k]; p < nl.offsets[k + 1]; ++p) {
      const std::uint32_t j = nl.indices[p];
      const double V = g.volume[j];
      const Vec2& rkj = g.r_ij[p];
      for (int a = 0; a < 2; ++a)
        for (int c = 0; c < 2; ++c)
          r[r0 + 2 * a + c] -= V * out.K[p][a] * rkj[c];
      if (sum_rows)
        for (int a = 0; a < 2; ++a)
          r[r0 + 4 + a] -= h * V * out.K[p][a];
      const auto q = l.pair[p];
      if (q < 0)
        continue;
      const double s = j > k ? 1.0 : -1.0;
      // Corrections where the kernel is large: close pairs absorb them, the support's edge
      // keeps its smooth fall to zero.
      for (int a = 0; a < 2; ++a) {
        const auto col = 2 * q + a;
        weight[col] = g.w_ij[p] * h * h;
        for (int c = 0; c < 2; ++c)
          t.emplace_back(r0 + 2 * a + c, col, s * V / h * rkj[c]);
        if (sum_rows)
          t.emplace_back(r0 + 4 + a, col, s * V);
      }
    }
  }
  Eigen::SparseMatrix<double> C(l.rows, 2 * l.pairs);
  C.setFromTriplets(t.begin(), t.end());
  // Least-norm d = W C^T (C W C^T)^-1 r.
  const Eigen::SparseMatrix<double> CW = C * weight.asDiagonal();
  const Eigen::SparseMatrix<double> N = CW * Eigen::SparseMatrix<double>(C.transpose());
  // CHOLMOD's supernodal factorisation: 6 rows per particle coupled over two kernel radii.
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
  llt.cholmod().print = 0; // a singular system is an expected outcome here, not a warning
  llt.compute(N);
  if (llt.info() != Eigen::Success) {
    // Where no particle is exempt from the sum rows (a periodic box: no surface, no wall),
    // sum_k V_k (sum row of k) vanishes identically, so N is singular along those two
    // directions while r has no part along them: a tiny shift makes it factorisable and
    // leaves the solution; the constraint errors below say whether it was that case.
    const double shift = 1e-12 * N.diagonal().cwiseAbs().maxCoeff();
    Eigen::SparseMatrix<double> I(N.rows(), N.cols());
    I.setIdentity();
    llt.compute(N + shift * I);
    if (llt.info() != Eigen::Success)
      return false;
  }
  const Eigen::VectorXd y = llt.solve(r);
  const Eigen::VectorXd d = Eigen::SparseMatrix<double>(CW.transpose()) * y;
  out.consistency_error = out.sum_error = 0.0;
  for (std::size_t k = 0; k < kind.size(); ++k) {
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
    Vec2 sum = Vec2::Zero();
    for (std::size_t p = nl.offsets[k]; p < nl.offsets[k + 1]; ++p) {
      const std::uint32_t j = nl.indices[p];
      if (l.pair[p] >= 0)
        out.K[p] += (j > k ? 1.0 : -1.0) / h * Vec2(d[2 * l.pair[p]], d[2 * l.pair[p] + 1]);
      moment += g.volume[j] * out.K[p] * g.r_ij[p].transpose();
      sum += g.volume[j] * out.K[p];
    }
    if (kind[k] != Kind::Fluid)
      continue;
    out.consistency_error =
        std::max(out.consistency_error, (moment - Eigen::Matrix2d::Identity()).norm());
    if (!free_surface[k])
      out.sum_error = std::max(out.sum_error, h * sum.norm());
  }
  // A regularised solve of a system that had no solution leaves large errors: not met.
  return out.consistency_error < 1e-6 && out.sum_error < 1e-6;
}

} // namespace

void buildCompatibleKernel(const Geometry& g, std::span<const Kind> kind,
                           std::span<const std::uint8_t> free_surface, CompatibleKernel& out,
                           double reach) {
  // Corrections on the closer pairs only: the constraint system is then 4x cheaper to
  // factorise (1,908-particle tank), and close pairs are where the weight puts them anyway.
  // At 0.5 support the constraints could not all be met near corners; all pairs then.
  if (!solveCorrections(g, kind, free_surface, reach, out) &&
      !solveCorrections(g, kind, free_surface, 1.0, out))
    throw std::runtime_error("compatible kernel: the constraints cannot be met (singular system)");
}

} // namespace isph2
