#include "interval_blocks.hpp"

#include <algorithm>
#include <array>

#include "fixed_length.hpp"

namespace mintime::bvp::detail {
namespace {

/// Row by row over Jm's nonzeros: a PMP Jacobian is mostly zeros (kinematic rows, the costates'
/// transposed blocks, controls that enter few rates), and each nonzero adds one contiguous row of
/// [J_j | J_{j+1}] (a dense product spends two thirds of its work on zeros). With N fixed the row
/// being summed stays in registers.
template <int N>
MINTIME_VECTOR_CLONES void interval_blocks(int n_at_run_time, double h, const double* __restrict jm,
                                           const double* __restrict nodes, double* __restrict rows,
                                           long stride) {
  const int n = FixedLength<N>::of(n_at_run_time);
  const int width = 2 * n;
  const double h2 = h * h / 12.0, sixth = h / 6.0, third = h / 3.0;
  for (int r = 0; r < n; ++r) {
    double* __restrict const out = rows + r * stride;
    // The sum h^2/12 Jm [J_j | J_{j+1}], in registers when N is fixed.
    std::array<double, N == 0 ? 1 : 2 * N> fixed;
    double* __restrict const sum = N == 0 ? out : fixed.data();
    std::fill(sum, sum + width, 0.0);
    for (int c = 0; c < n; ++c) {
      const double v = jm[r * n + c];
      if (v == 0.0) continue;
      const double* __restrict const from = nodes + c * width;
      const double scaled = h2 * v;
      for (int i = 0; i < width; ++i) sum[i] += scaled * from[i];
    }
    const double* __restrict const left = nodes + r * width;
    const double* __restrict const right = left + n;
    for (int c = 0; c < n; ++c) {
      const double mid = third * jm[r * n + c];
      out[c] = -sum[c] - sixth * left[c] - mid;
      out[n + c] = sum[n + c] + (-sixth * right[c] - mid);
    }
    out[r] -= 1.0;
    out[n + r] += 1.0;
  }
}

struct IntervalKernels {
  template <int N>
  static IntervalBlocks at() {
    return interval_blocks<N>;
  }
};

}  // namespace

IntervalBlocks interval_blocks_for(int n) {
  return instantiation_for<IntervalKernels>(n, StateDimensions{});
}

}  // namespace mintime::bvp::detail
