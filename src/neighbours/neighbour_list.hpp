// Fixed-radius neighbour search in 2D: a cell list (particles sorted by cell key) searched
// with OpenMP, and a brute-force reference for tests.
#pragma once

#include "neighbours/periodicity.hpp"
#include "particles/particle_set.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace isph2 {

/// Neighbours in compressed rows: the neighbours of i are
/// indices[offsets[i] .. offsets[i+1]), sorted ascending, never i itself.
/// A pair (i, j) is a neighbour when |r_j - r_i| < radius (strictly).
struct NeighbourList {
  std::vector<std::size_t> offsets{0};
  std::vector<std::uint32_t> indices;

  std::size_t particleCount() const { return offsets.size() - 1; }
  std::size_t pairCount() const { return indices.size(); }
  std::span<const std::uint32_t> row(std::size_t i) const {
    return {indices.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
};

/// Cell-list search. Throws std::invalid_argument for a radius that is not positive and
/// finite, a non-finite coordinate (naming the particle) or more than 2^32-1 points.
NeighbourList findNeighbours(std::span<const Vec2> points, double radius);

/// Periodic search: pairs across the periodic faces of the box are found as well (the
/// index is the original particle's). The box must be at least twice the radius wide.
NeighbourList findNeighbours(std::span<const Vec2> points, double radius,
                             const Periodicity& periodic);

/// The last phase of a search that OpenMP thread t of `threads` ran into its own buffer:
/// thread t holds the rows [from, to) in buffer[0, used) with list.offsets[i + 1] its local
/// running count. Makes the offsets global and copies the buffer to its place, each thread
/// its own, in row order. `base` is threads + 1 zeros shared by the team; every thread of the
/// parallel region must call it (it holds a barrier). list.offsets must have its size.
void joinThreadRows(NeighbourList& list, std::vector<std::size_t>& base, int t, int threads,
                    std::size_t from, std::size_t to, std::span<const std::uint32_t> buffer,
                    std::size_t used);

/// O(N^2) reference search with the same contract, for tests.
NeighbourList findNeighboursBruteForce(std::span<const Vec2> points, double radius);

} // namespace isph2
