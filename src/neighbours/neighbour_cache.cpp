#include "neighbours/neighbour_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace isph2 {

NeighbourCache::NeighbourCache(double skin) : max_skin_(skin), skin_(skin) {
  if (!(skin > 0.0 && skin < 10.0))
    throw std::invalid_argument("neighbour cache: skin " + std::to_string(skin) +
                                " must be in (0, 10)");
}

/// The largest move of a point since the search, as a fraction of the radius; infinite when
/// the candidates are for another radius or point count, or a point is not finite (the
/// search then reports it).
double NeighbourCache::largestMove(std::span<const Vec2> points, double radius) const {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (radius != radius_ || points.size() != reference_.size())
    return never;
  double largest2 = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d2 = (points[i] - reference_[i]).squaredNorm();
    if (!(d2 <= largest2)) // also true for NaN
      largest2 = std::isfinite(d2) ? d2 : never;
  }
  return std::sqrt(largest2) / radius;
}

/// A pair closer than radius now was closer than radius + 2 d_max at the reference
/// positions; d_max < 0.49 skin radius keeps that strictly inside the candidates' radius.
///
/// The skin of a new search follows the flow. Where a search serves many requests (a slow
/// flow) it stays at the largest skin. Where the flow outgrows any skin between two
/// requests (the advection of a fast flow: at the dam break's surge a particle moves 0.2-0.6
/// of the support per step, so every step searches), a large skin only makes that search
/// and every filter dearer (candidates grow as (1 + skin)^2); what it can still save is the
/// search of the next, shorter hop (r* to the next step's r^n: the pressure correction and
/// the shift). So the new skin covers twice the largest move the old candidates served (or,
/// when they served none, the move that outgrew them), within [0.05, largest skin]. The
/// lists are the exact ones whatever the skin: results do not change by a bit.
void NeighbourCache::find(std::span<const Vec2> points, double radius, const Periodicity& periodic,
                          NeighbourList& out) {
  ++requests_;
  if (periodic.any()) {
    ++searches_;
    out = findNeighbours(points, radius, periodic);
    return;
  }
  const double moved = largestMove(points, radius);
  if (moved < 0.49 * skin_) {
    served_move_ = std::max(served_move_, moved);
    ++served_;
  } else {
    if (std::isfinite(moved)) {
      const double cover = served_ > 0 ? served_move_ : moved;
      skin_ = std::clamp(2.0 * cover / 0.49, std::min(min_skin, max_skin_), max_skin_);
    } else {
      skin_ = max_skin_; // a new radius or particle count: nothing known of the flow
    }
    candidates_ = findNeighbours(points, radius * (1.0 + skin_));
    reference_.assign(points.begin(), points.end());
    radius_ = radius;
    served_ = 0;
    served_move_ = 0.0;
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
    joinThreadRows(out, base, t, threads, from, to, buffer, used);
  }
}

} // namespace isph2
