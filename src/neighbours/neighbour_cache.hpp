// A Verlet list over the cell-list search: candidates within (1 + skin) radius of reference
// positions, searched again only when some point has moved by more than (almost) half the
// skin since. The two searches of a viscous step (at r^n and r*) and the steps of a slow
// flow then share one cell-list search; each request filters the candidates to the exact
// list, the same pairs in the same order as findNeighbours (results do not change by a bit).
// The skin of each new search follows the moves seen (neighbour_cache.cpp, find): the
// largest skin in a slow flow, less where the flow outgrows any skin between requests.
#pragma once

#include "neighbours/neighbour_list.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace isph2 {

class NeighbourCache {
public:
  /// skin: the candidates' largest extra radius as a fraction of the search radius.
  explicit NeighbourCache(double skin = 0.3);

  /// The smallest skin a search chooses (a fraction of the radius).
  static constexpr double min_skin = 0.05;

  /// The neighbour list of `points` within `radius` into `out` (its storage is reused).
  /// Periodic boxes are searched afresh every time (the images' rounding would differ).
  void find(std::span<const Vec2> points, double radius, const Periodicity& periodic,
            NeighbourList& out);

  std::size_t searches() const { return searches_; } ///< cell-list searches so far
  std::size_t requests() const { return requests_; }
  double skin() const { return skin_; } ///< of the candidates held (the last search's)

private:
  double largestMove(std::span<const Vec2> points, double radius) const;
  void filter(std::span<const Vec2> points, double radius2, NeighbourList& out);

  double max_skin_;
  double skin_; ///< of the candidates held
  double radius_ = 0.0;
  std::size_t served_ = 0;   ///< requests the candidates served after their search
  double served_move_ = 0.0; ///< the largest move among them, a fraction of the radius
  NeighbourList candidates_;
  std::vector<Vec2> reference_;
  std::vector<std::vector<std::uint32_t>> buffers_; ///< per thread, for filter()
  std::size_t searches_ = 0, requests_ = 0;
};

} // namespace isph2
