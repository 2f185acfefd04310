// isph2 analyse: the stability of the projection at one frozen particle configuration
// (solver/projection_probe.hpp; docs/projection_stability.md), and the growth of a small
// velocity perturbation through the full step.
#include "app/analyse_growth.hpp"
#include "app/commands.hpp"

#include "cases/scene_builder.hpp"
#include "solver/projection_probe.hpp"
#include "solver/simulation.hpp"
#include "solver/step_map_probe.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

/// One mode per particle as CSV (real part), for plotting where it lives.
void writeModeCsv(const ProjectionProbe& probe, const std::string& path,
                  const Eigen::VectorXcd& mode) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    throw std::runtime_error("isph2 analyse: cannot write " + path);
  const auto& s = probe.frozen().state;
  const auto& fluid = probe.fluidParticles();
  std::fprintf(f, "particle,x,y,free_surface,det_L,vx,vy\n");
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    const std::uint32_t i = fluid[a];
    std::fprintf(f, "%u,%.9g,%.9g,%d,%.6g,%.9g,%.9g\n", i, s.position[i].x(), s.position[i].y(),
                 int(s.free_surface[i]), probe.frozen().geometry.det_L[i], mode[2 * a].real(),
                 mode[2 * a + 1].real());
  }
  if (std::fclose(f) != 0)
    throw std::runtime_error("isph2 analyse: cannot write " + path);
}

/// Spectral radius and the leading modes of the frozen projection, with where they live.
void printSpectrum(const ProjectionProbe& probe, const AnalyseOptions& options) {
  const SpectrumReport r = projectionSpectrum(probe, options.modes, options.dense_limit);
  std::printf("spectral radius %.8f (%s), eigenvalues with |lambda| > 1 + 1e-6: %zu%s", r.radius,
              r.method.c_str(), r.above_one, r.method == "arnoldi" ? " (of those found)" : "");
  if (r.norm2 >= 0)
    std::printf(", |P|_2 = %.4g", r.norm2);
  std::printf("\n");
  if (r.unconverged > 0 && r.method == "arnoldi")
    std::printf("  Arnoldi did not converge in %d of its 2 searches: the radius above is only of "
                "the eigenvalues that converged (0 if none); --dense-limit N computes every "
                "eigenvalue\n",
                r.unconverged);
  for (std::size_t k = 0; k < r.leading.size(); ++k) {
    printMode(probe, k, r.leading[k], r.modes[k]);
    if (!options.mode_csv.empty())
      writeModeCsv(probe, options.mode_csv + std::to_string(k + 1) + ".csv", r.modes[k]);
  }
}

/// A line on stderr every 10 s while a probe takes its columns (one full step each).
ProbeProgress columnProgress(const char* what) {
  const auto start = std::chrono::steady_clock::now();
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(start);
  return [what, start, last](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::seconds(10) && done < total)
      return;
    *last = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    std::fprintf(stderr, "isph2 analyse: %s: column %zu / %zu, %.0f s, about %.0f s left\n", what,
                 done, total, elapsed, elapsed * static_cast<double>(total - done) / done);
  };
}

/// Finite differences of 1e-8 need the PPE solved exactly: say so when it is not.
void warnIfIterative(const CaseDefinition& def, const char* what) {
  const LinearSolverKind k = def.scheme.solver.kind;
  if (k != LinearSolverKind::Umfpack && k != LinearSolverKind::Cholmod)
    std::fprintf(stderr,
                 "isph2 analyse: warning: %s uses finite differences of 1e-8, below an "
                 "iterative solver's tolerance; its figures are noise unless the PPE is solved "
                 "directly (--set solver.type=umfpack, or cholmod for the composite PPE)\n",
                 what);
}

/// The leading eigenvalues of the full step's linearisation (solver/step_map_probe.hpp) and
/// where their modes live, classified on the frozen projection at the same state.
void printStepMap(const CaseDefinition& def, Simulation& sim, const ProjectionProbe& probe,
                  int modes) {
  warnIfIterative(def, "--step-modes");
  const StepMapSpectrum r = stepMapSpectrum(def, sim.state(), sim.referenceDensity(), modes, 2.0,
                                            1e-8, columnProgress("--step-modes"));
  std::printf("full step (r, v) -> (r, v) linearised on %zu fluid particles%s (%d steps of "
              "finite differences): %zu eigenvalues with |lambda| > 1 + 1e-6\n",
              r.particles, def.tank ? " away from the walls" : "", r.steps_taken, r.above_one);
  const auto& fluid = probe.fluidParticles();
  for (std::size_t k = 0; k < r.modes.size(); ++k) {
    const StepMapMode& m = r.modes[k];
    std::printf("  mode %zu: lambda = %.6f%+.6fi (|lambda| = %.6f)", k + 1, m.lambda.real(),
                m.lambda.imag(), std::abs(m.lambda));
    if (m.position_share.size() != fluid.size()) { // eigenvalues only (a large system)
      std::printf("\n");
      continue;
    }
    Eigen::VectorXcd share(2 * fluid.size());
    double in_positions = 0.0, total = 0.0;
    for (std::size_t a = 0; a < fluid.size(); ++a) {
      share[2 * a] = std::sqrt(m.position_share[a] + m.velocity_share[a]);
      share[2 * a + 1] = 0.0;
      in_positions += m.position_share[a];
      total += m.position_share[a] + m.velocity_share[a];
    }
    const ModeLocation loc = locateMode(probe, share);
    const auto& s = probe.frozen().state;
    std::printf("; %.0f %% in positions / dt; surface %.0f %%, det L band %.0f %%, near wall "
                "%.0f %%, interior %.0f %%; peak particle %u at (%.4f, %.4f)%s\n",
                100 * in_positions / total, 100 * loc.surface, 100 * loc.det_band,
                100 * loc.near_wall, 100 * loc.interior, loc.peak, s.position[loc.peak].x(),
                s.position[loc.peak].y(), s.free_surface[loc.peak] ? " (surface)" : "");
    std::printf("    at its largest particle: dr/dt (%.3f%+.3fi, %.3f%+.3fi), dv (%.3f%+.3fi, "
                "%.3f%+.3fi)\n",
                m.peak[0].real(), m.peak[0].imag(), m.peak[1].real(), m.peak[1].imag(),
                m.peak[2].real(), m.peak[2].imag(), m.peak[3].real(), m.peak[3].imag());
  }
}

/// One stiffness matrix: its eigenvalues, the most positive first (a positive one grows),
/// its symmetric part's range, the zig-zag shape's Rayleigh quotient and the leading shape.
void printStiffness(const CaseDefinition& def, const Eigen::MatrixXd& m, const char* what) {
  const auto n = m.rows();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(m, true);
  std::vector<Eigen::Index> order(n);
  for (Eigen::Index k = 0; k < n; ++k)
    order[k] = k;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return eig.eigenvalues()[a].real() > eig.eigenvalues()[b].real();
  });
  Eigen::VectorXd zigzag(n);
  for (Eigen::Index a = 0; a < n; ++a)
    zigzag[a] = a % 2 ? -1.0 : 1.0;
  const Eigen::MatrixXd sym = 0.5 * (m + m.transpose());
  const Eigen::VectorXd sym_eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues();
  std::printf("surface stiffness (%s, %td surface particles away from the walls) [1/s^2]; "
              "restoring < 0:\n",
              what, n);
  std::printf("  eigenvalues, largest real part first:");
  for (Eigen::Index k = 0; k < std::min<Eigen::Index>(n, 6); ++k)
    std::printf(" %.4g%+.3gi", eig.eigenvalues()[order[k]].real(),
                eig.eigenvalues()[order[k]].imag());
  std::printf("\n  most negative: %.4g; symmetric part from %.4g to %.4g; zig-zag Rayleigh "
              "quotient %.4g; growth per step of the largest, 1 + dt sqrt(lambda): x%.5f\n",
              eig.eigenvalues()[order[n - 1]].real(), sym_eig[0], sym_eig[n - 1],
              zigzag.dot(m * zigzag) / zigzag.squaredNorm(),
              1.0 + def.time.dt * std::sqrt(std::max(0.0, eig.eigenvalues()[order[0]].real())));
  const Eigen::VectorXcd lead = eig.eigenvectors().col(order[0]);
  std::printf("  the largest's shape (surface particles by x):");
  for (Eigen::Index a = 0; a < n; ++a)
    std::printf(" %.2f", lead[a].real() / lead.cwiseAbs().maxCoeff());
  std::printf("\n");
}

/// The surface's restoring matrices (solver/step_map_probe.hpp), vertical and horizontal.
void printSurfaceStiffness(const CaseDefinition& def, const Simulation& sim) {
  warnIfIterative(def, "--surface-stiffness");
  const SurfaceStiffness s = surfaceStiffness(def, sim.state(), sim.referenceDensity(), 2.0, 1e-8,
                                              columnProgress("--surface-stiffness"));
  if (s.particles.empty()) {
    std::printf("surface stiffness: no surface particle away from the walls\n");
    return;
  }
  printStiffness(def, s.accel_per_metre,
                 "vertical acceleration per metre of vertical displacement");
  printStiffness(def, s.horizontal_per_metre,
                 "horizontal acceleration per metre of horizontal displacement");
}

} // namespace

int analyseCommand(const CaseArguments& args, const AnalyseOptions& options) {
  const LoadedCase c = loadCaseFile(args.case_path, args.overrides);
  const CaseDefinition& def = c.definition;
  if (def.time.adaptive) // the probes linearise steps of one given dt
    throw CaseError(args.case_path + ": time.dt = \"adaptive\": isph2 analyse studies steps of "
                                     "one fixed dt; give it one, e.g. --set time.dt=1e-3");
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
  std::fflush(stdout); // each section as it is done: the probes below can take minutes
  if (options.modes > 0)
    printSpectrum(probe, options);
  std::fflush(stdout);
  if (options.surface_stiffness)
    printSurfaceStiffness(def, sim);
  std::fflush(stdout);
  if (options.step_modes > 0)
    printStepMap(def, sim, probe, options.step_modes);
  std::fflush(stdout);
  if (options.growth_steps > 0)
    perturbationGrowth(def, sim, options.growth_steps, options.perturbation);
  std::fflush(stdout);
  return exitcode::success;
}

} // namespace isph2::app
