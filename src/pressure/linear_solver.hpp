// Sparse linear solvers behind one interface shaped like Eigen's: compute(matrix) once per
// matrix, solve(rhs, x) with x the initial guess on entry (warm start) and the solution on
// exit. A solve that does not converge is reported, never asserted away.
#pragma once

#include "settings/scheme_settings.hpp"

#include <Eigen/SparseCore>

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace isph2 {

/// Row-major: Eigen's iterative solvers multiply row-major matrices with OpenMP.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

struct SolveReport {
  int iterations = 0;
  double residual = 0.0; ///< |b - A x| / |b|, recomputed after the solve (0 when b = 0)
  bool converged = false;
  std::string message; ///< why it did not converge (empty when it did)
  /// Solves started again with a preconditioner built for this matrix, after the one kept
  /// from an earlier matrix did not converge within its budget (AMG only; 0 otherwise).
  /// iterations counts both attempts.
  int retries = 0;
};

class LinearSolver {
public:
  virtual ~LinearSolver() = default;
  /// Factorises or builds the preconditioner. Failure is reported by the next solve().
  virtual void compute(const SparseMatrix& A) = 0;
  /// compute(A) for a matrix whose row r is particle particle_of[r]. A back-end that keeps
  /// its preconditioner across matrices (AMG) needs it: its hierarchy is only valid for
  /// the same particles in the same rows, and a count alone misses one particle leaving
  /// the unknowns while another joins (every row between them is then another particle's).
  virtual void computeForRows(const SparseMatrix& A, std::span<const std::uint32_t> particle_of) {
    (void)particle_of;
    compute(A);
  }
  virtual SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  virtual std::string name() const = 0;
  /// The relative residual the next solves stop at (iterative solvers; a direct one is
  /// exact anyway). The step sets it back to solver.tolerance after a looser solve.
  virtual void setTolerance(double relative) { (void)relative; }
};

/// Eigen BiCGSTAB with ILU(0), IncompleteLUT or a diagonal preconditioner, UMFPACK, or
/// hypre's GMRES / BiCGSTAB with BoomerAMG (only in a build with hypre: otherwise
/// settings.validate() rejects those kinds).
std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverSettings& settings);

/// The report every back-end gives, its residual |b - A x| / |b| recomputed here so that
/// all back-ends are measured the same way (not by each library's own criterion).
SolveReport measuredReport(const SparseMatrix& A, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& x, int iterations, double tolerance);

} // namespace isph2
