#pragma once

// Continuations in a parameter, each step a BVP started from the last solutions: the secant guess
// (also the eps continuation's secant predictor, in log eps), and the steps of a homotopy in s
// from 0 to 1 between two problems (the weights; H(T) from a fixed-time start).

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "mintime/bvp/arclength_continuation.hpp"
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

/// Linear extrapolation in a parameter s through two solutions (`before` at s_before, `now` at
/// s_now) to s_next, on now's mesh (T extrapolated too where the problem has it as its parameter);
/// `now` itself where that leaves T <= 0 or values that are not finite, where the two s coincide,
/// or where `before` has no rates for its cubic (a start that came from elsewhere).
inline bvp::BvpSolution secant_guess(double s_before, const bvp::BvpSolution& before, double s_now,
                                     const bvp::BvpSolution& now, double s_next) {
  if (!(std::abs(s_now - s_before) > 0.0) || before.yp.cols() != before.y.cols()) return now;
  bvp::BvpSolution guess = bvp::along_secant(before, now, (s_next - s_now) / (s_now - s_before));
  if ((guess.p.size() > 0 && !(guess.p[0] > 0.0)) || !guess.y.allFinite()) return now;
  return guess;
}

/// Follows a homotopy from `now`, the solution at s = 0, towards s = 1 in HomotopySteps:
/// attempt(next, guess) solves the problem at s = next from the guess (the secant in s through the
/// last two solutions) and returns its solution, or nothing when the step is refused. At most
/// max_steps attempts; `now` ends as the last accepted solution and `previous` (s and solution)
/// as the one accepted before it, if any. Returns the s it reached.
template <class Attempt>
double follow_homotopy(bvp::BvpSolution& now, int max_steps, Attempt&& attempt,
                       std::optional<std::pair<double, bvp::BvpSolution>>& previous) {
  previous.reset();
  HomotopySteps steps;
  for (int k = 0; k < max_steps && !steps.done(); ++k) {
    const double s = steps.s(), next = steps.next();
    std::optional<bvp::BvpSolution> solved = attempt(
        next, previous ? secant_guess(previous->first, previous->second, s, now, next) : now);
    if (solved) {
      previous.emplace(s, std::move(now));
      now = std::move(*solved);
      steps.accept();
    } else if (!steps.reject()) {
      break;
    }
  }
  return steps.s();
}
template <class Attempt>
double follow_homotopy(bvp::BvpSolution& now, int max_steps, Attempt&& attempt) {
  std::optional<std::pair<double, bvp::BvpSolution>> previous;
  return follow_homotopy(now, max_steps, std::forward<Attempt>(attempt), previous);
}

}  // namespace mintime::indirect::detail
