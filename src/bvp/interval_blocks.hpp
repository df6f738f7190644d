#pragma once

// The state blocks [A | B] of one interval's rows of the collocation Newton matrix, from the rhs
// Jacobians at its two nodes and its midpoint (docs/derivations/collocation.md).

namespace mintime::bvp::detail {

/// With y_mid = (y_j + y_{j+1}) / 2 - h / 8 (f_{j+1} - f_j):
///   A = -I - h/6 J_j - h/3 Jm - h^2/12 Jm J_j,  B = I - h/6 J_{j+1} - h/3 Jm + h^2/12 Jm J_{j+1}.
/// jm: Jm, n x n row-major; nodes: [J_j | J_{j+1}], n x 2n row-major; rows: n rows of `stride`
/// doubles, [A | B] written into the first 2n of each.
using IntervalBlocks = void (*)(int n, double h, const double* jm, const double* nodes,
                                double* rows, long stride);

/// The kernel for state dimension n: unrolled for the common sizes, run-time sized otherwise.
IntervalBlocks interval_blocks_for(int n);

}  // namespace mintime::bvp::detail
