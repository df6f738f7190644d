#pragma once

#include "mintime/indirect/time_energy_solver.hpp"

namespace mintime::indirect {

/// Independent checks of an indirect solution, for users as well as tests.
/// The objective along a solution, J = c T + (eps / 2) int u'Wu dt + int sum_j F_j |u_j| dt, and
/// its parts (Simpson's rule over the mesh intervals, with u* at the nodes and midpoints). For a
/// fixed final time (minimum energy) T is given, not minimised: no time term.
struct CostIntegrals {
  double time_term = 0.0;    ///< c T, 0 for a fixed final time
  double energy = 0.0;       ///< int u'Wu dt
  double energy_term = 0.0;  ///< (eps / 2) int u'Wu dt
  double fuel = 0.0;         ///< int sum_j F_j |u_j| dt
  double objective = 0.0;    ///< J at the solution's eps
};

struct SolutionChecks {
  /// max_i |x_i(T) - xf_i| after integrating x' = f(x, u(t)) from x0 with the computed control
  /// (u(t) from the dense solution's states and costates) by the adaptive integrator at 1e-12.
  double final_state_error;
  /// The same integration restarted from the solution's state at each of kPiecewiseSegments
  /// equal parts of [0, T]: the largest gap at a part's end between the integrated state and the
  /// solution's (the target's, at T; free components skipped). Where the motion is unstable
  /// open-loop (an arm held near upright) the single integration amplifies the collocation error
  /// beyond any tolerance (by 1e11 over 2.2 s for a two-link arm), while each part still shows
  /// whether the solution satisfies the dynamics.
  double piecewise_final_state_error;
  /// max |H| over the mesh nodes and interval midpoints (H = 0 for free final time); for a fixed
  /// final time (H constant) max |H - H(0)| / max(1, |H(0)|).
  double max_abs_hamiltonian;
  /// Largest violation of the minimum condition at the nodes: the subgradient of
  /// L_j(u) + sigma_j u must contain 0 where u is strictly inside the bounds (|eps W u + sigma +
  /// F sign u|, and |sigma| <= F at u = 0), and point outwards where u is on a bound.
  double max_minimum_condition_violation;
  /// What the solution costs (not a check: to compare extremals, or a feasible motion).
  CostIntegrals cost;
};

/// Parts of [0, T] in SolutionChecks::piecewise_final_state_error.
inline constexpr int kPiecewiseSegments = 16;

/// The cost integrals of a PMP BVP solution at eps over T (fixed_time: T given, no time term):
/// Simpson's rule over its mesh intervals, u* at the nodes and midpoints of its C1 cubic. What
/// SolutionChecks::cost holds; also to compare extremals before they are checked.
CostIntegrals cost_integrals(ocp::DifferentiableDynamics& dynamics,
                             const ocp::TimeEnergyProblem& problem, const bvp::BvpSolution& bvp,
                             double eps, double T, bool fixed_time);

SolutionChecks check_solution(ocp::DifferentiableDynamics& dynamics,
                              const ocp::TimeEnergyProblem& problem,
                              const IndirectSolution& solution);

/// Share of the time, in [0, 1], during which every control is within margin (upper - lower) of
/// one of its bounds (trapezoidal over the nodes; a share of nodes would follow the mesh, which
/// clusters at the switchings). Tends to 1 as the controls approach bang-bang.
double saturated_time_share(const ocp::TimeEnergyProblem& problem, const IndirectSolution& solution,
                            double margin = 0.005);

}  // namespace mintime::indirect
