// hypre's BoomerAMG solvers (solver.type gmres_amg, bicgstab_amg) on the SPH(2) pressure
// matrix of a disordered particle square, against BiCGSTAB + ILU(0); and their settings.
#include "cases/case_loader.hpp"
#include "cases/scene_builder.hpp"
#include "kernels/kernels.hpp"
#include "operators/geometry.hpp"
#include "operators/sph2_operators.hpp"
#include "pressure/linear_solver.hpp"
#include "solver/simulation.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace isph2;

#ifdef ISPH2_HAVE_HYPRE

namespace {

/// A PPE and which particle each of its rows is.
struct Ppe {
  SparseMatrix A;
  std::vector<std::uint32_t> particle_of;
};

/// The unknowns of sph2Ppe: all but the outer two rings.
bool interior(int n, int ix, int iy) {
  return ix >= 2 && iy >= 2 && ix < n - 2 && iy < n - 2;
}

/// The SPH(2) PPE of an n x n square of disordered particles, -lap p = 1 on the unknowns and
/// p = 0 on the others (the free surface, as PpeSystem drops it): non-symmetric, since the
/// SPH(2) coefficients c_ij and c_ji of a disordered pair differ. Particle k sits at lattice
/// site site[k] = ix * n + iy (site[k] = k unless shuffled: as in a flow that has mixed its
/// particles, neighbours in space are then far apart in index) and is an unknown when
/// unknown(k, ix, iy); its rows in particle order, as PpeSystem numbers them.
template <class Unknown>
Ppe sph2PpeOf(int n, std::uint32_t seed, Unknown unknown, bool shuffled = false) {
  const double dx = 1.0 / n;
  const auto sites = test::lattice(n, n, dx, 0.2, seed);
  std::vector<std::size_t> site(sites.size());
  std::iota(site.begin(), site.end(), std::size_t{0});
  if (shuffled) {
    std::mt19937 random(seed);
    std::shuffle(site.begin(), site.end(), random);
  }
  std::vector<Vec2> points(sites.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    points[k] = sites[site[k]];
  const std::vector<double> volume(points.size(), dx * dx);
  const Geometry g = buildGeometry(points, volume, makeKernel("wendland_c2", 1.3 * dx));
  const PpeStencil stencil = ppeStencilSph2(g, buildSph2Geometry(g));
  std::vector<int> row(points.size(), -1);
  Ppe ppe;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const int ix = static_cast<int>(site[k]) / n, iy = static_cast<int>(site[k]) % n;
    if (unknown(k, ix, iy)) {
      row[k] = static_cast<int>(ppe.particle_of.size());
      ppe.particle_of.push_back(static_cast<std::uint32_t>(k));
    }
  }
  std::vector<Eigen::Triplet<double, int>> t;
  const auto& nl = g.neighbours;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (row[i] < 0)
      continue;
    double diagonal = 0.0;
    for (std::size_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
      diagonal += stencil.c[k];
      if (const int j = row[nl.indices[k]]; j >= 0)
        t.emplace_back(row[i], j, -stencil.c[k]);
    }
    t.emplace_back(row[i], row[i], diagonal);
  }
  const int rows = static_cast<int>(ppe.particle_of.size());
  ppe.A.resize(rows, rows);
  ppe.A.setFromTriplets(t.begin(), t.end());
  ppe.A.makeCompressed();
  return ppe;
}

SparseMatrix sph2Ppe(int n, std::uint32_t seed) {
  return sph2PpeOf(n, seed, [n](std::size_t, int ix, int iy) { return interior(n, ix, iy); }).A;
}

double asymmetry(const SparseMatrix& A) {
  const SparseMatrix At = A.transpose();
  return (A - At).norm() / A.norm();
}

struct Solved {
  Eigen::VectorXd x;
  SolveReport report;
};

Solved solveWith(LinearSolverKind kind, const SparseMatrix& A, const Eigen::VectorXd& b,
                 int aggressive_levels = LinearSolverSettings{}.amg_aggressive_levels) {
  LinearSolverSettings s;
  s.kind = kind;
  s.tolerance = 1e-10;
  s.amg_aggressive_levels = aggressive_levels;
  auto solver = makeLinearSolver(s);
  solver->compute(A);
  Solved out;
  out.report = solver->solve(b, out.x);
  return out;
}

/// hypre BiCGSTAB + BoomerAMG with the default settings.
std::unique_ptr<LinearSolver> bicgstabAmg() {
  LinearSolverSettings s;
  s.kind = LinearSolverKind::BicgstabAmg;
  return makeLinearSolver(s);
}

} // namespace

TEST_CASE("the AMG solvers solve the non-symmetric SPH(2) PPE as BiCGSTAB + ILU(0) does",
          "[solver][amg]") {
  const SparseMatrix A = sph2Ppe(40, 7);
  REQUIRE(asymmetry(A) > 1e-3); // the test is about a non-symmetric matrix
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const Solved ilu0 = solveWith(LinearSolverKind::BicgstabIlu0, A, b);
  REQUIRE(ilu0.report.converged);
  // Fewer iterations than ILU(0) with the classical hierarchy (GMRES 10, BiCGSTAB 6 against
  // 14); aggressive coarsening of the finest level (the default, a cheaper set-up) needs more
  // at this size (GMRES 20) and is only held to the same solution.
  for (int aggressive : {0, 1})
    for (auto kind : {LinearSolverKind::GmresAmg, LinearSolverKind::BicgstabAmg}) {
      const Solved amg = solveWith(kind, A, b, aggressive);
      INFO(name(kind) << ", aggressive levels " << aggressive << ": " << amg.report.iterations
                      << " iterations, residual " << amg.report.residual
                      << " (ILU(0): " << ilu0.report.iterations << ")");
      CHECK(amg.report.converged);
      CHECK(amg.report.residual <= 1e-10);
      if (aggressive == 0)
        CHECK(amg.report.iterations < ilu0.report.iterations);
      CHECK((amg.x - ilu0.x).norm() <= 1e-8 * ilu0.x.norm());
    }
}

TEST_CASE("AMG iterations stay nearly flat when the particles are refined", "[solver][amg]") {
  // 1,296 and 12,996 unknowns: ILU(0)'s iterations grow about as N^0.5 on such matrices.
  std::vector<int> iterations;
  for (int n : {40, 118}) {
    const SparseMatrix A = sph2Ppe(n, 11);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
    const Solved amg = solveWith(LinearSolverKind::GmresAmg, A, b);
    INFO(A.rows() << " unknowns: " << amg.report.iterations << " iterations");
    CHECK(amg.report.converged);
    iterations.push_back(amg.report.iterations);
  }
  CHECK(iterations[1] <= 1.5 * iterations[0]);
}

TEST_CASE("an AMG hierarchy kept across matrices still solves each to tolerance", "[solver][amg]") {
  LinearSolverSettings s;
  s.kind = LinearSolverKind::GmresAmg;
  s.tolerance = 1e-9;
  s.amg_setup_interval = 3;
  auto solver = makeLinearSolver(s);
  // Different particle disorder each "step", and a size change at the fourth (which must
  // rebuild the hierarchy rather than reuse one of the wrong size).
  const int sizes[] = {30, 30, 30, 32, 32, 30};
  Eigen::VectorXd x;
  for (int step = 0; step < 6; ++step) {
    const SparseMatrix A = sph2Ppe(sizes[step], 100 + static_cast<std::uint32_t>(step));
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), 0.5, 1.5);
    solver->compute(A);
    const SolveReport r = solver->solve(b, x);
    INFO("step " << step << ": " << r.iterations << " iterations, residual " << r.residual);
    CHECK(r.converged);
    CHECK((b - A * x).norm() <= 1e-9 * b.norm());
  }
}

namespace {

/// Shuffled particles (see sph2PpeOf), all but the outer two rings unknown.
Ppe mixedPpe(int n, std::uint32_t seed) {
  return sph2PpeOf(
      n, seed, [n](std::size_t, int ix, int iy) { return interior(n, ix, iy); }, true);
}

/// The failure of PySPH's dam break (docs/amg_solver.md) in small: mixedPpe's particles with
/// as many unknowns, but the first unknown particle has become a surface one and the last
/// particle of the outer rings an unknown, so every row between them is the next particle's.
Ppe shiftedRows(int n, std::uint32_t seed) {
  const Ppe before = mixedPpe(n, seed);
  const std::size_t leaves = before.particle_of.front();
  std::size_t joins = 0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(n * n); ++k)
    if (!std::binary_search(before.particle_of.begin(), before.particle_of.end(), k))
      joins = k;
  return sph2PpeOf(
      n, seed,
      [&](std::size_t k, int ix, int iy) {
        return k == joins || (k != leaves && interior(n, ix, iy));
      },
      true);
}

} // namespace

TEST_CASE("a kept AMG hierarchy that does not converge on a later matrix is rebuilt for it",
          "[solver][amg]") {
  // Told only the matrices (compute(A)), the solver cannot see that the rows are other
  // particles and keeps the hierarchy. 3,136 unknowns, the classical hierarchy (no aggressive
  // coarsening, as before the retry was added): the first matrix takes 5 BiCGSTAB (8 GMRES)
  // iterations; the second with the kept hierarchy needed 102 (145), twice the budget of 50,
  // before the retry (with it 30 + 4).
  const int n = 60;
  const Ppe before = mixedPpe(n, 5);
  const Ppe after = shiftedRows(n, 5);
  REQUIRE(before.A.rows() == after.A.rows());
  for (auto kind : {LinearSolverKind::BicgstabAmg, LinearSolverKind::GmresAmg}) {
    LinearSolverSettings s;
    s.kind = kind;
    s.max_iterations = 50;
    s.amg_aggressive_levels = 0;
    auto solver = makeLinearSolver(s);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(before.A.rows());
    Eigen::VectorXd x;
    solver->compute(before.A);
    const SolveReport first = solver->solve(b, x);
    REQUIRE(first.converged);
    solver->compute(after.A);
    x.setZero();
    const SolveReport r = solver->solve(b, x);
    INFO(name(kind) << ": " << r.iterations << " iterations (set-up matrix: " << first.iterations
                    << "), residual " << r.residual << ", " << r.retries << " retries");
    CHECK(r.converged);
    CHECK((b - after.A * x).norm() <= 1e-8 * b.norm());
  }
}

TEST_CASE("a retried AMG solve is reported, one that converges with the kept hierarchy is not",
          "[solver][amg]") {
  const int n = 40;
  const Ppe before = mixedPpe(n, 5);
  auto solver = bicgstabAmg();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(before.A.rows());
  Eigen::VectorXd x;
  solver->compute(before.A);
  CHECK(solver->solve(b, x).retries == 0);
  solver->compute(before.A); // the same matrix: the kept hierarchy is its own
  x.setZero();
  const SolveReport same = solver->solve(b, x);
  CHECK(same.converged);
  CHECK(same.retries == 0);
  const Ppe after = shiftedRows(n, 5); // compute() keeps a reference to its matrix
  solver->compute(after.A);
  x.setZero();
  const SolveReport shifted = solver->solve(b, x);
  INFO(shifted.iterations << " iterations");
  CHECK(shifted.converged);
  CHECK(shifted.retries == 1);
}

TEST_CASE("an AMG hierarchy is rebuilt when its rows are other particles of the same count",
          "[solver][amg]") {
  // Told which particle each row is, the solver rebuilds before solving: no retry, and as
  // few iterations as the first matrix needed.
  const int n = 40;
  const Ppe before = mixedPpe(n, 5);
  const Ppe after = shiftedRows(n, 5);
  auto solver = bicgstabAmg();
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(before.A.rows());
  Eigen::VectorXd x;
  solver->computeForRows(before.A, before.particle_of);
  const SolveReport first = solver->solve(b, x);
  REQUIRE(first.converged);
  solver->computeForRows(after.A, after.particle_of);
  x.setZero();
  const SolveReport r = solver->solve(b, x);
  INFO(r.iterations << " iterations, set-up matrix " << first.iterations);
  CHECK(r.converged);
  CHECK(r.retries == 0);
  CHECK(r.iterations <= first.iterations + 2);
}

TEST_CASE("an AMG solver held to an impossible budget reports the failure", "[solver][amg]") {
  const SparseMatrix A = sph2Ppe(30, 3);
  LinearSolverSettings s;
  s.kind = LinearSolverKind::BicgstabAmg;
  s.tolerance = 1e-14;
  s.max_iterations = 1;
  auto solver = makeLinearSolver(s);
  solver->compute(A);
  Eigen::VectorXd x;
  const SolveReport r = solver->solve(Eigen::VectorXd::Ones(A.rows()), x);
  CHECK_FALSE(r.converged);
  CHECK(r.message.find("after 1 iterations") != std::string::npos);
}

TEST_CASE("a simulation with bicgstab_amg keeps the pressures of bicgstab_ilu0", "[solver][amg]") {
  // A rotating square of 400 particles, 15 steps: the hierarchy is kept over steps 2-10
  // (amg_setup_interval 10) and rebuilt at step 11; each solve to 1e-10.
  CaseDefinition d = test::rotatingSquareCase(0.05);
  d.scheme.solver.tolerance = 1e-10;
  CaseDefinition amg = d;
  amg.scheme.solver.kind = LinearSolverKind::BicgstabAmg;
  Simulation a(d, buildParticles(d)), b(amg, buildParticles(amg));
  for (int step = 0; step < 15; ++step) {
    a.step();
    b.step();
    INFO("step " << step + 1 << ": " << b.diagnostics().ppe_iterations << " AMG iterations, "
                 << a.diagnostics().ppe_iterations << " ILU(0)");
    REQUIRE(b.diagnostics().ppe_converged);
  }
  const auto& p = a.state().pressure;
  const auto& q = b.state().pressure;
  REQUIRE(p.size() == q.size());
  double diff = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    diff += (p[i] - q[i]) * (p[i] - q[i]);
    norm += p[i] * p[i];
  }
  CHECK(std::sqrt(diff) <= 1e-9 * std::sqrt(norm)); // measured 1.6e-12
}

#else

TEST_CASE("a build without hypre rejects the AMG solver types by name", "[solver][amg]") {
  LinearSolverSettings s;
  s.kind = LinearSolverKind::GmresAmg;
  CHECK_THROWS_WITH(s.validate(), Catch::Contains("gmres_amg") && Catch::Contains("hypre"));
}

#endif

TEST_CASE("bad AMG settings are errors naming the case file, the key and the value",
          "[solver][amg]") {
  const std::string base = "[geometry]\ntank = { width = 1.0, height = 1.0 }\n"
                           "fluid = [{ origin = [0.0, 0.0], size = [0.5, 0.5] }]\n"
                           "[resolution]\ndx = 0.05\n[time]\ndt = 1e-3\nend = 0.01\n";
  const std::pair<std::string, std::vector<std::string>> rows[] = {
      {"[solver]\ntype = \"gmres_amg\"\namg_setup_interval = 0\n",
       {"solver.amg_setup_interval", "0", "at least 1"}},
      {"[solver]\namg_strong_threshold = 1.5\n", {"solver.amg_strong_threshold", "1.5", "(0, 1)"}},
      {"[solver]\namg_aggressive_levels = -1\n",
       {"solver.amg_aggressive_levels", "-1", "at least 0"}},
      {"[solver]\ntype = \"amg\"\n", {"solver.type", "\"amg\"", "gmres_amg", "bicgstab_amg"}},
  };
  for (const auto& [text, parts] : rows) {
    INFO(text);
    try {
      (void)loadCaseText(base + text, "amg_case.toml");
      FAIL("no error");
    } catch (const std::exception& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("amg_case.toml") != std::string::npos);
      for (const auto& part : parts)
        CHECK(what.find(part) != std::string::npos);
    }
  }
}
