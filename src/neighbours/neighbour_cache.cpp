#include "neighbours/neighbour_cache.hpp"

#include <stdexcept>
#include <string>

namespace isph2 {

NeighbourCache::NeighbourCache(double skin) : skin_(skin) {
  if (!(skin > 0.0 && skin < 10.0))
    throw std::invalid_argument("neighbour cache: skin " + std::to_string(skin) +
                                " must be in (0, 10)");
}

/// A pair closer than radius now was closer than radius + 2 d_max at the reference
/// positions; d_max < 0.49 skin radius keeps that strictly inside the candidates' radius.
bool NeighbourCache::stillValid(std::span<const Vec2> points, double radius) const {
  if (radius != radius_ || points.size() != reference_.size())
    return false;
  const double limit = 0.49 * skin_ * radius, limit2 = limit * limit;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 d = points[i] - reference_[i];
    if (!(d.squaredNorm() < limit2)) // also false for a non-finite point: search reports it
      return false;
  }
  return true;
}

void NeighbourCache::find(std::span<const Vec2> points, double radius, const Periodicity& periodic,
                          NeighbourList& out) {
  ++requests_;
  if (periodic.any()) {
    ++searches_;
    out = findNeighbours(points, radius, periodic);
    return;
  }
  if (!stillValid(points, radius)) {
    candidates_ = findNeighbours(points, radius * (1.0 + skin_));
    reference_.assign(points.begin(), points.end());
    radius_ = radius;
    ++searches_;
  }
  // Filtered with the search's own test, (r_j - r_i)^2 < radius^2, in candidate order.
  const double radius2 = radius * radius;
  const auto n = static_cast<std::ptrdiff_t>(points.size());
  out.offsets.resize(points.size() + 1);
  out.offsets[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    for (std::uint32_t j : candidates_.row(static_cast<std::size_t>(i)))
      count += (points[j] - points[i]).squaredNorm() < radius2;
    out.offsets[i + 1] = count;
  }
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out.offsets[i + 1] += out.offsets[i];
  out.indices.resize(out.offsets[points.size()]);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t k = out.offsets[i];
    for (std::uint32_t j : candidates_.row(static_cast<std::size_t>(i)))
      if ((points[j] - points[i]).squaredNorm() < radius2)
        out.indices[k++] = j;
  }
}

} // namespace isph2
