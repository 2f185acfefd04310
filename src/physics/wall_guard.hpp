// The kinematic last resort that keeps fluid particles out of fixed walls.
#pragma once

#include "operators/geometry.hpp"

#include <span>
#include <utility>
#include <vector>

namespace isph2 {

/// Removes from `vectors[i]` (a velocity or a displacement of fluid particle i) its component
/// into a wall when i is closer than `gap_fraction` spacings (default 1) to a wall particle j
/// along j's outward normal (and within half a spacing of it sideways). At rest, fluid sits one
/// spacing from the wall layer, so with 1 only particles that have already come closer are
/// held; 0.5 lets fluid come up to the wall's face, 0 holds nothing.
/// Pistons count as walls. `wall_normal` is per particle (outward unit normal at wall and
/// piston particles); with `wall_velocity` (per particle) the approach is measured relative
/// to the wall particle's velocity (a moving piston), without it relative to rest. Returns
/// how many vectors were changed. With `removed`, appends each (particle, normal) whose
/// component was removed, in order: the guard's linearisation about this state (the
/// projection probe applies the same removals to a perturbation).
std::size_t removeWallApproach(const Geometry& g, std::span<const Kind> kind,
                               std::span<const Vec2> wall_normal, double dx,
                               std::span<Vec2> vectors, std::span<const Vec2> wall_velocity = {},
                               std::vector<std::pair<std::uint32_t, Vec2>>* removed = nullptr,
                               double gap_fraction = 1.0);

} // namespace isph2
