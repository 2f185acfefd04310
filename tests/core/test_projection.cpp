// The projection's stability and consistency at a frozen configuration (solver/projection_probe,
// operators/compatible_kernel, pressure/composite_ppe; docs/projection_stability.md). What
// these frozen-configuration properties do not give, a stable time loop, is in that page.
#include "cases/scene_builder.hpp"
#include "operators/basic_operators.hpp"
#include "operators/compatible_kernel.hpp"
#include "solver/projection_probe.hpp"
#include "solver/simulation.hpp"
#include "surface/free_surface.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace isph2;

namespace {

/// The Taylor-Green vortex (U = 1 m/s, Re 100) in the periodic unit box, disorder 0.25 dx.
CaseDefinition taylorGreenBox(double dx) {
  CaseDefinition d = test::periodicBoxCase(dx);
  d.initial.velocity = InitialVelocity::TaylorGreen;
  d.initial.pressure = InitialPressure::TaylorGreen;
  d.initial.speed = 1.0;
  d.initial.disorder = 0.25;
  d.physics.kinematic_viscosity = 0.01;
  d.time.dt = 2e-3;
  return d;
}

/// Kinetic energy after 20 steps over that after the first; every step must not throw.
double kineticEnergyDecay(const CaseDefinition& d) {
  Simulation sim(d, buildParticles(d));
  double ke1 = 0.0, ke = 0.0;
  for (int s = 0; s < 20; ++s) {
    REQUIRE_NOTHROW(ke = sim.step().kinetic_energy);
    if (s == 0)
      ke1 = ke;
  }
  return ke / ke1;
}

ProjectionProbe probeAtStart(const CaseDefinition& d) {
  Simulation sim(d, buildParticles(d));
  return ProjectionProbe(sim.freezeProjection());
}

} // namespace

TEST_CASE("compatible kernel: antisymmetric, exact for linear fields, zero sums at the "
          "pressure unknowns on a disordered square with a free surface",
          "[projection]") {
  const test::FrozenParticles f =
      test::freezeInitialParticles(test::freeRotatingSquareCase(0.05, 0.25));
  const ParticleSet& p = f.particles;
  const Geometry& g = f.geometry;
  CompatibleKernel c;
  buildCompatibleKernel(g, p.kind, f.surface.free_surface, c);
  INFO("moment error " << c.consistency_error << ", sum error " << c.sum_error);
  CHECK(c.consistency_error < 1e-9);
  CHECK(c.sum_error < 1e-9);
  double asymmetry = 0.0;
  const auto& nl = g.neighbours;
  for (std::size_t k = 0; k < p.size(); ++k)
    for (std::size_t a = nl.offsets[k]; a < nl.offsets[k + 1]; ++a) {
      const std::uint32_t j = nl.indices[a];
      for (std::size_t b = nl.offsets[j]; b < nl.offsets[j + 1]; ++b)
        if (nl.indices[b] == k)
          asymmetry = std::max(asymmetry, (c.K[a] + c.K[b]).norm());
    }
  CHECK(asymmetry < 1e-9);
  // G and D exact for linear fields everywhere, the surface included.
  std::vector<double> phi(p.size());
  std::vector<Vec2> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    phi[i] = 2.0 * p.position[i].x() - 3.0 * p.position[i].y() + 1.0;
    v[i] = Vec2(0.5 * p.position[i].x() + 2.0 * p.position[i].y(), p.position[i].x() + 1.5);
  }
  const std::vector<Vec2> grad = gradientWithKernel(g, phi, c.K);
  const std::vector<double> div = divergenceWithKernel(g, v, c.K);
  double grad_error = 0.0, div_error = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    grad_error = std::max(grad_error, (grad[i] - Vec2(2.0, -3.0)).norm());
    div_error = std::max(div_error, std::abs(div[i] - 0.5));
  }
  CHECK(grad_error < 1e-8);
  CHECK(div_error < 1e-8);
}

TEST_CASE("projection probe: the paper's projection amplifies on disordered particles, the "
          "composite projection with the compatible kernel does not and keeps rigid motions",
          "[projection]") {
  CaseDefinition d = test::freeRotatingSquareCase(0.05, 0.25);
  const ProjectionProbe paper = probeAtStart(d);
  const SpectrumReport growing = projectionSpectrum(paper, 1);
  INFO("paper's projection: radius " << growing.radius);
  CHECK(growing.radius > 1.0 + 1e-4); // the probe sees the amplification the issue measured
  CHECK(projectionQuality(paper).rotation_change < 1e-12); // consistent, though amplifying

  test::useCompositeProjection(d, GradientKernel::Compatible);
  const ProjectionProbe composite = probeAtStart(d);
  const SpectrumReport r = projectionSpectrum(composite, 1, 2000);
  const ProjectionQuality q = projectionQuality(composite);
  INFO("composite: radius " << r.radius << " (" << r.method << "), |P| " << r.norm2
                            << ", idempotence " << q.idempotence << ", uniform " << q.uniform_change
                            << ", rotation " << q.rotation_change);
  CHECK(r.radius <= 1.0 + 1e-9);
  CHECK(r.above_one == 0);
  CHECK(r.norm2 <= 1.0 + 1e-9);
  CHECK(q.uniform_change < 1e-9);
  CHECK(q.rotation_change < 1e-9);
  CHECK(q.divergence_left < 0.01);
}

TEST_CASE("quadratic projection: the disordered square's growing modes decay, rigid motions "
          "are kept",
          "[projection]") {
  CaseDefinition d = test::freeRotatingSquareCase(0.05, 0.25);
  d.scheme.solver.kind = LinearSolverKind::Umfpack;
  const SpectrumReport single = projectionSpectrum(probeAtStart(d), 0, 2000); // dense only
  d.scheme.ppe.projection = ProjectionForm::Quadratic;
  const ProjectionProbe quadratic = probeAtStart(d);
  const SpectrumReport r = projectionSpectrum(quadratic, 0, 2000);
  const ProjectionQuality q = projectionQuality(quadratic);
  INFO("single: radius " << single.radius << " (" << single.above_one << " above 1 + 1e-6); "
                         << "quadratic: " << r.radius << " (" << r.above_one << ")");
  // Measured: 1.01831 (38 eigenvalues above 1 + 1e-6) and 1.0000023 (10, a complex pair
  // near 1 whose mu^2 has a negative real part: 1 - mu^2 grows where mu is imaginary).
  CHECK(single.radius > 1.0 + 1e-3);
  CHECK(r.radius < 1.0 + 1e-5);
  CHECK(q.uniform_change < 1e-12);
  CHECK(q.rotation_change < 1e-12);
}

TEST_CASE("composite projection with the compatible kernel in a periodic box: the directions "
          "with no Dirichlet or wall particle are regularised, and the Taylor-Green vortex runs",
          "[projection]") {
  CaseDefinition d = taylorGreenBox(0.1);
  test::useCompositeProjection(d, GradientKernel::Compatible);
  // The bounds below are the projection's: without the default noise damping, which on 10
  // particles per wavelength takes the decay to 0.64 (measured).
  d.scheme.noise_damping = 0.0;
  // Before the regularisation: "the constraints cannot be met (singular system)" at step 1,
  // and CHOLMOD failing on the composite matrix a few steps later.
  const double decay = kineticEnergyDecay(d);
  // Re 100: the exact kinetic energy decays as exp(-4 nu k^2 t), k = 2 pi, to 0.94 over these
  // 19 steps; measured 0.81 on these 100 disordered particles (the composite's penalty and the
  // coarse support dissipate more; at dx 0.02 the velocity error at t = 1 s is 0.66 % against
  // the paper's projection's 0.26 %). The bounds say: kept, neither lost nor growing.
  CHECK(decay > 0.7);
  CHECK(decay < 1.0);
}

TEST_CASE("quadratic projection in a periodic box: the second solve's right-hand side is made "
          "consistent with the regularised system, and the Taylor-Green vortex decays as the "
          "single projection's does",
          "[projection]") {
  CaseDefinition d = taylorGreenBox(0.02);
  d.scheme.shifting.enabled = true; // as cases/taylor_green.toml
  const double single = kineticEnergyDecay(d);
  d.scheme.ppe.projection = ProjectionForm::Quadratic;
  // Before the fix: "bicgstab_ilu0 (quadratic projection's second solve): relative residual
  // 1.356e-08 after 28 iterations" at step 2 (a right-hand side with a mean on a system
  // whose constant mode is only shifted by 1e-6).
  const double quadratic = kineticEnergyDecay(d);
  INFO("kinetic energy after 19 steps / after 1: single " << single << ", quadratic " << quadratic);
  CHECK(std::abs(quadratic - single) < 0.01 * single);
}

TEST_CASE("quartic projection: on the disordered square no eigenvalue exceeds 1 + 1e-6 (the "
          "quadratic one leaves a complex pair above), rigid motions are kept",
          "[projection]") {
  CaseDefinition d = test::freeRotatingSquareCase(0.05, 0.25);
  d.scheme.solver.kind = LinearSolverKind::Umfpack;
  d.scheme.ppe.projection = ProjectionForm::Quadratic;
  const SpectrumReport quadratic = projectionSpectrum(probeAtStart(d), 0, 2000); // dense only
  d.scheme.ppe.projection = ProjectionForm::Quartic;
  const ProjectionProbe quartic = probeAtStart(d);
  const SpectrumReport r = projectionSpectrum(quartic, 0, 2000);
  const ProjectionQuality q = projectionQuality(quartic);
  INFO("quadratic: radius " << quadratic.radius << " (" << quadratic.above_one
                            << " above 1 + 1e-6); quartic: " << r.radius << " (" << r.above_one
                            << ")");
  // Measured: quadratic 1.0000023 (10 above), quartic 1.00000000 (0 above): 1 - mu^4 is below
  // 1 for small real and small imaginary mu alike.
  CHECK(quadratic.above_one > 0);
  CHECK(r.above_one == 0);
  CHECK(r.radius <= 1.0 + 1e-6);
  CHECK(q.uniform_change < 1e-12);
  CHECK(q.rotation_change < 1e-12);
}

TEST_CASE("quartic projection: one step of the time loop applies I - (I - P)^4 to v*, as the "
          "probe's linear map does",
          "[projection]") {
  CaseDefinition d = taylorGreenBox(0.1); // periodic: no walls, so no wall guard in P
  d.scheme.solver.kind = LinearSolverKind::Umfpack;
  d.scheme.ppe.projection = ProjectionForm::Quartic;
  Simulation sim(d, buildParticles(d));
  const ProjectionProbe probe(sim.freezeProjection()); // the state is left as it was
  const Eigen::VectorXd predicted = probe.gather(probe.frozen().state.velocity);
  Eigen::VectorXd quartic, once;
  probe.apply(predicted, quartic);
  CaseDefinition single = d;
  single.scheme.ppe.projection = ProjectionForm::Single;
  probeAtStart(single).apply(predicted, once);
  sim.step();
  const Eigen::VectorXd stepped = probe.gather(sim.state().velocity);
  const double error = (stepped - quartic).norm() / quartic.norm();
  const double against_single = (stepped - once).norm() / quartic.norm();
  INFO("step against the probe's quartic map " << error << ", against its single projection "
                                               << against_single);
  CHECK(error < 1e-8);
  CHECK(against_single > 1e-4); // the comparison can tell the forms apart
}
