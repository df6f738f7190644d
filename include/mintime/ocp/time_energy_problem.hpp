#pragma once

#include <Eigen/Core>
#include <vector>

#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::ocp {

/// Rest-to-rest (or any fixed-end) transfer in free final time T minimising
///   J = integral of 1 + (eps / 2) u' W u dt   (paper 001, eq 16; eps -> 0 is minimum time)
/// for a control-affine system x' = a(x) + B(x) u with box bounds lower <= u <= upper.
///
/// Pontryagin (costates lam with lam' = -dH/dx, H = 1 + (eps/2) u'Wu + lam' f): H is minimised over
/// the box by u_j = clamp(-sigma_j / (eps W_j), lower_j, upper_j) with the switching function
/// sigma = B' lam = fu' lam; at eps = 0 it is bang-bang (docs/derivations/pmp_time_energy.md).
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

  /// Throws InvalidArgument for size mismatches, NaN, lower >= upper, non-positive weights.
  void validate(int state_dim, int control_dim) const;
  Eigen::VectorXd weight_vector(int control_dim) const;
  bool initial_is_free(int i) const { return !initial_free.empty() && initial_free[i]; }
  bool final_is_free(int i) const { return !final_free.empty() && final_free[i]; }
  /// The target is met at T = 0: every component fixed at both ends has the same value there (a
  /// component free at either end can take the other end's value).
  bool reached_at_start() const;
};

/// The minimiser of H over the box and d u / d sigma (diagonal; 0 where saturated).
struct ControlLaw {
  Eigen::VectorXd u;
  Eigen::VectorXd du_dsigma;
};
/// The minimiser of H over u_j without its bounds, -sigma_j / (eps W_j) (eps > 0): u*_j is this
/// value clamped into [lower_j, upper_j].
inline double unclamped_minimiser(double sigma, double eps, double weight) {
  return -sigma / (eps * weight);
}
ControlLaw minimise_hamiltonian(const Eigen::VectorXd& sigma, double eps,
                                const Eigen::VectorXd& weights, const Eigen::VectorXd& lower,
                                const Eigen::VectorXd& upper);
/// The same into `law`, reusing its storage (no allocation once sized).
void minimise_hamiltonian(const Eigen::VectorXd& sigma, double eps, const Eigen::VectorXd& weights,
                          const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                          ControlLaw& law);

/// H = 1 + (eps/2) u'Wu + lam' f.
double hamiltonian(double eps, const Eigen::VectorXd& weights, const Eigen::VectorXd& u,
                   const Eigen::VectorXd& lam, const Eigen::VectorXd& f);

}  // namespace mintime::ocp
