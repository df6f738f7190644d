#pragma once

#include <vector>

#include "mintime/models/serial_chain.hpp"

namespace mintime::models {

enum class DhConvention {
  standard,  ///< T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); body i's frame at the far end
  modified,  ///< T_i = Rx(alpha_(i-1)) Tx(a_(i-1)) Rz(theta_i) Tz(d_i) (Craig)
};

/// One row of a Denavit-Hartenberg table. For a revolute joint theta is the offset added to q; for
/// a prismatic joint d is. With the modified convention a and alpha are those of the row's own
/// line (a_(i-1), alpha_(i-1)).
struct DhRow {
  double a = 0.0;      ///< link length [m]
  double alpha = 0.0;  ///< link twist [rad]
  double d = 0.0;      ///< link offset [m]
  double theta = 0.0;  ///< joint angle offset [rad]
  JointType type = JointType::revolute;
};

/// A chain from a DH table. bodies[i] is body i's mass properties in DH frame i (with the standard
/// convention the frame at the distal end of the link, as most published tables give them).
/// Names are "joint1".. and "link1".. unless given.
SerialChain from_dh(const std::vector<DhRow>& table, DhConvention convention,
                    const std::vector<RigidBodyInertia>& bodies,
                    const Eigen::Vector3d& gravity = {0.0, 0.0, -9.81},
                    const JointLimits& limits = {});

}  // namespace mintime::models
