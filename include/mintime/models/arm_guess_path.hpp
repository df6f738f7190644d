#pragma once

// A first guess of a point-to-point motion for the arm models: smooth in the joints and consistent
// with the state form (velocities the rates of the positions, currents those that drive the
// accelerations), where the straight line between two rest states moves the joints without
// velocity.

#include <Eigen/Core>
#include <functional>

#include "mintime/models/arm_dynamics.hpp"

namespace mintime::models {

/// States x(s) and their rates dx/dt at s = t / T in [0, 1] of a motion lasting T [s].
using GuessPath =
    std::function<void(double s, double T, Eigen::VectorXd& x, Eigen::VectorXd& rate)>;

/// Each joint on the quintic that meets the positions, velocities and accelerations of x0 and xf
/// (accelerations 0 where the state form has none); in the current form the currents that give
/// those accelerations through inverse dynamics, corrected linearly in s to meet the given end
/// currents. The model is copied into the returned function.
GuessPath quintic_arm_path(const ArmDynamics& model, const Eigen::VectorXd& x0,
                           const Eigen::VectorXd& xf);

}  // namespace mintime::models
