#pragma once

// An admissible control of a minimum-energy problem computed apart from the solver, to compare
// its solution with: the control that drives a given path exactly.

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect {

/// A path: states x(s) and their rates dx/dt at s = t / T in [0, 1] (ContinuationOptions's
/// guess_path, e.g. models::quintic_arm_path).
using StatePath =
    std::function<void(double s, double T, Eigen::VectorXd& x, Eigen::VectorXd& rate)>;

/// (1/2) int u'Wu dt over [0, T] of the control u(t) that makes the path a motion of the dynamics,
/// u the least-squares solution of f(x, 0) + fu(x) u = rate at each of intervals + 1 points
/// (Simpson's rule; the dynamics are control-affine). Empty when that control is not admissible:
/// where the path leaves a residual (1e-6 relative: it is no motion of the dynamics), a control
/// outside the bounds, or a fixed end state unmet (1e-9 relative). Any minimum-energy solution
/// costs at most this much; an extremal that costs more is not the minimum.
std::optional<double> path_energy(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, const StatePath& path,
                                  double T, int intervals = 2000);

}  // namespace mintime::indirect
