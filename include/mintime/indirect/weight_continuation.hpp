#pragma once

// The control weights W of the energy term as a continuation parameter. The minimum-energy start
// of solve_time_energy weighs every control alike; for an arm whose light distal joints follow a
// heavy base, int u'u dt is lowest when the light joints swing far and act as reaction wheels
// (a 10 deg move of a 3-link arm in 1 s: the last joint swings to 75 deg), far from any guessed
// path, and Newton does not find it. W_j proportional to the squared norm of column j of
// fu = df/du (the diagonal of fu'fu, which weighs the rate error |fu u|^2 the controls cause)
// puts the controls on the scales of their effects. docs/derivations/pmp_time_energy.md.

#include "mintime/indirect/time_energy_solver.hpp"

namespace mintime::indirect {

/// W_j proportional to |fu_j|^2 at the start state (fu's column j), scaled to the problem's
/// weights' geometric mean. Empty when a column is zero or not finite there.
Eigen::VectorXd input_balanced_weights(ocp::DifferentiableDynamics& dynamics,
                                       const ocp::TimeEnergyProblem& problem);

/// Continues a free-time solution `from` (at from.eps, for the weights from_weights) to the
/// problem's weights at the same eps: W(s) = from_weights^(1 - s) W^s as s goes from 0 to 1, each
/// step started by the secant through the last two solutions. Steps (first 1/4) double after two
/// successes in a row and halve after a failure (options.max_steps attempts, smallest step
/// 1/256). Steps before s = 1 at options.intermediate_tolerance. The log continues from's log;
/// status success only at s = 1.
IndirectSolution continue_in_weights(ocp::DifferentiableDynamics& dynamics,
                                     const ocp::TimeEnergyProblem& problem,
                                     const IndirectSolution& from,
                                     const Eigen::VectorXd& from_weights,
                                     const ContinuationOptions& options = {});

}  // namespace mintime::indirect
