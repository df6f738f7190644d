#include "mintime/models/dh.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "mintime/core/error.hpp"
#include "rigid_pose.hpp"

namespace mintime::models {
namespace {

using Pose = detail::RigidPose;

Pose rot_z(double t) {
  return {Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
          Eigen::Vector3d::Zero()};
}
Pose rot_x(double t) {
  return {Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix(),
          Eigen::Vector3d::Zero()};
}
Pose move_z(double d) {
  return {Eigen::Matrix3d::Identity(), {0.0, 0.0, d}};
}
Pose move_x(double a) {
  return {Eigen::Matrix3d::Identity(), {a, 0.0, 0.0}};
}

void check_row(const DhRow& row, std::size_t i) {
  const std::string where = "DH row " + std::to_string(i + 1);
  check::finite(where + " a", row.a);
  check::finite(where + " alpha", row.alpha);
  check::finite(where + " d", row.d);
  check::finite(where + " theta", row.theta);
}

}  // namespace

SerialChain from_dh(const std::vector<DhRow>& table, DhConvention convention,
                    const std::vector<RigidBodyInertia>& bodies, const Eigen::Vector3d& gravity,
                    const JointLimits& limits) {
  if (table.empty()) throw InvalidArgument("from_dh: expected at least one DH row");
  check::size("from_dh bodies (one per DH row)", static_cast<long>(table.size()),
              static_cast<long>(bodies.size()));
  std::vector<JointSpec> joints;
  std::vector<BodySpec> body_specs;
  // Every row is a motion along or about z of the joint frame plus fixed parts. Fixed parts before
  // the motion become the joint's placement; with the standard convention the fixed part after the
  // motion (the row's "F") moves into the next joint's placement, and body i's mass properties are
  // carried from DH frame i back through F_i into the body frame.
  Pose carried;  // standard convention: F of the previous row
  for (std::size_t i = 0; i < table.size(); ++i) {
    const DhRow& row = table[i];
    check_row(row, i);
    const bool revolute = row.type == JointType::revolute;
    Pose placement, after_motion;
    if (convention == DhConvention::standard) {
      // Rz(theta) and Tz(d) commute, so the variable one comes first.
      after_motion =
          revolute ? rot_z(row.theta).then(move_z(row.d)) : move_z(row.d).then(rot_z(row.theta));
      after_motion = after_motion.then(move_x(row.a)).then(rot_x(row.alpha));
      placement = carried;
      carried = after_motion;
    } else {
      placement =
          rot_x(row.alpha).then(move_x(row.a)).then(revolute ? rot_z(row.theta) : move_z(row.d));
      placement = placement.then(revolute ? move_z(row.d) : rot_z(row.theta));
    }
    const std::string index = std::to_string(i + 1);
    joints.push_back(
        {"joint" + index, row.type, placement.R, placement.p, Eigen::Vector3d::UnitZ()});
    body_specs.push_back(
        {"link" + index, after_motion.R.isIdentity() && after_motion.p.isZero()
                             ? bodies[i]
                             : bodies[i].transformed(after_motion.R, after_motion.p)});
  }
  SerialChain chain = make_serial_chain(joints, body_specs, gravity, limits);
  if (convention == DhConvention::standard) {
    chain.tool_rotation = carried.R;
    chain.tool_translation = carried.p;
  }
  return chain;
}

}  // namespace mintime::models
