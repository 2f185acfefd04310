// Wave gauges from particles: free-surface elevation at a given x, the crest of a wave, and
// velocity probes.
//
// The free surface is where the kernel-interpolated fluid fraction
//   phi(r) = sum_fluid V_j w(|r - r_j|)
// crosses 0.5: phi is 1 inside the fluid and 0 outside, and at a flat surface of a filled
// lattice it is 0.5 half a spacing above the top row of particles, on the edge of the
// fluid's volume (the still-water level of a block of depth h is read as h). The elevation at
// x is the highest crossing found scanning down from above the highest fluid particle near x
// (a drop above the surface would count: the solitary waves here do not break).
#pragma once

#include "kernels/kernels.hpp"
#include "particles/particle_set.hpp"

#include <cstddef>
#include <vector>

namespace isph2 {

/// The fluid particles of a state, binned in columns of x for local queries.
class SurfaceProbe {
public:
  /// `spacing` is the particle spacing dx (the scan step and the column width).
  SurfaceProbe(const ParticleSet& particles, const Kernel& kernel, double spacing);

  /// Fluid fraction phi at r.
  double fluidFraction(const Vec2& r) const;
  /// y of the free surface above x (highest phi = 0.5 crossing, to 1e-6 dx); NaN where no
  /// fluid particle lies within the kernel support of x.
  double surfaceHeight(double x) const;
  /// Kernel-weighted (Shepard) mean fluid velocity at r; NaN where phi(r) < 0.5 (not in
  /// the water).
  Vec2 velocity(const Vec2& r) const;

private:
  template <class F>
  void forNear(const Vec2& r, F&& f) const;
  const ParticleSet& p_;
  Kernel kernel_;
  double support_, spacing_, x0_ = 0.0;
  std::vector<std::vector<std::uint32_t>> columns_; ///< fluid particles per column of width support
};

struct Crest {
  double x = 0.0;      ///< position of the highest surface point [m]
  double height = 0.0; ///< its surface height y [m]
};

/// The highest point of the surface between x_from and x_to, sampled every `step` and
/// refined by the parabola through the best sample and its neighbours. NaN height when no
/// sample finds fluid.
Crest findCrest(const SurfaceProbe& probe, double x_from, double x_to, double step);

} // namespace isph2
