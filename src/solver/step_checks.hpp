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

/// Throws NumericalFailure for: a non-finite field ("NaN"), a fluid particle outside the
/// domain ("left domain") or behind a tank wall ("through wall"), dt above the CFL, viscous
/// or gravity limit ("CFL", "viscous", "gravity"). `d` gives step, time and max speed.
/// `e` is energies(p, ...) of the same state (its max speed and fastest particle).
void checkStep(const CaseDefinition& def, const ParticleSet& p, const StepDiagnostics& d,
               const Energies& e);

/// The time-step limits of a case for a given maximum speed: cfl h / v, viscous h^2 / nu,
/// gravity sqrt(h / |g|) (infinite where the physics is absent).
struct DtLimits {
  double cfl = 0, viscous = 0, gravity = 0;
};
DtLimits dtLimits(const CaseDefinition& def, double max_speed);

} // namespace isph2
