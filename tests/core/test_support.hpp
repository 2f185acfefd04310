// Particle arrangements shared by the core tests.
#pragma once

#include "cases/case_definition.hpp"
#include "cases/scene_builder.hpp"
#include "operators/geometry.hpp"
#include "particles/particle_set.hpp"
#include "surface/free_surface.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace isph2::test {

/// The paper's rotating square, coarse: a 1 m square of fluid spinning at 1 rad/s about its
/// centre, no walls, no gravity, dt 1e-3 s, a +-2 m domain. Tests add what they vary.
inline CaseDefinition rotatingSquareCase(double dx) {
  CaseDefinition d;
  d.name = "rotating square test";
  d.dx = dx;
  d.fluid.push_back({Vec2(-0.5, -0.5), Vec2(1.0, 1.0)});
  d.domain_lo = Vec2(-2, -2);
  d.domain_hi = Vec2(2, 2);
  d.initial.velocity = InitialVelocity::RigidRotation;
  d.initial.omega = 1.0;
  d.time.dt = 1e-3;
  return d;
}

/// The paper's rotating square as its case file has it (a +-2.5 m domain, the series
/// pressure), moved off the lattice by up to +-disorder dx: the projection tests' square.
inline CaseDefinition freeRotatingSquareCase(double dx, double disorder) {
  CaseDefinition d = rotatingSquareCase(dx);
  d.domain_lo = Vec2(-2.5, -2.5);
  d.domain_hi = Vec2(2.5, 2.5);
  d.initial.pressure = InitialPressure::RotatingSquareSeries;
  d.initial.disorder = disorder;
  return d;
}

/// The composite (least-squares) PPE with a per-pair kernel (compatible or sbp), solved
/// directly, as docs/usage.md says to run it.
inline void useCompositeProjection(CaseDefinition& d, GradientKernel kernel) {
  d.scheme.ppe.laplacian = PpeLaplacian::Composite;
  d.scheme.gradient_kernel = kernel;
  d.scheme.solver.kind = LinearSolverKind::Cholmod;
}

/// A case's initial particles with their geometry and free-surface flags (every particle a
/// candidate): what a per-pair kernel is built from.
struct FrozenParticles {
  ParticleSet particles;
  Geometry geometry;
  SurfaceResult surface;
};

inline FrozenParticles freezeInitialParticles(const CaseDefinition& d) {
  FrozenParticles f{buildParticles(d), {}, {}};
  const Kernel kernel = makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx);
  f.geometry = buildGeometry(f.particles.position, f.particles.volume, kernel);
  std::vector<std::uint8_t> candidate(f.particles.size(), 1);
  f.surface = detectFreeSurface(f.geometry, d.scheme.surface, candidate);
  return f;
}

/// A unit box of fluid, periodic both ways (no surface, no wall: surface detection off).
inline CaseDefinition periodicBoxCase(double dx) {
  CaseDefinition d;
  d.name = "periodic box test";
  d.dx = dx;
  d.fluid.push_back({Vec2::Zero(), Vec2(1.0, 1.0)});
  d.periodic = Periodicity{true, true, Vec2::Zero(), Vec2(1.0, 1.0)};
  d.domain_lo = Vec2::Zero();
  d.domain_hi = Vec2(1.0, 1.0);
  d.scheme.surface.method = SurfaceMethod::None;
  return d;
}

/// Still water at rest in an open tank (walls at x = 0 and width, floor at y = 0, 0.4 m
/// high), hydrostatic pressure, gravity, dt 1e-3 s.
inline CaseDefinition hydrostaticTankCase(double dx, double width = 0.4, double depth = 0.25) {
  CaseDefinition d;
  d.name = "hydrostatic test";
  d.dx = dx;
  d.tank = Tank{width, 0.4};
  d.fluid.push_back({Vec2::Zero(), Vec2(width, depth)});
  d.domain_lo = Vec2(-0.1, -0.1);
  d.domain_hi = Vec2(width + 0.1, 0.8);
  d.physics.gravity = Vec2(0.0, -9.81);
  d.initial.pressure = InitialPressure::Hydrostatic;
  d.time.dt = 1e-3;
  return d;
}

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
    return c + gx * r.x() + gy * r.y() + 0.5 * (hxx * r.x() * r.x() + hyy * r.y() * r.y()) +
           hxy * r.x() * r.y();
  }
  Vec2 gradient(const Vec2& r) const {
    return {gx + hxx * r.x() + hxy * r.y(), gy + hyy * r.y() + hxy * r.x()};
  }
  double laplacian() const { return hxx + hyy; }
};

/// f at every point; T = Vec2 samples a vector field (f must then return a Vec2, not an
/// Eigen expression of its locals, which would dangle).
template <class T = double, class F>
std::vector<T> sample(const std::vector<Vec2>& points, F f) {
  std::vector<T> values(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    values[i] = f(points[i]);
  return values;
}

} // namespace isph2::test
