#include "mintime/ocp/scaled_states.hpp"

#include <utility>

#include "mintime/core/error.hpp"

namespace mintime::ocp {

ScaledStates::ScaledStates(DifferentiableDynamics& inner, Eigen::VectorXd origin,
                           Eigen::VectorXd scale)
    : inner_(inner), origin_(std::move(origin)), scale_(std::move(scale)) {
  check::size("ScaledStates origin", inner.state_dim(), origin_.size());
  check::size("ScaledStates scale", inner.state_dim(), scale_.size());
  if (!origin_.allFinite() || !scale_.allFinite() || !(scale_.array() > 0.0).all())
    throw InvalidArgument("ScaledStates: expected a finite origin and finite scales > 0");
}

Eigen::VectorXd ScaledStates::state(const Eigen::VectorXd& scaled) const {
  return origin_ + scale_.cwiseProduct(scaled);
}
Eigen::VectorXd ScaledStates::scaled_state(const Eigen::VectorXd& x) const {
  return (x - origin_).cwiseQuotient(scale_);
}
Eigen::VectorXd ScaledStates::costate(const Eigen::VectorXd& scaled) const {
  return scaled.cwiseQuotient(scale_);
}

// Into the workspaces (no allocation once sized: this runs at every collocation point).
void ScaledStates::to_original(const Eigen::VectorXd& x, const Eigen::VectorXd* lam) {
  x_ = origin_ + scale_.cwiseProduct(x);
  if (lam) lam_ = lam->cwiseQuotient(scale_);
}

// f~ = S^-1 f, fx~ = S^-1 fx S, fu~ = S^-1 fu.
void ScaledStates::scale_first_order(Eigen::VectorXd& f, Eigen::MatrixXd& fx,
                                     Eigen::MatrixXd& fu) const {
  f.array() /= scale_.array();
  fx.array().colwise() /= scale_.array();
  fx.array().rowwise() *= scale_.array().transpose();
  fu.array().colwise() /= scale_.array();
}

// Over z = (x, u): d/dx~ = S d/dx, d/du unchanged; the Hessian's state rows and columns by S.
void ScaledStates::scale_second_order(Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian) const {
  const Eigen::Index n = scale_.size();
  gradient.head(n).array() *= scale_.array();
  hessian.topRows(n).array().colwise() *= scale_.array();
  hessian.leftCols(n).array().rowwise() *= scale_.array().transpose();
}

void ScaledStates::jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                             Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) {
  to_original(x, nullptr);
  inner_.jacobians(x_, u, f, fx, fu);
  scale_first_order(f, fx, fu);
}

void ScaledStates::value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) {
  to_original(x, nullptr);
  inner_.value(x_, u, f);
  f.array() /= scale_.array();
}

// lam~' f~ = lam' f, so its gradient in x~ is S (fx' lam).
void ScaledStates::value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                     const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                                     Eigen::VectorXd& adjoint) {
  to_original(x, &lam);
  inner_.value_and_adjoint(x_, u, lam_, f, adjoint);
  f.array() /= scale_.array();
  adjoint.array() *= scale_.array();
}

void ScaledStates::lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                      const Eigen::VectorXd& lam, Eigen::VectorXd& gradient,
                                      Eigen::MatrixXd& hessian) {
  to_original(x, &lam);
  inner_.lagrangian_hessian(x_, u, lam_, gradient, hessian);
  scale_second_order(gradient, hessian);
}

void ScaledStates::input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) {
  to_original(x, nullptr);
  inner_.input_matrix(x_, fu);
  fu.array().colwise() /= scale_.array();
}

void ScaledStates::second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                const Eigen::VectorXd& lam, Eigen::VectorXd& f, Eigen::MatrixXd& fx,
                                Eigen::MatrixXd& fu, Eigen::VectorXd& gradient,
                                Eigen::MatrixXd& hessian) {
  to_original(x, &lam);
  inner_.second_order(x_, u, lam_, f, fx, fu, gradient, hessian);
  scale_first_order(f, fx, fu);
  scale_second_order(gradient, hessian);
}

}  // namespace mintime::ocp
