#pragma once

// Rigid-body algorithms on a SerialChainTpl, generic in the scalar (double or AutoDiff): recursive
// Newton-Euler inverse dynamics, composite-rigid-body mass matrix, forward dynamics, gravity and
// Coriolis/centrifugal torques, energies and forward kinematics (Featherstone's spatial form).
// Results are written into the SerialChainData workspace, sized once: no allocation per call for
// fixed-derivative scalars.

#include <vector>

#include "mintime/core/error.hpp"
#include "mintime/core/small_cholesky.hpp"
#include "mintime/models/serial_chain.hpp"

namespace mintime::models {

template <class S>
struct SerialChainData {
  using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  explicit SerialChainData(const SerialChainTpl<S>& model)
      : X(model.dof()),
        motion(model.dof()),
        v(model.dof()),
        a(model.dof()),
        f(model.dof()),
        Ic(model.dof()),
        M(model.dof(), model.dof()),
        tau(model.dof()),
        bias(model.dof()),
        ddq(model.dof()),
        tau_rate(model.dof()),
        a_rate(model.dof()),
        f_rate(model.dof()),
        f_ddq(model.dof()),
        cholesky(model.dof()) {}

  std::vector<spatial::Transform<S>> X;     ///< parent -> body i
  std::vector<spatial::Vector6<S>> motion;  ///< motion subspace S_i
  std::vector<spatial::Vector6<S>> v, a, f;
  std::vector<spatial::Inertia<S>> Ic;  ///< composite inertias
  MatrixX M;                            ///< mass matrix after mass_matrix()
  VectorX tau;                          ///< after inverse_dynamics()
  VectorX bias;                         ///< C(q, dq) dq + g(q) after forward_dynamics()
  VectorX ddq;                          ///< after forward_dynamics()
  VectorX tau_rate;                     ///< after inverse_dynamics_rate()
  std::vector<spatial::Vector6<S>> a_rate, f_rate;
  std::vector<spatial::Vector6<S>> f_ddq;  ///< scratch of add_acceleration_terms
  SmallCholesky<S> cholesky;
};

namespace detail {

template <class S, class Q>
void require_size(const SerialChainTpl<S>& model, const char* what, const Q& v) {
  if (v.size() != model.dof())
    throw InvalidArgument(std::string("serial chain ") + what + ": expected size " +
                          std::to_string(model.dof()) + ", got " + std::to_string(v.size()));
}

}  // namespace detail

/// Joint transforms X_i(q) and motion subspaces.
template <class S>
void update_kinematics(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                       const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  detail::require_size(model, "q", q);
  using T = spatial::Transform<S>;
  for (int i = 0; i < model.dof(); ++i) {
    const auto& joint = model.joints[i];
    const T placement = T::from_pose(joint.rotation, joint.translation);
    T motion;
    spatial::Vector6<S>& s = data.motion[i];
    if (joint.type == JointType::revolute) {
      if (joint.axis_is_z) {  // Rz(q)' directly instead of Rodrigues' formula
        using std::cos;
        using std::sin;
        const S c = cos(q[i]), sn = sin(q[i]);
        motion.E << c, sn, S(0), -sn, c, S(0), S(0), S(0), S(1);
      } else {
        motion =
            T::from_pose(spatial::axis_rotation<S>(joint.axis, q[i]), spatial::Vector3<S>::Zero());
      }
      s << joint.axis, spatial::Vector3<S>::Zero();
    } else {
      motion = T::from_pose(spatial::Matrix3<S>::Identity(), joint.axis * q[i]);
      s << spatial::Vector3<S>::Zero(), joint.axis;
    }
    data.X[i] = motion.after(placement);
  }
}

namespace detail {

/// Newton-Euler with the kinematics of q already in data.
template <class S>
void newton_euler_pass(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                       const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
                       const Eigen::Matrix<S, Eigen::Dynamic, 1>& ddq, bool with_gravity) {
  const int n = model.dof();
  spatial::Vector6<S> base_acceleration = spatial::Vector6<S>::Zero();
  if (with_gravity) base_acceleration.template tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const spatial::Vector6<S> vJ = data.motion[i] * dq[i];
    if (i == 0) {
      data.v[i] = vJ;
      data.a[i] = data.X[i].apply(base_acceleration) + data.motion[i] * ddq[i];
    } else {
      data.v[i] = data.X[i].apply(data.v[i - 1]) + vJ;
      data.a[i] = data.X[i].apply(data.a[i - 1]) + data.motion[i] * ddq[i] +
                  spatial::cross_motion(data.v[i], vJ);
    }
    const auto& I = model.bodies[i].spatial_inertia;
    data.f[i] = I.apply(data.a[i]) + spatial::cross_force<S>(data.v[i], I.apply(data.v[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    data.tau[i] = data.motion[i].dot(data.f[i]);
    if (i > 0) data.f[i - 1] += data.X[i].apply_transpose_force(data.f[i]);
  }
}

/// Turns the values of a Newton-Euler pass at (q, dq, 0) in data (a, f, tau) into those at
/// (q, dq, ddq); v and the kinematics stay. Newton-Euler is linear in ddq: body i gains the
/// acceleration X_i a'_p + S_i ddq_i and the force I_i a'_i, with no velocity products, so this
/// costs about half a pass and needs no sines, where a second pass at ddq would redo both.
template <class S>
void add_acceleration_terms(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                            const Eigen::Matrix<S, Eigen::Dynamic, 1>& ddq) {
  const int n = model.dof();
  spatial::Vector6<S> a = spatial::Vector6<S>::Zero();
  for (int i = 0; i < n; ++i) {
    a = (i == 0 ? a : data.X[i].apply(a)) + data.motion[i] * ddq[i];
    data.a[i] += a;
    data.f_ddq[i] = model.bodies[i].spatial_inertia.apply(a);
  }
  for (int i = n - 1; i >= 0; --i) {
    if (i < n - 1) data.f_ddq[i] += data.X[i + 1].apply_transpose_force(data.f_ddq[i + 1]);
    data.f[i] += data.f_ddq[i];
    data.tau[i] += data.motion[i].dot(data.f_ddq[i]);
  }
}

/// Composite-rigid-body algorithm with the kinematics of q already in data.
template <class S>
void composite_rigid_body_pass(const SerialChainTpl<S>& model, SerialChainData<S>& data) {
  const int n = model.dof();
  for (int i = 0; i < n; ++i) data.Ic[i] = model.bodies[i].spatial_inertia;
  for (int i = n - 1; i > 0; --i) data.Ic[i - 1] += data.Ic[i].to_parent(data.X[i]);
  for (int i = 0; i < n; ++i) {
    spatial::Vector6<S> F = data.Ic[i].apply(data.motion[i]);
    data.M(i, i) = data.motion[i].dot(F);
    for (int j = i; j > 0; --j) {
      F = data.X[j].apply_transpose_force(F);
      data.M(i, j - 1) = data.motion[j - 1].dot(F);
      data.M(j - 1, i) = data.M(i, j - 1);
    }
  }
}

}  // namespace detail

/// tau = M(q) ddq + C(q, dq) dq + g(q) (recursive Newton-Euler); gravity can be left out.
template <class S>
const Eigen::Matrix<S, Eigen::Dynamic, 1>& inverse_dynamics(
    const SerialChainTpl<S>& model, SerialChainData<S>& data,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q, const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& ddq, bool with_gravity = true) {
  detail::require_size(model, "dq", dq);
  detail::require_size(model, "ddq", ddq);
  update_kinematics(model, data, q);
  detail::newton_euler_pass(model, data, dq, ddq, with_gravity);
  return data.tau;
}

/// tau = inverse_dynamics(q, dq, ddq) and its time derivative along a motion with these velocities
/// and accelerations and zero jerk: dtau/dt = dID/dq dq + dID/ddq ddq (one extra recursion of
/// derivatives, docs/derivations/inverse_dynamics_rate.md). Both land in data.tau and
/// data.tau_rate. With `jerk` the derivative is the full one along a motion with that third
/// derivative: dtau/dt = dID/dq dq + dID/ddq ddq + M(q) jerk.
template <class S>
void inverse_dynamics_rate(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                           const Eigen::Matrix<S, Eigen::Dynamic, 1>& q,
                           const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
                           const Eigen::Matrix<S, Eigen::Dynamic, 1>& ddq, bool with_gravity = true,
                           const Eigen::Matrix<S, Eigen::Dynamic, 1>* jerk = nullptr) {
  using spatial::cross_force;
  using spatial::cross_motion;
  inverse_dynamics(model, data, q, dq, ddq, with_gravity);  // v, a, X, motion; f is overwritten
  const int n = model.dof();
  spatial::Vector6<S> base_acceleration = spatial::Vector6<S>::Zero();
  if (with_gravity) base_acceleration.template tail<3>() = -model.gravity;
  for (int i = 0; i < n; ++i) {
    const spatial::Vector6<S> vJ = data.motion[i] * dq[i];
    const spatial::Vector6<S> aJ = data.motion[i] * ddq[i];  // d(vJ)/dt
    const spatial::Vector6<S> parent_a = i == 0 ? base_acceleration : data.a[i - 1];
    const spatial::Vector6<S> moved_a = data.X[i].apply(parent_a);
    // d/dt (X a_parent) = X da_parent/dt - vJ x (X a_parent); d/dt (v x vJ) = a x vJ + v x aJ.
    data.a_rate[i] = (i == 0 ? spatial::Vector6<S>::Zero() : data.X[i].apply(data.a_rate[i - 1])) -
                     cross_motion<S>(vJ, moved_a) + cross_motion<S>(data.a[i], vJ) +
                     cross_motion<S>(data.v[i], aJ);
    if (jerk) data.a_rate[i] += data.motion[i] * (*jerk)[i];
    const auto& I = model.bodies[i].spatial_inertia;
    const spatial::Vector6<S> Iv = I.apply(data.v[i]);
    data.f[i] = I.apply(data.a[i]) + cross_force<S>(data.v[i], Iv);
    data.f_rate[i] = I.apply(data.a_rate[i]) + cross_force<S>(data.a[i], Iv) +
                     cross_force<S>(data.v[i], I.apply(data.a[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    data.tau[i] = data.motion[i].dot(data.f[i]);
    data.tau_rate[i] = data.motion[i].dot(data.f_rate[i]);
    if (i > 0) {
      // d/dt (X' f) = X' (df/dt + vJ x* f)
      const spatial::Vector6<S> vJ = data.motion[i] * dq[i];
      data.f_rate[i - 1] +=
          data.X[i].apply_transpose_force(data.f_rate[i] + cross_force<S>(vJ, data.f[i]));
      data.f[i - 1] += data.X[i].apply_transpose_force(data.f[i]);
    }
  }
}

/// M(q) by the composite-rigid-body algorithm.
template <class S>
const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& mass_matrix(
    const SerialChainTpl<S>& model, SerialChainData<S>& data,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  update_kinematics(model, data, q);
  detail::composite_rigid_body_pass(model, data);
  return data.M;
}

/// ddq = M(q)^-1 (tau - C(q, dq) dq - g(q)). If M is not positive definite the result is NaN.
template <class S>
const Eigen::Matrix<S, Eigen::Dynamic, 1>& forward_dynamics(
    const SerialChainTpl<S>& model, SerialChainData<S>& data,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q, const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& tau) {
  detail::require_size(model, "tau", tau);
  detail::require_size(model, "dq", dq);
  update_kinematics(model, data, q);
  data.ddq.setZero();
  detail::newton_euler_pass(model, data, dq, data.ddq, true);
  data.bias = data.tau;
  detail::composite_rigid_body_pass(model, data);
  data.ddq = tau - data.bias;
  if (!data.cholesky.compute(data.M)) {
    data.ddq.setConstant(S(std::numeric_limits<double>::quiet_NaN()));
    return data.ddq;
  }
  data.cholesky.solve_in_place(data.ddq);
  return data.ddq;
}

/// g(q): the torques that hold the chain still.
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> gravity_torques(const SerialChainTpl<S>& model,
                                                    SerialChainData<S>& data,
                                                    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  const Eigen::Matrix<S, Eigen::Dynamic, 1> zero =
      Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(model.dof());
  return inverse_dynamics(model, data, q, zero, zero, true);
}

/// C(q, dq) dq: Coriolis and centrifugal torques.
template <class S>
Eigen::Matrix<S, Eigen::Dynamic, 1> coriolis_torques(
    const SerialChainTpl<S>& model, SerialChainData<S>& data,
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q, const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq) {
  const Eigen::Matrix<S, Eigen::Dynamic, 1> zero =
      Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(model.dof());
  return inverse_dynamics(model, data, q, dq, zero, false);
}

/// Kinetic energy as the sum of 1/2 v_i' I_i v_i over the bodies (independent of M(q)) [J].
template <class S>
S kinetic_energy(const SerialChainTpl<S>& model, SerialChainData<S>& data,
                 const Eigen::Matrix<S, Eigen::Dynamic, 1>& q,
                 const Eigen::Matrix<S, Eigen::Dynamic, 1>& dq) {
  detail::require_size(model, "dq", dq);
  update_kinematics(model, data, q);
  S energy(0);
  for (int i = 0; i < model.dof(); ++i) {
    data.v[i] = (i == 0 ? spatial::Vector6<S>::Zero() : data.X[i].apply(data.v[i - 1])) +
                data.motion[i] * dq[i];
    energy += S(0.5) * data.v[i].dot(model.bodies[i].spatial_inertia.apply(data.v[i]));
  }
  return energy;
}

/// Pose (rotation, origin) of every body frame in the base frame.
template <class S>
struct BodyPose {
  spatial::Matrix3<S> rotation;
  spatial::Vector3<S> origin;
};

template <class S>
std::vector<BodyPose<S>> body_poses(const SerialChainTpl<S>& model,
                                    const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  detail::require_size(model, "q", q);
  std::vector<BodyPose<S>> poses;
  spatial::Matrix3<S> R = spatial::Matrix3<S>::Identity();
  spatial::Vector3<S> p = spatial::Vector3<S>::Zero();
  for (int i = 0; i < model.dof(); ++i) {
    const auto& joint = model.joints[i];
    p += R * joint.translation;
    R = R * joint.rotation;
    if (joint.type == JointType::revolute) {
      R = R * spatial::axis_rotation<S>(joint.axis, q[i]);
    } else {
      p += R * (joint.axis * q[i]);
    }
    poses.push_back({R, p});
  }
  return poses;
}

/// Pose of the flange (tool) frame in the base frame.
template <class S>
BodyPose<S> tool_pose(const SerialChainTpl<S>& model,
                      const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  const BodyPose<S> last = body_poses(model, q).back();
  return {last.rotation * model.tool_rotation,
          last.origin + last.rotation * model.tool_translation};
}

/// Potential energy in the uniform gravity field, zero at the base origin [J].
template <class S>
S potential_energy(const SerialChainTpl<S>& model, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  S energy(0);
  const auto poses = body_poses(model, q);
  for (int i = 0; i < model.dof(); ++i) {
    const auto& body = model.bodies[i];
    energy -= body.mass * model.gravity.dot(poses[i].origin + poses[i].rotation * body.com);
  }
  return energy;
}

}  // namespace mintime::models
