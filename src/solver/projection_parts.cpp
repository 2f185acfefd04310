#include "solver/projection_parts.hpp"

#include "operators/basic_operators.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace isph2 {

std::span<const Vec2> gradientKernel(const Geometry& g, GradientKernel kernel,
                                     std::span<const Vec2> compatible) {
  if (kernel == GradientKernel::Compatible || kernel == GradientKernel::Sbp)
    return compatible;
  return kernel == GradientKernel::Standard ? g.grad_w : g.grad_w_corrected;
}

namespace {

/// The exact adjoint of G in the volume-weighted inner products, on the pressure unknowns:
/// sum_f V_f p_f (D v)_f = -sum_i V_i v_i . (G p)_i for every p that vanishes on the
/// surface, with dummy pressures copied from their wall particle and wall pressures
/// extrapolated from the fluid (p_w = sum_f a_wf p_f, the PPE's wall rows) eliminated.
/// c_m = sum_i V_i G_im^T v_i is the coefficient of p_m in that sum.
std::vector<double> adjointDivergence(const Geometry& g, std::span<const Vec2> K,
                                      std::span<const Vec2> v, std::span<const Kind> kind,
                                      std::span<const std::int64_t> mirror) {
  const std::size_t n = g.particleCount();
  const auto& nl = g.neighbours;
  std::vector<double> c(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      const double term = g.volume[i] * g.volume[j] * K[k].dot(v[i]);
      c[j] += term; // p_j enters (G p)_i with V_j K_ij
      c[i] -= term; // and p_i with -V_j K_ij
    }
  }
  for (std::size_t d = 0; d < n; ++d) // dummies carry their wall particle's pressure
    if (kind[d] == Kind::Dummy && !mirror.empty() && mirror[d] >= 0)
      c[static_cast<std::size_t>(mirror[d])] += c[d];
  for (std::size_t w = 0; w < n; ++w) { // p_w = sum_f a_wf p_f, a_wf = w_wf / sum w_wf
    if (kind[w] != Kind::Wall && kind[w] != Kind::Piston)
      continue;
    double weight = 0.0;
    for (std::size_t k = nl.offsets[w]; k < nl.offsets[w + 1]; ++k)
      if (kind[nl.indices[k]] == Kind::Fluid)
        weight += g.w_ij[k];
    if (!(weight > 0.0))
      continue;
    for (std::size_t k = nl.offsets[w]; k < nl.offsets[w + 1]; ++k)
      if (kind[nl.indices[k]] == Kind::Fluid)
        c[nl.indices[k]] += g.w_ij[k] / weight * c[w];
  }
  std::vector<double> div(n, 0.0);
  for (std::size_t f = 0; f < n; ++f)
    if (kind[f] == Kind::Fluid)
      div[f] = -c[f] / g.volume[f];
  return div;
}

/// D_k v = -sum_i V_i C_k K_ik . (v_i - v_k) over every neighbour i (walls with their own
/// velocity): the adjoint's pair weights in difference form, so a uniform flow has none.
/// With `consistent`, C_k = (sum_i V_i K_ik r_ik^T)^-1 makes it exact for linear fields
/// (r_ik = r_k - r_i); otherwise C_k = I.
std::vector<double> adjointDifferenceDivergence(const Geometry& g, std::span<const Vec2> K,
                                                std::span<const Vec2> v, bool consistent) {
  const std::size_t n = g.particleCount();
  const auto& nl = g.neighbours;
  std::vector<Eigen::Matrix2d> M(n, Eigen::Matrix2d::Zero()); // sum_i V_i K_ik r_ik^T
  std::vector<Eigen::Matrix2d> S(n, Eigen::Matrix2d::Zero()); // sum_i -V_i K_ik (v_i - v_k)^T
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k]; // pair (i, j) of row i: K_ij, r_ij = r_j - r_i
      M[j] += g.volume[i] * K[k] * g.r_ij[k].transpose();
      S[j] -= g.volume[i] * K[k] * (v[i] - v[j]).transpose();
    }
  std::vector<double> div(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Matrix2d C = Eigen::Matrix2d::Identity();
    if (consistent) {
      // As the moment matrix L: no correction where M_k is near singular (isolated particle).
      if (std::abs(M[k].determinant()) > 1e-3 * M[k].squaredNorm())
        C = M[k].inverse();
    }
    div[k] = (C * S[k]).trace();
  }
  return div;
}

/// The adjoint away from the surface, the near-surface form on rows that see it.
std::vector<double> adjointInteriorDivergence(const Geometry& g, std::span<const Vec2> K,
                                              std::span<const Vec2> v, const DivergenceInputs& in) {
  std::vector<double> div = adjointDivergence(g, K, v, in.kind, in.mirror);
  const std::vector<double> near = divergenceNearSurface(g, v, in.near_surface_det);
  const auto& nl = g.neighbours;
  for (std::size_t i = 0; i < div.size(); ++i) {
    bool sees_surface = in.free_surface[i] != 0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1] && !sees_surface; ++k)
      sees_surface = in.free_surface[nl.indices[k]] != 0;
    if (sees_surface)
      div[i] = near[i];
  }
  return div;
}

} // namespace

std::vector<double> velocityDivergence(const Geometry& g, const SchemeSettings& scheme,
                                       std::span<const Vec2> v, const DivergenceInputs& in) {
  std::span<const Vec2> K = gradientKernel(g, scheme.gradient_kernel, in.compatible_kernel);
  switch (scheme.ppe.divergence) {
  case DivergenceForm::Standard:
    return divergenceStandard(g, v);
  case DivergenceForm::Corrected:
    return divergenceCorrected(g, v);
  case DivergenceForm::NearSurface:
    break;
  case DivergenceForm::Adjoint:
    return adjointDivergence(g, K, v, in.kind, in.mirror);
  case DivergenceForm::AdjointDifference:
    return adjointDifferenceDivergence(g, K, v, false);
  case DivergenceForm::AdjointConsistent:
    return adjointDifferenceDivergence(g, K, v, true);
  case DivergenceForm::AdjointInterior:
    return adjointInteriorDivergence(g, K, v, in);
  case DivergenceForm::Compatible:
    return divergenceWithKernel(g, v, K);
  }
  return divergenceNearSurface(g, v, in.near_surface_det);
}

std::vector<Vec2> divergenceKernel(const Geometry& g, const SchemeSettings& scheme,
                                   const DivergenceInputs& in) {
  const auto& nl = g.neighbours;
  switch (scheme.ppe.divergence) {
  case DivergenceForm::Standard:
    return {g.grad_w.begin(), g.grad_w.end()};
  case DivergenceForm::Corrected:
    return {g.grad_w_corrected.begin(), g.grad_w_corrected.end()};
  case DivergenceForm::Compatible:
    return {in.compatible_kernel.begin(), in.compatible_kernel.end()};
  case DivergenceForm::NearSurface: {
    std::vector<Vec2> K(nl.pairCount());
    for (std::size_t i = 0; i < g.particleCount(); ++i) {
      const auto& source = g.det_L[i] <= in.near_surface_det ? g.grad_w : g.grad_w_corrected;
      for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
        K[k] = source[k];
    }
    return K;
  }
  default:
    throw std::invalid_argument("scheme.divergence = \"" + name(scheme.ppe.divergence) +
                                "\" is not a difference form with a per-pair kernel");
  }
}

} // namespace isph2
