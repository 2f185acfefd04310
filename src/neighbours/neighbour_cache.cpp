#include "neighbours/neighbour_cache.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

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
  filter(points, radius * radius, out);
}

/// The candidates within radius (squared: the search's own test, (r_j - r_i)^2 < radius2), in
/// candidate order, in one pass: each thread filters a block of rows into its own buffer,
/// writing every candidate and advancing by the test's result (no branch to mispredict),
/// then copies its buffer to its place in the list.
void NeighbourCache::filter(std::span<const Vec2> points, double radius2, NeighbourList& out) {
  const std::size_t n = points.size();
  out.offsets.resize(n + 1);
  out.offsets[0] = 0;
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  buffers_.resize(static_cast<std::size_t>(threads));
  std::vector<std::size_t> base(static_cast<std::size_t>(threads) + 1, 0);
  const auto block = [n, threads](int t) {
    return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(threads);
  };
#pragma omp parallel num_threads(threads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    std::vector<std::uint32_t>& buffer = buffers_[static_cast<std::size_t>(t)];
    const std::size_t from = block(t), to = block(t + 1);
    // At most every candidate of the block passes.
    const std::size_t most = candidates_.offsets[to] - candidates_.offsets[from];
    if (buffer.size() < most)
      buffer.resize(most);
    std::size_t used = 0;
    for (std::size_t i = from; i < to; ++i) {
      const Vec2 ri = points[i];
      for (std::uint32_t j : candidates_.row(i)) {
        buffer[used] = j;
        used += (points[j] - ri).squaredNorm() < radius2;
      }
      out.offsets[i + 1] = used; // local count, made global below
    }
    base[static_cast<std::size_t>(t) + 1] = used;
#pragma omp barrier
#pragma omp single
    {
      for (int u = 0; u < threads; ++u)
        base[static_cast<std::size_t>(u) + 1] += base[static_cast<std::size_t>(u)];
      out.indices.resize(base[static_cast<std::size_t>(threads)]);
    } // (implicit barrier)
    const std::size_t offset = base[static_cast<std::size_t>(t)];
    for (std::size_t i = from; i < to; ++i)
      out.offsets[i + 1] += offset;
    std::copy(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(used),
              out.indices.begin() + static_cast<std::ptrdiff_t>(offset));
  }
}

} // namespace isph2
