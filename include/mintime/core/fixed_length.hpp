#pragma once

#include <utility>

namespace mintime {

/// A loop length known to the compiler where an instantiation asks for one (Fixed > 0), so that
/// loops over it unroll into straight code without the general loop's index arithmetic, or the
/// run-time value (Fixed = 0): one kernel source serves the common sizes and every other.
template <int Fixed>
struct FixedLength {
  static constexpr int of(int) { return Fixed; }
};
template <>
struct FixedLength<0> {
  static int of(int length) { return length; }
};

/// Family::at<L>() for the L of Lengths equal to `length`, else Family::at<0>() (the run-time
/// sized instantiation): how a kernel written once over FixedLength is picked for a problem.
template <class Family, int... Lengths>
auto instantiation_for(int length, std::integer_sequence<int, Lengths...>) {
  auto kernel = Family::template at<0>();
  ((length == Lengths ? (kernel = Family::template at<Lengths>(), true) : false) || ...);
  return kernel;
}

}  // namespace mintime

/// Gives a kernel an AVX2 clone chosen when the program loads (GCC's function multi-versioning):
/// the binary still runs on any x86-64, and AVX2 without FMA rounds exactly as SSE2 does, so
/// results do not depend on the machine.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define MINTIME_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MINTIME_VECTOR_CLONES
#endif
