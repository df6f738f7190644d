#pragma once

#include <type_traits>

#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::models {

/// Scratch space of inverse_dynamics_derivatives: the tangents of v, a and f of every body along
/// the 2n directions (q_j, dq_j). Sized on first use, then reused: no allocation per call.
template <class S>
struct InverseDynamicsTangents {
  using Matrix6X = Eigen::Matrix<S, 6, Eigen::Dynamic>;
  std::vector<Matrix6X> dv, da, df;

  void resize(int n) {
    if (static_cast<int>(dv.size()) == n && (n == 0 || dv[0].cols() == 2 * n)) return;
    dv.assign(n, Matrix6X::Zero(6, 2 * n));
    da.assign(n, Matrix6X::Zero(6, 2 * n));
    df.assign(n, Matrix6X::Zero(6, 2 * n));
  }
};

/// Partial derivatives of inverse dynamics, d tau / d q and d tau / d dq (n x n each), at
/// (q, dq, ddq), by differentiating the Newton-Euler recursion analytically (a tangent recursion
/// with all 2n directions at once, docs/derivations/inverse_dynamics_derivatives.md); d tau / d ddq
/// is the mass matrix. Faster than AD scalars by a wide margin. Generic in the scalar: with
/// forward-mode AD scalars it gives second derivatives of inverse dynamics exactly, at the cost of
/// one AD pass over this first-order recursion instead of nested AD over Newton-Euler.
template <class S>
void inverse_dynamics_derivatives(
    const SerialChainTpl<S>& model, SerialChainData<S>& data, InverseDynamicsTangents<S>& tangents,
    const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& q,
    const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& dq,
    const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& ddq,
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dq,
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dv, bool with_gravity = true) {
  using spatial::cross_force;
  using spatial::cross_motion;
  using V6 = spatial::Vector6<S>;
  inverse_dynamics(model, data, q, dq, ddq, with_gravity);  // values: X, S, v, a, f (totals)
  const int n = model.dof(), nd = 2 * n;
  tangents.resize(n);
  auto &dv = tangents.dv, &da = tangents.da, &df = tangents.df;
  // Columns 0..n-1: directions q_j; n..2n-1: directions dq_j.
  V6 base = V6::Zero();
  if (with_gravity) base.template tail<3>() = -model.gravity;
  const auto apply_columns = [nd](const spatial::Transform<S>& X, const auto& in, auto& out) {
    for (int c = 0; c < nd; ++c) out.col(c) = X.apply(V6(in.col(c)));
  };
  for (int i = 0; i < n; ++i) {
    const auto& X = data.X[i];
    const V6& Si = data.motion[i];
    const V6 vJ = Si * dq[i];
    const V6 moved_v = i == 0 ? V6(V6::Zero()) : X.apply(data.v[i - 1]);
    const V6 moved_a = X.apply(i == 0 ? base : data.a[i - 1]);
    if (i > 0) {
      apply_columns(X, dv[i - 1], dv[i]);
      apply_columns(X, da[i - 1], da[i]);
    } else {
      dv[i].setZero();
      da[i].setZero();
    }
    // d/dq_i (X y) = -S x (X y)
    dv[i].col(i) -= cross_motion<S>(Si, moved_v);
    dv[i].col(n + i) += Si;
    da[i].col(i) -= cross_motion<S>(Si, moved_a);
    // v x vJ: dv x vJ + v x dvJ, with dvJ = S along dq_i.
    for (int c = 0; c < nd; ++c) da[i].col(c) += cross_motion<S>(V6(dv[i].col(c)), vJ);
    da[i].col(n + i) += cross_motion<S>(data.v[i], Si);
    const auto& I = model.bodies[i].spatial_inertia;
    const V6 Iv = I.apply(data.v[i]);
    for (int c = 0; c < nd; ++c) {
      const V6 dvc = dv[i].col(c);
      df[i].col(c) = I.apply(V6(da[i].col(c))) + cross_force<S>(dvc, Iv) +
                     cross_force<S>(data.v[i], I.apply(dvc));
    }
  }
  dtau_dq.resize(n, n);
  dtau_dv.resize(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const V6& Si = data.motion[i];
    for (int c = 0; c < n; ++c) {
      dtau_dq(i, c) = Si.dot(df[i].col(c));
      dtau_dv(i, c) = Si.dot(df[i].col(n + c));
    }
    if (i == 0) break;
    const auto& X = data.X[i];
    for (int c = 0; c < nd; ++c) df[i - 1].col(c) += X.apply_transpose_force(V6(df[i].col(c)));
    // d/dq_i (X' f) = X' (S x* f), f the total force of body i.
    df[i - 1].col(i) += X.apply_transpose_force(cross_force<S>(Si, data.f[i]));
  }
}

/// The same with a scratch space of its own (allocates on every call).
inline void inverse_dynamics_derivatives(const SerialChain& model, SerialChainData<double>& data,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                         const Eigen::VectorXd& ddq, Eigen::MatrixXd& dtau_dq,
                                         Eigen::MatrixXd& dtau_dv, bool with_gravity = true) {
  InverseDynamicsTangents<double> tangents;
  inverse_dynamics_derivatives(model, data, tangents, q, dq, ddq, dtau_dq, dtau_dv, with_gravity);
}

}  // namespace mintime::models
