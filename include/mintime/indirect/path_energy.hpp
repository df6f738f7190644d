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
/// u a least-squares solution of f(x, 0) + fu(x) u = rate at each of intervals + 1 points
/// (Simpson's rule; the dynamics are control-affine; where fu is rank-deficient the basic
/// solution: still admissible, not always the cheapest). Empty when that control is not
/// admissible: where the rates are not those of the states (Simpson's rule over each pair of
/// intervals and over [0, T] against the change of x, 1e-6 relative), the fit leaves a residual
/// (1e-6 relative: no motion of the dynamics), a control is outside the bounds, or a fixed end
/// state is unmet (1e-9 relative). Any minimum-energy solution costs at most this much, to
/// quadrature and collocation error (dearer_than_path).
std::optional<double> path_energy(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, const StatePath& path,
                                  double T, int intervals = 2000);

/// Whether a minimum-energy solution's J, solved at collocation `tolerance`, costs more than a
/// path's `reference` beyond their numerical error: by more than max(1e-3, 100 tolerance) of it
/// (J itself is off by about the tolerance; a minimum-jerk-like optimum can sit 1e-6 above its
/// quintic path's energy at tolerance 1e-4).
bool dearer_than_path(double J, double reference, double tolerance);

}  // namespace mintime::indirect
