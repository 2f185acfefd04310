// Periodic boundaries of a box: minimum-image pair vectors and wrapping of positions.
#pragma once

#include "particles/particle_set.hpp"

#include <cmath>

namespace isph2 {

/// Periodic directions of a box [lo, hi].
struct Periodicity {
  bool x = false;
  bool y = false;
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
  bool any() const { return x || y; }
  /// r_ij under the minimum-image convention.
  Vec2 minimumImage(Vec2 d) const {
    if (x) {
      const double L = hi.x() - lo.x();
      d.x() -= L * std::round(d.x() / L);
    }
    if (y) {
      const double L = hi.y() - lo.y();
      d.y() -= L * std::round(d.y() / L);
    }
    return d;
  }
  /// A position wrapped back into the box.
  Vec2 wrap(Vec2 r) const {
    if (x)
      r.x() = lo.x() + std::fmod(std::fmod(r.x() - lo.x(), hi.x() - lo.x()) + (hi.x() - lo.x()),
                                 hi.x() - lo.x());
    if (y)
      r.y() = lo.y() + std::fmod(std::fmod(r.y() - lo.y(), hi.y() - lo.y()) + (hi.y() - lo.y()),
                                 hi.y() - lo.y());
    return r;
  }
};

} // namespace isph2
