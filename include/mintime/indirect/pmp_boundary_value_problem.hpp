#pragma once

// Pontryagin's principle for a TimeEnergyProblem as a two-point boundary value problem for the
// collocation solver, and its derivative in log eps for the continuation's tangent predictor.

#include <utility>

#include "mintime/bvp/bvp_problem.hpp"
#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect {

/// Pontryagin's conditions of a TimeEnergyProblem as a BVP in s = t / T in [0, 1]:
///   y = (x, lam), dy/ds = T (f(x, u*), -fx' lam), u* = argmin H, x(0) = x0, x(1) = xf, H(1) = 0.
/// With fixed_time > 0 the final time is that value instead (no parameter, no H(1) = 0): the
/// minimum-energy problem used to start the continuation from zero costates. With free time,
/// end_hamiltonian replaces the 0 of H(1) = 0 (the homotopy from a fixed-time solution).
bvp::BvpProblem pmp_boundary_value_problem(ocp::DifferentiableDynamics& dynamics,
                                           const ocp::TimeEnergyProblem& problem, double eps,
                                           double fixed_time = 0.0, double end_hamiltonian = 0.0);

/// d/d(log eps) of pmp_boundary_value_problem's right-hand side and boundary conditions (free
/// final time) at fixed (y, T), for bvp::solution_derivative: the tangent predictor.
std::pair<bvp::RhsDerivative, bvp::BoundaryDerivative> pmp_log_eps_derivative(
    ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem, double eps);

}  // namespace mintime::indirect
