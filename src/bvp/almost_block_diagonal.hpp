#pragma once

// LU factorisation of the collocation Newton matrix with separated boundary conditions.
//
// Unknowns z = (y_0, ..., y_{m-1}, p); rows: interval i couples y_i, y_{i+1}, p through
// (A_i, B_i, C_i); the boundary rows are split into left rows (y_0 only) and right rows
// (y_{m-1}, p). Ordered as [left; interval 0; ...; interval m-2; right] the matrix is banded
// apart from the p columns, and Gaussian elimination with row partial pivoting only ever looks at
// a window of n + n_left rows: this is plain partial pivoting (as stable as dense GEPP), done
// block by block in O(m n^3) time and O(m n^2) memory with small dense kernels. Hand-written
// because Eigen has no banded LU and the general sparse LU spends most of its time on symbolic
// work and supernode bookkeeping for these small blocks (docs/derivations/collocation.md).

#include <Eigen/Core>
#include <Eigen/LU>
#include <functional>
#include <memory>
#include <vector>

namespace mintime::bvp::detail {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Writes interval j's rows of the Newton matrix, [A_j | B_j | C_j] (n x (2n + k): the columns of
/// y_j, y_{j+1} and p), into `rows`. Called for j = 0, 1, ..., m - 2 in that order, so that a
/// caller can keep only the Jacobians of two neighbouring nodes.
using IntervalRows = std::function<void(int j, Eigen::Ref<RowMajorMatrix> rows)>;

/// Equal blocks of doubles, one per stage, in chunks of 16 stages: a finer mesh adds chunks
/// without moving (or touching again) the stages already stored. Released chunks go to a
/// per-thread pool that the next factorisation takes them from: a continuation runs one solve
/// after another, and pages already faulted in cost nothing, while fresh ones cost more than the
/// arithmetic done on them.
class StageBlocks {
 public:
  StageBlocks() = default;
  StageBlocks(StageBlocks&&) noexcept = default;
  StageBlocks& operator=(StageBlocks&& other) noexcept;
  ~StageBlocks();

  /// Room for `stages` blocks of `block` doubles (the contents are left undefined).
  void reserve(std::size_t stages, std::size_t block);
  double* operator[](std::size_t stage) {
    return chunks_[stage / kPerChunk].get() + stage % kPerChunk * block_;
  }
  const double* operator[](std::size_t stage) const {
    return chunks_[stage / kPerChunk].get() + stage % kPerChunk * block_;
  }

 private:
  void release();
  static constexpr std::size_t kPerChunk = 16;
  std::size_t block_ = 0;
  std::vector<std::unique_ptr<double[]>> chunks_;
};

class AlmostBlockDiagonalLu {
 public:
  enum class Outcome {
    factorised,
    not_separated,  ///< a boundary row couples y_0 with y_{m-1} or p: use a general sparse LU
    singular,       ///< a zero pivot (or one whose reciprocal overflows), or the last block's
                    ///< reciprocal condition below 1e-15
  };
  /// n states, k parameters, m nodes; the boundary rows' blocks Ba, Bb ((n + k) x n) and Bp
  /// ((n + k) x k); the interval rows streamed in by `interval_rows`, straight into the
  /// elimination windows (no copy of the whole matrix is held).
  Outcome factorize(int n, int k, int m, const Eigen::MatrixXd& Ba, const Eigen::MatrixXd& Bb,
                    const Eigen::MatrixXd& Bp, const IntervalRows& interval_rows);
  /// Solves J x = rhs, rhs in the collocation's row order (intervals, then boundary rows).
  void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const;

 private:
  int n_ = 0, k_ = 0, m_ = 0, left_ = 0, stride_ = 0;
  std::vector<int> left_rows_, right_rows_;  // boundary rows by kind
  // Stage j eliminates y_j in a window of left_ + n rows, columns [y_j | y_{j+1} | p] (row-major:
  // elimination works on rows, each padded with zeros to stride_ doubles for fixed-length loops).
  // Of the eliminated window the solve needs the n pivot rows (U with its diagonal as
  // reciprocals, and their multipliers packed left of it) and the carried rows' multipliers; the
  // rest of the carried rows moves to the next window. Only those are kept: the factors' memory is
  // what a first solve pays for page by page.
  RowMajorMatrix window_;
  RowMajorMatrix multipliers_;     // the window's, (left_ + n) x n, during its elimination
  StageBlocks pivot_rows_;         // n x stride_ per stage
  StageBlocks carry_multipliers_;  // left_ x n per stage
  std::vector<int> permutation_;   // left_ + n per stage: the rows' order
  bool (*eliminate_)(double*, double*, int*, int, int, int) = nullptr;
  void (*forward_)(const double*, long, const double*, double*, double*, int, int) = nullptr;
  void (*back_)(const double*, long, double*, const double*, int) = nullptr;
  Eigen::MatrixXd last_;  // final (n + k) square system in (y_{m-1}, p)
  Eigen::PartialPivLU<Eigen::MatrixXd> last_lu_;
  // solve()'s scratch (a Newton iteration solves several times with one factorisation).
  mutable Eigen::VectorXd carry_, window_rhs_, permuted_, back_rhs_, last_rhs_, last_solution_;
};

}  // namespace mintime::bvp::detail
