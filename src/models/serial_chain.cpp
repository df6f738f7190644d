#include "mintime/models/serial_chain.hpp"

#include <sstream>

#include "mintime/core/error.hpp"

namespace mintime::models {

JointLimits JointLimits::unlimited(int dof) {
  const double inf = std::numeric_limits<double>::infinity();
  return {Eigen::VectorXd::Constant(dof, -inf), Eigen::VectorXd::Constant(dof, inf),
          Eigen::VectorXd::Constant(dof, inf), Eigen::VectorXd::Constant(dof, inf)};
}

void JointLimits::validate(int dof) const {
  check::size("JointLimits.position_lower", dof, position_lower.size());
  check::size("JointLimits.position_upper", dof, position_upper.size());
  check::size("JointLimits.velocity", dof, velocity.size());
  check::size("JointLimits.effort", dof, effort.size());
  for (int i = 0; i < dof; ++i) {
    const std::string joint = "joint " + std::to_string(i);
    if (std::isnan(position_lower[i]) || std::isnan(position_upper[i]) ||
        !(position_lower[i] < position_upper[i])) {
      std::ostringstream message;
      message << "JointLimits (" << joint << "): expected position_lower < position_upper, got "
              << position_lower[i] << " and " << position_upper[i];
      throw InvalidArgument(message.str());
    }
    if (!(velocity[i] > 0.0))
      throw InvalidArgument("JointLimits.velocity (" + joint + "): expected > 0");
    if (!(effort[i] > 0.0))
      throw InvalidArgument("JointLimits.effort (" + joint + "): expected > 0");
  }
}

SerialChain make_serial_chain(const std::vector<JointSpec>& joints,
                              const std::vector<BodySpec>& bodies, const Eigen::Vector3d& gravity,
                              const JointLimits& limits) {
  if (joints.empty()) throw InvalidArgument("serial chain: expected at least one joint");
  check::size("serial chain bodies (one per joint)", static_cast<long>(joints.size()),
              static_cast<long>(bodies.size()));
  if (!gravity.allFinite()) throw InvalidArgument("serial chain gravity: expected finite");
  SerialChain chain;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointSpec& j = joints[i];
    const std::string name =
        j.name.empty() ? "joint " + std::to_string(i) : "joint '" + j.name + "'";
    if (!j.rotation.allFinite() || !j.translation.allFinite() || !j.axis.allFinite())
      throw InvalidArgument(name + ": placement and axis must be finite");
    if ((j.rotation.transpose() * j.rotation - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
        j.rotation.determinant() < 0.0)
      throw InvalidArgument(name + ": placement rotation is not a proper rotation matrix");
    if (std::abs(j.axis.norm() - 1.0) > 1e-9)
      throw InvalidArgument(name + ": expected a unit axis, got norm " +
                            std::to_string(j.axis.norm()));
    chain.joints.push_back(
        {j.name, j.type, j.rotation, j.translation, j.axis, j.axis == Eigen::Vector3d::UnitZ()});
    const BodySpec& b = bodies[i];
    b.inertia.validate(b.name.empty() ? "body " + std::to_string(i) : b.name);
    chain.bodies.push_back(
        {b.name, b.inertia.mass, b.inertia.com, b.inertia.inertia,
         spatial::Inertia<double>::from_body(b.inertia.mass, b.inertia.com, b.inertia.inertia)});
  }
  chain.gravity = gravity;
  const int dof = chain.dof();
  chain.limits = limits.position_lower.size() == 0 ? JointLimits::unlimited(dof) : limits;
  chain.limits.validate(dof);
  return chain;
}

}  // namespace mintime::models
