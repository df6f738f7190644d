#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "mintime/core/fixed_length.hpp"

namespace mintime {

/// Cholesky factorisation and solve for small dense SPD matrices, generic in the scalar.
///
/// Hand-written because Eigen's LLT does not compile for nested AutoDiff scalars (second-order
/// forward mode), which the costate Hessians need; for the sizes of robot mass matrices (n <= 10)
/// this loop is as fast as Eigen's, and unrolled for n = 2 ... 7 faster.
template <class S>
class SmallCholesky {
 public:
  using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  explicit SmallCholesky(int n = 0) : L_(n, n) {}

  /// Factorises A = L L'; false if A is not (numerically) positive definite.
  bool compute(const MatrixX& A) {
    const Eigen::Index n = A.rows();
    if (L_.rows() != n || L_.cols() != n) L_.resize(n, n);
    with_size(n, [&](auto N) { ok_ = factorise<decltype(N)::value>(A, n); });
    return ok_;
  }
  bool ok() const { return ok_; }

  /// Solves A x = b in place (b becomes x).
  void solve_in_place(VectorX& b) const { solve_in_place(b.data()); }
  /// Solves A X = B in place for `columns` columns of n values each, `stride` apart (a block of
  /// columns of a column-major matrix): every column as solve_in_place does it, the columns side
  /// by side so that their divisions, independent of one another, overlap.
  void solve_columns_in_place(S* b, Eigen::Index columns, Eigen::Index stride) const {
    eigen_assert(columns <= 1 || stride >= L_.rows());
    with_size(L_.rows(),
              [&](auto N) { substitute<decltype(N)::value, 0>(b, columns, stride, L_.rows()); });
  }
  /// The same on n contiguous values (a column of a column-major matrix).
  void solve_in_place(S* b) const {
    with_size(L_.rows(),
              [&](auto N) { substitute<decltype(N)::value, 1>(b, 1, L_.rows(), L_.rows()); });
  }

 private:
  /// The arms' usual sizes, unrolled (the same operations in the same order as the loop).
  using UnrolledSizes = std::integer_sequence<int, 2, 3, 4, 5, 6, 7>;

  /// f(std::integral_constant<int, n>) where n is one of UnrolledSizes, else
  /// f(std::integral_constant<int, 0>) (the run-time-sized loop), as instantiation_for picks.
  template <class F>
  static void with_size(Eigen::Index n, F&& f) {
    with_size(n, f, UnrolledSizes{});
  }
  template <class F, int... Sizes>
  static void with_size(Eigen::Index n, F& f, std::integer_sequence<int, Sizes...>) {
    const bool unrolled =
        ((n == Sizes ? (f(std::integral_constant<int, Sizes>{}), true) : false) || ...);
    if (!unrolled) f(std::integral_constant<int, 0>{});
  }

  template <int N>
  bool factorise(const MatrixX& A, Eigen::Index n_at_run_time) {
    using std::sqrt;
    const Eigen::Index n = FixedLength<N>::of(static_cast<int>(n_at_run_time));
    for (Eigen::Index j = 0; j < n; ++j) {
      S d = A(j, j);
      for (Eigen::Index k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
      if (!(value_of(d) > 0.0)) return false;
      L_(j, j) = sqrt(d);
      for (Eigen::Index i = j + 1; i < n; ++i) {
        S s = A(i, j);
        for (Eigen::Index k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s / L_(j, j);
      }
    }
    return true;
  }

  /// Forward and back substitution on `columns` columns of n values, `stride` apart, side by
  /// side (Columns > 0: that many, known to the compiler).
  template <int N, int Columns>
  void substitute(S* b, Eigen::Index columns_at_run_time, Eigen::Index stride,
                  Eigen::Index n_at_run_time) const {
    const Eigen::Index n = FixedLength<N>::of(static_cast<int>(n_at_run_time));
    const Eigen::Index columns = FixedLength<Columns>::of(static_cast<int>(columns_at_run_time));
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index c = 0; c < columns; ++c) {
        S* const x = b + c * stride;
        for (Eigen::Index k = 0; k < i; ++k) x[i] -= L_(i, k) * x[k];
        x[i] /= L_(i, i);
      }
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      for (Eigen::Index c = 0; c < columns; ++c) {
        S* const x = b + c * stride;
        for (Eigen::Index k = i + 1; k < n; ++k) x[i] -= L_(k, i) * x[k];
        x[i] /= L_(i, i);
      }
    }
  }

  static double value_of(double x) { return x; }
  template <class T>
  static double value_of(const T& x) {
    return value_of(x.value());
  }

  MatrixX L_;
  bool ok_ = false;
};

}  // namespace mintime
