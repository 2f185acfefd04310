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

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace isph2;

namespace {

/// The SPH(2) PPE of an n x n square of disordered particles, -lap p = 1 inside and p = 0 on
/// the outer two rings (the free surface, as PpeSystem drops it): non-symmetric, since the
/// SPH(2) coefficients c_ij and c_ji of a disordered pair differ.
SparseMatrix sph2Ppe(int n, std::uint32_t seed) {
  const double dx = 1.0 / n;
  const auto points = test::lattice(n, n, dx, 0.2, seed);
  const std::vector<double> volume(points.size(), dx * dx);
  const Geometry g = buildGeometry(points, volume, makeKernel("wendland_c2", 1.3 * dx));
  const PpeStencil stencil = ppeStencilSph2(g, buildSph2Geometry(g));
  std::vector<int> row(points.size(), -1);
  int rows = 0;
  for (int ix = 0; ix < n; ++ix)
    for (int iy = 0; iy < n; ++iy)
      if (ix >= 2 && iy >= 2 && ix < n - 2 && iy < n - 2)
        row[static_cast<std::size_t>(ix * n + iy)] = rows++;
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
  SparseMatrix A(rows, rows);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

double asymmetry(const SparseMatrix& A) {
  const SparseMatrix At = A.transpose();
  return (A - At).norm() / A.norm();
}

struct Solved {
  Eigen::VectorXd x;
  SolveReport report;
};

Solved solveWith(LinearSolverKind kind, const SparseMatrix& A, const Eigen::VectorXd& b) {
  LinearSolverSettings s;
  s.kind = kind;
  s.tolerance = 1e-10;
  auto solver = makeLinearSolver(s);
  solver->compute(A);
  Solved out;
  out.report = solver->solve(b, out.x);
  return out;
}

} // namespace

#ifdef ISPH2_HAVE_HYPRE

TEST_CASE("the AMG solvers solve the non-symmetric SPH(2) PPE as BiCGSTAB + ILU(0) does",
          "[solver][amg]") {
  const SparseMatrix A = sph2Ppe(40, 7);
  REQUIRE(asymmetry(A) > 1e-3); // the test is about a non-symmetric matrix
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const Solved ilu0 = solveWith(LinearSolverKind::BicgstabIlu0, A, b);
  REQUIRE(ilu0.report.converged);
  for (auto kind : {LinearSolverKind::GmresAmg, LinearSolverKind::BicgstabAmg}) {
    const Solved amg = solveWith(kind, A, b);
    INFO(name(kind) << ": " << amg.report.iterations << " iterations, residual "
                    << amg.report.residual << " (ILU(0): " << ilu0.report.iterations << ")");
    CHECK(amg.report.converged);
    CHECK(amg.report.residual <= 1e-10);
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
