// The projection solver on problems with a known answer (fast versions; the long runs are
// documented commands, see docs/testing.md).
#include "cases/scene_builder.hpp"
#include "pressure/linear_solver.hpp"
#include "cases/initial_fields.hpp"
#include "solver/observables.hpp"
#include "solver/simulation.hpp"

#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace isph2;

namespace {

CaseDefinition hydrostaticTank(double dx) {
  CaseDefinition d = test::hydrostaticTankCase(dx);
  d.observables = ObservableSet::Hydrostatic;
  return d;
}

} // namespace

TEST_CASE("I-SPH(2) hydrostatic tank stays at rest with the hydrostatic bottom pressure",
          "[solver]") {
  CaseDefinition d = hydrostaticTank(0.02);
  Simulation sim(d, buildParticles(d));
  for (int s = 0; s < 300; ++s)
    sim.step();
  const auto o = observe(d, sim.state()); // time, p_bottom, exact, max_speed, limit, through
  INFO("t = " << o[0] << ": p_bottom " << o[1] << " vs rho g H " << o[2] << ", max speed "
              << o[3] << " (limit " << o[4] << "), through wall " << o[5]);
  CHECK(std::abs(o[1] - o[2]) <= 0.02 * o[2]);
  CHECK(o[3] < o[4]);
  CHECK(o[5] == 0);
  CHECK(sim.diagnostics().ppe_converged);
}

TEST_CASE("a periodic flume at rest stays at rest: the floor closes on itself at the seam",
          "[solver][periodic]") {
  // The tank periodic in x: no side walls; the water at the seam x = 0 = W must feel the
  // floor and the water across the seam exactly as everywhere else.
  CaseDefinition d = hydrostaticTank(0.02);
  d.periodic.x = true;
  d.periodic.lo = Vec2(0.0, 0.0);
  d.periodic.hi = Vec2(d.tank->width, 0.0);
  REQUIRE_NOTHROW(d.validate());
  const ParticleSet start = buildParticles(d);
  for (std::size_t i = 0; i < start.size(); ++i)
    if (start.kind[i] != Kind::Fluid)
      REQUIRE(start.position[i].y() < 0.0); // the floor only
  Simulation sim(d, start);
  for (int s = 0; s < 300; ++s)
    sim.step();
  const auto o = observe(d, sim.state());
  INFO("t = " << o[0] << ": p_bottom " << o[1] << " vs rho g H " << o[2] << ", max speed " << o[3]
              << " (limit " << o[4] << ")");
  CHECK(std::abs(o[1] - o[2]) <= 0.02 * o[2]);
  CHECK(o[3] < o[4]);
  // Columns at the seam move as the middle ones: every fluid particle within 1e-3 dx of x.
  double moved = 0.0;
  for (std::size_t i = 0; i < start.size(); ++i)
    if (start.kind[i] == Kind::Fluid)
      moved = std::max(
          moved,
          std::abs(d.periodic.minimumImage(sim.state().position[i] - start.position[i]).x()));
  CHECK(moved < 1e-3 * d.dx);
}

TEST_CASE("rotating-square initial pressure: the series gives -0.1473 rho omega^2 L^2 at the "
          "centre",
          "[solver]") {
  const double p = rotatingSquarePressure(Vec2(0.3, -0.2), Vec2(0.3, -0.2), 2.0, 1.5, 1000.0);
  CHECK(p / (1000.0 * 1.5 * 1.5 * 4.0) == Approx(-0.1473).margin(1e-4));
  // Zero on the edges (a free surface).
  CHECK(std::abs(rotatingSquarePressure(Vec2(1.3, 0.1), Vec2(0.3, -0.2), 2.0, 1.5, 1000.0)) <
        1e-9);
}

TEST_CASE("every linear-solver back-end solves the same PPE to its tolerance", "[solver]") {
  CaseDefinition d = hydrostaticTank(0.04);
  const ParticleSet p = buildParticles(d);
  // A small non-symmetric system: a 1D Laplacian with an upwind term.
  const int n = 200;
  std::vector<Eigen::Triplet<double, int>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.3);
    if (i > 0)
      t.emplace_back(i, i - 1, -1.2);
    if (i + 1 < n)
      t.emplace_back(i, i + 1, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd reference;
  for (auto kind : {LinearSolverKind::Umfpack, LinearSolverKind::BicgstabIlut,
                    LinearSolverKind::BicgstabIlu0, LinearSolverKind::BicgstabDiagonal}) {
    LinearSolverSettings s;
    s.kind = kind;
    s.tolerance = 1e-10;
    auto solver = makeLinearSolver(s);
    solver->compute(A);
    Eigen::VectorXd x;
    const SolveReport r = solver->solve(b, x);
    INFO(solver->name() << ": " << r.iterations << " iterations, residual " << r.residual);
    CHECK(r.converged);
    CHECK(r.residual <= 1e-10);
    if (reference.size() == 0)
      reference = x;
    CHECK((x - reference).norm() <= 1e-8 * reference.norm());
  }
  // A solver held to an impossible iteration budget reports the failure.
  LinearSolverSettings s;
  s.kind = LinearSolverKind::BicgstabDiagonal;
  s.tolerance = 1e-14;
  s.max_iterations = 1;
  auto solver = makeLinearSolver(s);
  solver->compute(A);
  Eigen::VectorXd x;
  const SolveReport r = solver->solve(b, x);
  CHECK_FALSE(r.converged);
  CHECK_FALSE(r.message.empty());
  CHECK(p.size() > 0);
}

TEST_CASE("every linear-solver back-end solves an empty system (a PPE without unknowns)",
          "[solver]") {
  // The composite PPE of a layer whose fluid particles are all on the surface has no
  // unknowns; CHOLMOD's factorisation crashed on the empty matrix, ILUT divided by zero.
  const SparseMatrix A(0, 0);
  const Eigen::VectorXd b(0);
  for (auto kind :
       {LinearSolverKind::Cholmod, LinearSolverKind::Umfpack, LinearSolverKind::BicgstabIlut,
        LinearSolverKind::BicgstabIlu0, LinearSolverKind::BicgstabDiagonal}) {
    LinearSolverSettings s;
    s.kind = kind;
    auto solver = makeLinearSolver(s);
    solver->compute(A);
    Eigen::VectorXd x;
    const SolveReport r = solver->solve(b, x);
    INFO(solver->name() << ": " << r.message);
    CHECK(r.converged);
    CHECK(x.size() == 0);
  }
}

TEST_CASE("a time step above the CFL limit is a numerical failure naming the check", "[solver]") {
  CaseDefinition d = hydrostaticTank(0.04);
  d.initial.velocity = InitialVelocity::RigidRotation;
  d.initial.omega = 500.0; // 100 m/s at the corners: fast enough that dt breaks the CFL limit at once
  d.initial.pressure = InitialPressure::Zero;
  Simulation sim(d, buildParticles(d));
  const ParticleSet before = sim.state();
  try {
    sim.step();
    FAIL("no numerical failure");
  } catch (const NumericalFailure& e) {
    CHECK(e.check == "CFL");
    CHECK(e.step == 1);
    CHECK(std::string(e.what()).find("CFL") != std::string::npos);
  }
  CHECK(sim.state().time == before.time); // the last good state is kept
  CHECK(sim.state().position == before.position);
}
