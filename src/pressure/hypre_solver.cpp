#include "pressure/hypre_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace isph2 {
namespace {

/// OpenMPI does not free what MPI_Init allocates (its components, hwloc's topology) and
/// unloads the components at MPI_Finalize, so LeakSanitizer reports their blocks with
/// stacks it cannot name and a suppression file cannot match. In sanitizer builds the
/// allocations of these two calls are not counted as leaks; everything else still is.
struct NotLeakChecked {
#if defined(__SANITIZE_ADDRESS__)
  NotLeakChecked() {
    __lsan_disable();
  }
  ~NotLeakChecked() {
    __lsan_enable();
  }
#endif
};

bool owns_mpi = false; // true when we called MPI_Init (and so must call MPI_Finalize)

void finaliseHypre() {
  HYPRE_Finalize();
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (owns_mpi && !finalised) {
    [[maybe_unused]] const NotLeakChecked scope;
    MPI_Finalize();
  }
}

/// A serial run must not need mpirun: MPI's singleton start does without it. A program
/// that already started MPI (pvpython with ParaView's MPI) keeps it and finalises it.
void ensureHypre() {
  static const bool started = [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0; // only the thread that built the solver calls MPI (and hypre)
      [[maybe_unused]] const NotLeakChecked scope;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      owns_mpi = true;
    }
    HYPRE_Init();
    std::atexit(finaliseHypre);
    return true;
  }();
  (void)started;
}

/// Keeps the AMG hierarchy of an earlier matrix: hypre's Krylov set-up calls this instead
/// of BoomerAMGSetup. BoomerAMGSolve smooths with the matrix it is given (the current one)
/// and only the coarse levels are the old ones.
HYPRE_Int keepHierarchy(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) {
  return 0;
}

/// One IJ (parallel CSR) matrix or vector on MPI_COMM_SELF, destroyed with its owner.
struct IjMatrix {
  HYPRE_IJMatrix ij = nullptr;
  ~IjMatrix() { reset(); }
  void reset() {
    if (ij)
      HYPRE_IJMatrixDestroy(ij);
    ij = nullptr;
  }
};
struct IjVector {
  HYPRE_IJVector ij = nullptr;
  ~IjVector() {
    if (ij)
      HYPRE_IJVectorDestroy(ij);
  }
};

class HypreAmg final : public LinearSolver {
public:
  explicit HypreAmg(const LinearSolverSettings& s) : settings_(s) {
    ensureHypre();
    gmres_ = s.kind == LinearSolverKind::GmresAmg;
  }
  ~HypreAmg() override {
    destroyKrylov();
    destroyAmg();
  }

  void compute(const SparseMatrix& A) override { computeForRows(A, {}); }

  void computeForRows(const SparseMatrix& A, std::span<const std::uint32_t> particle_of) override {
    A_ = &A;
    const int n = static_cast<int>(A.rows());
    failure_.clear();
    rows_now_.assign(particle_of.begin(), particle_of.end());
    const bool setup = needsSetup(n);
    releaseMatrices(setup);
    n_ = n;
    destroyKrylov();
    if (n == 0)
      return;
    if (!A.isCompressed()) {
      failure_ = "the matrix is not in compressed form";
      destroyAmg();
      return;
    }
    assemble(A);
    if (setup)
      noteSetup();
    else
      ++since_setup_;
    setUpKrylov(setup);
  }

  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    if (!failure_.empty()) {
      SolveReport r;
      r.message = failure_;
      return r;
    }
    if (!settings_.warm_start || x.size() != b.size())
      x = Eigen::VectorXd::Zero(b.size());
    if (b.size() == 0)
      return measuredReport(*A_, b, x, 0, settings_.tolerance);
    if (since_setup_ == 0)
      return solveWithFreshHierarchy(b, x);
    return solveWithKeptHierarchy(b, x);
  }

  std::string name() const override { return gmres_ ? "gmres_amg" : "bicgstab_amg"; }
  void setTolerance(double relative) override {
    settings_.tolerance = relative;
    if (krylov_)
      gmres_ ? HYPRE_GMRESSetTol(krylov_, relative) : HYPRE_BiCGSTABSetTol(krylov_, relative);
  }

private:
  /// A new matrix each step (particles move); the AMG hierarchy is rebuilt every
  /// amg_setup_interval matrices, and whenever the rows are not the particles it was built
  /// for (a hierarchy of other rows is no preconditioner: on PySPH's dam break BiCGSTAB then
  /// stagnated at a residual of 3.5e-2 after 2,000 iterations, docs/amg_solver.md).
  bool needsSetup(int n) const {
    return !amg_ || n != n_ || since_setup_ + 1 >= settings_.amg_setup_interval ||
           rows_now_ != setup_rows_;
  }

  /// The hierarchy's own matrix must outlive it: kept while the hierarchy is.
  void releaseMatrices(bool setup) {
    if (setup) {
      destroyAmg();
      kept_.reset();
      current_.reset();
    } else if (current_holds_hierarchy_) {
      std::swap(kept_.ij, current_.ij);
    } else {
      current_.reset();
    }
    current_holds_hierarchy_ = setup;
  }

  void noteSetup() {
    since_setup_ = 0;
    setup_rows_ = rows_now_;
    fresh_iterations_.reset();
  }

  /// The Krylov solver of the current matrix, preconditioned by a new hierarchy of it or by
  /// the kept one.
  void setUpKrylov(bool new_hierarchy) {
    if (new_hierarchy) {
      destroyAmg();
      createAmg();
    }
    createKrylov();
    const HYPRE_PtrToParSolverFcn amg_setup = new_hierarchy ? HYPRE_BoomerAMGSetup : keepHierarchy;
    // The Krylov set-up (which calls the AMG set-up) needs vectors of the right size.
    IjVector b, x;
    makeVector(b, nullptr);
    makeVector(x, nullptr);
    HYPRE_ParVector pb, px;
    HYPRE_IJVectorGetObject(b.ij, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(x.ij, reinterpret_cast<void**>(&px));
    if (gmres_) {
      HYPRE_ParCSRGMRESSetPrecond(krylov_, HYPRE_BoomerAMGSolve, amg_setup, amg_);
      HYPRE_ParCSRGMRESSetup(krylov_, parcsr_, pb, px);
    } else {
      HYPRE_ParCSRBiCGSTABSetPrecond(krylov_, HYPRE_BoomerAMGSolve, amg_setup, amg_);
      HYPRE_ParCSRBiCGSTABSetup(krylov_, parcsr_, pb, px);
    }
    if (HYPRE_GetError() != 0) {
      char text[256] = {};
      HYPRE_DescribeError(HYPRE_GetError(), text);
      failure_ = std::string("hypre set-up failed: ") + text;
      HYPRE_ClearAllErrors();
      destroyAmg(); // rebuilt at the next matrix
    }
  }

  SolveReport solveWithFreshHierarchy(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    const int iterations = krylovSolve(b, x, settings_.max_iterations);
    if (!fresh_iterations_) // the first solve of the set-up matrix, not a looser further one
      fresh_iterations_ = iterations;
    return measuredReport(*A_, b, x, iterations, settings_.tolerance);
  }

  /// A kept hierarchy is a good preconditioner as long as the matrix has not changed much
  /// (on the dam break as few iterations as a fresh one), but nothing guarantees it: given
  /// twice the iterations of the set-up matrix's solve and 20 more, a solve that has not
  /// converged is started again with a hierarchy built for this matrix, before a failure is
  /// reported.
  SolveReport solveWithKeptHierarchy(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    const Eigen::VectorXd guess = x;
    const int budget = std::min(settings_.max_iterations, 2 * fresh_iterations_.value_or(10) + 20);
    const int kept_iterations = krylovSolve(b, x, budget);
    SolveReport kept = measuredReport(*A_, b, x, kept_iterations, settings_.tolerance);
    if (kept.converged)
      return kept;
    rebuildHierarchy();
    if (!failure_.empty()) {
      kept.message += "; " + failure_;
      return kept;
    }
    // From whichever is nearer: a stagnated attempt may be, a diverged one is not.
    if (!(kept.residual < measuredReport(*A_, b, guess, 0, settings_.tolerance).residual))
      x = guess;
    const int fresh = krylovSolve(b, x, settings_.max_iterations);
    fresh_iterations_ = fresh;
    SolveReport r = measuredReport(*A_, b, x, kept_iterations + fresh, settings_.tolerance);
    r.retries = 1;
    if (!r.converged)
      r.message += ", the last " + std::to_string(fresh) +
                   " with the AMG hierarchy rebuilt for this matrix after the kept one's " +
                   std::to_string(kept_iterations) + " did not converge";
    return r;
  }

  /// BoomerAMG set up on the current matrix, which from now on holds the hierarchy.
  void rebuildHierarchy() {
    destroyKrylov();
    destroyAmg();
    kept_.reset();
    current_holds_hierarchy_ = true;
    noteSetup();
    setUpKrylov(true);
  }

  /// hypre's Krylov solve from x, at most max_iterations; returns the iterations.
  int krylovSolve(const Eigen::VectorXd& b, Eigen::VectorXd& x, int max_iterations) {
    IjVector hb, hx;
    makeVector(hb, b.data());
    makeVector(hx, x.data());
    HYPRE_ParVector pb, px;
    HYPRE_IJVectorGetObject(hb.ij, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(hx.ij, reinterpret_cast<void**>(&px));
    HYPRE_Int iterations = 0;
    if (gmres_) {
      HYPRE_GMRESSetMaxIter(krylov_, max_iterations);
      HYPRE_ParCSRGMRESSolve(krylov_, parcsr_, pb, px);
      HYPRE_GMRESGetNumIterations(krylov_, &iterations);
    } else {
      HYPRE_BiCGSTABSetMaxIter(krylov_, max_iterations);
      HYPRE_ParCSRBiCGSTABSolve(krylov_, parcsr_, pb, px);
      HYPRE_BiCGSTABGetNumIterations(krylov_, &iterations);
    }
    // Not converging within max_iterations sets hypre's error flag; the residual measured
    // by the caller reports it.
    HYPRE_ClearAllErrors();
    HYPRE_IJVectorGetValues(hx.ij, static_cast<HYPRE_Int>(x.size()), rows_.data(), x.data());
    return static_cast<int>(iterations);
  }

  /// The matrix in hypre's IJ form; with one process every entry is in the "diagonal" block.
  void assemble(const SparseMatrix& A) {
    const int n = static_cast<int>(A.rows());
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &current_.ij);
    HYPRE_IJMatrixSetObjectType(current_.ij, HYPRE_PARCSR);
    rows_.resize(static_cast<std::size_t>(n));
    std::iota(rows_.begin(), rows_.end(), 0);
    counts_.resize(static_cast<std::size_t>(n));
    const int* outer = A.outerIndexPtr();
    for (int i = 0; i < n; ++i)
      counts_[static_cast<std::size_t>(i)] = outer[i + 1] - outer[i];
    zeros_.assign(static_cast<std::size_t>(n), 0);
    HYPRE_IJMatrixSetDiagOffdSizes(current_.ij, counts_.data(), zeros_.data());
    HYPRE_IJMatrixInitialize(current_.ij);
    HYPRE_IJMatrixSetValues(current_.ij, n, counts_.data(), rows_.data(), A.innerIndexPtr(),
                            A.valuePtr());
    HYPRE_IJMatrixAssemble(current_.ij);
    HYPRE_IJMatrixGetObject(current_.ij, reinterpret_cast<void**>(&parcsr_));
  }

  void makeVector(IjVector& v, const double* values) const {
    const int n = n_;
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &v.ij);
    HYPRE_IJVectorSetObjectType(v.ij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v.ij);
    if (values)
      HYPRE_IJVectorSetValues(v.ij, n, rows_.data(), values);
    HYPRE_IJVectorAssemble(v.ij);
  }

  void createAmg() {
    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1); // one V-cycle per preconditioner application
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetStrongThreshold(amg_, settings_.amg_strong_threshold);
    HYPRE_BoomerAMGSetAggNumLevels(amg_, settings_.amg_aggressive_levels);
    // hypre 2.26's defaults otherwise: HMIS coarsening, extended+i interpolation (at most 4
    // entries per row of P), l1-Gauss-Seidel smoothing: all usable for non-symmetric rows.
  }
  void destroyAmg() {
    if (amg_)
      HYPRE_BoomerAMGDestroy(amg_);
    amg_ = nullptr;
  }

  void createKrylov() {
    const double tol = settings_.tolerance;
    if (gmres_) {
      HYPRE_ParCSRGMRESCreate(MPI_COMM_SELF, &krylov_);
      HYPRE_GMRESSetKDim(krylov_, 50);
      HYPRE_GMRESSetMaxIter(krylov_, settings_.max_iterations);
      HYPRE_GMRESSetTol(krylov_, tol); // |b - A x| <= tol |b|, as measuredReport
      HYPRE_GMRESSetAbsoluteTol(krylov_, 0.0);
      HYPRE_GMRESSetPrintLevel(krylov_, 0);
      HYPRE_GMRESSetLogging(krylov_, 0);
    } else {
      HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_SELF, &krylov_);
      HYPRE_BiCGSTABSetMaxIter(krylov_, settings_.max_iterations);
      HYPRE_BiCGSTABSetTol(krylov_, tol);
      HYPRE_BiCGSTABSetAbsoluteTol(krylov_, 0.0);
      HYPRE_BiCGSTABSetPrintLevel(krylov_, 0);
      HYPRE_BiCGSTABSetLogging(krylov_, 0);
    }
  }
  void destroyKrylov() {
    if (krylov_)
      gmres_ ? HYPRE_ParCSRGMRESDestroy(krylov_) : HYPRE_ParCSRBiCGSTABDestroy(krylov_);
    krylov_ = nullptr;
  }

  LinearSolverSettings settings_;
  bool gmres_ = true;
  const SparseMatrix* A_ = nullptr;
  int n_ = 0;
  int since_setup_ = 0;
  std::optional<int> fresh_iterations_;   ///< of the first solve after the last set-up
  std::vector<std::uint32_t> rows_now_;   ///< particle of each row of the current matrix
  std::vector<std::uint32_t> setup_rows_; ///< of the matrix the hierarchy was built from
  bool current_holds_hierarchy_ = false;
  std::string failure_;
  IjMatrix current_; ///< the matrix being solved
  IjMatrix kept_;    ///< the one the AMG hierarchy was built from
  HYPRE_ParCSRMatrix parcsr_ = nullptr;
  HYPRE_Solver amg_ = nullptr;
  HYPRE_Solver krylov_ = nullptr;
  std::vector<HYPRE_BigInt> rows_; ///< 0 .. n-1
  std::vector<HYPRE_Int> counts_, zeros_;
};

} // namespace

std::unique_ptr<LinearSolver> makeHypreSolver(const LinearSolverSettings& settings) {
  if (settings.kind != LinearSolverKind::GmresAmg && settings.kind != LinearSolverKind::BicgstabAmg)
    throw std::invalid_argument("makeHypreSolver: solver.type = \"" + name(settings.kind) +
                                "\" is not a hypre solver");
  return std::make_unique<HypreAmg>(settings);
}

} // namespace isph2
