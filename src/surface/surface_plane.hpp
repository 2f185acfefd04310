// The free surface as a line through the surface particles near each of them: where the
// pressure's zero lies when surface particles are not taken to be on it (the extrapolated
// surface pressure, pressure/ppe.hpp).
#pragma once

#include "operators/geometry.hpp"
#include "particles/particle_set.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace isph2 {

/// The local surface seen from one free-surface particle: the weighted least-squares line
/// through it and its free-surface fluid neighbours (weights w_ij, w(0) for itself).
struct SurfacePlane {
  bool valid = false;         ///< false: no surface neighbour, or no line through them
  Vec2 normal = Vec2::Zero(); ///< unit, outward (on the side of the particle's own normal)
  double height = 0.0;        ///< of the line above the particle, along `normal` [m]
};

/// One entry per particle; valid only at free-surface fluid particles that have at least one
/// free-surface fluid neighbour. The line's normal is the direction of least spread of the
/// points (so walls and the fluid below do not tilt it, unlike the kernel-sum normal next to
/// a wall), oriented like the detector's normal (`normal`: SurfaceResult::normal, the
/// kernel-sum normal at surface particles).
std::vector<SurfacePlane> localSurfacePlanes(const Geometry& g, const Kernel& kernel,
                                             std::span<const Kind> kind,
                                             std::span<const std::uint8_t> free_surface,
                                             std::span<const Vec2> normal);

} // namespace isph2
