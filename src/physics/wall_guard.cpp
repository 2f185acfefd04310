#include "physics/wall_guard.hpp"

namespace isph2 {

std::size_t removeWallApproach(const Geometry& g, std::span<const Kind> kind,
                               std::span<const Vec2> wall_normal, double dx,
                               std::span<Vec2> vectors, std::span<const Vec2> wall_velocity,
                               std::vector<std::pair<std::uint32_t, Vec2>>* removed,
                               double gap_fraction) {
  const auto& nl = g.neighbours;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < g.particleCount(); ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      const std::uint32_t j = nl.indices[k];
      if (kind[j] != Kind::Wall && kind[j] != Kind::Piston)
        continue;
      const Vec2& n = wall_normal[j];
      // r_ij = r_j - r_i and n points out of the fluid: (r_i - r_j) . n < 0 inside, so the
      // distance of i from the wall particle, measured inwards, is r_ij . n.
      const double gap = g.r_ij[k].dot(n);
      const double sideways = (g.r_ij[k] - gap * n).norm();
      const double into =
          (wall_velocity.empty() ? vectors[i] : Vec2(vectors[i] - wall_velocity[j])).dot(n);
      if (gap < gap_fraction * dx && sideways < 0.5 * dx && into > 0.0) {
        vectors[i] -= into * n;
        ++changed;
        if (removed)
          removed->emplace_back(static_cast<std::uint32_t>(i), n);
      }
    }
  }
  return changed;
}

} // namespace isph2
