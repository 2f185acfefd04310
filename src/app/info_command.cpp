// isph2 info: what a run of the case would be, without running it.
#include "app/commands.hpp"

#include "cases/scene_builder.hpp"
#include "kernels/kernels.hpp"
#include "operators/geometry.hpp"
#include "physics/momentum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace isph2::app {
namespace {

/// A flow-speed estimate for the CFL limit, with the reason it was chosen.
struct SpeedEstimate {
  double value = 0.0;
  std::string basis = "no flow speed expected (fluid at rest, no gravity)";
};

SpeedEstimate estimateSpeed(const CaseDefinition& d, const ParticleSet& p) {
  SpeedEstimate est;
  auto consider = [&](double v, std::string basis) {
    if (v > est.value) {
      est.value = v;
      est.basis = std::move(basis);
    }
  };
  double y_lo = INFINITY, y_hi = -INFINITY, r_max = 0.0;
  Vec2 centroid = Vec2::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) {
      y_lo = std::min(y_lo, p.position[i].y());
      y_hi = std::max(y_hi, p.position[i].y());
      centroid += p.position[i];
      ++n;
    }
  if (n > 0)
    centroid /= static_cast<double>(n);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid)
      r_max = std::max(r_max, (p.position[i] - centroid).norm());
  if (d.physics.gravity && n > 0)
    consider(std::sqrt(2.0 * d.physics.gravity->norm() * (y_hi - y_lo + d.dx)),
             "free fall over the fluid's height, sqrt(2 |g| H)");
  if (d.initial.velocity == InitialVelocity::RigidRotation)
    consider(std::abs(d.initial.omega) * r_max, "rigid rotation, |omega| r_max");
  if (d.initial.velocity == InitialVelocity::TaylorGreen)
    consider(d.initial.speed, "Taylor-Green amplitude U");
  if (d.initial.velocity == InitialVelocity::StandingWave)
    consider(d.initial.speed, "standing-wave amplitude U");
  return est;
}

void printLimit(const char* name, double limit, double dt, const std::string& formula,
                bool adaptive) {
  if (!std::isfinite(limit)) {
    std::printf("  %-9s none (%s)\n", name, formula.c_str());
    return;
  }
  if (adaptive)
    std::printf("  %-9s %.3g s  (%s)\n", name, limit, formula.c_str());
  else
    std::printf("  %-9s %.3g s  (%s; dt is %.2g of it)\n", name, limit, formula.c_str(),
                dt / limit);
}

/// The noise damping's own explicit limit on the initial particles: not a limit on dt (a step
/// above it substeps), so it is printed with the substeps it costs rather than as a fraction
/// of dt. Each step of a run bounds its own spectrum (physics/momentum.hpp
/// noiseDampingSpectralBound), so a compressed flow substeps more than this says.
void printNoiseDamping(const CaseDefinition& d, const ParticleSet& p) {
  const double lambda = d.scheme.noise_damping;
  if (lambda <= 0.0)
    return;
  const bool viscous = d.scheme.noise_damping_form == NoiseDampingForm::Viscous;
  const Geometry g =
      buildGeometry(p.position, p.volume, makeKernel(d.scheme.kernel, d.scheme.h_over_dx * d.dx));
  const double mu = noiseDampingSpectralBound(g, p.kind);
  const double limit = noiseDampingLimit(d.scheme.noise_damping_form, lambda, mu);
  std::printf("  noise     %.3g s  (%s noise damping, lambda %g 1/s: %s, mu = %.3g its spectral "
              "bound on the initial particles; each step bounds its own; not a limit on dt: a "
              "longer step takes ceil(dt / it) substeps",
              limit, name(d.scheme.noise_damping_form).c_str(), lambda,
              viscous ? "2 / (lambda mu)" : "2 / (lambda mu^2)", mu);
  if (!d.time.adaptive)
    std::printf(", %d at dt %g s",
                noiseDampingSubsteps(d.scheme.noise_damping_form, lambda, mu, d.time.dt),
                d.time.dt);
  std::printf(")\n");
}

/// An adaptive dt is chosen from the limits below every step, so only its bounds and a
/// step count at the smallest of the limits (an estimate: the flow's real speed decides).
void printAdaptiveStep(const TimeSettings& t, double smallest_limit) {
  std::printf("time step\n  dt        adaptive: min(limits below, %g x the previous dt",
              t.dt_growth);
  if (std::isfinite(t.dt_max))
    std::printf(", dt_max %g s", t.dt_max);
  std::printf("), first step <= %g s, shortened to land on output times\n", t.dt);
  const double dt = std::min(smallest_limit, t.dt_max);
  if (std::isfinite(dt))
    std::printf("            about %lld steps to t = %g s at %.3g s (the smallest limit below)\n",
                static_cast<long long>(std::ceil(t.end_time / dt - 1e-9)), t.end_time, dt);
}

void printTimeStep(const CaseDefinition& d, const ParticleSet& p) {
  const TimeSettings& t = d.time;
  const SpeedEstimate v = estimateSpeed(d, p);
  const DtLimits l = dtLimits(d, v.value);
  if (t.adaptive) {
    printAdaptiveStep(t, l.smallest());
  } else {
    const auto steps = static_cast<long long>(std::ceil(t.end_time / t.dt - 1e-9));
    std::printf("time step\n  dt        %g s, %lld steps to t = %g s\n", t.dt, steps, t.end_time);
  }
  char v_text[32];
  std::snprintf(v_text, sizeof v_text, "%.3g", v.value);
  printLimit("CFL", l.cfl, t.dt,
             v.value > 0 ? "cfl h / v_est, v_est = " + std::string(v_text) + " m/s: " + v.basis
                         : v.basis,
             t.adaptive);
  const bool viscous = d.physics.kinematic_viscosity > 0;
  printLimit("viscous", l.viscous, t.dt, viscous ? "viscous h^2 / nu" : "inviscid", t.adaptive);
  const bool gravity = d.physics.gravity && d.physics.gravity->norm() > 0;
  printLimit("gravity", l.gravity, t.dt, gravity ? "gravity sqrt(h / |g|)" : "no gravity",
             t.adaptive);
  printNoiseDamping(d, p);
}

/// Memory of one step, from the arrays the core keeps: a sketch of the peak, not a bound.
void printCost(const CaseDefinition& d, const ParticleCounts& counts, double support) {
  // Interior particle on the dx lattice: the others inside the support circle.
  const double neighbours = std::numbers::pi * support * support / (d.dx * d.dx) - 1.0;
  const double pairs = neighbours * static_cast<double>(counts.total());
  // Per pair: neighbour index 4, r_ij 16, w 8, grad w 16, corrected grad w 16, F_ij 8,
  // stencil 8, matrix entry 12 (value + column) = 88 B; ILUT keeps up to fill_factor
  // entries per matrix entry (12 B each), ILU(0) one.
  const bool ilut = d.scheme.solver.kind == LinearSolverKind::BicgstabIlut;
  const bool ilu0 = d.scheme.solver.kind == LinearSolverKind::BicgstabIlu0;
  const double per_pair =
      88.0 + (ilut ? 12.0 * d.scheme.solver.ilut_fill_factor : 0.0) + (ilu0 ? 12.0 : 0.0);
  // Per particle: state 98 B, L/L^-1/det/lambda/V 89 B, SPH(2) G and M^-1 121 B, solver
  // vectors ~80 B, with a second copy of the state for the last good one: ~490 B.
  const double per_particle = 490.0;
  const double bytes = pairs * per_pair + per_particle * static_cast<double>(counts.total());
  std::printf("neighbours\n  about %.0f per particle (pi (support / dx)^2 - 1, support %.3g m)\n",
              neighbours, support);
  std::printf("memory\n  about %.0f MB: %.0f B per neighbour pair (geometry, stencil, matrix%s)"
              " + %.0f B per particle (state, last good state, L, M, solver vectors)\n",
              bytes / 1e6, per_pair,
              ilut   ? ", ILUT factors at the fill-factor cap"
              : ilu0 ? ", ILU(0) factors"
                     : "",
              per_particle);
}

} // namespace

int infoCommand(const CaseArguments& args) {
  const CaseDefinition d = loadCase(args.case_path, args.overrides);
  const ParticleSet p = buildParticles(d);
  const ParticleCounts counts = countKinds(p);
  const double h = d.scheme.h_over_dx * d.dx;
  const double support = kernelSupport(makeKernel(d.scheme.kernel, h));
  std::printf("case      %s (%s)\nscheme    %s\n", d.name.c_str(), d.source_file.c_str(),
              d.scheme.preset.c_str());
  std::printf("resolution\n  dx = %g m, h = %g m (h/dx = %g), kernel %s, support %g m\n", d.dx,
              h, d.scheme.h_over_dx, d.scheme.kernel.c_str(), support);
  std::printf("particles\n  fluid %zu, wall %zu, dummy %zu, piston %zu, total %zu\n",
              counts.fluid, counts.wall, counts.dummy, counts.piston, counts.total());
  printTimeStep(d, p);
  printCost(d, counts, support);
  std::printf("domain    [%g, %g] x [%g, %g] m\n", d.domain_lo.x(), d.domain_hi.x(),
              d.domain_lo.y(), d.domain_hi.y());
  std::printf("output    particles every %g s, observables %s, diagnostics ", d.output.interval,
              name(d.observables).c_str());
  if (d.output.diagnostics_interval > 0)
    std::printf("every %g s\n", d.output.diagnostics_interval);
  else
    std::printf("every step\n");
  return exitcode::success;
}

} // namespace isph2::app
