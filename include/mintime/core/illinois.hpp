#pragma once

namespace mintime {

/// A bracket [a, b] (either order) of a sign change of g, g(a) = ga and g(b) = gb of opposite
/// signs, narrowed by the Illinois variant of regula falsi: the secant point replaces the end whose
/// g has its sign, and an end kept twice in a row has its g halved, so that the bracket shrinks
/// from both sides instead of converging from one. Hand-written: callers stop on their own tests
/// (a budget of evaluations, the best |g| seen), where Boost's bracketing solvers test only the
/// bracket's ends.
struct IllinoisBracket {
  double a, b, ga, gb;
  int side = 0;  ///< the end replaced last: -1 for b, 1 for a

  /// The secant point of the bracket.
  double next() const { return (a * gb - b * ga) / (gb - ga); }

  /// The bracket with g(x) = gx, x from next(), gx != 0.
  void narrow(double x, double gx) {
    if ((gx > 0.0) == (gb > 0.0)) {
      b = x;
      gb = gx;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = x;
      ga = gx;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
};

}  // namespace mintime
