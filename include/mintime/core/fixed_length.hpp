#pragma once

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

}  // namespace mintime
