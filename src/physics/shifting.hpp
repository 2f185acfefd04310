// Optimised particle shifting (OPS), Khayyer, Gotoh & Shimizu (2017), METHOD.md 3.5.
#pragma once

#include "operators/geometry.hpp"
#include "settings/scheme_settings.hpp"

#include <cstddef>
#include <span>

namespace isph2 {

struct ShiftReport {
  std::size_t shifted = 0; ///< fluid particles moved
  std::size_t capped = 0;  ///< shifts limited to max_fraction dx
  double max_shift = 0.0;  ///< largest |dr| [m]
};

/// Fickian shift dr_i = -D sum_j V_j [1 + 0.2 (w_ij / w(dx))^4] grad w_ij,
/// D = A h max(|v_i|, U_ref) dt, projected on the tangent (I - n n^T) at surface particles and
/// at fluid particles with a surface neighbour, capped at max_fraction dx. Velocity and
/// pressure are corrected by phi + grad phi . dr (corrected gradient), limited to the range of
/// phi over the particle and its fluid neighbours. With `wall_normal` (per particle, empty when
/// there are no walls) a shift never takes fluid closer than one spacing further into a wall.
/// `g` is the geometry of the current positions.
ShiftReport shiftParticles(const Geometry& g, const ShiftingSettings& settings, double dx,
                           double dt, double w_dx, std::span<const Kind> kind,
                           std::span<const std::uint8_t> free_surface,
                           std::span<const Vec2> wall_normal, std::span<Vec2> position,
                           std::span<Vec2> velocity, std::span<double> pressure);

} // namespace isph2
