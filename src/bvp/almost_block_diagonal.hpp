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
#include <vector>

namespace mintime::bvp::detail {

/// The blocks of one Newton matrix (n states, k parameters, m nodes).
struct CollocationBlocks {
  int n = 0, k = 0, m = 0;
  std::vector<Eigen::MatrixXd> A, B, C;  ///< per interval: n x n, n x n, n x k
  Eigen::MatrixXd Ba, Bb, Bp;            ///< boundary rows: (n + k) x n, (n + k) x n, (n + k) x k
};

class AlmostBlockDiagonalLu {
 public:
  enum class Outcome {
    factorised,
    not_separated,  ///< a boundary row couples y_0 with y_{m-1} or p: use a general sparse LU
    singular,       ///< a zero pivot, or the last block's reciprocal condition below 1e-15
  };
  Outcome factorize(const CollocationBlocks& blocks);
  /// Solves J x = rhs, rhs in the collocation's row order (intervals, then boundary rows).
  void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const;

 private:
  int n_ = 0, k_ = 0, m_ = 0, left_ = 0;
  std::vector<int> left_rows_, right_rows_;  // boundary rows by kind
  // Per stage j: the window (left_ + n rows) after elimination, columns [y_j | y_{j+1} | p],
  // multipliers below the diagonal of the y_j block, and the row permutation applied.
  // Row-major: elimination works on rows.
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<RowMajorMatrix> window_;
  std::vector<std::vector<int>> permutation_;
  Eigen::MatrixXd last_;  // final (n + k) square system in (y_{m-1}, p)
  Eigen::PartialPivLU<Eigen::MatrixXd> last_lu_;
  // solve()'s scratch (a Newton iteration solves several times with one factorisation).
  mutable Eigen::VectorXd carry_, window_rhs_, permuted_, back_, last_rhs_, last_solution_;
};

}  // namespace mintime::bvp::detail
