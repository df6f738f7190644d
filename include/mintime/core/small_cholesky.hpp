#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mintime {

/// Cholesky factorisation and solve for small dense SPD matrices, generic in the scalar.
///
/// Hand-written because Eigen's LLT does not compile for nested AutoDiff scalars (second-order
/// forward mode), which the costate Hessians need; for the sizes of robot mass matrices (n <= 10)
/// this loop is as fast as Eigen's.
template <class S>
class SmallCholesky {
 public:
  using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  explicit SmallCholesky(int n = 0) : L_(n, n) {}

  /// Factorises A = L L'; false if A is not (numerically) positive definite.
  bool compute(const MatrixX& A) {
    using std::sqrt;
    const Eigen::Index n = A.rows();
    L_.resize(n, n);
    ok_ = true;
    for (Eigen::Index j = 0; j < n; ++j) {
      S d = A(j, j);
      for (Eigen::Index k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
      if (!(value_of(d) > 0.0)) {
        ok_ = false;
        return false;
      }
      L_(j, j) = sqrt(d);
      for (Eigen::Index i = j + 1; i < n; ++i) {
        S s = A(i, j);
        for (Eigen::Index k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s / L_(j, j);
      }
    }
    return true;
  }
  bool ok() const { return ok_; }

  /// Solves A x = b in place (b becomes x).
  void solve_in_place(VectorX& b) const {
    const Eigen::Index n = L_.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index k = 0; k < i; ++k) b[i] -= L_(i, k) * b[k];
      b[i] /= L_(i, i);
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      for (Eigen::Index k = i + 1; k < n; ++k) b[i] -= L_(k, i) * b[k];
      b[i] /= L_(i, i);
    }
  }

 private:
  static double value_of(double x) { return x; }
  template <class T>
  static double value_of(const T& x) {
    return value_of(x.value());
  }

  MatrixX L_;
  bool ok_ = false;
};

}  // namespace mintime
