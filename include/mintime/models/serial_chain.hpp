#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "mintime/models/rigid_body_inertia.hpp"
#include "mintime/models/spatial.hpp"

namespace mintime::models {

enum class JointType { revolute, prismatic };

/// Limits carried with a model; +-infinity where there is none.
struct JointLimits {
  Eigen::VectorXd position_lower;  ///< [rad] or [m]
  Eigen::VectorXd position_upper;  ///< [rad] or [m]
  Eigen::VectorXd velocity;        ///< largest |dq| [rad/s] or [m/s]
  Eigen::VectorXd effort;          ///< largest |tau| [N m] or [N]

  static JointLimits unlimited(int dof);
  /// Throws InvalidArgument unless all have size dof, lower < upper and velocity, effort > 0.
  void validate(int dof) const;
};

/// A serial chain of rigid bodies joined by revolute or prismatic joints (an immutable model; the
/// algorithms in serial_chain_algorithms.hpp use a SerialChainData workspace).
///
/// Joint i connects body i-1 (the base for i = 0) to body i: a fixed placement (rotation and
/// translation of the joint frame in the parent body's frame), then the motion q_i about (revolute)
/// or along (prismatic) the unit axis in the joint frame. Body i's frame is the joint frame after
/// the motion. Generic in the scalar, so cast<AutoDiff>() gives derivatives.
template <class S>
struct SerialChainTpl {
  using Scalar = S;
  using Vector3 = spatial::Vector3<S>;
  using Matrix3 = spatial::Matrix3<S>;
  using Matrix6 = spatial::Matrix6<S>;

  struct Joint {
    std::string name;
    JointType type = JointType::revolute;
    Matrix3 rotation = Matrix3::Identity();  ///< joint frame axes in the parent body frame
    Vector3 translation = Vector3::Zero();   ///< joint frame origin in the parent body frame [m]
    Vector3 axis = Vector3::UnitZ();         ///< unit axis in the joint frame
    bool axis_is_z = true;                   ///< axis == (0, 0, 1): the fast path (all DH joints)
  };
  struct Body {
    std::string name;
    S mass = S(0);                        ///< [kg]
    Vector3 com = Vector3::Zero();        ///< [m], body frame
    Matrix3 inertia = Matrix3::Zero();    ///< about the centre of mass [kg m^2], body frame
    spatial::Inertia<S> spatial_inertia;  ///< at the body frame origin
  };

  std::vector<Joint> joints;
  std::vector<Body> bodies;
  Vector3 gravity = Vector3(S(0), S(0), S(-9.81));  ///< in the base frame [m/s^2]
  Matrix3 tool_rotation = Matrix3::Identity();      ///< flange frame in the last body frame
  Vector3 tool_translation = Vector3::Zero();       ///< [m]
  JointLimits limits;

  int dof() const { return static_cast<int>(joints.size()); }

  template <class T>
  SerialChainTpl<T> cast() const {
    SerialChainTpl<T> out;
    for (const Joint& j : joints)
      out.joints.push_back({j.name, j.type, j.rotation.template cast<T>(),
                            j.translation.template cast<T>(), j.axis.template cast<T>(),
                            j.axis_is_z});
    for (const Body& b : bodies)
      out.bodies.push_back({b.name, T(b.mass), b.com.template cast<T>(),
                            b.inertia.template cast<T>(), b.spatial_inertia.template cast<T>()});
    out.gravity = gravity.template cast<T>();
    out.tool_rotation = tool_rotation.template cast<T>();
    out.tool_translation = tool_translation.template cast<T>();
    out.limits = limits;
    return out;
  }
};

using SerialChain = SerialChainTpl<double>;

/// What a serial chain is built from; `make_serial_chain` checks it all.
struct JointSpec {
  std::string name;
  JointType type = JointType::revolute;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};
struct BodySpec {
  std::string name;
  RigidBodyInertia inertia;
};

/// Validates and assembles a chain: as many bodies as joints, orthonormal rotations, unit axes,
/// physical inertias, finite gravity, consistent limits (unlimited when `limits` is empty).
SerialChain make_serial_chain(const std::vector<JointSpec>& joints,
                              const std::vector<BodySpec>& bodies,
                              const Eigen::Vector3d& gravity = {0.0, 0.0, -9.81},
                              const JointLimits& limits = {});

}  // namespace mintime::models
