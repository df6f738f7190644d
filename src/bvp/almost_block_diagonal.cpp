#include "almost_block_diagonal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "fixed_length.hpp"

namespace mintime::bvp::detail {
namespace {

/// Gaussian elimination with row partial pivoting of columns 0..n-1 of the window (`rows` rows of
/// `width` doubles, padding included), the multipliers going to `multipliers` (rows x n, swapped
/// with the rows) instead of into the eliminated columns. That frees each row update to run over
/// the whole row, in a loop of fixed length: the columns right of the pivot get the same
/// operations in the same order as an update of the tail alone, those left of it subtract
/// multiples of the exact zeros the pivot row has there, and the pivot's own column is set to an
/// exact zero. So U comes out with exact zeros left of its diagonal, which holds the pivots'
/// reciprocals (back substitution then multiplies: a division's latency on every link of its
/// chain otherwise). False on a zero pivot, or one so small (below about 1e-308) that its
/// reciprocal overflows.
template <int Width>
MINTIME_VECTOR_CLONES bool eliminate(double* __restrict data, double* __restrict multipliers,
                                     int* perm, int rows, int n, int width_at_run_time) {
  const int width = FixedLength<Width>::of(width_at_run_time);
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    double largest = std::abs(data[c * width + c]);
    for (int r = c + 1; r < rows; ++r) {
      const double size = std::abs(data[r * width + c]);
      if (size > largest) {
        largest = size;
        pivot = r;
      }
    }
    double* const pivot_row = data + c * width;
    if (pivot != c) {
      std::swap_ranges(pivot_row, pivot_row + width, data + pivot * width);
      std::swap_ranges(multipliers + c * n, multipliers + c * n + c, multipliers + pivot * n);
      std::swap(perm[c], perm[pivot]);
    }
    const double diagonal = pivot_row[c];
    // One division per column, not one per row (LAPACK's dgetf2 too scales by the reciprocal,
    // dividing only below the safe minimum); a pivot whose reciprocal overflows counts as zero:
    // the largest entry of its column, it leaves the block as good as singular.
    const double reciprocal = 1.0 / diagonal;
    if (!(std::abs(diagonal) > 0.0) || !std::isfinite(reciprocal)) return false;
    for (int r = c + 1; r < rows; ++r) {
      double* __restrict const row = data + r * width;
      const double l = row[c] * reciprocal;
      multipliers[r * n + c] = l;
      for (int i = 0; i < width; ++i) row[i] -= l * pivot_row[i];
      row[c] = 0.0;
    }
    pivot_row[c] = reciprocal;  // the later columns update only the rows below
  }
  return true;
}

using Eliminate = bool (*)(double*, double*, int*, int, int, int);

struct Eliminations {
  template <int Width>
  static Eliminate at() {
    return eliminate<Width>;
  }
};

/// Rows padded to a multiple of four doubles (zeros that stay zero): one vector length of the
/// widest common registers, and an instantiated width for every state dimension in
/// StateDimensions with up to three unknown parameters.
int padded(int width) {
  return (width + 3) / 4 * 4;
}

/// sum a[i] b[i] over i < length, in four interleaved partial sums held in one vector (strict
/// IEEE order forbids the compiler to split a single sum, so the split is written out).
inline double dot(const double* __restrict a, const double* __restrict b, int length) {
  typedef double Four __attribute__((vector_size(32)));
  Four part = {0.0, 0.0, 0.0, 0.0}, x, y;
  int i = 0;
  for (; i + 4 <= length; i += 4) {
    std::memcpy(&x, a + i, sizeof x);
    std::memcpy(&y, b + i, sizeof y);
    part += x * y;
  }
  double sum = (part[0] + part[1]) + (part[2] + part[3]);
  for (; i < length; ++i) sum += a[i] * b[i];
  return sum;
}

/// Forward substitution through one stage: v = the window's values in pivot order. Column by
/// column over the pivot rows' multipliers (packed left of U's diagonal): each y_c, once known,
/// updates the rows below it, so the chain from one row to the next is a single multiply and
/// subtract (a dot product per row would put its whole reduction on that chain). Then the
/// carried rows' values, v[n..rows), lose their multipliers (n each) times y, independently.
template <int N>
MINTIME_VECTOR_CLONES void forward_stage(const double* __restrict pivots, long stride,
                                         const double* __restrict carried, double* __restrict v,
                                         double* __restrict y, int rows, int n_at_run_time) {
  const int n = FixedLength<N>::of(n_at_run_time);
  for (int c = 0; c < n; ++c) {
    const double yc = v[c];
    y[c] = yc;
    for (int r = c + 1; r < n; ++r) v[r] -= pivots[r * stride + c] * yc;
  }
  for (int r = n; r < rows; ++r) v[r] -= dot(carried + (r - n) * n, y, n);
}

/// Back substitution through one stage: u = (y_j, y_{j+1}, p, padding), y_j solved. First every
/// pivot row's rhs minus its part in (y_{j+1}, p), independent dot products; then column by
/// column from the last pivot row up, each solved y_j[r] (times the reciprocal stored on U's
/// diagonal) updating the rows above it.
template <int N>
MINTIME_VECTOR_CLONES void back_stage(const double* __restrict pivots, long stride,
                                      double* __restrict u, const double* __restrict rhs,
                                      int n_at_run_time) {
  const int n = FixedLength<N>::of(n_at_run_time);
  const int rest = static_cast<int>(stride) - n;
  for (int r = 0; r < n; ++r) u[r] = rhs[r] - dot(pivots + r * stride + n, u + n, rest);
  for (int c = n - 1; c >= 0; --c) {
    const double uc = u[c] * pivots[c * stride + c];
    u[c] = uc;
    for (int r = 0; r < c; ++r) u[r] -= pivots[r * stride + c] * uc;
  }
}

using Forward = void (*)(const double*, long, const double*, double*, double*, int, int);
using Back = void (*)(const double*, long, double*, const double*, int);

struct ForwardStages {
  template <int N>
  static Forward at() {
    return forward_stage<N>;
  }
};

struct BackStages {
  template <int N>
  static Back at() {
    return back_stage<N>;
  }
};

/// Chunks given back by StageBlocks, by size, for the next factorisation on this thread; at most
/// kPoolDoubles in all (a few meshes of a few thousand nodes), the rest freed.
/// (A factorisation destroyed after the pool, at thread exit, frees its chunks instead.)
thread_local bool chunk_pool_alive = false;
struct ChunkPool {
  static constexpr std::size_t kPoolDoubles = std::size_t{1} << 23;  // 64 MiB
  std::vector<std::pair<std::size_t, std::unique_ptr<double[]>>> chunks;
  std::size_t doubles = 0;
  ChunkPool() { chunk_pool_alive = true; }
  ~ChunkPool() { chunk_pool_alive = false; }
};
thread_local ChunkPool chunk_pool;

}  // namespace

void StageBlocks::release() {
  for (auto& chunk : chunks_) {
    if (!chunk_pool_alive) break;
    const std::size_t size = kPerChunk * block_;
    if (chunk_pool.doubles + size > ChunkPool::kPoolDoubles) break;
    chunk_pool.chunks.emplace_back(size, std::move(chunk));
    chunk_pool.doubles += size;
  }
  chunks_.clear();
}

StageBlocks& StageBlocks::operator=(StageBlocks&& other) noexcept {
  if (this != &other) {
    release();
    block_ = other.block_;
    chunks_ = std::move(other.chunks_);
  }
  return *this;
}

StageBlocks::~StageBlocks() {
  release();
}

void StageBlocks::reserve(std::size_t stages, std::size_t block) {
  if (block != block_) {
    release();
    block_ = block;
  }
  const std::size_t chunks = (stages + kPerChunk - 1) / kPerChunk, size = kPerChunk * block;
  while (chunks_.size() < chunks) {
    auto& pool = chunk_pool.chunks;
    const auto reused = std::find_if(pool.rbegin(), pool.rend(),
                                     [size](const auto& chunk) { return chunk.first == size; });
    if (reused == pool.rend()) {
      chunks_.push_back(std::make_unique_for_overwrite<double[]>(size));
      continue;
    }
    chunks_.push_back(std::move(reused->second));
    chunk_pool.doubles -= size;
    pool.erase(std::next(reused).base());
  }
}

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
  const int window_rows = left_ + n, stride = padded(width);
  stride_ = stride;
  const std::size_t stages = static_cast<std::size_t>(m_ - 1);
  pivot_rows_.reserve(stages, static_cast<std::size_t>(n) * stride);
  carry_multipliers_.reserve(stages, static_cast<std::size_t>(left_) * n);
  multipliers_.resize(window_rows, n);
  permutation_.resize(stages * window_rows);
  int* const permutation = permutation_.data();
  RowMajorMatrix& W = window_;
  W.setZero(window_rows, stride);
  eliminate_ = instantiation_for<Eliminations>(stride, RowLengths{});
  forward_ = instantiation_for<ForwardStages>(n, StateDimensions{});
  back_ = instantiation_for<BackStages>(n, StateDimensions{});
  // Carry rows: columns [y_j | p]; they start as the left boundary rows.
  Eigen::MatrixXd carry(left_, n + k);
  for (int i = 0; i < left_; ++i) {
    carry.row(i).head(n) = Ba.row(left_rows_[i]);
    carry.row(i).tail(k) = Bp.row(left_rows_[i]);
  }
  for (std::size_t j = 0; j < stages; ++j) {
    W.topLeftCorner(left_, n) = carry.leftCols(n);
    W.block(0, n, left_, n).setZero();
    W.topLeftCorner(left_, width).rightCols(k) = carry.rightCols(k);
    W.rightCols(stride - width).setZero();  // no stale padding, even after a NaN
    interval_rows(static_cast<int>(j), W.bottomRows(n).leftCols(width));
    int* const perm = permutation + j * window_rows;
    for (int r = 0; r < window_rows; ++r) perm[r] = r;
    if (!eliminate_(W.data(), multipliers_.data(), perm, window_rows, n, stride))
      return Outcome::singular;
    // The pivot rows with their multipliers packed left of the diagonal (where U is zero), and
    // the carried rows' multipliers.
    double* const stage_pivots = pivot_rows_[j];
    std::copy(W.data(), W.data() + n * stride, stage_pivots);
    for (int r = 1; r < n; ++r)
      std::copy(multipliers_.data() + r * n, multipliers_.data() + r * n + r,
                stage_pivots + r * stride);
    std::copy(multipliers_.data() + n * n, multipliers_.data() + window_rows * n,
              carry_multipliers_[j]);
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
  const bool nonzero = (last_lu_.matrixLU().diagonal().array() != 0.0).all();
  return nonzero && std::isfinite(rcond) && rcond > 1e-15 ? Outcome::factorised : Outcome::singular;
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
    window.head(left_) = carry;
    window.tail(n) = rhs.segment(j * n, n);
    const int* const perm = permutation_.data() + static_cast<std::size_t>(j) * window_rows;
    for (int r = 0; r < window_rows; ++r) permuted[r] = window[perm[r]];
    forward_(pivot_rows_[j], stride_, carry_multipliers_[j], permuted.data(), x.data() + j * n,
             window_rows, n);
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
  // Back: u = (y_j, y_{j+1}, p, padding) in the window's column order; y_j from the pivot rows'
  // right-hand sides, which the forward pass left in x's y_j slot.
  Eigen::VectorXd& u = back_rhs_;
  u.setZero(stride_);
  u.segment(2 * n, k) = x.tail(k);
  for (int j = m - 2; j >= 0; --j) {
    u.segment(n, n) = x.segment((j + 1) * n, n);
    back_(pivot_rows_[j], stride_, u.data(), x.data() + j * n, n);
    x.segment(j * n, n) = u.head(n);
  }
}

}  // namespace mintime::bvp::detail
