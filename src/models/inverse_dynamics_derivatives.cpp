#include "mintime/models/inverse_dynamics_derivatives.hpp"

namespace mintime::models {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using spatial::cross_force;
using spatial::cross_motion;
using spatial::Vector6;

void apply_columns(const spatial::Transform<double>& X, const Matrix6X& in, Matrix6X& out) {
  for (Eigen::Index c = 0; c < in.cols(); ++c) out.col(c) = X.apply(in.col(c));
}

}  // namespace

void inverse_dynamics_derivatives(const SerialChain& model, SerialChainData<double>& data,
                                  const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                  const Eigen::VectorXd& ddq, Eigen::MatrixXd& dtau_dq,
                                  Eigen::MatrixXd& dtau_dv, bool with_gravity) {
  inverse_dynamics(model, data, q, dq, ddq, with_gravity);  // values: X, S, v, a, f (totals)
  const int n = model.dof(), nd = 2 * n;
  // Columns 0..n-1: directions q_j; n..2n-1: directions dq_j.
  std::vector<Matrix6X> dv(n, Matrix6X::Zero(6, nd)), da(n, Matrix6X::Zero(6, nd)),
      df(n, Matrix6X::Zero(6, nd));
  Vector6<double> base = Vector6<double>::Zero();
  if (with_gravity) base.tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const auto& X = data.X[i];
    const Vector6<double>& S = data.motion[i];
    const Vector6<double> vJ = S * dq[i];
    const Vector6<double> moved_v = i == 0 ? Vector6<double>::Zero() : X.apply(data.v[i - 1]);
    const Vector6<double> moved_a = X.apply(i == 0 ? base : data.a[i - 1]);
    if (i > 0) {
      apply_columns(X, dv[i - 1], dv[i]);
      apply_columns(X, da[i - 1], da[i]);
    }
    // d/dq_i (X y) = -S x (X y)
    dv[i].col(i) -= cross_motion<double>(S, moved_v);
    dv[i].col(n + i) += S;
    da[i].col(i) -= cross_motion<double>(S, moved_a);
    // v x vJ: dv x vJ + v x dvJ, with dvJ = S along dq_i.
    for (int c = 0; c < nd; ++c) da[i].col(c) += cross_motion<double>(dv[i].col(c), vJ);
    da[i].col(n + i) += cross_motion<double>(data.v[i], S);
    const auto& I = model.bodies[i].spatial_inertia;
    const Vector6<double> Iv = I.apply(data.v[i]);
    for (int c = 0; c < nd; ++c) {
      const Vector6<double> dvc = dv[i].col(c);
      df[i].col(c) = I.apply(da[i].col(c)) + cross_force<double>(dvc, Iv) +
                     cross_force<double>(data.v[i], I.apply(dvc));
    }
  }
  dtau_dq.resize(n, n);
  dtau_dv.resize(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const Vector6<double>& S = data.motion[i];
    for (int c = 0; c < n; ++c) {
      dtau_dq(i, c) = S.dot(df[i].col(c));
      dtau_dv(i, c) = S.dot(df[i].col(n + c));
    }
    if (i == 0) break;
    const auto& X = data.X[i];
    for (int c = 0; c < nd; ++c) df[i - 1].col(c) += X.apply_transpose_force(df[i].col(c));
    // d/dq_i (X' f) = X' (S x* f), f the total force of body i.
    df[i - 1].col(i) += X.apply_transpose_force(cross_force<double>(S, data.f[i]));
  }
}

}  // namespace mintime::models
