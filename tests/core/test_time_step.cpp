// The adaptive time step (solver/time_step.hpp): each limit and the growth bound binds when
// it is the smallest, steps land exactly on the output and end times, a restart continues
// bit for bit, and a fixed dt is what it always was.
#include "cases/scene_builder.hpp"
#include "solver/simulation.hpp"
#include "solver/step_checks.hpp"
#include "solver/time_step.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace isph2;

namespace {

/// The coarse still-water tank (dx 4 cm, 10 x 6 fluid particles), adaptive, starting at 1 ms.
CaseDefinition adaptiveTank() {
  CaseDefinition d = test::hydrostaticTankCase(0.04, 0.4, 0.24);
  d.time.adaptive = true;
  d.time.dt = 1e-3;
  d.time.end_time = 10.0;
  d.output.interval = 10.0;
  return d;
}

/// The tank's particles as the state after a step of `previous` s, fluid moving at `speed`.
ParticleSet movingState(const CaseDefinition& d, double speed, double previous) {
  ParticleSet p = buildParticles(d);
  p.step = 5;
  p.dt = previous;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid)
      p.velocity[i] = Vec2(0.6 * speed, 0.8 * speed);
  return p;
}

struct Run {
  std::vector<double> times, dts, natural;
  ParticleSet last;
};

Run runUntil(const CaseDefinition& d, double end) {
  Simulation sim(d, buildParticles(d));
  Run r;
  while (sim.state().time < end) {
    const double dt = sim.step().dt;
    r.times.push_back(sim.state().time);
    r.dts.push_back(dt);
    r.natural.push_back(sim.state().dt);
  }
  r.last = sim.state();
  return r;
}

bool sameBits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

} // namespace

TEST_CASE("an adaptive dt is the smallest of the limits, the growth bound and dt_max",
          "[solver][time step]") {
  CaseDefinition d = adaptiveTank();
  d.physics.kinematic_viscosity = 1e-6;
  const double h = d.scheme.h_over_dx * d.dx;
  const double gravity_limit = 0.25 * std::sqrt(h / 9.81); // 1.8e-2 s
  auto natural = [&](double speed, double previous) {
    return planStep(d, movingState(d, speed, previous)).natural;
  };
  SECTION("CFL: cfl h / v for fast fluid") {
    CHECK(natural(10.0, 1.0) == Approx(0.5 * h / 10.0).epsilon(1e-12));
  }
  SECTION("gravity: 0.25 sqrt(h / |g|) for fluid at rest") {
    CHECK(natural(0.0, 1.0) == Approx(gravity_limit).epsilon(1e-12));
  }
  SECTION("viscous: 0.125 h^2 / nu for a viscous fluid") {
    d.physics.kinematic_viscosity = 1.0;
    CHECK(natural(0.0, 1.0) == Approx(0.125 * h * h).epsilon(1e-12));
  }
  SECTION("growth: 1.1 x the previous step") {
    CHECK(natural(0.0, 1e-4) == Approx(1.1e-4).epsilon(1e-12));
    d.time.dt_growth = 1.5;
    CHECK(natural(0.0, 1e-4) == Approx(1.5e-4).epsilon(1e-12));
  }
  SECTION("dt_max") {
    d.time.dt_max = 2e-3;
    CHECK(natural(0.0, 1.0) == 2e-3);
  }
  SECTION("the first step: time.dt (dt_initial), whatever the state's dt") {
    ParticleSet p = movingState(d, 0.0, 1.0);
    p.step = 0;
    CHECK(planStep(d, p).natural == 1e-3);
  }
  SECTION("the binding limit is never exceeded") {
    for (double speed : {0.0, 0.1, 1.0, 3.0, 30.0})
      for (double previous : {1e-5, 1e-3, 1.0}) {
        const double dt = natural(speed, previous);
        const DtLimits l = dtLimits(d, speed);
        CHECK(dt > 0.0);
        CHECK(dt <= l.cfl);
        CHECK(dt <= l.viscous);
        CHECK(dt <= l.gravity);
        CHECK(dt <= 1.1 * previous);
      }
  }
}

TEST_CASE("adaptive steps land exactly on every output time and on the end, never past one",
          "[solver][time step]") {
  CaseDefinition d = adaptiveTank();
  d.output.interval = 0.01;
  d.output.diagnostics_interval = 0.0035; // not commensurate with the particle frames
  d.time.end_time = 0.03;
  const Run r = runUntil(d, d.time.end_time);
  REQUIRE(r.times.back() == d.time.end_time);
  std::vector<double> landings;
  for (int k = 1; k * 0.01 <= d.time.end_time; ++k)
    landings.push_back(k * 0.01);
  for (int k = 1; k * 0.0035 <= d.time.end_time; ++k)
    landings.push_back(k * 0.0035);
  for (double t : landings) {
    INFO("output time " << t);
    CHECK(std::find(r.times.begin(), r.times.end(), t) != r.times.end());
    for (std::size_t i = 1; i < r.times.size(); ++i) // no step jumps over it
      CHECK(!(r.times[i - 1] < t && r.times[i] > t));
  }
  double previous_time = 0.0;
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    INFO("step " << i + 1);
    CHECK(r.dts[i] > 0.0);
    CHECK(r.dts[i] <= r.natural[i]); // shortened only
    CHECK(r.times[i] - previous_time == Approx(r.dts[i]).epsilon(1e-9));
    if (i > 0)
      CHECK(r.natural[i] <= 1.1 * r.natural[i - 1] * (1 + 1e-15));
    previous_time = r.times[i];
  }
  // It did adapt: from 1 ms towards the gravity limit (1.8e-2 s), capped by the landings.
  CHECK(*std::max_element(r.dts.begin(), r.dts.end()) > 2e-3);
}

TEST_CASE("a restart from a mid-run state continues an adaptive run bit for bit",
          "[solver][time step]") {
  CaseDefinition d = adaptiveTank();
  d.output.interval = 0.01;
  d.time.end_time = 0.03;
  Simulation whole(d, buildParticles(d));
  std::vector<ParticleSet> states;
  for (int i = 0; i < 12; ++i) {
    whole.step();
    states.push_back(whole.state());
  }
  Simulation continued(d, states[4], whole.referenceDensity());
  for (int i = 5; i < 12; ++i)
    continued.step();
  CHECK(continued.state().time == whole.state().time);
  CHECK(continued.state().dt == whole.state().dt);
  CHECK(sameBits(continued.state().position, whole.state().position));
  CHECK(sameBits(continued.state().velocity, whole.state().velocity));
}

TEST_CASE("every phase of an adaptive step integrates over the step's dt, not time.dt",
          "[solver][time step]") {
  // dt_max holds the adaptive run at the fixed run's 1 ms while its time.dt (the first
  // step's bound) is 2 ms: a phase that read time.dt would integrate twice as far.
  CaseDefinition fixed = test::hydrostaticTankCase(0.04, 0.4, 0.24);
  fixed.scheme.ppe.alpha = 0.01; // the density-invariance source (1/dt^2) too
  fixed.physics.kinematic_viscosity = 1e-3;
  fixed.output.interval = 1.0;
  fixed.time.end_time = 1.0;
  CaseDefinition adaptive = fixed;
  adaptive.time.adaptive = true;
  adaptive.time.dt = 2e-3;
  adaptive.time.dt_max = 1e-3;
  Simulation a(fixed, buildParticles(fixed)), b(adaptive, buildParticles(adaptive));
  for (int i = 0; i < 8; ++i) {
    a.step();
    CHECK(b.step().dt == 1e-3);
  }
  // No landing in 8 ms, so the same arithmetic: the same bits.
  CHECK(a.state().time == b.state().time);
  CHECK(sameBits(a.state().position, b.state().position));
  CHECK(sameBits(a.state().velocity, b.state().velocity));
  CHECK(a.state().pressure == b.state().pressure);
}

TEST_CASE("a fixed dt ignores the limits and the output times", "[solver][time step]") {
  CaseDefinition d = test::hydrostaticTankCase(0.04, 0.4, 0.24);
  d.output.interval = 0.0015; // not a multiple of dt: nothing lands on it
  d.output.diagnostics_interval = 0.0007;
  d.time.end_time = 0.01;
  CHECK(planStep(d, movingState(d, 30.0, 1.0)).dt == 1e-3); // CFL would say 8.7e-4 s
  Simulation sim(d, buildParticles(d));
  double t = 0.0;
  for (int i = 0; i < 6; ++i) {
    CHECK(sim.step().dt == 1e-3);
    t += 1e-3; // the accumulated time, as ever
    CHECK(sim.state().time == t);
    CHECK(sim.state().dt == 1e-3);
  }
}

TEST_CASE("the CFL check allows an adaptive dt up to twice the limit at the step's end",
          "[solver][time step]") {
  // An adaptive dt is chosen from the speed at the step's start; an accelerating flow ends
  // the step faster. Only a speed that more than doubled within the step is a failure.
  auto check = [](bool adaptive, double dt_over_limit) {
    CaseDefinition d = adaptiveTank();
    d.time.adaptive = adaptive;
    const ParticleSet p = movingState(d, 5.0, 1e-3); // CFL 5.2e-3 s, gravity 1.8e-2 s
    StepDiagnostics diag;
    diag.step = 6;
    diag.dt = dt_over_limit * dtLimits(d, 5.0).cfl;
    d.time.dt = diag.dt; // the fixed case's dt is the step's
    try {
      checkStep(d, p, diag, energies(p, d.physics.gravity));
    } catch (const NumericalFailure& f) {
      return f.check;
    }
    return std::string();
  };
  CHECK(check(false, 1.5) == "CFL");
  CHECK(check(true, 1.5).empty());
  CHECK(check(true, 2.5) == "CFL");
}
