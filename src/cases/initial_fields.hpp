// Initial velocity and pressure of a case (METHOD.md section 4).
#pragma once

#include "cases/case_definition.hpp"
#include "particles/particle_set.hpp"

namespace isph2 {

/// Rotating-square initial pressure (series solution, odd m, n up to `terms`) at (x, y)
/// for a square of side L centred at c rotating at omega.
double rotatingSquarePressure(const Vec2& r, const Vec2& centre, double side, double omega,
                              double density, int terms = 199);

/// Taylor-Green vortex on the periodic box, at time t (velocity decays as exp(-8 pi^2 nu t /
/// L^2) for a box of side L): velocity and pressure.
Vec2 taylorGreenVelocity(const Vec2& r, const Periodicity& box, double speed, double nu, double t);
double taylorGreenPressure(const Vec2& r, const Periodicity& box, double speed, double nu,
                           double t, double density);

/// Fills velocity and pressure of every particle from def.initial.
void setInitialFields(const CaseDefinition& def, ParticleSet& particles);

/// Centroid of the fluid particles.
Vec2 fluidCentroid(const ParticleSet& particles);

} // namespace isph2
