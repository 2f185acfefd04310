// Particle arrangements shared by the core tests.
#pragma once

#include "particles/particle_set.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace isph2::test {

/// nx x ny lattice with spacing dx, lower-left particle at (dx/2, dx/2), each coordinate
/// perturbed uniformly in [-perturbation, perturbation] * dx (fixed seed: reproducible).
inline std::vector<Vec2> lattice(int nx, int ny, double dx, double perturbation = 0.0,
                                 std::uint32_t seed = 12345) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-perturbation, perturbation);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      points.emplace_back((ix + 0.5 + u(rng)) * dx, (iy + 0.5 + u(rng)) * dx);
  return points;
}

/// A quadratic field and its exact derivatives.
struct Quadratic {
  double c = 0.3, gx = 2.0, gy = -3.0, hxx = 1.4, hyy = 0.8, hxy = -1.1;
  double operator()(const Vec2& r) const {
    return c + gx * r.x() + gy * r.y() +
           0.5 * (hxx * r.x() * r.x() + hyy * r.y() * r.y()) + hxy * r.x() * r.y();
  }
  Vec2 gradient(const Vec2& r) const {
    return {gx + hxx * r.x() + hxy * r.y(), gy + hyy * r.y() + hxy * r.x()};
  }
  double laplacian() const { return hxx + hyy; }
};

template <class F>
std::vector<double> sample(const std::vector<Vec2>& points, F f) {
  std::vector<double> values(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    values[i] = f(points[i]);
  return values;
}

} // namespace isph2::test
