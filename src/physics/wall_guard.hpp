// The kinematic last resort that keeps fluid particles out of fixed walls.
#pragma once

#include "operators/geometry.hpp"

#include <span>

namespace isph2 {

/// Removes from `vectors[i]` (a velocity or a displacement of fluid particle i) its component
/// into a wall when i is closer than one spacing to a wall particle j along j's outward
/// normal (and within half a spacing of it sideways). At rest, fluid sits one spacing from
/// the wall layer, so only particles that have already come too close are held.
/// `wall_normal` is per particle (outward unit normal at wall particles); returns how many
/// vectors were changed.
std::size_t removeWallApproach(const Geometry& g, std::span<const Kind> kind,
                               std::span<const Vec2> wall_normal, double dx,
                               std::span<Vec2> vectors);

} // namespace isph2
