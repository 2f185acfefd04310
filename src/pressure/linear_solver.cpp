#include "pressure/linear_solver.hpp"

#include "pressure/ilu0.hpp"
#ifdef ISPH2_HAVE_HYPRE
#include "pressure/hypre_solver.hpp"
#endif

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/UmfPackSupport>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace isph2 {

SolveReport measuredReport(const SparseMatrix& A, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& x, int iterations, double tolerance) {
  SolveReport r;
  r.iterations = iterations;
  const double bnorm = b.norm();
  r.residual = bnorm > 0.0 ? (b - A * x).norm() / bnorm : (A * x).norm();
  r.converged = std::isfinite(r.residual) && r.residual <= tolerance;
  if (!r.converged) {
    std::ostringstream m;
    m << "relative residual " << std::scientific << std::setprecision(3) << r.residual << " after "
      << iterations << " iterations (tolerance " << tolerance << ")";
    r.message = m.str();
  }
  return r;
}

namespace {

/// A system without unknowns (the composite PPE of a layer whose fluid particles are all on
/// the surface): solved by the empty vector, with nothing factorised or preconditioned.
SolveReport emptySolution(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                          double tolerance) {
  x.resize(0);
  return measuredReport(A, b, x, 0, tolerance);
}

template <class Preconditioner>
class EigenBicgstab final : public LinearSolver {
public:
  explicit EigenBicgstab(const LinearSolverSettings& s, std::string name)
      : settings_(s), name_(std::move(name)) {
    solver_.setTolerance(s.tolerance);
    solver_.setMaxIterations(s.max_iterations);
    if constexpr (std::is_same_v<Preconditioner, Eigen::IncompleteLUT<double, int>>) {
      solver_.preconditioner().setDroptol(s.ilut_drop_tolerance);
      solver_.preconditioner().setFillfactor(s.ilut_fill_factor);
    }
  }
  void compute(const SparseMatrix& A) override {
    A_ = &A;
    if (A.rows() > 0) // the preconditioners divide by the size: an empty system skips them
      solver_.compute(A);
  }
  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    if (A_->rows() == 0)
      return emptySolution(*A_, b, x, settings_.tolerance);
    if (solver_.info() != Eigen::Success) {
      SolveReport r;
      r.message = "preconditioner could not be built (zero pivot?)";
      return r;
    }
    if (!settings_.warm_start || x.size() != b.size())
      x = Eigen::VectorXd::Zero(b.size());
    // BiCGSTAB stops on its recursive residual; the true one can be a hair above the
    // tolerance (1.000e-08 after 2 iterations, from a warm start on still water): then it
    // continues from where it stopped, a few times, before the report says so.
    int iterations = 0;
    SolveReport r;
    for (int attempt = 0; attempt < 4; ++attempt) {
      x = solver_.solveWithGuess(b, x);
      iterations += static_cast<int>(solver_.iterations());
      r = measuredReport(*A_, b, x, iterations, settings_.tolerance);
      if (r.converged || iterations >= settings_.max_iterations)
        break;
    }
    return r;
  }
  std::string name() const override { return name_; }
  void setTolerance(double relative) override {
    settings_.tolerance = relative;
    solver_.setTolerance(relative);
  }

private:
  LinearSolverSettings settings_;
  std::string name_;
  const SparseMatrix* A_ = nullptr;
  Eigen::BiCGSTAB<SparseMatrix, Preconditioner> solver_;
};

using ColumnMajorMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A direct factorisation (Eigen's wrappers of UMFPACK, CHOLMOD), which take compressed
/// columns: compute() factorises, solve() back-substitutes; one "iteration".
template <class Factorisation>
class EigenDirect final : public LinearSolver {
public:
  EigenDirect(const LinearSolverSettings& s, std::string name, std::string failure)
      : settings_(s), name_(std::move(name)), failure_(std::move(failure)) {}
  void compute(const SparseMatrix& A) override {
    A_ = &A;
    column_major_ = A;
    // No unknowns (every fluid particle on the surface, walls eliminated: the composite
    // PPE of a thin layer): CHOLMOD rejects an empty matrix and the process crashed in the
    // factorisation, so an empty system is solved by the empty vector without one.
    if (A.rows() > 0)
      solver_.compute(column_major_);
  }
  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    if (A_->rows() == 0)
      return emptySolution(*A_, b, x, settings_.tolerance);
    if (solver_.info() != Eigen::Success) {
      SolveReport r;
      r.message = failure_;
      return r;
    }
    x = solver_.solve(b);
    return measuredReport(*A_, b, x, 1, settings_.tolerance);
  }
  std::string name() const override { return name_; }

private:
  LinearSolverSettings settings_;
  std::string name_, failure_;
  const SparseMatrix* A_ = nullptr;
  ColumnMajorMatrix column_major_;
  Factorisation solver_;
};

} // namespace

std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverSettings& settings) {
  settings.validate();
  switch (settings.kind) {
  case LinearSolverKind::BicgstabIlut:
    return std::make_unique<EigenBicgstab<Eigen::IncompleteLUT<double, int>>>(settings,
                                                                              "bicgstab_ilut");
  case LinearSolverKind::BicgstabIlu0:
    return std::make_unique<EigenBicgstab<Ilu0Preconditioner>>(settings, "bicgstab_ilu0");
  case LinearSolverKind::BicgstabDiagonal:
    return std::make_unique<EigenBicgstab<Eigen::DiagonalPreconditioner<double>>>(
        settings, "bicgstab_diagonal");
  case LinearSolverKind::Umfpack:
    return std::make_unique<EigenDirect<Eigen::UmfPackLU<ColumnMajorMatrix>>>(
        settings, "umfpack", "UMFPACK factorisation failed (singular matrix?)");
  case LinearSolverKind::Cholmod:
    // The composite PPE (pressure/composite_ppe.hpp) is symmetric positive definite; the
    // symbolic analysis is redone every compute() since the neighbours change.
    return std::make_unique<EigenDirect<Eigen::CholmodSupernodalLLT<ColumnMajorMatrix>>>(
        settings, "cholmod",
        "CHOLMOD factorisation failed (matrix not symmetric positive definite? cholmod is "
        "for scheme.ppe_laplacian = \"composite\")");
  case LinearSolverKind::GmresAmg:
  case LinearSolverKind::BicgstabAmg:
#ifdef ISPH2_HAVE_HYPRE
    return makeHypreSolver(settings);
#else
    break; // validate() has thrown
#endif
  }
  return nullptr;
}

} // namespace isph2
