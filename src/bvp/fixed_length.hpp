#pragma once

// The sizes the collocation's small dense kernels are instantiated for (FixedLength: loops that
// unroll into straight vector code and keep short rows in registers; instantiation_for picks one;
// MINTIME_VECTOR_CLONES gives them AVX2 clones).

#include <utility>

#include "mintime/core/fixed_length.hpp"

namespace mintime::bvp::detail {

/// The state dimensions and padded row lengths the kernels are instantiated for: every even
/// dimension up to 20, and the six- and seven-joint arms' PMP systems in the torque form (24, 28).
using StateDimensions = std::integer_sequence<int, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 24, 28>;
using RowLengths =
    std::integer_sequence<int, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40, 44, 48, 52, 56, 60>;

}  // namespace mintime::bvp::detail
