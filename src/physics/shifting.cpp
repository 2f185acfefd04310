#include "physics/shifting.hpp"

#include "operators/basic_operators.hpp"
#include "physics/wall_guard.hpp"
#include "surface/free_surface.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace isph2 {
namespace {

bool nearSurface(const Geometry& g, std::span<const std::uint8_t> free_surface, std::size_t i) {
  if (free_surface[i])
    return true;
  for (std::uint32_t j : g.neighbours.row(i))
    if (free_surface[j])
      return true;
  return false;
}

Vec2 fickianShift(const Geometry& g, std::size_t i, double w_dx) {
  Vec2 sum = Vec2::Zero();
  for (std::size_t k = g.neighbours.offsets[i]; k < g.neighbours.offsets[i + 1]; ++k) {
    const double ratio = g.w_ij[k] / w_dx;
    const double r2 = ratio * ratio;
    sum += g.volume[g.neighbours.indices[k]] * (1.0 + 0.2 * r2 * r2) * g.grad_w[k];
  }
  return -sum;
}

/// phi_i + grad phi_i . dr_i, limited to the range of phi over i and its fluid neighbours.
/// In splashes and thin sheets the velocity varies by metres per second over one spacing
/// and the corrected gradient of a nearly singular L_i is large, so the unlimited carry can
/// make values that no neighbour has. Limited, a shift only interpolates between
/// neighbouring values (a safeguard; its effect alone was not measured).
double carried(const Geometry& g, std::span<const Kind> kind, std::span<const double> phi,
               const Vec2& grad, std::size_t i, const Vec2& dr) {
  double lo = phi[i], hi = phi[i];
  for (std::uint32_t j : g.neighbours.row(i))
    if (kind[j] == Kind::Fluid) {
      lo = std::min(lo, phi[j]);
      hi = std::max(hi, phi[j]);
    }
  return std::clamp(phi[i] + grad.dot(dr), lo, hi);
}

} // namespace

ShiftReport shiftParticles(const Geometry& g, const ShiftingSettings& s, double dx, double dt,
                           double w_dx, std::span<const Kind> kind,
                           std::span<const std::uint8_t> free_surface,
                           std::span<const Vec2> wall_normal, std::span<Vec2> position,
                           std::span<Vec2> velocity, std::span<double> pressure) {
  const std::size_t n = g.particleCount();
  std::vector<Vec2> dr(n, Vec2::Zero());
  std::size_t capped = 0;
#pragma omp parallel for schedule(static) reduction(+ : capped)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    const double D = s.coefficient * g.h * std::max(velocity[i].norm(), s.reference_speed) * dt;
    Vec2 d = D * fickianShift(g, static_cast<std::size_t>(i), w_dx);
    if (nearSurface(g, free_surface, static_cast<std::size_t>(i))) {
      const Vec2 normal = surfaceNormal(g, static_cast<std::size_t>(i));
      d -= normal * normal.dot(d);
    }
    const double limit = s.max_fraction * dx, length = d.norm();
    if (length > limit) {
      d *= limit / length;
      ++capped;
    }
    dr[i] = d;
  }
  // The Fickian shift pushes away from crowded places; on a compressed layer above a floor
  // that is into the floor, where nothing else stops it.
  if (!wall_normal.empty())
    removeWallApproach(g, kind, wall_normal, dx, dr);
  // Carried fields follow the shift to first order (corrected gradients at the old places),
  // limited to their neighbourhood's range.
  std::vector<double> vx(n), vy(n);
  for (std::size_t i = 0; i < n; ++i) {
    vx[i] = velocity[i].x();
    vy[i] = velocity[i].y();
  }
  const std::vector<double> p(pressure.begin(), pressure.end());
  const auto gvx = gradientCorrected(g, vx), gvy = gradientCorrected(g, vy);
  const auto gp = gradientCorrected(g, p);
  ShiftReport report;
  report.capped = capped;
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::Fluid || dr[i].isZero())
      continue;
    position[i] += dr[i];
    velocity[i] =
        Vec2(carried(g, kind, vx, gvx[i], i, dr[i]), carried(g, kind, vy, gvy[i], i, dr[i]));
    if (!free_surface[i]) // the surface keeps its Dirichlet p = 0
      pressure[i] = carried(g, kind, p, gp[i], i, dr[i]);
    ++report.shifted;
    report.max_shift = std::max(report.max_shift, dr[i].norm());
  }
  return report;
}

} // namespace isph2
