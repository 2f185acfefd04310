#include "operators/geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace isph2 {

void GeometrySettings::validate() const {
  if (!(min_L_condition >= 0.0 && min_L_condition < 1.0))
    throw std::invalid_argument("geometry: min_L_condition = " + std::to_string(min_L_condition) +
                                " must be in [0, 1)");
}

Eigen::Vector2d symmetricEigenvalues(const Eigen::Matrix2d& m) {
  const double a = m(0, 0), d = m(1, 1), b = 0.5 * (m(0, 1) + m(1, 0));
  const double mean = 0.5 * (a + d);
  const double radius = std::hypot(0.5 * (a - d), b);
  return {mean - radius, mean + radius};
}

namespace {

void checkInputs(std::span<const Vec2> positions, std::span<const double> volume,
                 const NeighbourList& neighbours) {
  if (volume.size() != positions.size())
    throw std::invalid_argument("geometry: " + std::to_string(volume.size()) + " volumes for " +
                                std::to_string(positions.size()) + " particles");
  if (neighbours.particleCount() != positions.size())
    throw std::invalid_argument("geometry: neighbour list is for " +
                                std::to_string(neighbours.particleCount()) + " particles, not " +
                                std::to_string(positions.size()));
  for (std::size_t i = 0; i < volume.size(); ++i)
    if (!(volume[i] > 0.0) || !std::isfinite(volume[i]))
      throw std::invalid_argument("geometry: particle " + std::to_string(i) + " has volume " +
                                  std::to_string(volume[i]) + " (must be positive and finite)");
}

/// Per-pair kernel values and gradients; the kernel type is fixed for the whole loop.
template <class K>
void computePairs(std::span<const Vec2> positions, const K& kernel, Geometry& g) {
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto& nl = g.neighbours;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const Vec2 rij = g.periodic.minimumImage(positions[nl.indices[k]] - positions[i]);
      const double r = rij.norm();
      g.r_ij[k] = rij;
      g.w_ij[k] = kernel.w(r);
      // Coincident points: the direction is undefined and the kernel slope is zero there.
      g.grad_w[k] = r > 0.0 ? Vec2(-kernel.dwdr(r) / r * rij) : Vec2::Zero();
    }
  }
}

/// L_i, its inverse (or the documented fallback), det L_i, lambda_min, corrected gradients.
void computeMomentMatrices(const GeometrySettings& settings, Geometry& g) {
  const auto n = static_cast<std::ptrdiff_t>(g.particleCount());
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto& nl = g.neighbours;
    Eigen::Matrix2d L = Eigen::Matrix2d::Zero();
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      L += g.volume[nl.indices[k]] * g.grad_w[k] * g.r_ij[k].transpose();
    const Eigen::Vector2d eig = symmetricEigenvalues(L);
    const bool singular = !(eig[1] > 1e-12) || eig[0] <= settings.min_L_condition * eig[1];
    g.L[i] = L;
    g.det_L[i] = L.determinant();
    g.lambda_min[i] = eig[0];
    g.L_inv[i] = singular ? Eigen::Matrix2d::Identity() : Eigen::Matrix2d(L.inverse());
    g.L_fallback[i] = singular ? 1 : 0;
    fallbacks += singular ? 1 : 0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      g.grad_w_corrected[k] = g.L_inv[i] * g.grad_w[k];
  }
  g.L_fallback_count = fallbacks;
}

} // namespace

void rebuildGeometry(Geometry& g, std::span<const Vec2> positions, std::span<const double> volume,
                     NeighbourList neighbours, const Kernel& kernel,
                     const GeometrySettings& settings, const Periodicity& periodic) {
  settings.validate();
  checkInputs(positions, volume, neighbours);
  g.neighbours = std::move(neighbours);
  g.periodic = periodic;
  g.h = std::visit([](const auto& k) { return k.h(); }, kernel);
  g.support = kernelSupport(kernel);
  const std::size_t n = positions.size(), pairs = g.neighbours.pairCount();
  g.volume.assign(volume.begin(), volume.end());
  g.r_ij.resize(pairs);
  g.w_ij.resize(pairs);
  g.grad_w.resize(pairs);
  g.grad_w_corrected.resize(pairs);
  g.L.resize(n);
  g.L_inv.resize(n);
  g.det_L.resize(n);
  g.lambda_min.resize(n);
  g.L_fallback.resize(n);
  std::visit([&](const auto& k) { computePairs(positions, k, g); }, kernel);
  computeMomentMatrices(settings, g);
}

Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       NeighbourList neighbours, const Kernel& kernel,
                       const GeometrySettings& settings) {
  Geometry g;
  rebuildGeometry(g, positions, volume, std::move(neighbours), kernel, settings);
  return g;
}

Geometry buildGeometry(std::span<const Vec2> positions, std::span<const double> volume,
                       const Kernel& kernel, const GeometrySettings& settings) {
  return buildGeometry(positions, volume, findNeighbours(positions, kernelSupport(kernel)), kernel,
                       settings);
}

} // namespace isph2
