// The projection ISPH time stepper (METHOD.md section 3) and its per-step diagnostics.
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace isph2 {

struct FrozenProjection;

/// A run that cannot go on: names the step, time, particle, position and the check.
/// The state that was good before the failing step is kept by the Simulation.
class NumericalFailure : public std::runtime_error {
public:
  NumericalFailure(std::string check, std::int64_t step, double time, std::int64_t particle,
                   Vec2 position, const std::string& detail);
  std::string check; ///< "NaN", "CFL", "viscous", "gravity", "left domain", "PPE"
  std::int64_t step;
  double time;
  std::int64_t particle; ///< -1 when no single particle is to blame
  Vec2 position;
};

/// Wall-clock seconds spent in each named phase of the last step.
struct PhaseTimes {
  double neighbours = 0, geometry = 0, predict = 0, surface = 0, assemble = 0, solve = 0,
         correct = 0, shift = 0, diagnostics = 0;
  double total() const {
    return neighbours + geometry + predict + surface + assemble + solve + correct + shift +
           diagnostics;
  }
};

/// Where the step's change of total energy (kinetic + potential, fluid only) comes from, by
/// phase [J/m]; the four sum to the step's change of total_energy. Forces + advection is
/// gravity's exchange of kinetic and potential energy, pressure the pressure's work
/// (-int p div v in the continuum: 0 for incompressible flow with p = 0 at the surface). In
/// water at rest the two carry -/+ M g^2 dt^2 / 2 per step (gravity's v* = g dt, removed by
/// the projection), which cancel; a phase that keeps adding more is the one that makes a run
/// gain energy (docs/projection_stability.md).
struct EnergyBudget {
  double forces = 0;    ///< gravity and viscosity on v^n -> v* (kinetic)
  double advection = 0; ///< r^n -> r^n + dt v* (potential)
  double pressure = 0;  ///< v* -> v^{n+1} with the wall guard, and the positions' correction
  double shift = 0;     ///< particle shifting: the moves and the carried velocities
};

struct StepDiagnostics {
  std::int64_t step = 0;
  double time = 0, dt = 0;
  double kinetic_energy = 0, potential_energy = 0, total_energy = 0; ///< per unit depth [J/m]
  double max_speed = 0;
  EnergyBudget energy_change;
  std::size_t surface_particles = 0;
  /// Surface particles farther than 1.5 dx from every interior particle: rows peeled off
  /// the surface, threads, drops (a diagnostic; no check acts on it).
  std::size_t detached_surface = 0;
  /// Fluid particles with a fluid neighbour nearer than dx / 2: pairing and clumping, which
  /// the kernel-gradient operators barely see (docs/projection_stability.md; a diagnostic).
  std::size_t close_particles = 0;
  int ppe_iterations = 0;
  double ppe_residual = 0;
  bool ppe_converged = true;
  /// The PPE solve started again with a preconditioner built for this step's matrix after
  /// the one kept from an earlier step did not converge (AMG solvers; 0 or 1).
  int ppe_retries = 0;
  std::size_t L_fallbacks = 0, M_fallbacks = 0;
  std::size_t weak_ppe_rows = 0; ///< SPH(2) PPE rows replaced by Morris (weak diagonal)
  /// Substeps of the noise damping in this step (0 without it; physics/momentum.hpp
  /// noiseDampingSubsteps).
  int damping_substeps = 0;
  PhaseTimes seconds;
};

/// Names of the diagnostics columns, in the order of diagnosticsRow().
std::vector<std::string> diagnosticsColumns();
std::vector<double> diagnosticsRow(const StepDiagnostics& d);

class Simulation {
public:
  /// Builds the stepper once from the case's settings (throws std::invalid_argument for
  /// inconsistent settings) and takes the initial particles.
  Simulation(const CaseDefinition& definition, ParticleSet initial);
  /// Continues a run from a later state of it: `reference_density` is the value
  /// referenceDensity() had in the run's first Simulation (the density-invariance term's
  /// reference is measured on the initial particles, not on the state given here).
  Simulation(const CaseDefinition& definition, ParticleSet state, double reference_density);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// Advances one step (time_step.hpp: the case's fixed dt, or an adaptive one landing on
  /// the output times). On failure throws NumericalFailure and leaves
  /// state() at the last good state.
  const StepDiagnostics& step();
  /// The projection the next step would apply, frozen at the current state (positions r*,
  /// free surface, PPE matrix, the wall guard's removals) for the stability analysis
  /// (solver/projection_probe.hpp). The state is not advanced.
  FrozenProjection freezeProjection();
  const ParticleSet& state() const;
  const StepDiagnostics& diagnostics() const;
  const CaseDefinition& definition() const;
  /// Reference density of the density-invariance term (rho0 when alpha = 0).
  double referenceDensity() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace isph2
