// ILU(0): incomplete LU factorisation on the matrix's own sparsity pattern, as an Eigen
// preconditioner (the interface of Eigen::DiagonalPreconditioner). Eigen's IncompleteLUT
// builds new fill with a drop rule and costs more to factorise than BiCGSTAB saves on the
// PPE (measured, bench/results/perf.md); ILU(0) needs no allocation beyond a copy of the
// values and one pass over the rows. Its triangular solves are serial.
#pragma once

#include <Eigen/SparseCore>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace isph2 {

class Ilu0Preconditioner {
public:
  using Scalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  Ilu0Preconditioner() = default;

  Eigen::Index rows() const { return lu_.rows(); }
  Eigen::Index cols() const { return lu_.cols(); }

  template <class MatType>
  Ilu0Preconditioner& analyzePattern(const MatType&) {
    return *this;
  }
  template <class MatType>
  Ilu0Preconditioner& compute(const MatType& mat) {
    return factorize(mat);
  }

  /// IKJ ILU(0) of a row-major matrix with sorted column indices (Eigen's compressed form).
  /// A pivot that vanishes (|u_ii| <= 1e-12 |a_ii|) is replaced by a_ii, so that the
  /// preconditioner stays defined; a row without a diagonal entry fails (info()).
  template <class MatType>
  Ilu0Preconditioner& factorize(const MatType& mat) {
    lu_ = mat;
    lu_.makeCompressed();
    const int n = static_cast<int>(lu_.rows());
    const int* outer = lu_.outerIndexPtr();
    const int* inner = lu_.innerIndexPtr();
    double* val = lu_.valuePtr();
    diagonal_.assign(static_cast<std::size_t>(n), -1);
    position_.assign(static_cast<std::size_t>(n), -1);
    info_ = Eigen::Success;
    for (int i = 0; i < n; ++i) {
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        position_[inner[p]] = p;
      const int d = position_[i];
      if (d < 0) {
        info_ = Eigen::NumericalIssue;
        return *this;
      }
      const double original = val[d];
      for (int p = outer[i]; p < d; ++p) {
        const int k = inner[p];
        val[p] /= val[diagonal_[k]];
        const double lik = val[p];
        for (int q = diagonal_[k] + 1; q < outer[k + 1]; ++q)
          if (const int target = position_[inner[q]]; target >= 0)
            val[target] -= lik * val[q];
      }
      if (!(std::abs(val[d]) > 1e-12 * std::abs(original)))
        val[d] = original;
      diagonal_[i] = d;
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        position_[inner[p]] = -1;
    }
    return *this;
  }

  /// x = U^-1 L^-1 b (L with unit diagonal).
  template <class Rhs, class Dest>
  void _solve_impl(const Rhs& b, Dest& x) const {
    x = b;
    const int n = static_cast<int>(lu_.rows());
    const int* outer = lu_.outerIndexPtr();
    const int* inner = lu_.innerIndexPtr();
    const double* val = lu_.valuePtr();
    for (int i = 0; i < n; ++i) {
      double s = x[i];
      for (int p = outer[i]; p < diagonal_[i]; ++p)
        s -= val[p] * x[inner[p]];
      x[i] = s;
    }
    for (int i = n - 1; i >= 0; --i) {
      double s = x[i];
      for (int p = diagonal_[i] + 1; p < outer[i + 1]; ++p)
        s -= val[p] * x[inner[p]];
      x[i] = s / val[diagonal_[i]];
    }
  }

  template <class Rhs>
  Eigen::Solve<Ilu0Preconditioner, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const {
    return Eigen::Solve<Ilu0Preconditioner, Rhs>(*this, b.derived());
  }

  Eigen::ComputationInfo info() const { return info_; }

  /// Bytes held: the factor (values, column indices, row starts) and the diagonal positions.
  std::size_t bytes() const {
    return static_cast<std::size_t>(lu_.nonZeros()) * (sizeof(double) + sizeof(int)) +
           static_cast<std::size_t>(lu_.rows() + 1) * sizeof(int) +
           diagonal_.size() * sizeof(int) * 2;
  }

private:
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> lu_;
  std::vector<int> diagonal_; ///< per row: position of the diagonal entry in lu_
  std::vector<int> position_; ///< scratch: column -> position in the current row, or -1
  Eigen::ComputationInfo info_ = Eigen::Success;
};

} // namespace isph2
