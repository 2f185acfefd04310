// isph2 analyse: the stability of the projection at one frozen particle configuration
// (solver/projection_probe.hpp; docs/projection_stability.md), and the growth of a small
// velocity perturbation through the full step.
#include "app/commands.hpp"

#include "cases/scene_builder.hpp"
#include "solver/projection_probe.hpp"
#include "solver/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>

namespace isph2::app {
namespace {

/// Steps to `at` (the state the probe freezes); a failure on the way is reported.
Simulation simulationAt(const CaseDefinition& def, double at) {
  Simulation sim(def, buildParticles(def));
  while (sim.state().time < at - 0.5 * def.time.dt)
    sim.step();
  return sim;
}

void printMode(const ProjectionProbe& probe, std::size_t k, std::complex<double> lambda,
               const Eigen::VectorXcd& mode) {
  const ModeLocation loc = locateMode(probe, mode);
  const auto& s = probe.frozen().state;
  std::printf("  mode %zu: lambda = %.8f%+.8fi (|lambda| = %.8f); surface %.0f %%, det L band "
              "%.0f %%, near wall %.0f %%, interior %.0f %%; peak particle %u at (%.4f, %.4f), "
              "det L %.3f%s\n",
              k + 1, lambda.real(), lambda.imag(), std::abs(lambda), 100 * loc.surface,
              100 * loc.det_band, 100 * loc.near_wall, 100 * loc.interior, loc.peak,
              s.position[loc.peak].x(), s.position[loc.peak].y(),
              probe.frozen().geometry.det_L[loc.peak],
              s.free_surface[loc.peak] ? " (surface)" : "");
}

/// Twin runs from the same state, one with fluid velocities perturbed by `size` (random
/// directions): the growth of their difference per step.
void perturbationGrowth(const CaseDefinition& def, const Simulation& base, int steps, double size) {
  Simulation a(def, base.state(), base.referenceDensity());
  ParticleSet perturbed = base.state();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  double n0 = 0.0;
  for (std::size_t i = 0; i < perturbed.size(); ++i)
    if (perturbed.kind[i] == Kind::Fluid) {
      const Vec2 d(size * normal(rng), size * normal(rng));
      perturbed.velocity[i] += d;
      n0 += d.squaredNorm();
    }
  Simulation b(def, std::move(perturbed), base.referenceDensity());
  n0 = std::sqrt(n0);
  std::printf("perturbation growth (full step, %.1e m/s per component, dt = %g s):\n", size,
              def.time.dt);
  double last = n0;
  for (int s = 1; s <= steps; ++s) {
    a.step();
    b.step();
    double d2 = 0.0;
    for (std::size_t i = 0; i < a.state().size(); ++i)
      if (a.state().kind[i] == Kind::Fluid)
        d2 += (a.state().velocity[i] - b.state().velocity[i]).squaredNorm();
    const double d = std::sqrt(d2);
    if (s == steps || s % std::max(1, steps / 10) == 0)
      std::printf("  step %4d: |dv| / |dv0| = %.4e, last step x%.5f, mean per step x%.5f "
                  "(per second x%.3g)\n",
                  s, d / n0, d / last, std::pow(d / n0, 1.0 / s),
                  std::pow(d / n0, 1.0 / (s * def.time.dt)));
    last = d;
  }
}

} // namespace

int analyseCommand(const CaseArguments& args, const AnalyseOptions& options) {
  const LoadedCase c = loadCaseFile(args.case_path, args.overrides);
  const CaseDefinition& def = c.definition;
  Simulation sim = simulationAt(def, options.at);
  std::printf("case %s (%s), t = %g s (step %lld), dt = %g s, %zu particles\n", def.name.c_str(),
              def.scheme.preset.c_str(), sim.state().time, static_cast<long long>(sim.state().step),
              def.time.dt, sim.state().size());
  const ProjectionProbe probe(sim.freezeProjection());
  std::size_t surface = 0;
  for (std::uint32_t i : probe.fluidParticles())
    surface += probe.frozen().state.free_surface[i];
  std::printf("velocity map v* -> v^{n+1}: %zu unknowns (%zu fluid particles, %zu on the "
              "surface), %zu PPE rows, %zu wall-guard removals\n",
              probe.dimension(), probe.fluidParticles().size(), surface,
              probe.frozen().ppe.particle_of.size(), probe.frozen().guard.size());
  const ProjectionQuality q = projectionQuality(probe);
  std::printf("idempotence |P(Pv) - Pv| / |Pv| = %.4f; divergence left |D P v| / |D v| = %.4f, "
              "after a second projection %.4f\n",
              q.idempotence, q.divergence_left, q.divergence_left2);
  std::printf("consistency: uniform flow changed by %.3e, rigid rotation by %.3e (relative)\n",
              q.uniform_change, q.rotation_change);
  const SpectrumReport r = projectionSpectrum(probe, options.modes, options.dense_limit);
  std::printf("spectral radius %.8f (%s), eigenvalues with |lambda| > 1 + 1e-6: %zu%s", r.radius,
              r.method.c_str(), r.above_one, r.method == "arnoldi" ? " (of those found)" : "");
  if (r.norm2 >= 0)
    std::printf(", |P|_2 = %.4g", r.norm2);
  std::printf("\n");
  for (std::size_t k = 0; k < r.leading.size(); ++k)
    printMode(probe, k, r.leading[k], r.modes[k]);
  if (options.growth_steps > 0)
    perturbationGrowth(def, sim, options.growth_steps, options.perturbation);
  std::fflush(stdout);
  return exitcode::success;
}

} // namespace isph2::app
