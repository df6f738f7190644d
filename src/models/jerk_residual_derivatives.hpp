#pragma once

// The jerk form's residual derivatives for ArmDerivatives. The residual holds d/dt ID along the
// motion, so what its derivatives need beyond those of ID is the rate of ID's Jacobian and Hessian
// along that motion: one forward-mode direction over the analytic recursions of
// inverse_dynamics_derivatives.hpp (docs/derivations/jerk_form_derivatives.md).

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/inverse_dynamics_derivatives.hpp"

namespace mintime::models::detail {

/// A value and its rate along the motion (one derivative direction).
using RateScalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

class JerkResidualDerivatives {
 public:
  explicit JerkResidualDerivatives(const ArmDynamics& model);

  /// dR_nl/dm (n x 3n) at the mechanical state m = (q, dq, ddq) and the jerk a.
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& m, const Eigen::VectorXd& a,
                Eigen::MatrixXd& jacobian);
  /// (dR_nl/dm)' mu, the gradient of mu' R_nl over m, at m and a: one reverse sweep, O(n) where
  /// jacobian() is O(n^2). It moves the point hessian() reads, so jacobian() must come after it.
  void gradient(const Eigen::Ref<const Eigen::VectorXd>& m, const Eigen::VectorXd& a,
                const Eigen::VectorXd& mu, Eigen::VectorXd& gradient);
  /// Hessian of mu' R_nl over w = (m, a), 4n square, at the point of the last jacobian() call
  /// (whose tangents it reads).
  void hessian(const Eigen::VectorXd& mu, Eigen::MatrixXd& hessian);

 private:
  /// q_, dq_, ddq_ at m = (q, dq, ddq) with their rates (dq, ddq, a) along the motion.
  void seed_motion(const Eigen::Ref<const Eigen::VectorXd>& m, const Eigen::VectorXd& a);
  using VectorX = Eigen::Matrix<RateScalar, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<RateScalar, Eigen::Dynamic, Eigen::Dynamic>;

  SerialChainTpl<RateScalar> chain_;
  SerialChainData<RateScalar> data_;
  InverseDynamicsTangents<RateScalar> tangents_;
  InverseDynamicsAdjoints<RateScalar> adjoints_;
  // Per joint: R/L, N Kt N Ke / L and the reflected rotor inertia J.
  Eigen::VectorXd rho_, damping_, rotor_;
  VectorX q_, dq_, ddq_, mu_;            // seeded with their rates along the motion
  MatrixX dtau_dq_, dtau_dv_, hessian_;  // d ID / d q, d ID / d dq, Hessian of mu' ID
  VectorX g_q_, g_dq_, g_ddq_;           // gradient of mu' ID
};

}  // namespace mintime::models::detail
