#include "mintime/models/rigid_body_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <sstream>

#include "mintime/core/error.hpp"

namespace mintime::models {
namespace {

Eigen::Matrix3d point_inertia(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

RigidBodyInertia RigidBodyInertia::point(double mass, const Eigen::Vector3d& position) {
  return {mass, position, Eigen::Matrix3d::Zero()};
}

RigidBodyInertia RigidBodyInertia::rod(double mass, double length,
                                       const Eigen::Vector3d& direction) {
  const Eigen::Vector3d u = direction.normalized();
  const Eigen::Matrix3d I =
      mass * length * length / 12.0 * (Eigen::Matrix3d::Identity() - u * u.transpose());
  return {mass, 0.5 * length * u, I};
}

RigidBodyInertia RigidBodyInertia::combined(const RigidBodyInertia& other) const {
  const double m = mass + other.mass;
  if (!(m > 0.0)) return {0.0, Eigen::Vector3d::Zero(), inertia + other.inertia};
  const Eigen::Vector3d c = (mass * com + other.mass * other.com) / m;
  const Eigen::Matrix3d I = inertia + point_inertia(mass, com - c) + other.inertia +
                            point_inertia(other.mass, other.com - c);
  return {m, c, I};
}

RigidBodyInertia RigidBodyInertia::transformed(const Eigen::Matrix3d& R,
                                               const Eigen::Vector3d& p) const {
  return {mass, R * com + p, R * inertia * R.transpose()};
}

void RigidBodyInertia::validate(const std::string& body) const {
  std::ostringstream message;
  message.precision(12);
  if (!std::isfinite(mass) || !(mass > 0.0)) {
    message << "body '" << body << "': expected mass > 0 kg, got " << mass;
    throw InvalidArgument(message.str());
  }
  if (!com.allFinite() || !inertia.allFinite()) {
    message << "body '" << body << "': centre of mass and inertia must be finite";
    throw InvalidArgument(message.str());
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + scale)) {
    message << "body '" << body << "': inertia matrix is not symmetric";
    throw InvalidArgument(message.str());
  }
  const Eigen::Vector3d principal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia, Eigen::EigenvaluesOnly).eigenvalues();
  if (principal.minCoeff() < -1e-12 * (1.0 + scale)) {
    message << "body '" << body << "': inertia about the centre of mass must be positive "
            << "semi-definite, "
            << "got principal moments " << principal.transpose() << " kg m^2";
    throw InvalidArgument(message.str());
  }
  const double slack = 1e-9 * principal.sum();
  if (principal[0] + principal[1] < principal[2] - slack) {
    message << "body '" << body << "': principal moments " << principal.transpose()
            << " kg m^2 violate the triangle inequality (no real body has them)";
    throw InvalidArgument(message.str());
  }
}

}  // namespace mintime::models
