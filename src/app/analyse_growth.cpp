#include "app/analyse_growth.hpp"

#include "solver/projection_probe.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

namespace isph2::app {
namespace {

/// The difference of two runs' fluid particles, positions scaled by 1/dt so both halves
/// are velocities: the state of a perturbation of the full step map (r, v) -> (r, v).
struct StepDifference {
  std::vector<Vec2> dr, dv; // per fluid particle, in the order of the ParticleSet
  double norm() const {
    double s = 0.0;
    for (std::size_t a = 0; a < dr.size(); ++a)
      s += dr[a].squaredNorm() + dv[a].squaredNorm();
    return std::sqrt(s);
  }
  double velocityShare() const {
    double v = 0.0, t = 0.0;
    for (std::size_t a = 0; a < dr.size(); ++a) {
      v += dv[a].squaredNorm();
      t += dr[a].squaredNorm() + dv[a].squaredNorm();
    }
    return t > 0 ? v / t : 0.0;
  }
};

StepDifference difference(const ParticleSet& a, const ParticleSet& b, double dt) {
  StepDifference d;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.kind[i] == Kind::Fluid) {
      d.dr.push_back((b.position[i] - a.position[i]) / dt);
      d.dv.push_back(b.velocity[i] - a.velocity[i]);
    }
  return d;
}

/// `base` with the difference `d` scaled by `scale` added to its fluid particles.
ParticleSet perturbedBy(const ParticleSet& base, const StepDifference& d, double scale, double dt) {
  ParticleSet p = base;
  std::size_t a = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) {
      p.position[i] += scale * dt * d.dr[a];
      p.velocity[i] += scale * d.dv[a];
      ++a;
    }
  return p;
}

/// Where a perturbation lives, by the projection probe's classes (surface, det L band, near a
/// wall, interior) of the state it grew on.
void printLocation(Simulation& at, const StepDifference& d) {
  const ProjectionProbe probe(at.freezeProjection());
  const auto& fluid = probe.fluidParticles();
  if (fluid.size() != d.dv.size())
    return;
  Eigen::VectorXcd mode(2 * fluid.size());
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    // Both halves count: the energy of particle a in the combined norm.
    mode[2 * a] = std::hypot(d.dr[a].x(), d.dv[a].x());
    mode[2 * a + 1] = std::hypot(d.dr[a].y(), d.dv[a].y());
  }
  const ModeLocation loc = locateMode(probe, mode);
  const auto& s = probe.frozen().state;
  std::printf("  the perturbation: %.0f %% in velocities, %.0f %% in positions / dt; surface "
              "%.0f %%, det L band %.0f %%, near wall %.0f %%, interior %.0f %%; peak particle "
              "%u at (%.4f, %.4f)%s\n",
              100 * d.velocityShare(), 100 * (1 - d.velocityShare()), 100 * loc.surface,
              100 * loc.det_band, 100 * loc.near_wall, 100 * loc.interior, loc.peak,
              s.position[loc.peak].x(), s.position[loc.peak].y(),
              s.free_surface[loc.peak] ? " (surface)" : "");
}

} // namespace

/// Twin runs from the same state, one with fluid velocities perturbed by `size` (random
/// directions): the growth of their difference (positions / dt and velocities) per step.
/// The difference is scaled back to `size` whenever it has grown 100-fold, so the twin stays
/// in the linear range: a power iteration on the full step map, whose mean growth per step
/// tends to the spectral radius of its linearisation (position coupling included, which the
/// frozen projection leaves out).
void perturbationGrowth(const CaseDefinition& def, const Simulation& base, int steps, double size) {
  const double dt = def.time.dt;
  Simulation a(def, base.state(), base.referenceDensity());
  StepDifference d;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (std::size_t i = 0; i < base.state().size(); ++i)
    if (base.state().kind[i] == Kind::Fluid) {
      d.dr.push_back(Vec2::Zero());
      d.dv.push_back(Vec2(normal(rng), normal(rng)));
    }
  const double n0 = size * std::sqrt(static_cast<double>(2 * d.dv.size()));
  const double scale = n0 / d.norm();
  auto b = std::make_unique<Simulation>(def, perturbedBy(base.state(), d, scale, dt),
                                        base.referenceDensity());
  std::printf("perturbation growth (full step (r, v) -> (r, v), %.1e m/s per component, "
              "dt = %g s, rescaled at x100):\n",
              size, dt);
  double log_growth = 0.0, last = n0;
  for (int s = 1; s <= steps; ++s) {
    a.step();
    b->step();
    d = difference(a.state(), b->state(), dt);
    const double n = d.norm();
    log_growth += std::log(n / last);
    last = n;
    const bool report = s == steps || s % std::max(1, steps / 10) == 0;
    if (report)
      std::printf("  step %4d: growth since start x%.4e, mean per step x%.5f (per second "
                  "x%.3g)\n",
                  s, std::exp(log_growth), std::exp(log_growth / s),
                  std::exp(log_growth / (s * dt)));
    if (s == steps)
      printLocation(a, d);
    if (n > 100 * n0 && s < steps) { // back into the linear range, same direction
      b = std::make_unique<Simulation>(def, perturbedBy(a.state(), d, n0 / n, dt),
                                       a.referenceDensity());
      last = n0;
    }
  }
}

} // namespace isph2::app
