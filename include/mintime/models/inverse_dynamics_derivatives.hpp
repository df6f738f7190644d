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

namespace detail {

/// inverse_dynamics_derivatives with the kinematics and the Newton-Euler values (v, a, f totals)
/// at (q, dq, ddq) already in data, from the same gravity setting.
template <class S>
void inverse_dynamics_tangent_pass(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                                   InverseDynamicsTangents<S>& tangents,
                                   const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
                                   Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dq,
                                   Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dv,
                                   bool with_gravity) {
  using spatial::cross_force;
  using spatial::cross_motion;
  using V6 = spatial::Vector6<S>;
  const int n = model.dof(), nd = 2 * n;
  tangents.resize(n);
  auto &dv = tangents.dv, &da = tangents.da, &df = tangents.df;
  // Columns 0..n-1: directions q_j; n..2n-1: directions dq_j. Going out, body i depends on
  // q_j, dq_j for j <= i only: the other columns stay zero and are skipped.
  V6 base = V6::Zero();
  if (with_gravity) base.template tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const auto& X = data.X[i];
    const V6& Si = data.motion[i];
    const V6 vJ = Si * dq[i];
    dv[i].setZero();
    da[i].setZero();
    df[i].setZero();
    for (int k = 0; k < i; ++k) {
      for (const int c : {k, n + k}) {
        dv[i].col(c) = X.apply(V6(dv[i - 1].col(c)));
        da[i].col(c) = X.apply(V6(da[i - 1].col(c)));
      }
    }
    // d/dq_i (X y) = -S x (X y)
    if (i > 0) dv[i].col(i) = -cross_motion<S>(Si, X.apply(data.v[i - 1]));
    dv[i].col(n + i) = Si;
    da[i].col(i) = -cross_motion<S>(Si, X.apply(i == 0 ? base : data.a[i - 1]));
    // v x vJ: dv x vJ + v x dvJ, with dvJ = S along dq_i.
    da[i].col(n + i) = cross_motion<S>(data.v[i], Si);
    const auto& I = model.bodies[i].spatial_inertia;
    const V6 Iv = I.apply(data.v[i]);
    for (int k = 0; k <= i; ++k) {
      for (const int c : {k, n + k}) {
        const V6 dvc = dv[i].col(c);
        const V6 dac = V6(da[i].col(c)) + cross_motion<S>(dvc, vJ);
        da[i].col(c) = dac;
        df[i].col(c) =
            I.apply(dac) + cross_force<S>(dvc, Iv) + cross_force<S>(data.v[i], I.apply(dvc));
      }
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

/// inverse_dynamics_derivatives with the kinematics of q already in data (update_kinematics, or
/// any pass that ran it at q).
template <class S>
void inverse_dynamics_derivatives_pass(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                                       InverseDynamicsTangents<S>& tangents,
                                       const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
                                       const Eigen::Matrix<S, Eigen::Dynamic, 1>& ddq,
                                       Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dq,
                                       Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& dtau_dv,
                                       bool with_gravity) {
  newton_euler_pass(model, data, dq, ddq, with_gravity);
  inverse_dynamics_tangent_pass(model, data, tangents, dq, dtau_dq, dtau_dv, with_gravity);
}

}  // namespace detail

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
  detail::require_size(model, "dq", dq);
  detail::require_size(model, "ddq", ddq);
  update_kinematics(model, data, q);
  detail::inverse_dynamics_derivatives_pass(model, data, tangents, dq, ddq, dtau_dq, dtau_dv,
                                            with_gravity);
}

/// Scratch space of inverse_dynamics_gradient: per body, the velocity w the joint rates mu would
/// give and the parent's acceleration seen in the body frame. Sized on first use, then reused.
/// inverse_dynamics_hessian adds the tangents of w along the q directions and of the sweep's
/// adjoints along (q, dq).
template <class S>
struct InverseDynamicsAdjoints {
  using Matrix6X = Eigen::Matrix<S, 6, Eigen::Dynamic>;
  std::vector<spatial::Vector6<S>> w, moved_a;
  std::vector<Matrix6X> dw;
  Matrix6X da_bar, dv_bar, child_da_bar, child_dv_bar;

  void resize(int n) {
    if (static_cast<int>(w.size()) == n && (n == 0 || dw[0].cols() == n)) return;
    w.assign(n, spatial::Vector6<S>::Zero());
    moved_a.assign(n, spatial::Vector6<S>::Zero());
    dw.assign(n, Matrix6X::Zero(6, n));
    da_bar = child_da_bar = Matrix6X::Zero(6, n);
    dv_bar = child_dv_bar = Matrix6X::Zero(6, 2 * n);
  }
};

namespace detail {

/// inverse_dynamics_gradient with the kinematics and the Newton-Euler values (v, a, f totals) at
/// (q, dq, ddq) already in data, from the same gravity setting.
template <class S>
void inverse_dynamics_gradient_pass(const SerialChainTpl<S>& model, const SerialChainData<S>& data,
                                    InverseDynamicsAdjoints<S>& adjoints,
                                    const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
                                    const Eigen::Matrix<S, Eigen::Dynamic, 1>& mu,
                                    Eigen::Matrix<S, Eigen::Dynamic, 1>& g_q,
                                    Eigen::Matrix<S, Eigen::Dynamic, 1>& g_dq,
                                    Eigen::Matrix<S, Eigen::Dynamic, 1>& g_ddq, bool with_gravity) {
  using spatial::cross_force;
  using spatial::cross_motion;
  using V6 = spatial::Vector6<S>;
  const int n = model.dof();
  adjoints.resize(n);
  auto &w = adjoints.w, &moved_a = adjoints.moved_a;
  V6 base = V6::Zero();
  if (with_gravity) base.template tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const V6 Smu = data.motion[i] * mu[i];
    w[i] = i == 0 ? Smu : V6(data.X[i].apply(w[i - 1]) + Smu);
    moved_a[i] = data.X[i].apply(i == 0 ? base : data.a[i - 1]);
  }
  g_q.resize(n);
  g_dq.resize(n);
  g_ddq.resize(n);
  // a_bar, v_bar: d phi / d a_i and d phi / d v_i, accumulated from the tip; d phi / d w_i = F_i.
  V6 a_bar = V6::Zero(), v_bar = V6::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const V6& Si = data.motion[i];
    const auto& I = model.bodies[i].spatial_inertia;
    const V6& v = data.v[i];
    if (i < n - 1) {
      a_bar = data.X[i + 1].apply_transpose_force(a_bar);
      v_bar = data.X[i + 1].apply_transpose_force(v_bar);
    }
    // f_i = I a_i + v_i x* I v_i, weighted by w_i; a_i contains v_i x (S_i dq_i).
    a_bar += I.apply(w[i]);
    v_bar += I.apply(cross_motion<S>(w[i], v)) - cross_force<S>(w[i], I.apply(v)) +
             cross_force<S>(V6(Si * dq[i]), a_bar);
    g_ddq[i] = Si.dot(a_bar);
    g_dq[i] = Si.dot(v_bar) - Si.dot(cross_force<S>(v, a_bar));
    // d (X_i y) / d q_i = -S_i x (X_i y), and S_i x (X_i v_p) = S_i x v_i (same for w).
    g_q[i] = -(cross_motion<S>(Si, moved_a[i]).dot(a_bar) + cross_motion<S>(Si, v).dot(v_bar) +
               cross_motion<S>(Si, w[i]).dot(data.f[i]));
  }
}

}  // namespace detail

/// Gradient of the scalar phi = mu' ID(q, dq, ddq) with respect to q, dq and ddq (the last is
/// M(q) mu), by one reverse sweep over Newton-Euler written as the virtual power sum_k w_k' f_k
/// (docs/derivations/inverse_dynamics_derivatives.md): O(n) work where the rows of
/// inverse_dynamics_derivatives cost O(n^2). Generic in the scalar: with forward-mode AD scalars on
/// (q, dq) it gives the Hessian of mu' ID in one pass.
template <class S>
void inverse_dynamics_gradient(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                               InverseDynamicsAdjoints<S>& adjoints,
                               const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& q,
                               const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& dq,
                               const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& ddq,
                               const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& mu,
                               Eigen::Matrix<S, Eigen::Dynamic, 1>& g_q,
                               Eigen::Matrix<S, Eigen::Dynamic, 1>& g_dq,
                               Eigen::Matrix<S, Eigen::Dynamic, 1>& g_ddq,
                               bool with_gravity = true) {
  detail::require_size(model, "mu", mu);
  inverse_dynamics(model, data, q, dq, ddq, with_gravity);  // X, S, v, a; f: the totals F
  detail::inverse_dynamics_gradient_pass(model, data, adjoints, dq, mu, g_q, g_dq, g_ddq,
                                         with_gravity);
}

/// Hessian of phi = mu' ID(q, dq, ddq) over (q, dq, ddq), 3n square, at the point of the last
/// inverse_dynamics_derivatives call on `data` and `tangents` (which it reads, with the same
/// gravity setting): the tangent of inverse_dynamics_gradient's reverse sweep along (q, dq),
/// written out like the tangent recursion (docs/derivations/inverse_dynamics_derivatives.md).
/// Costs about as much as that recursion again, where AD over the sweep costs several times more.
/// The ddq-ddq and ddq-dq blocks are zero (ID is linear in ddq and M does not depend on dq).
template <class S>
void inverse_dynamics_hessian(const SerialChainTpl<S>& model, const SerialChainData<S>& data,
                              const InverseDynamicsTangents<S>& tangents,
                              InverseDynamicsAdjoints<S>& adjoints,
                              const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& dq,
                              const std::type_identity_t<Eigen::Matrix<S, Eigen::Dynamic, 1>>& mu,
                              Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& hessian) {
  using spatial::cross_force;
  using spatial::cross_motion;
  using V6 = spatial::Vector6<S>;
  const int n = model.dof(), nd = 2 * n;
  detail::require_size(model, "mu", mu);
  adjoints.resize(n);
  auto& w = adjoints.w;
  auto& dw = adjoints.dw;
  // w_i (velocities for joint rates mu) depends on q alone: n tangent columns.
  for (int i = 0; i < n; ++i) {
    const auto& X = data.X[i];
    const V6& Si = data.motion[i];
    if (i == 0) {
      w[i] = Si * mu[i];
      dw[i].setZero();
    } else {
      w[i] = X.apply(w[i - 1]) + Si * mu[i];
      for (int c = 0; c < i; ++c) dw[i].col(c) = X.apply(V6(dw[i - 1].col(c)));
      dw[i].rightCols(n - i).setZero();
    }
    dw[i].col(i) = -cross_motion<S>(Si, w[i]);  // S_i x (X_i w_p) = S_i x w_i
  }
  hessian.setZero(3 * n, 3 * n);
  auto &dA = adjoints.da_bar, &dV = adjoints.dv_bar;
  auto &child_dA = adjoints.child_da_bar, &child_dV = adjoints.child_dv_bar;
  V6 a_bar = V6::Zero(), v_bar = V6::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const V6& Si = data.motion[i];
    const auto& I = model.bodies[i].spatial_inertia;
    const V6 &v = data.v[i], &F = data.f[i];
    const auto &dv = tangents.dv[i], &da = tangents.da[i], &dF = tangents.df[i];
    const V6 vJ = Si * dq[i];
    // Bring the child's adjoints and their tangents into this frame; d/dq_c (X_c' y) =
    // X_c' (S_c x* y).
    if (i < n - 1) {
      const auto& Xc = data.X[i + 1];
      const V6& Sc = data.motion[i + 1];
      child_dA = dA;
      child_dV = dV;
      for (int c = 0; c < n; ++c) dA.col(c) = Xc.apply_transpose_force(V6(child_dA.col(c)));
      for (int c = 0; c < nd; ++c) dV.col(c) = Xc.apply_transpose_force(V6(child_dV.col(c)));
      dA.col(i + 1) += Xc.apply_transpose_force(cross_force<S>(Sc, a_bar));
      dV.col(i + 1) += Xc.apply_transpose_force(cross_force<S>(Sc, v_bar));
      a_bar = Xc.apply_transpose_force(a_bar);
      v_bar = Xc.apply_transpose_force(v_bar);
    } else {
      dA.setZero();
      dV.setZero();
    }
    const V6 Iv = I.apply(v);
    a_bar += I.apply(w[i]);
    for (int c = 0; c <= i; ++c) dA.col(c) += I.apply(V6(dw[i].col(c)));
    v_bar +=
        I.apply(cross_motion<S>(w[i], v)) - cross_force<S>(w[i], Iv) + cross_force<S>(vJ, a_bar);
    // Body i's own tangents (dv, da, dw) vanish along the joints after it (c % n > i): those
    // columns only carry what the adjoints brought from the children.
    for (int c = 0; c < nd; ++c) {
      const bool moves = c % n <= i;
      V6 term = V6::Zero();
      if (moves) {
        const V6 dvc = dv.col(c);
        term = I.apply(cross_motion<S>(w[i], dvc)) - cross_force<S>(w[i], I.apply(dvc));
      }
      if (c < n) {
        if (moves) {
          const V6 dwc = dw[i].col(c);
          term += I.apply(cross_motion<S>(dwc, v)) - cross_force<S>(dwc, Iv);
        }
        term += cross_force<S>(vJ, V6(dA.col(c)));
      }
      dV.col(c) += term;
    }
    dV.col(n + i) += cross_force<S>(Si, a_bar);  // d vJ / d dq_i = S_i
    // Rows of the Hessian: d g_ddq_i (q columns), d g_dq_i (all), d g_q_i (q columns; the q-dq
    // block follows by symmetry).
    const V6 ma = data.a[i] - cross_motion<S>(v, vJ);  // X_i a_p up to S_i ddq_i
    const V6 S_ma = cross_motion<S>(Si, ma), S_v = cross_motion<S>(Si, v),
             S_w = cross_motion<S>(Si, w[i]);
    for (int c = 0; c < nd; ++c) {
      const bool moves = c % n <= i;
      if (c >= n) {  // dA is zero along dq
        const S own = moves ? S(Si.dot(cross_force<S>(V6(dv.col(c)), a_bar))) : S(0);
        hessian(n + i, c) = Si.dot(dV.col(c)) - own;
        continue;
      }
      const V6 dAc = dA.col(c);
      S h_dq = Si.dot(dV.col(c)) - Si.dot(cross_force<S>(v, dAc));
      S h_q = S_ma.dot(dAc) + S_v.dot(dV.col(c)) + S_w.dot(dF.col(c));
      if (moves) {
        const V6 dvc = dv.col(c);
        h_dq -= Si.dot(cross_force<S>(dvc, a_bar));
        const V6 dma = V6(da.col(c)) - cross_motion<S>(dvc, vJ);
        h_q += cross_motion<S>(Si, dma).dot(a_bar) + cross_motion<S>(Si, dvc).dot(v_bar) +
               cross_motion<S>(Si, V6(dw[i].col(c))).dot(F);
      }
      hessian(n + i, c) = h_dq;
      hessian(2 * n + i, c) = Si.dot(dAc);
      hessian(i, c) = -h_q;
    }
  }
  hessian.block(0, n, n, n) = hessian.block(n, 0, n, n).transpose();
  hessian.block(0, 2 * n, n, n) = hessian.block(2 * n, 0, n, n).transpose();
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
