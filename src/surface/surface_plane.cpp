#include "surface/surface_plane.hpp"

#include <Eigen/Eigenvalues>

#include <variant>

namespace isph2 {
namespace {

bool surfaceFluid(std::span<const Kind> kind, std::span<const std::uint8_t> free_surface,
                  std::size_t j) {
  return kind[j] == Kind::Fluid && free_surface[j];
}

SurfacePlane planeAt(const Geometry& g, std::span<const Kind> kind,
                     std::span<const std::uint8_t> free_surface, const Vec2& own, std::size_t i,
                     double w0) {
  const auto& nl = g.neighbours;
  // Weighted centroid of i (at the origin) and its surface neighbours, relative to i.
  double weight = w0;
  Vec2 centroid = Vec2::Zero();
  std::size_t points = 1;
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
    if (surfaceFluid(kind, free_surface, nl.indices[k])) {
      centroid += g.w_ij[k] * g.r_ij[k];
      weight += g.w_ij[k];
      ++points;
    }
  SurfacePlane plane;
  if (points < 2)
    return plane;
  centroid /= weight;
  Eigen::Matrix2d spread = w0 * centroid * centroid.transpose();
  for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
    if (surfaceFluid(kind, free_surface, nl.indices[k])) {
      const Vec2 e = g.r_ij[k] - centroid;
      spread += g.w_ij[k] * e * e.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(1) > 0.0) || own.isZero())
    return plane;
  Vec2 n = eigen.eigenvectors().col(0); // least spread: across the line
  if (n.dot(own) < 0.0)
    n = -n;
  plane.valid = true;
  plane.normal = n;
  plane.height = n.dot(centroid);
  return plane;
}

} // namespace

std::vector<SurfacePlane> localSurfacePlanes(const Geometry& g, const Kernel& kernel,
                                             std::span<const Kind> kind,
                                             std::span<const std::uint8_t> free_surface,
                                             std::span<const Vec2> normal) {
  const std::size_t n = g.particleCount();
  const double w0 = std::visit([](const auto& k) { return k.w(0.0); }, kernel);
  std::vector<SurfacePlane> planes(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i)
    if (surfaceFluid(kind, free_surface, static_cast<std::size_t>(i)))
      planes[static_cast<std::size_t>(i)] =
          planeAt(g, kind, free_surface, normal[static_cast<std::size_t>(i)],
                  static_cast<std::size_t>(i), w0);
  return planes;
}

} // namespace isph2
