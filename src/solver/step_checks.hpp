// Per-step energies and the checks that stop a run (METHOD.md 3; issue: exit code 3).
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"
#include "solver/simulation.hpp"

#include <optional>

namespace isph2 {

struct Energies {
  double kinetic = 0.0;   ///< 1/2 sum m |v|^2 over fluid [J/m]
  double potential = 0.0; ///< -sum m g . r over fluid [J/m] (0 without gravity)
  double max_speed = 0.0;
  std::int64_t fastest = -1;
};

Energies energies(const ParticleSet& p, const std::optional<Vec2>& gravity);

/// Throws NumericalFailure, naming step, time, particle (when one is to blame), its position
/// and the check, for:
///  - "NaN": a non-finite value in any per-particle field (the field is named);
///  - "viscous", "gravity", "CFL": the step's dt (d.dt) above a time-step limit (CFL names
///    the fastest particle; an adaptive dt, chosen at the step's start, may exceed the CFL
///    limit at its end by up to 2x);
///  - "left domain": a fluid particle outside [domain_lo, domain_hi];
///  - "through wall": with a tank, a fluid particle beyond the centre line of a wall layer
///    (x < -dx/2 or x > width + dx/2 below the wall tops, or y < -dx/2);
///  - "surface collapse": the free-surface count jumped by more than
///    scheme.checks.surface_jump_factor and by more than surface_jump_min particles since
///    `previous_surface_particles` (the count of the step before; nullopt: no check).
/// `d` gives step and time, `e` is energies(p, ...) of the same state (its max speed and
/// fastest particle). The caller keeps the last good state; nothing here changes p.
void checkStep(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
               const Energies& e,
               std::optional<std::size_t> previous_surface_particles = std::nullopt);

/// The free-surface count of a state that a step starts from, for checkStep; nullopt for
/// the initial state (step 0), whose flags come from no detection.
std::optional<std::size_t> previousSurfaceCount(const ParticleSet& state);

} // namespace isph2
