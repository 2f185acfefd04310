#include "operators/sbp_kernel.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace isph2 {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using Sparse = Eigen::SparseMatrix<double>;

/// The unknowns of the least-change problem, per gradient component: u = h G_ik for every
/// pair entry of a fluid row (pair p of row i) and every fluid row's diagonal, dimensionless.
struct Layout {
  std::vector<std::int64_t> first;   ///< per particle: its row's first unknown, or -1
  std::vector<std::int64_t> row;     ///< per particle: its first row constraint, or -1
  std::vector<std::uint8_t> moments; ///< per particle: its row has the moment conditions
  std::vector<std::int64_t> col;     ///< per particle: its first column constraint, or -1
  std::int64_t unknowns = 0, constraints = 0;
  std::int64_t diagonal(const Geometry& g, std::size_t i) const {
    return first[i] +
           static_cast<std::int64_t>(g.neighbours.offsets[i + 1] - g.neighbours.offsets[i]);
  }
};

Layout layout(const Geometry& g, std::span<const Kind> kind,
              std::span<const std::uint8_t> free_surface) {
  const std::size_t n = kind.size();
  Layout l;
  l.first.assign(n, -1);
  l.row.assign(n, -1);
  l.col.assign(n, -1);
  l.moments.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    l.first[i] = l.unknowns;
    l.unknowns +=
        static_cast<std::int64_t>(g.neighbours.offsets[i + 1] - g.neighbours.offsets[i]) + 1;
    // The sum condition ties the diagonal to the pair entries (the difference form); the
    // moments only where the row can be exact for linear fields.
    l.moments[i] = !g.L_fallback[i];
    l.row[i] = l.constraints;
    l.constraints += l.moments[i] ? 3 : 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (kind[i] == Kind::Fluid && !free_surface[i]) {
      l.col[i] = l.constraints;
      l.constraints += 3;
    }
  return l;
}

/// J: the constraints on u (the same for both components). Row constraint of i: sum u = 0
/// and (with moments) sum u r_ij / h = e_c. Column constraint of k: sum_i (V_i / V) u_ik = 0
/// and sum_i (V_i / V) u_ik (x_i - x_k) / h = -(V_k / V) e_c, V the mean volume.
Sparse constraintMatrix(const Geometry& g, const Layout& l, double mean_volume) {
  const auto& nl = g.neighbours;
  const double h = g.h;
  Triplets t;
  for (std::size_t i = 0; i < l.first.size(); ++i) {
    if (l.first[i] < 0)
      continue;
    const double wi = g.volume[i] / mean_volume;
    for (std::size_t p = nl.offsets[i]; p < nl.offsets[i + 1]; ++p) {
      const auto u = static_cast<int>(l.first[i] + static_cast<std::int64_t>(p - nl.offsets[i]));
      const Vec2 r = g.r_ij[p] / h;
      const auto r0 = static_cast<int>(l.row[i]);
      t.emplace_back(r0, u, 1.0);
      if (l.moments[i]) {
        t.emplace_back(r0 + 1, u, r[0]);
        t.emplace_back(r0 + 2, u, r[1]);
      }
      const std::int64_t c = l.col[nl.indices[p]];
      if (c >= 0) {
        const auto c0 = static_cast<int>(c);
        t.emplace_back(c0, u, wi);
        t.emplace_back(c0 + 1, u, -wi * r[0]); // x_i - x_k = -r_ik
        t.emplace_back(c0 + 2, u, -wi * r[1]);
      }
    }
    const auto d = static_cast<int>(l.diagonal(g, i));
    t.emplace_back(static_cast<int>(l.row[i]), d, 1.0);
    if (l.col[i] >= 0)
      t.emplace_back(static_cast<int>(l.col[i]), d, wi);
  }
  Sparse J(l.constraints, l.unknowns);
  J.setFromTriplets(t.begin(), t.end());
  return J;
}

/// The corrected kernel's u for component c, and the constraints' right-hand side.
void start(const Geometry& g, const Layout& l, double mean_volume, int c, Eigen::VectorXd& u,
           Eigen::VectorXd& rhs) {
  const auto& nl = g.neighbours;
  u.setZero(l.unknowns);
  rhs.setZero(l.constraints);
  for (std::size_t i = 0; i < l.first.size(); ++i) {
    if (l.first[i] < 0)
      continue;
    double diagonal = 0.0;
    for (std::size_t p = nl.offsets[i]; p < nl.offsets[i + 1]; ++p) {
      const double v = g.h * g.volume[nl.indices[p]] * g.grad_w_corrected[p][c];
      u[l.first[i] + static_cast<std::int64_t>(p - nl.offsets[i])] = v;
      diagonal -= v;
    }
    u[l.diagonal(g, i)] = diagonal;
    if (l.moments[i])
      rhs[l.row[i] + 1 + c] = 1.0;
    if (l.col[i] >= 0)
      rhs[l.col[i] + 1 + c] = -g.volume[i] / mean_volume;
  }
}

/// The largest row (moment) and column (sum and moment) errors of K, dimensionless.
void measure(const Geometry& g, std::span<const Kind> kind, const Layout& l,
             CompatibleKernel& out) {
  const auto& nl = g.neighbours;
  const std::size_t n = kind.size();
  std::vector<Vec2> col_sum(n, Vec2::Zero());
  std::vector<Eigen::Matrix2d> col_moment(n, Eigen::Matrix2d::Zero());
  out.consistency_error = out.sum_error = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (l.first[i] < 0)
      continue;
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
    Vec2 diagonal = Vec2::Zero();
    for (std::size_t p = nl.offsets[i]; p < nl.offsets[i + 1]; ++p) {
      const std::uint32_t j = nl.indices[p];
      const Vec2 entry = g.volume[j] * out.K[p]; // G_ij
      moment += entry * g.r_ij[p].transpose();
      diagonal -= entry;
      col_sum[j] += g.volume[i] * entry;
      col_moment[j] -= g.volume[i] * entry * g.r_ij[p].transpose();
    }
    col_sum[i] += g.volume[i] * diagonal;
    if (l.moments[i])
      out.consistency_error =
          std::max(out.consistency_error, (moment - Eigen::Matrix2d::Identity()).norm());
  }
  for (std::size_t k = 0; k < n; ++k)
    if (l.col[k] >= 0) {
      const double V = g.volume[k];
      out.sum_error = std::max({out.sum_error, g.h * col_sum[k].norm() / V,
                                (col_moment[k] / V + Eigen::Matrix2d::Identity()).norm()});
    }
}

} // namespace

void buildSbpKernel(const Geometry& g, std::span<const Kind> kind,
                    std::span<const std::uint8_t> free_surface, CompatibleKernel& out) {
  const auto& nl = g.neighbours;
  const Layout l = layout(g, kind, free_surface);
  double mean_volume = 0.0;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == Kind::Fluid) {
      mean_volume += g.volume[i];
      ++fluid;
    }
  out.K = g.grad_w_corrected; // wall and dummy rows keep the corrected kernel
  if (fluid == 0 || l.constraints == 0)
    return;
  mean_volume /= static_cast<double>(fluid);
  const Sparse J = constraintMatrix(g, l, mean_volume);
  const Sparse N = J * Sparse(J.transpose());
  // Where no particle is exempt from the column conditions (a periodic box: no surface,
  // no wall) the discrete divergence theorem makes N singular along the sum directions,
  // with a right-hand side that has no part along them: a tiny shift solves it.
  Eigen::CholmodSupernodalLLT<Sparse> llt;
  llt.cholmod().print = 0;
  llt.compute(N);
  if (llt.info() != Eigen::Success) {
    Sparse I(N.rows(), N.cols());
    I.setIdentity();
    llt.compute(N + 1e-12 * N.diagonal().cwiseAbs().maxCoeff() * I);
    if (llt.info() != Eigen::Success)
      throw std::runtime_error("sbp kernel: the constraint system is singular");
  }
  Eigen::VectorXd u, rhs;
  for (int c = 0; c < 2; ++c) {
    start(g, l, mean_volume, c, u, rhs);
    const Eigen::VectorXd lambda = llt.solve(rhs - J * u);
    u += J.transpose() * lambda;
    for (std::size_t i = 0; i < kind.size(); ++i)
      if (l.first[i] >= 0)
        for (std::size_t p = nl.offsets[i]; p < nl.offsets[i + 1]; ++p)
          out.K[p][c] = u[l.first[i] + static_cast<std::int64_t>(p - nl.offsets[i])] /
                        (g.h * g.volume[nl.indices[p]]);
  }
  measure(g, kind, l, out);
  // The diagonal is -sum_j V_j K_ij in the difference form the step applies, so the row sum
  // condition, met here, is what lets the pair entries alone carry the solution.
  if (!(out.consistency_error < 1e-6 && out.sum_error < 1e-6))
    throw std::runtime_error("sbp kernel: the conditions cannot be met (row error " +
                             std::to_string(out.consistency_error) + ", column error " +
                             std::to_string(out.sum_error) + ")");
}

} // namespace isph2
