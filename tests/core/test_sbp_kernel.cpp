// The summation-by-parts kernel (operators/sbp_kernel): G exact for linear pressures at every
// fluid particle, its adjoint divergence -W^-1 G^T W exact for linear velocities at every
// pressure unknown, from a change of the corrected kernel that stays of its size; with the
// composite PPE the projection is then W-orthogonal and consistent (docs/projection_stability.md).
#include "cases/scene_builder.hpp"
#include "operators/basic_operators.hpp"
#include "operators/sbp_kernel.hpp"
#include "solver/projection_probe.hpp"
#include "solver/simulation.hpp"
#include "surface/free_surface.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace isph2;

namespace {

/// (D v)_k = -(1/V_k) sum_i V_i G_ik . v_i over the fluid rows i, G_ik the matrix entries of
/// the difference form with kernel K (pair entries V_k K_ik, diagonal -sum_j V_j K_ij).
std::vector<double> adjointDivergence(const Geometry& g, std::span<const Kind> kind,
                                      std::span<const Vec2> K, std::span<const Vec2> v) {
  const auto& nl = g.neighbours;
  std::vector<double> d(g.particleCount(), 0.0);
  for (std::size_t i = 0; i < g.particleCount(); ++i) {
    if (kind[i] != Kind::Fluid)
      continue;
    for (std::size_t p = nl.offsets[i]; p < nl.offsets[i + 1]; ++p) {
      const std::uint32_t k = nl.indices[p];
      const Vec2 entry = g.volume[k] * K[p];
      d[k] -= g.volume[i] * entry.dot(v[i]);
      d[i] += g.volume[i] * entry.dot(v[i]); // the diagonal's share
    }
  }
  for (std::size_t k = 0; k < d.size(); ++k)
    d[k] /= g.volume[k];
  return d;
}

} // namespace

TEST_CASE("sbp kernel: exact for linear fields in G and in its adjoint divergence on a "
          "disordered square with a free surface, from a change of the kernel's own size",
          "[projection]") {
  const test::FrozenParticles f =
      test::freezeInitialParticles(test::freeRotatingSquareCase(0.05, 0.25));
  const ParticleSet& p = f.particles;
  const Geometry& g = f.geometry;
  const SurfaceResult& surface = f.surface;
  CompatibleKernel c;
  buildSbpKernel(g, p.kind, surface.free_surface, c);
  INFO("row error " << c.consistency_error << ", column error " << c.sum_error);
  CHECK(c.consistency_error < 1e-9);
  CHECK(c.sum_error < 1e-9);
  std::vector<double> phi(p.size());
  std::vector<Vec2> uniform(p.size(), Vec2(0.3, -0.7)), linear(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    phi[i] = 2.0 * p.position[i].x() - 3.0 * p.position[i].y() + 1.0;
    linear[i] = Vec2(0.5 * p.position[i].x() + 2.0 * p.position[i].y(), p.position[i].x() + 1.5);
  }
  const std::vector<Vec2> grad = gradientWithKernel(g, phi, c.K);
  const std::vector<double> div_u = adjointDivergence(g, p.kind, c.K, uniform);
  const std::vector<double> div_l = adjointDivergence(g, p.kind, c.K, linear);
  // The corrected kernel's own adjoint fails near the surface (the reason for the change).
  const std::vector<double> div_0 = adjointDivergence(g, p.kind, g.grad_w_corrected, uniform);
  double grad_error = 0.0, div_error = 0.0, corrected_div_error = 0.0;
  std::size_t unknowns = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    grad_error = std::max(grad_error, (grad[i] - Vec2(2.0, -3.0)).norm());
    if (surface.free_surface[i])
      continue;
    ++unknowns;
    div_error = std::max({div_error, std::abs(div_u[i]), std::abs(div_l[i] - 0.5)});
    corrected_div_error = std::max(corrected_div_error, std::abs(div_0[i]));
  }
  INFO(unknowns << " unknowns; corrected kernel's adjoint of a uniform flow "
                << corrected_div_error);
  CHECK(grad_error < 1e-8);
  CHECK(div_error < 1e-8);
  CHECK(corrected_div_error > 1.0);
  // Locality: the largest entry within 1.5 times the corrected kernel's (the compatible
  // kernel's corrections were 10-40 times the kernel they correct).
  double largest = 0.0, largest_corrected = 0.0;
  for (std::size_t a = 0; a < c.K.size(); ++a) {
    largest = std::max(largest, c.K[a].norm());
    largest_corrected = std::max(largest_corrected, g.grad_w_corrected[a].norm());
  }
  INFO("largest |K| " << largest << " against the corrected kernel's " << largest_corrected);
  CHECK(largest < 1.5 * largest_corrected);
}

TEST_CASE("composite projection with the sbp kernel on the disordered square: radius 1, "
          "idempotent, rigid motions kept",
          "[projection]") {
  CaseDefinition d = test::freeRotatingSquareCase(0.05, 0.25);
  test::useCompositeProjection(d, GradientKernel::Sbp);
  Simulation sim(d, buildParticles(d));
  const ProjectionProbe probe(sim.freezeProjection());
  const SpectrumReport r = projectionSpectrum(probe, 1, 2000);
  const ProjectionQuality q = projectionQuality(probe);
  INFO("radius " << r.radius << " (" << r.method << "), |P| " << r.norm2 << ", idempotence "
                 << q.idempotence << ", uniform " << q.uniform_change << ", rotation "
                 << q.rotation_change);
  CHECK(r.radius <= 1.0 + 1e-9);
  CHECK(r.above_one == 0);
  CHECK(r.norm2 <= 1.0 + 1e-9);
  // What is left of idempotence is the composite's Morris penalty (eps 1e-6); the paper's 0.1.
  CHECK(q.idempotence < 1e-4);
  CHECK(q.uniform_change < 1e-9);
  CHECK(q.rotation_change < 1e-9);
}

TEST_CASE("lattice still water stays at rest with the sbp kernel and the composite PPE",
          "[projection]") {
  CaseDefinition d = test::hydrostaticTankCase(0.025);
  test::useCompositeProjection(d, GradientKernel::Sbp);
  Simulation sim(d, buildParticles(d));
  double speed = 0.0;
  for (int s = 0; s < 300; ++s)
    speed = sim.step().max_speed;
  CHECK(speed < 1e-6);
}

TEST_CASE("the disordered square keeps its kinetic energy over 500 steps with the sbp kernel "
          "and the composite PPE, where the paper's projection gains unless the default noise "
          "damping holds it",
          "[projection]") {
  auto energyChange = [](CaseDefinition d) {
    Simulation sim(d, buildParticles(d));
    double ke0 = 0.0, ke = 0.0;
    for (int s = 0; s < 500; ++s) {
      ke = sim.step().kinetic_energy;
      if (s == 0)
        ke0 = ke;
    }
    return ke / ke0 - 1.0;
  };
  CaseDefinition d =
      test::freeRotatingSquareCase(0.1, 0.25); // 10 across: the stability matrix's base row
  const double damped = energyChange(d);       // the I-SPH(2) default: biharmonic damping, 4 1/s
  d.scheme.noise_damping = 0.0;                // the projections alone from here on
  const double paper = energyChange(d);
  test::useCompositeProjection(d, GradientKernel::Sbp);
  const double sbp = energyChange(d);
  INFO("kinetic energy change over 500 steps of 1e-3 s: paper " << paper << ", sbp " << sbp
                                                                << ", paper + damping " << damped);
  CHECK(paper > 0.005); // measured +1.6 % by 0.5 s
  CHECK(sbp <= 0.0);    // W-orthogonal: the projection never adds energy here
  CHECK(sbp > -0.002);  // and consistent: a rigid rotation is not damped away
  CHECK(damped <= 0.0); // measured -0.22 %: the damping takes out what the projection pumps in
  CHECK(damped > -0.005);
}
