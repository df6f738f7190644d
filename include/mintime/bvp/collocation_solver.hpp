#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mintime/bvp/bvp_problem.hpp"
#include "mintime/core/status.hpp"
#include "mintime/core/trajectory.hpp"

namespace mintime::bvp {

/// Settings of the collocation solver (the bvp4c / scipy solve_bvp algorithm class).
struct CollocationOptions {
  /// Bound on the RMS of the relative residual of the C1 cubic solution, r / (1 + |f|), on every
  /// interval [-]. Must be in (0, 1) and not below 100 machine epsilons.
  double tolerance = 1e-6;
  double bc_tolerance = 1e-9;      ///< bound on |bc| at the solution [bc units]
  int max_nodes = 10000;           ///< mesh size cap
  int max_newton_iterations = 10;  ///< per mesh
  int max_mesh_iterations = 40;    ///< refinement passes
  bool coarsen = true;             ///< merge pairs of intervals far below the tolerance, once
  /// When the damped Newton step finds no decrease: true ends the solve at the last good iterate
  /// (a cheap failure that lets a continuation shorten its step); false takes the smallest step
  /// anyway and goes on, as solve_bvp does (slower to fail, sometimes recovers from a far guess).
  bool stop_without_descent = true;
  /// Keep the factorised Newton matrix of a converged solve's last pass in the solution
  /// (BvpSolution::linearisation), so that solution_derivative reuses it instead of building and
  /// factorising a new Jacobian. It holds O(m n^2) memory until the solution drops it.
  bool keep_linearisation = false;
};

/// One pass over a mesh: Newton on the collocation equations, then the residual check.
struct BvpIterationLog {
  int nodes;
  int newton_iterations;
  bool newton_converged;
  double max_rms_residual;  ///< after the Newton solve (NaN when it failed)
  double bc_residual;
};

namespace detail {
class Linearisation;  // the Newton matrix of a solve's last pass, factorised
}

struct BvpSolution {
  Status status = Status::not_converged;
  std::string message;
  std::vector<double> mesh;       ///< nodes a = t_0 < ... < t_N = b
  Eigen::MatrixXd y;              ///< state_dim x nodes
  Eigen::MatrixXd yp;             ///< f at the nodes
  Eigen::VectorXd p;              ///< parameters
  Eigen::VectorXd rms_residuals;  ///< per interval
  /// Over the intervals that count: not those shorter than 1e-10 of their position or of the
  /// whole interval [a, b], whose residual estimate is rounding noise (the slope of a cubic that
  /// short) and whose defect moves the solution by less than rounding.
  double max_rms_residual = 0.0;
  int rounding_intervals = 0;  ///< of those left out, how many showed a residual above tolerance
  double bc_residual = 0.0;
  int newton_iterations = 0;     ///< in total
  int jacobian_evaluations = 0;  ///< factorisations of the Newton matrix
  int chord_steps = 0;           ///< Newton steps taken with an earlier step's factorisation
  double seconds = 0.0;          ///< wall time of the solve [s]
  std::vector<BvpIterationLog> log;
  /// With CollocationOptions::keep_linearisation, on success: the last pass's factorised Newton
  /// matrix (at the last iterate that was factorised, a few Newton steps before y) when that pass
  /// factorised one with the block LU; empty otherwise (also when the coarsened mesh missed the
  /// tolerance and the solution from before coarsening is returned, and for boundary conditions
  /// that couple both ends). It belongs to the problem this solution solved. Copies share it:
  /// the memory goes with the last copy's reset(); not for concurrent solution_derivative calls.
  std::shared_ptr<const detail::Linearisation> linearisation;

  /// The C1 cubic solution as a Trajectory (states and rates; no controls).
  Trajectory trajectory() const;
};

/// Solves the BVP from an initial mesh and guess (y_guess: state_dim x mesh.size()).
///
/// Three-stage Lobatto IIIa collocation (fourth order) with the C1 cubic interpolant, damped
/// Newton with an affine-invariant line search (a block LU of the almost block-diagonal Jacobian
/// for separated boundary conditions, a sparse LU otherwise: time linear in the mesh), error
/// control on the residual of the continuous solution at Lobatto points, node insertion where it
/// is too large (at the sign changes of problem.switching where given) and, once converged,
/// coarsening where it is far below the tolerance. Always returns the last iterate; the status
/// says whether it is a solution (docs/derivations/collocation.md).
BvpSolution solve_bvp(const BvpProblem& problem, std::vector<double> mesh, Eigen::MatrixXd y_guess,
                      Eigen::VectorXd p_guess, const CollocationOptions& options = {});

/// How a collocation solution moves with a scalar lambda the problem depends on: the linearised
/// collocation equations J (dy, dp) = -dF/dlambda on the solution's mesh (one Jacobian and one
/// factorisation; with the solution's kept linearisation no Newton matrix is built or factorised,
/// only the midpoints' rhs Jacobians are evaluated again, and J is the last Newton matrix, exact to
/// the distance of its iterate from the solution: pass the problem the solution solved),
/// dF/dlambda from df/dlambda and dbc/dlambda. The Euler predictor of a continuation in lambda.
struct SolutionDerivative {
  Status status = Status::numerical_failure;  ///< success, or the Jacobian is singular
  Eigen::MatrixXd dy;                         ///< state_dim x nodes
  Eigen::VectorXd dp;                         ///< parameter_dim
};
SolutionDerivative solution_derivative(const BvpProblem& problem, const BvpSolution& solution,
                                       const RhsDerivative& rhs_derivative,
                                       const BoundaryDerivative& boundary_derivative);

}  // namespace mintime::bvp
