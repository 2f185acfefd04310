// The wall rows' extrapolation along the wall (scheme.wall_extrapolation) and the guard's
// gap (scheme.wall_guard_gap): the pair that keeps the row of water next to a tank wall
// together in a standing wave (docs/projection_stability.md, "What breaks the standing wave").
#include "cases/scene_builder.hpp"
#include "pressure/ppe.hpp"
#include "solver/simulation.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace isph2;

TEST_CASE("the fluid-gradient extrapolation takes the fluid's gradient along the wall and "
          "the wall's condition across it",
          "[ppe][walls]") {
  const std::vector<Vec2> normal = {Vec2(1.0, 0.0), Vec2::Zero()}; // a right-hand wall
  std::vector<Vec2> fluid = {Vec2::Zero(), Vec2(300.0, -9000.0)};
  PpeInputs in;
  in.density = 1000.0;
  in.gravity = Vec2(0.0, -9.81);
  const Vec2 accel(0.5, 0.0); // the wall accelerates into the fluid... from the fluid's side
  // Without the fluid's gradient: rho (g - a_w), whatever the normal.
  const Vec2 hydro = wallExtrapolationGradient(in, 0, 1, accel);
  CHECK(hydro.x() == Approx(-500.0));
  CHECK(hydro.y() == Approx(-9810.0));
  in.extrapolation_normal = normal;
  in.fluid_pressure_gradient = fluid;
  const Vec2 mixed = wallExtrapolationGradient(in, 0, 1, accel);
  CHECK(mixed.x() == Approx(-500.0)); // across the wall: its Neumann condition
  CHECK(mixed.y() == Approx(-9000.0)); // along it: the fluid's own gradient
  fluid[1] = Vec2(0.0, std::numeric_limits<double>::quiet_NaN());
  const Vec2 fallback = wallExtrapolationGradient(in, 0, 1, accel);
  CHECK(fallback.y() == Approx(-9810.0));
  // The bound: a gradient 0.6 rho |g| away from rho g (an impact) falls back at bound 0.5 and
  // counts at bound 1.
  fluid[1] = Vec2(0.0, -9810.0 - 0.6 * 9810.0);
  in.extrapolation_bound = 0.5;
  CHECK(wallExtrapolationGradient(in, 0, 1, accel).y() == Approx(-9810.0));
  in.extrapolation_bound = 1.0;
  CHECK(wallExtrapolationGradient(in, 0, 1, accel).y() == Approx(-1.6 * 9810.0));
}

namespace {

/// cases/standing_wave.toml at dx 2 cm (25 x 15 particles): mode 4, 0.05 m/s, dt 1e-3 s.
CaseDefinition standingWave() {
  CaseDefinition d = test::hydrostaticTankCase(0.02, 0.5, 0.3);
  d.physics.kinematic_viscosity = 1e-6;
  d.initial.velocity = InitialVelocity::StandingWave;
  d.initial.mode = 4;
  d.initial.speed = 0.05;
  d.domain_hi = Vec2(0.6, 0.9);
  return d;
}

} // namespace

TEST_CASE("still water stays still with the fluid-gradient extrapolation and the half-spacing "
          "guard",
          "[solver][walls]") {
  CaseDefinition d = test::hydrostaticTankCase(0.02);
  d.scheme.ppe.wall_extrapolation = WallExtrapolation::FluidGradient;
  d.scheme.ppe.wall_guard_gap = 0.5;
  Simulation sim(d, buildParticles(d));
  double fastest = 0.0;
  for (int s = 0; s < 300; ++s)
    fastest = std::max(fastest, sim.step().max_speed);
  CHECK(fastest < 1e-6);
}

TEST_CASE("a standing wave keeps the rows at the tank walls together with the fluid-gradient "
          "extrapolation",
          "[solver][walls]") {
  // With the default wall treatment (Adami's hydrostatic extrapolation, the guard at one
  // spacing) the particles next to the walls pair up: the closest fluid pair is 0.12 dx apart
  // at t = 2.8 s and the wave breaks up at 3.20 s. With these two, 0.56 dx at 2.8 s (the
  // periodic flume, no walls at all: 0.59 dx) and the break-up comes at 4.41 s.
  CaseDefinition d = standingWave();
  d.scheme.ppe.wall_extrapolation = WallExtrapolation::FluidGradient;
  d.scheme.ppe.wall_guard_gap = 0.5;
  REQUIRE_NOTHROW(d.validate());
  Simulation sim(d, buildParticles(d));
  double first_peak = 0.0;
  for (int s = 0; s < 2800; ++s) {
    const StepDiagnostics& diag = sim.step();
    if (diag.time < 0.2)
      first_peak = std::max(first_peak, diag.kinetic_energy);
  }
  // No two fluid particles closer than 0.4 spacings: the rows have not paired up.
  const ParticleSet& p = sim.state();
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p.kind[i] == Kind::Fluid && p.kind[j] == Kind::Fluid)
        closest = std::min(closest, (p.position[i] - p.position[j]).norm());
  INFO("closest fluid pair " << closest / d.dx << " dx at t = " << p.time);
  CHECK(closest > 0.4 * d.dx);
  CHECK(sim.diagnostics().kinetic_energy < 1.5 * first_peak);
}
