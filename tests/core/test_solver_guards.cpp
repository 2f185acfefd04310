// The solver's safeguards: the wall guard, the negative-pressure clamp (fast, exact checks).
#include "cases/scene_builder.hpp"
#include "kernels/kernels.hpp"
#include "operators/geometry.hpp"
#include "physics/wall_guard.hpp"
#include "solver/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

using namespace isph2;

TEST_CASE("the wall guard holds only fluid closer than one spacing that moves into the wall",
          "[solver][walls]") {
  const double dx = 0.01;
  // A floor wall particle at the origin (outward normal -y) and four fluid particles.
  const std::vector<Vec2> r = {Vec2(0, 0), Vec2(0, 0.8 * dx), Vec2(0.3 * dx, 0.9 * dx),
                               Vec2(0, 1.2 * dx), Vec2(0.7 * dx, 0.5 * dx)};
  const std::vector<double> volume(r.size(), dx * dx);
  const std::vector<Kind> kind = {Kind::Wall, Kind::Fluid, Kind::Fluid, Kind::Fluid, Kind::Fluid};
  std::vector<Vec2> normal(r.size(), Vec2::Zero());
  normal[0] = Vec2(0, -1);
  const Geometry g = buildGeometry(r, volume, makeKernel("wendland_c2", 1.3 * dx));
  std::vector<Vec2> v = {Vec2::Zero(), Vec2(1, -2), Vec2(1, 2), Vec2(1, -2), Vec2(1, -2)};
  const std::size_t changed = removeWallApproach(g, kind, normal, dx, v);
  CHECK(v[1] == Vec2(1, 0));  // close, moving down: the normal part is removed
  CHECK(v[2] == Vec2(1, 2));  // close, moving away: untouched
  CHECK(v[3] == Vec2(1, -2)); // more than one spacing away: untouched
  CHECK(v[4] == Vec2(1, -2)); // close but more than half a spacing sideways: untouched
  CHECK(changed == 1);
}

TEST_CASE("clamp_negative_pressure sets exactly the negative pressures of the solve to 0",
          "[solver]") {
  CaseDefinition d;
  d.name = "rotating square test";
  d.dx = 0.05;
  d.fluid.push_back({Vec2(-0.5, -0.5), Vec2(1.0, 1.0)});
  d.domain_lo = Vec2(-2, -2);
  d.domain_hi = Vec2(2, 2);
  d.initial.velocity = InitialVelocity::RigidRotation;
  d.initial.omega = 1.0;
  d.time.dt = 1e-3;
  CaseDefinition clamped = d;
  clamped.scheme.ppe.clamp_negative_pressure = true;
  Simulation keep(d, buildParticles(d)), clamp(clamped, buildParticles(clamped));
  keep.step();
  clamp.step();
  const auto& p = keep.state().pressure;
  const auto& q = clamp.state().pressure;
  REQUIRE(p.size() == q.size());
  std::size_t negative = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(q[i] == std::max(p[i], 0.0));
    negative += p[i] < 0.0;
  }
  CHECK(negative > p.size() / 2); // the rotating square's pressure is suction inside
}
