#pragma once

// Compile-time lengths for the collocation's small dense kernels. Loops over a length known to
// the compiler unroll into straight vector code (and keep short rows in registers); the same
// kernel source, instantiated for the common sizes, serves every other size at run time.
// MINTIME_VECTOR_CLONES gives a kernel an AVX2 clone chosen when the program loads (GCC's
// function multi-versioning): the binary still runs on any x86-64, and AVX2 without FMA rounds
// exactly as SSE2 does, so results do not depend on the machine.

namespace mintime::bvp::detail {

/// Fixed > 0: that length whatever the run-time value; Fixed = 0: the run-time value.
template <int Fixed>
struct Length {
  static constexpr int of(int) { return Fixed; }
};
template <>
struct Length<0> {
  static int of(int length) { return length; }
};

}  // namespace mintime::bvp::detail

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define MINTIME_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MINTIME_VECTOR_CLONES
#endif
