#pragma once

// Small moves that fail as posed, solved again in states scaled to them (ocp::ScaledStates): the
// collocation's residuals are relative to 1 + |f|, nearly absolute for a state that moves by
// 1e-6, where a solution of the wrong motion meets the tolerance
// (docs/derivations/pmp_time_energy.md).

#include <Eigen/Core>
#include <functional>

#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect::detail {

/// Moves below this are scaled to their size.
inline constexpr double kSmallMove = 1e-2;

/// When the largest move |xf_i - x0_i| of a state fixed at both ends is below kSmallMove (and not
/// zero): each state's size in such a move, from the motion under the controls at their larger
/// bounds until some state has gone that far (at least the state's own move, at most 1; 1 where
/// it does not move). Empty otherwise, and when no state is below 1 (nothing is scaled).
Eigen::VectorXd small_move_scales(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem);

using Solver = std::function<IndirectSolution(
    ocp::DifferentiableDynamics&, const ocp::TimeEnergyProblem&, const ContinuationOptions&)>;

/// `solve` on the problem as posed; where that fails (and options.scale_small_moves, and
/// small_move_scales is not empty), `solve` again in states shifted to the start and scaled by
/// small_move_scales (the guess path with them), its solution mapped back to the original states
/// and costates (its residuals those of the scaled problem, no linearisation kept) when it
/// succeeds, both routes' steps in the log.
IndirectSolution with_small_moves_scaled(ocp::DifferentiableDynamics& dynamics,
                                         const ocp::TimeEnergyProblem& problem,
                                         const ContinuationOptions& options, const Solver& solve);

}  // namespace mintime::indirect::detail
