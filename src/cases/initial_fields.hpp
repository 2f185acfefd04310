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

/// The linear standing wave of a tank (walls at x = 0 and `width`, floor at y = 0, still
/// water `depth` deep), `mode` half wavelengths across (k = mode pi / width), at the phase of
/// largest velocity, when the surface is flat and the pressure hydrostatic: the gradient of
/// phi = (U / k) cos(k x) cosh(k y) / cosh(k depth), so divergence-free, irrotational, without
/// flow through the walls and floor; U is the vertical speed at the surface's antinodes. It
/// oscillates with omega^2 = g k tanh(k depth) (linear theory).
Vec2 standingWaveVelocity(const Vec2& r, double width, double depth, int mode, double speed);

/// Fills velocity and pressure of every particle from def.initial.
void setInitialFields(const CaseDefinition& def, ParticleSet& particles);

/// Centroid of the fluid particles.
Vec2 fluidCentroid(const ParticleSet& particles);

} // namespace isph2
