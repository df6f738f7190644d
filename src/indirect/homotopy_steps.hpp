#pragma once

// The steps of a homotopy in s from 0 to 1 between two problems, each step a BVP started from the
// last solutions: the continuation in the weights and the one in H(T) from a fixed-time start.

#include <algorithm>
#include <optional>
#include <utility>

#include "mintime/bvp/collocation_solver.hpp"

namespace mintime::indirect::detail {

/// Steps of s: the first 1/4; a step grows (doubles) only after two successes in a row, since
/// near a fold of the path the steps shrink while each success would double them again; a failed
/// one halves, and the homotopy gives up below 1/256.
class HomotopySteps {
 public:
  double s() const { return s_; }
  double next() const { return std::min(1.0, s_ + step_); }
  bool done() const { return s_ >= 1.0; }
  void accept() {
    s_ = next();
    if (last_succeeded_) step_ = std::min(1.0, 2.0 * step_);
    last_succeeded_ = true;
  }
  /// False when the step is now too small to go on.
  bool reject() {
    step_ = 0.5 * std::min(step_, 1.0 - s_);  // a step capped at s = 1 shrinks from what it was
    last_succeeded_ = false;
    return step_ >= kSmallestStep;
  }

 private:
  static constexpr double kSmallestStep = 1.0 / 256.0;
  double s_ = 0.0, step_ = 0.25;
  bool last_succeeded_ = false;
};

/// Linear extrapolation in s through the last two solutions, on the current one's mesh; the
/// current one itself where that leaves T <= 0 or values that are not finite, or where the earlier
/// one has no rates for its cubic (a start that came from elsewhere).
inline bvp::BvpSolution secant_guess(
    const std::optional<std::pair<double, bvp::BvpSolution>>& previous, double s_now,
    const bvp::BvpSolution& now, double s_next) {
  bvp::BvpSolution guess = now;
  if (!previous || !(s_now > previous->first) ||
      previous->second.yp.cols() != previous->second.y.cols())
    return guess;
  const double r = (s_next - s_now) / (s_now - previous->first);
  const Trajectory before = previous->second.trajectory();
  for (std::size_t i = 0; i < now.mesh.size(); ++i)
    guess.y.col(i) = now.y.col(i) + r * (now.y.col(i) - before.state(now.mesh[i]));
  guess.p = now.p + r * (now.p - previous->second.p);
  if (!(guess.p[0] > 0.0) || !guess.y.allFinite()) return now;
  return guess;
}

}  // namespace mintime::indirect::detail
