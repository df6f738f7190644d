#include "almost_block_diagonal.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fixed_length.hpp"

namespace mintime::bvp::detail {
namespace {

/// Gaussian elimination with row partial pivoting of columns 0..n-1 of the window (`rows` rows of
/// `width` doubles, padding included), the multipliers going to `multipliers` (rows x n, swapped
/// with the rows) instead of into the eliminated columns. That frees each row update to run over
/// the whole row: the columns left of the pivot get rounding residue nobody reads, and the
/// columns right of it the same operations in the same order as an update of the tail alone,
/// but in a loop of fixed length. False on a zero pivot.
template <int Width>
MINTIME_VECTOR_CLONES bool eliminate(double* __restrict data, double* __restrict multipliers,
                                     int* perm, int rows, int n, int width_at_run_time) {
  const int width = Length<Width>::of(width_at_run_time);
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < rows; ++r)
      if (std::abs(data[r * width + c]) > std::abs(data[pivot * width + c])) pivot = r;
    double* const pivot_row = data + c * width;
    if (pivot != c) {
      std::swap_ranges(pivot_row, pivot_row + width, data + pivot * width);
      std::swap_ranges(multipliers + c * n, multipliers + c * n + c, multipliers + pivot * n);
      std::swap(perm[c], perm[pivot]);
    }
    const double diagonal = pivot_row[c];
    if (!(std::abs(diagonal) > 0.0)) return false;
    for (int r = c + 1; r < rows; ++r) {
      double* __restrict const row = data + r * width;
      const double l = row[c] / diagonal;
      multipliers[r * n + c] = l;
      for (int i = 0; i < width; ++i) row[i] -= l * pivot_row[i];
    }
  }
  return true;
}

using Eliminate = bool (*)(double*, double*, int*, int, int, int);

/// The instantiation for a padded width, or the run-time one.
Eliminate elimination_for(int width) {
  switch (width) {
    case 8:
      return eliminate<8>;
    case 12:
      return eliminate<12>;
    case 16:
      return eliminate<16>;
    case 20:
      return eliminate<20>;
    case 24:
      return eliminate<24>;
    case 28:
      return eliminate<28>;
    case 32:
      return eliminate<32>;
    case 36:
      return eliminate<36>;
    case 40:
      return eliminate<40>;
    default:
      return eliminate<0>;
  }
}

/// Rows padded to a multiple of four doubles (zeros that stay zero): one vector length of the
/// widest common registers, and an instantiated width for every state dimension up to 19.
int padded(int width) {
  return (width + 3) / 4 * 4;
}

}  // namespace

AlmostBlockDiagonalLu::Outcome AlmostBlockDiagonalLu::factorize(int n, int k, int m,
                                                                const Eigen::MatrixXd& Ba,
                                                                const Eigen::MatrixXd& Bb,
                                                                const Eigen::MatrixXd& Bp,
                                                                const IntervalRows& interval_rows) {
  n_ = n;
  k_ = k;
  m_ = m;
  const int rows_bc = n + k, width = 2 * n + k;
  left_rows_.clear();
  right_rows_.clear();
  for (int r = 0; r < rows_bc; ++r) {
    const bool on_start = Ba.row(r).any(), on_end = Bb.row(r).any() || Bp.row(r).any();
    if (on_start && on_end) return Outcome::not_separated;
    (on_start ? left_rows_ : right_rows_).push_back(r);
  }
  left_ = static_cast<int>(left_rows_.size());
  if (left_ > n || m_ < 2) return Outcome::not_separated;
  const int window_rows = left_ + n;
  pivot_rows_.resize(m_ - 1);
  carry_multipliers_.resize(m_ - 1);
  permutation_.resize(static_cast<std::size_t>(m_ - 1) * window_rows);
  RowMajorMatrix& W = window_;
  const int stride = padded(width);
  W.setZero(window_rows, stride);
  multipliers_.resize(window_rows, n);
  eliminate_ = elimination_for(stride);
  // Carry rows: columns [y_j | p]; they start as the left boundary rows.
  Eigen::MatrixXd carry(left_, n + k);
  for (int i = 0; i < left_; ++i) {
    carry.row(i).head(n) = Ba.row(left_rows_[i]);
    carry.row(i).tail(k) = Bp.row(left_rows_[i]);
  }
  for (int j = 0; j + 1 < m_; ++j) {
    W.topLeftCorner(left_, n) = carry.leftCols(n);
    W.block(0, n, left_, n).setZero();
    W.topLeftCorner(left_, width).rightCols(k) = carry.rightCols(k);
    W.rightCols(stride - width).setZero();  // no stale padding, even after a NaN
    interval_rows(j, W.bottomRows(n).leftCols(width));
    int* const perm = permutation_.data() + static_cast<std::size_t>(j) * window_rows;
    for (int r = 0; r < window_rows; ++r) perm[r] = r;
    if (!eliminate_(W.data(), multipliers_.data(), perm, window_rows, n, stride))
      return Outcome::singular;
    pivot_rows_[j] = W.topRows(n).leftCols(width);
    for (int r = 1; r < n; ++r) pivot_rows_[j].row(r).head(r) = multipliers_.row(r).head(r);
    carry_multipliers_[j] = multipliers_.bottomRows(left_);
    carry.leftCols(n) = W.bottomRows(left_).middleCols(n, n);
    carry.rightCols(k) = W.bottomRows(left_).middleCols(2 * n, k);
  }
  last_.resize(n + k, n + k);
  last_.topRows(left_) = carry;
  for (int i = 0; i < static_cast<int>(right_rows_.size()); ++i) {
    last_.row(left_ + i).head(n) = Bb.row(right_rows_[i]);
    last_.row(left_ + i).tail(k) = Bp.row(right_rows_[i]);
  }
  last_lu_.compute(last_);
  // An exact zero pivot can come with a finite rcond estimate (dependent left boundary rows).
  const double rcond = last_lu_.rcond();
  const bool pivots = (last_lu_.matrixLU().diagonal().array() != 0.0).all();
  return pivots && std::isfinite(rcond) && rcond > 1e-15 ? Outcome::factorised : Outcome::singular;
}

void AlmostBlockDiagonalLu::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const {
  const int n = n_, k = k_, m = m_, window_rows = left_ + n, bc_row = (m - 1) * n;
  x.resize(n * m + k);
  Eigen::VectorXd &carry = carry_, &window = window_rhs_, &permuted = permuted_;
  carry.resize(left_);
  window.resize(window_rows);
  permuted.resize(window_rows);
  for (int i = 0; i < left_; ++i) carry[i] = rhs[bc_row + left_rows_[i]];
  // Forward: the pivot rows' right-hand sides go into x's y_j slots until back substitution.
  for (int j = 0; j + 1 < m; ++j) {
    const RowMajorMatrix &U = pivot_rows_[j], &L = carry_multipliers_[j];
    window.head(left_) = carry;
    window.tail(n) = rhs.segment(j * n, n);
    const int* const perm = permutation_.data() + static_cast<std::size_t>(j) * window_rows;
    for (int r = 0; r < window_rows; ++r) permuted[r] = window[perm[r]];
    // Row by row (the multipliers of a row are contiguous): x_r -= L(r, 0:r) x(0:r).
    for (int r = 1; r < n; ++r) permuted[r] -= U.row(r).head(r).dot(permuted.head(r));
    for (int r = 0; r < left_; ++r) permuted[n + r] -= L.row(r).dot(permuted.head(n));
    x.segment(j * n, n) = permuted.head(n);
    carry = permuted.tail(left_);
  }
  Eigen::VectorXd& last = last_rhs_;
  last.resize(n + k);
  last.head(left_) = carry;
  for (int i = 0; i < static_cast<int>(right_rows_.size()); ++i)
    last[left_ + i] = rhs[bc_row + right_rows_[i]];
  Eigen::VectorXd& end = last_solution_;
  end = last_lu_.solve(last);
  x.segment((m - 1) * n, n) = end.head(n);
  x.tail(k) = end.tail(k);
  // Back: u = (y_j, y_{j+1}, p) in the window's column order; pivot row r gives y_j[r] from the
  // contiguous rest of its row, u[r+1:], one dot product per row.
  Eigen::VectorXd& u = back_;
  u.resize(2 * n + k);
  u.tail(k) = x.tail(k);
  for (int j = m - 2; j >= 0; --j) {
    const RowMajorMatrix& W = pivot_rows_[j];
    u.segment(n, n) = x.segment((j + 1) * n, n);
    for (int r = n - 1; r >= 0; --r) {
      const int rest = 2 * n + k - r - 1;
      u[r] = (x[j * n + r] - W.row(r).tail(rest).dot(u.tail(rest))) / W(r, r);
    }
    x.segment(j * n, n) = u.head(n);
  }
}

}  // namespace mintime::bvp::detail
