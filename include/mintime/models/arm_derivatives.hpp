#pragma once

#include <Eigen/Core>
#include <memory>

#include "mintime/models/arm_dynamics.hpp"

namespace mintime::models {

/// Exact Jacobians and costate Hessians of an ArmDynamics, faster than differentiating f as a
/// whole: f's only nonlinear block is the highest derivative a(z), z = (x, u), defined implicitly
/// by R(z, a) = 0 with dR/da = M_eff (see ArmDynamicsTpl::implicit_residual). So
///   da/dz = -M_eff^-1 dR/dz           (the tangent recursion of Newton-Euler),
///   d2(lam' f)/dz2 = -P' d2(mu' R)/dw2 P,  mu = M_eff^-1 lam_a, w = (m, a), P = dw/dz
/// (the reduced-Hessian identity; the tangent of Newton-Euler's reverse sweep), the jerk form
/// running both recursions in a scalar with one derivative, the rate along the motion.
/// docs/derivations/arm_derivatives.md and jerk_form_derivatives.md derive them; the tests check
/// them against finite differences and against differentiating f directly.
class ArmDerivatives {
 public:
  /// What computes inverse dynamics and its derivatives inside these identities.
  enum class Kernel {
    automatic,  ///< closed form for a planar two-link arm (not in the jerk form), else recursive
    recursive,  ///< the spatial recursions, for every chain
  };
  explicit ArmDerivatives(ArmDynamics model, Kernel kernel = Kernel::automatic);
  ~ArmDerivatives();
  ArmDerivatives(ArmDerivatives&&) noexcept;
  ArmDerivatives& operator=(ArmDerivatives&&) noexcept;

  const ArmDynamics& model() const;
  /// True when the closed form of a planar two-link arm is in use: the chain has two revolute
  /// joints with parallel axes pointing the same way and the closed form reproduces its recursions
  /// (docs/derivations/planar_two_link.md).
  bool closed_form() const;
  int state_dim() const;
  int control_dim() const;

  /// f(x, u).
  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f);
  /// f, df/dx (nx x nx), df/du (nx x nu).
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu);
  /// Gradient and Hessian of lam' f with respect to z = (x, u).
  void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& hessian);
  /// f and fx' lam without fx, by one reverse sweep over Newton-Euler:
  /// fx' lam = fixed rows' part - [d(mu' ID)/dq, d(mu' ID)/d dq, ...], mu = M_eff^-1 lam_a (O(n)
  /// work where fx costs O(n^2)); in the jerk form the sweep runs with the rates along the motion.
  void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lam, Eigen::VectorXd& f, Eigen::VectorXd& adjoint);
  /// df/du (independent of u): constant in the current form, else M_eff(q)^-1 B in the a rows.
  void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu);
  /// jacobians() and lagrangian_hessian() from one model pass.
  void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& lam,
                    Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                    Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mintime::models
