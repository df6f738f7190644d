#pragma once

#include <Eigen/Core>

#include "mintime/ocp/dynamics_interface.hpp"

namespace mintime::ocp {

/// The dynamics in shifted and scaled states x = origin + S x~ (S = diag(scale), scale > 0):
/// f~(x~, u) = S^-1 f(origin + S x~, u). Costates scale the other way, lam = S^-1 lam~, so that
/// lam~' f~ = lam' f: the Hamiltonian, the switching functions fu~' lam~ = fu' lam and the
/// controls are the original problem's, and a Pontryagin extremal in x~ is one in x. The
/// collocation measures its residuals relative to 1 + |f|, nearly absolutely for states far below
/// 1: in x~ a tiny move is measured on its own scale.
class ScaledStates final : public DifferentiableDynamics {
 public:
  /// `inner` must outlive this; origin and scale have its state dimension, scale > 0.
  ScaledStates(DifferentiableDynamics& inner, Eigen::VectorXd origin, Eigen::VectorXd scale);

  int state_dim() const override { return inner_.state_dim(); }
  int control_dim() const override { return inner_.control_dim(); }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override;
  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) override;
  void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                         Eigen::VectorXd& adjoint) override;
  void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                          Eigen::MatrixXd& hessian) override;
  void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) override;
  void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& lam,
                    Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                    Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) override;

  /// x = origin + S x~ and x~ back; lam = S^-1 lam~ and back; rates dx/dt = S dx~/dt.
  Eigen::VectorXd state(const Eigen::VectorXd& scaled) const;
  Eigen::VectorXd scaled_state(const Eigen::VectorXd& x) const;
  Eigen::VectorXd costate(const Eigen::VectorXd& scaled) const;
  const Eigen::VectorXd& scale() const { return scale_; }
  const Eigen::VectorXd& origin() const { return origin_; }

 private:
  void to_original(const Eigen::VectorXd& x, const Eigen::VectorXd* lam);
  void scale_first_order(Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) const;
  void scale_second_order(Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const;

  DifferentiableDynamics& inner_;
  Eigen::VectorXd origin_, scale_;
  Eigen::VectorXd x_, lam_;  // the point in the original states
};

}  // namespace mintime::ocp
