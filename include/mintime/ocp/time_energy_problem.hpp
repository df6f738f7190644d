#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::ocp {

/// Rest-to-rest (or any fixed-end) transfer in free final time T minimising
///   J = integral of c + sum_j F_j |u_j| + (eps / 2) u' W u dt
/// (c = time_weight, F = fuel_weights): with c = 1 and F = 0 paper 001's eq 16, eps -> 0 minimum
/// time; with F = 1 paper 002's weighted time-fuel c + sum |u_j|, eps the smoothing that turns
/// its bang-off-bang control continuous. For a control-affine system x' = a(x) + B(x) u with box
/// bounds lower <= u <= upper.
///
/// Pontryagin (costates lam with lam' = -dH/dx, H = L(u) + lam' f): H is minimised over the box
/// by u_j = clamp(-(sigma_j - F_j sign sigma_j) / (eps W_j), lower_j, upper_j) for |sigma_j| > F_j
/// and 0 (clamped) otherwise, with the switching function sigma = B' lam = fu' lam; at eps = 0 it
/// is bang-(off-)bang (docs/derivations/pmp_time_energy.md).
struct TimeEnergyProblem {
  Eigen::VectorXd initial_state;
  Eigen::VectorXd final_state;
  Eigen::VectorXd control_lower;
  Eigen::VectorXd control_upper;
  Eigen::VectorXd weights;  ///< W (diagonal, > 0); empty means all ones
  /// Components of the start and of the target left free, their costates zero there instead
  /// (transversality: lam_i(0) = 0, lam_i(T) = 0); empty: all fixed. A free component's value
  /// above only shapes the first guess.
  std::vector<bool> initial_free{}, final_free{};
  double time_weight = 1.0;        ///< c > 0 (paper 002's lambda)
  Eigen::VectorXd fuel_weights{};  ///< F >= 0 per control; empty: no fuel term

  /// Throws InvalidArgument for size mismatches, NaN, lower >= upper, non-positive weights.
  void validate(int state_dim, int control_dim) const;
  Eigen::VectorXd weight_vector(int control_dim) const;
  Eigen::VectorXd fuel_vector(int control_dim) const;
  bool has_fuel() const { return fuel_weights.size() != 0 && (fuel_weights.array() > 0.0).any(); }
  bool initial_is_free(int i) const { return !initial_free.empty() && initial_free[i]; }
  bool final_is_free(int i) const { return !final_free.empty() && final_free[i]; }
  /// The target is met at T = 0: every component fixed at both ends has the same value there (a
  /// component free at either end can take the other end's value).
  bool reached_at_start() const;
};

/// A TimeEnergyProblem's running cost at one eps, with its control box: what the minimiser of
/// H needs.
struct RunningCost {
  double eps = 0.0, time = 1.0;
  Eigen::VectorXd W, fuel, lower, upper;

  RunningCost() = default;
  RunningCost(const TimeEnergyProblem& problem, int control_dim, double eps);
  /// L(u) = time + sum_j fuel_j |u_j| + (eps / 2) u'Wu.
  double value(const Eigen::VectorXd& u) const;
  /// The minimiser of L_j(u) + sigma u over u without its bounds (eps > 0): u*_j is this value
  /// clamped into [lower_j, upper_j] (L_j convex). 0 in the fuel term's dead zone |sigma| <= F_j.
  double unclamped_minimiser(double sigma, int j) const {
    const double beyond = std::abs(sigma) - fuel[j];
    return beyond <= 0.0 ? 0.0 : -(sigma > 0.0 ? beyond : -beyond) / (eps * W[j]);
  }
};

/// The minimiser of H over the box and d u / d sigma (diagonal; 0 where saturated).
struct ControlLaw {
  Eigen::VectorXd u;
  Eigen::VectorXd du_dsigma;
};
ControlLaw minimise_hamiltonian(const Eigen::VectorXd& sigma, const RunningCost& cost);
/// The same into `law`, reusing its storage (no allocation once sized).
void minimise_hamiltonian(const Eigen::VectorXd& sigma, const RunningCost& cost, ControlLaw& law);

/// H = L(u) + lam' f.
inline double hamiltonian(const RunningCost& cost, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, const Eigen::VectorXd& f) {
  return cost.value(u) + lam.dot(f);
}

}  // namespace mintime::ocp
