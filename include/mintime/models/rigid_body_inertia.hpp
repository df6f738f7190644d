#pragma once

#include <Eigen/Core>
#include <string>

namespace mintime::models {

/// Mass properties of one body, in the body's own frame.
struct RigidBodyInertia {
  double mass = 0.0;                                  ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre of mass [kg m^2]

  /// A point mass at `position`.
  static RigidBodyInertia point(double mass, const Eigen::Vector3d& position);
  /// A thin uniform rod of length `length` from the origin along the unit `direction`.
  static RigidBodyInertia rod(double mass, double length, const Eigen::Vector3d& direction);
  /// The two bodies as one (parallel-axis theorem). Both must be in the same frame.
  RigidBodyInertia combined(const RigidBodyInertia& other) const;
  /// The same body seen from a frame in which this body's frame has rotation R and origin p.
  RigidBodyInertia transformed(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) const;

  /// Throws InvalidArgument naming `body` unless the mass is finite and > 0 and the inertia is
  /// physically realisable: symmetric, positive semi-definite (point masses and thin rods are
  /// allowed) and with principal moments satisfying the triangle inequality.
  void validate(const std::string& body) const;
};

}  // namespace mintime::models
