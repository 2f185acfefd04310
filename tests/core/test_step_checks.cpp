// The per-step fault checks (solver/step_checks.hpp): each check is provoked on a small tank
// and must name step, time, particle, position and the check; the Simulation keeps the last
// good state when one fires.
#include "cases/scene_builder.hpp"
#include "solver/simulation.hpp"
#include "solver/step_checks.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace isph2;

namespace {

/// 10 x 6 fluid particles (dx = 0.04) in a 0.4 m x 0.4 m tank, hydrostatic, dt = 1e-3 s.
CaseDefinition smallTank() {
  CaseDefinition d;
  d.name = "step checks";
  d.dx = 0.04;
  d.tank = Tank{0.4, 0.4};
  d.fluid.push_back({Vec2::Zero(), Vec2(0.4, 0.24)});
  d.domain_lo = Vec2(-0.2, -0.2);
  d.domain_hi = Vec2(0.6, 0.8);
  d.physics.gravity = Vec2(0.0, -9.81);
  d.initial.pressure = InitialPressure::Hydrostatic;
  d.time.dt = 1e-3;
  return d;
}

std::size_t firstFluid(const ParticleSet& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid)
      return i;
  return 0;
}

std::size_t firstOf(const ParticleSet& p, Kind k) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == k)
      return i;
  FAIL("no particle of that kind");
  return 0;
}

struct Provoked {
  std::string check;
  std::int64_t particle = -2;
  std::string message;
};

/// Runs checkStep on a state changed by `spoil`; returns what it threw (check "" if nothing).
Provoked provoke(CaseDefinition d, const std::function<void(CaseDefinition&, ParticleSet&)>& spoil,
                 std::optional<std::size_t> previous_surface = std::nullopt,
                 std::size_t surface_now = 0) {
  ParticleSet p = buildParticles(d);
  spoil(d, p);
  StepDiagnostics diag;
  diag.step = 7;
  diag.time = 0.007;
  diag.dt = d.time.dt; // a fixed-dt step: its dt is the case's (after spoil changed it)
  diag.surface_particles = surface_now;
  try {
    checkStep(d, p, diag, energies(p, d.physics.gravity), previous_surface);
  } catch (const NumericalFailure& f) {
    CHECK(f.step == 7);
    CHECK(f.time == 0.007);
    if (f.particle >= 0) { // bit for bit: the position itself may be the NaN
      const Vec2& r = p.position[static_cast<std::size_t>(f.particle)];
      CHECK(std::memcmp(f.position.data(), r.data(), sizeof(double) * 2) == 0);
    }
    return {f.check, f.particle, f.what()};
  }
  return {};
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

} // namespace

TEST_CASE("an unspoilt state passes every check", "[solver][checks]") {
  CHECK(provoke(smallTank(), [](CaseDefinition&, ParticleSet&) {}).check.empty());
}

TEST_CASE("a non-finite value in any field is a NaN failure naming field and particle",
          "[solver][checks]") {
  using Spoil = std::function<void(ParticleSet&, std::size_t)>;
  struct Row {
    const char* field;
    Kind kind;
    Spoil spoil;
  };
  const std::vector<Row> rows = {
      {"position", Kind::Fluid, [](ParticleSet& p, std::size_t i) { p.position[i].x() = kNaN; }},
      {"velocity", Kind::Fluid, [](ParticleSet& p, std::size_t i) { p.velocity[i].y() = kInf; }},
      {"pressure", Kind::Wall, [](ParticleSet& p, std::size_t i) { p.pressure[i] = kNaN; }},
      {"density", Kind::Fluid, [](ParticleSet& p, std::size_t i) { p.density[i] = kNaN; }},
      {"volume", Kind::Dummy, [](ParticleSet& p, std::size_t i) { p.volume[i] = -kInf; }},
      {"mass", Kind::Fluid, [](ParticleSet& p, std::size_t i) { p.mass[i] = kNaN; }},
      {"det_L", Kind::Wall, [](ParticleSet& p, std::size_t i) { p.det_L[i] = kNaN; }},
      {"lambda_min", Kind::Fluid, [](ParticleSet& p, std::size_t i) { p.lambda_min[i] = kInf; }},
      {"surface_normal", Kind::Fluid,
       [](ParticleSet& p, std::size_t i) { p.surface_normal[i].x() = kNaN; }},
  };
  for (const Row& row : rows) {
    INFO(row.field);
    std::size_t at = 0;
    const Provoked r = provoke(smallTank(), [&](CaseDefinition&, ParticleSet& p) {
      at = firstOf(p, row.kind) + 1; // not the first particle: the index must be the spoilt one
      while (p.kind[at] != row.kind)
        ++at;
      row.spoil(p, at);
    });
    INFO(r.message);
    CHECK(r.check == "NaN");
    CHECK(r.particle == static_cast<std::int64_t>(at));
    CHECK(r.message.find(std::string("non-finite ") + row.field) != std::string::npos);
    CHECK(r.message.find("step 7, t = 0.007 s, particle " + std::to_string(at)) !=
          std::string::npos);
  }
}

TEST_CASE("each time-step limit is its own check", "[solver][checks]") {
  SECTION("CFL names the fastest particle") {
    std::size_t fast = 0;
    const Provoked r = provoke(smallTank(), [&](CaseDefinition&, ParticleSet& p) {
      fast = firstFluid(p) + 3;
      p.velocity[fast] = Vec2(100.0, 0.0); // 0.5 h / v = 2.6e-4 s < dt
    });
    CHECK(r.check == "CFL");
    CHECK(r.particle == static_cast<std::int64_t>(fast));
    CHECK(r.message.find("exceeds the CFL limit") != std::string::npos);
  }
  SECTION("viscous") {
    const Provoked r = provoke(smallTank(), [](CaseDefinition& d, ParticleSet&) {
      d.physics.kinematic_viscosity = 10.0; // 0.125 h^2 / nu = 3.4e-5 s < dt
    });
    CHECK(r.check == "viscous");
    CHECK(r.message.find("exceeds the viscous limit") != std::string::npos);
  }
  SECTION("gravity") {
    const Provoked r = provoke(smallTank(), [](CaseDefinition& d, ParticleSet&) {
      d.physics.gravity = Vec2(0.0, -1e5); // 0.25 sqrt(h / g) = 5.7e-4 s < dt
    });
    CHECK(r.check == "gravity");
  }
}

TEST_CASE("a fluid particle outside the domain or behind a wall is named", "[solver][checks]") {
  struct Row {
    const char* what;
    Vec2 position;
    const char* check; ///< "" when the position is allowed
  };
  const double dx = 0.04;
  const std::vector<Row> rows = {
      {"beyond the domain's top", Vec2(0.2, 0.9), "left domain"},
      {"beyond the domain's side, above the walls", Vec2(-0.3, 0.5), "left domain"},
      {"behind the left wall layer", Vec2(-0.6 * dx, 0.1), "through wall"},
      {"behind the right wall layer", Vec2(0.4 + 0.6 * dx, 0.1), "through wall"},
      {"below the floor layer", Vec2(0.2, -0.6 * dx), "through wall"},
      {"in the wall layer, not behind it", Vec2(-0.4 * dx, 0.1), ""},
      {"over the wall top (a splash)", Vec2(-0.1, 0.45), ""},
  };
  for (const Row& row : rows) {
    INFO(row.what);
    std::size_t moved = 0;
    const Provoked r = provoke(smallTank(), [&](CaseDefinition&, ParticleSet& p) {
      moved = firstFluid(p) + 5;
      p.position[moved] = row.position;
    });
    INFO(r.message);
    CHECK(r.check == row.check);
    if (!std::string(row.check).empty()) {
      CHECK(r.particle == static_cast<std::int64_t>(moved));
      CHECK(r.message.find("particle " + std::to_string(moved) + " at (") != std::string::npos);
    }
  }
}

TEST_CASE("a sudden jump in the free-surface count is a surface collapse", "[solver][checks]") {
  struct Row {
    std::optional<std::size_t> before;
    std::size_t now;
    bool fails;
  };
  const std::vector<Row> rows = {
      {std::nullopt, 500, false}, // the first step: nothing to compare with
      {30, 61, true},             // factor 2.03 and 31 particles
      {30, 59, false},            // factor 1.97
      {100, 40, true},            // down by 2.5 and by 60
      {5, 24, false},             // factor 4.8 but only 19 particles
      {0, 21, true},              // from none to 21
      {0, 20, false},             // from none to 20: not more than 20
  };
  for (const Row& row : rows) {
    INFO("before " << (row.before ? std::to_string(*row.before) : "none") << ", now " << row.now);
    const Provoked r = provoke(
        smallTank(), [](CaseDefinition&, ParticleSet&) {}, row.before, row.now);
    CHECK((r.check == "surface collapse") == row.fails);
    if (row.fails) {
      CHECK(r.message.find("went from " + std::to_string(*row.before) + " to " +
                           std::to_string(row.now)) != std::string::npos);
      CHECK(r.message.find("step 7, t = 0.007 s") != std::string::npos);
    }
  }
  SECTION("the thresholds are settings; a factor of 0 switches the check off") {
    CaseDefinition d = smallTank();
    d.scheme.checks.surface_jump_factor = 0.0;
    CHECK(provoke(
              d, [](CaseDefinition&, ParticleSet&) {}, 10, 400)
              .check.empty());
    d.scheme.checks.surface_jump_factor = 1.5;
    d.scheme.checks.surface_jump_min = 5;
    CHECK(provoke(
              d, [](CaseDefinition&, ParticleSet&) {}, 10, 16)
              .check == "surface collapse");
  }
}

TEST_CASE("the Simulation compares with the previous step's count and keeps the good state",
          "[solver][checks]") {
  CaseDefinition d = smallTank();
  ParticleSet later = buildParticles(d);
  later.step = 5; // a state from the middle of a run whose step found no surface particle
  later.time = 0.005;
  std::fill(later.free_surface.begin(), later.free_surface.end(), 0);
  d.scheme.checks.surface_jump_min = 3; // the top row of 10 particles is a jump from 0
  Simulation sim(d, later, d.physics.density);
  const ParticleSet before = sim.state();
  try {
    sim.step();
    FAIL("no surface collapse");
  } catch (const NumericalFailure& f) {
    CHECK(f.check == "surface collapse");
    CHECK(f.step == 6);
  }
  CHECK(sim.state().step == before.step);
  CHECK(sim.state().position == before.position);
  CHECK(sim.state().pressure == before.pressure);
}

TEST_CASE("a particle flung out of the domain fails the step and keeps the good state",
          "[solver][checks]") {
  CaseDefinition d = smallTank();
  d.domain_hi.y() = 0.3;
  ParticleSet p = buildParticles(d);
  const std::size_t flung = firstFluid(p) + 5; // a fluid particle, lifted to just below the top
  p.position[flung].y() = 0.299;
  p.velocity[flung] = Vec2(0.0, 20.0); // 2 cm in one step of 1 ms: to y = 0.319
  Simulation sim(d, p);
  const ParticleSet before = sim.state();
  try {
    sim.step();
    FAIL("no failure");
  } catch (const NumericalFailure& f) {
    CHECK(f.check == "left domain");
    CHECK(f.particle == static_cast<std::int64_t>(flung));
  }
  CHECK(sim.state().velocity == before.velocity);
  CHECK(sim.state().time == before.time);
}

TEST_CASE("the energy budget's four phases add up to the step's change of total energy",
          "[solver][diagnostics]") {
  CaseDefinition d = smallTank();
  d.initial.disorder = 0.25;
  d.scheme.shifting.enabled = GENERATE(false, true);
  Simulation sim(d, buildParticles(d));
  const Energies start = energies(sim.state(), d.physics.gravity);
  double total = start.kinetic + start.potential;
  for (int s = 0; s < 5; ++s) {
    const StepDiagnostics& g = sim.step();
    const EnergyBudget& e = g.energy_change;
    CHECK(e.forces + e.advection + e.pressure + e.shift ==
          Approx(g.total_energy - total).margin(1e-12 * std::abs(total)));
    CHECK(e.forces != 0.0); // gravity does work on v^n
    CHECK(e.advection != 0.0);
    CHECK((e.shift != 0.0) == d.scheme.shifting.enabled);
    total = g.total_energy;
  }
}

TEST_CASE("without gravity the energy budget is the pressure's alone, and the noise damping's "
          "where it is on",
          "[solver][diagnostics]") {
  CaseDefinition d = test::rotatingSquareCase(0.1);
  d.scheme.noise_damping = GENERATE(0.0, 4.0); // the paper's scheme; the I-SPH(2) default
  Simulation sim(d, buildParticles(d));
  double kinetic = -1.0, forces = 0.0;
  for (int s = 0; s < 3; ++s) {
    const StepDiagnostics& g = sim.step();
    if (d.scheme.noise_damping == 0.0)
      CHECK(g.energy_change.forces == 0.0);
    else
      CHECK(g.energy_change.forces <= 0.0); // the damping only takes energy out
    forces += g.energy_change.forces;
    CHECK(g.energy_change.advection == 0.0);
    CHECK(g.energy_change.shift == 0.0);
    if (kinetic >= 0.0)
      CHECK(g.energy_change.forces + g.energy_change.pressure ==
            Approx(g.kinetic_energy - kinetic).margin(1e-15));
    kinetic = g.kinetic_energy;
  }
  // The first step's rigid rotation on the lattice is linear, so undamped; the next are not.
  CHECK((forces < 0.0) == (d.scheme.noise_damping > 0.0));
}
