#include "mintime/models/urdf.hpp"

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <fstream>
#include <sstream>

#include "mintime/core/error.hpp"
#include "rigid_pose.hpp"

namespace mintime::models {
namespace {

using Pose = detail::RigidPose;

Pose to_pose(const urdf::Pose& pose) {
  const auto& q = pose.rotation;
  const Eigen::Quaterniond quaternion(q.w, q.x, q.y, q.z);
  return {quaternion.normalized().toRotationMatrix(),
          {pose.position.x, pose.position.y, pose.position.z}};
}

/// The link's mass properties in its own frame; nullopt-like zero mass when it has none.
RigidBodyInertia inertia_of(const urdf::Link& link) {
  if (!link.inertial) return {};
  const urdf::Inertial& in = *link.inertial;
  const Pose frame = to_pose(in.origin);
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return RigidBodyInertia{in.mass, Eigen::Vector3d::Zero(), I}.transformed(frame.R, frame.p);
}

[[noreturn]] void fail(const std::string& message) {
  throw InvalidArgument("URDF: " + message);
}

}  // namespace

SerialChain from_urdf_string(const std::string& xml, const UrdfOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model)
    fail("could not parse the document (malformed XML or URDF; the parser said why above)");
  urdf::LinkConstSharedPtr link = model->getRoot();
  if (!link) fail("no root link");

  std::vector<JointSpec> joints;
  std::vector<BodySpec> bodies;
  std::vector<double> lower, upper, velocity, effort;
  Pose pending;  // fixed placements since the last moving joint
  const double inf = std::numeric_limits<double>::infinity();
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() > 1)
      fail("link '" + link->name + "' has " + std::to_string(link->child_joints.size()) +
           " child joints: only serial chains are supported");
    const urdf::Joint& joint = *link->child_joints.front();
    const urdf::LinkConstSharedPtr child = model->getLink(joint.child_link_name);
    if (!child) fail("joint '" + joint.name + "' has no child link");
    const Pose origin = pending.then(to_pose(joint.parent_to_joint_origin_transform));

    if (joint.type == urdf::Joint::FIXED) {
      pending = origin;
      if (!bodies.empty() && child->inertial) {
        // Rigidly attached: its mass joins the current body, seen from that body's frame.
        bodies.back().inertia =
            bodies.back().inertia.combined(inertia_of(*child).transformed(origin.R, origin.p));
      }
      link = child;
      continue;
    }
    JointType type;
    if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) {
      type = JointType::revolute;
    } else if (joint.type == urdf::Joint::PRISMATIC) {
      type = JointType::prismatic;
    } else {
      fail("joint '" + joint.name +
           "': only revolute, continuous, prismatic and fixed joints are "
           "supported");
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 0.0)) fail("joint '" + joint.name + "': zero axis");
    joints.push_back({joint.name, type, origin.R, origin.p, axis.normalized()});
    bodies.push_back({child->name, inertia_of(*child)});
    pending = Pose{};

    const bool continuous = joint.type == urdf::Joint::CONTINUOUS;
    double lo = -inf, hi = inf, v = inf, e = inf;
    if (joint.limits) {
      if (!continuous) {
        lo = joint.limits->lower;
        hi = joint.limits->upper;
        if (!(lo < hi)) {
          std::ostringstream message;
          message << "joint '" << joint.name << "': expected limit lower < upper, got " << lo
                  << " and " << hi;
          fail(message.str());
        }
      }
      // 0 (or the attribute left out) is no limit, as URDF files use it; below 0 is a typo.
      for (const auto& [name, value] : {std::pair{"velocity", joint.limits->velocity},
                                        std::pair{"effort", joint.limits->effort}})
        if (!(value >= 0.0)) {
          std::ostringstream message;
          message << "joint '" << joint.name << "': expected limit " << name
                  << " >= 0 (0: none), got " << value;
          fail(message.str());
        }
      if (joint.limits->velocity > 0.0) v = joint.limits->velocity;
      if (joint.limits->effort > 0.0) e = joint.limits->effort;
    }
    lower.push_back(lo);
    upper.push_back(hi);
    velocity.push_back(v);
    effort.push_back(e);
    link = child;
  }
  if (joints.empty()) fail("no moving joint");
  // Each moving body with the links fixed to it (a link without <inertial> is massless, as URDF
  // has it): urdfdom reads a <mass value> it cannot parse (nan, a word, none) as 0, after its own
  // message, so say that 0 may be one of those.
  for (const auto& body : bodies)
    if (!(body.inertia.mass > 0.0)) {
      std::ostringstream message;
      message << "link '" << body.name << "' (with the links fixed to it): expected a mass > 0 kg, "
              << "got " << body.inertia.mass
              << " (no <inertial>, or a <mass value> the parser could not read, counts as 0)";
      fail(message.str());
    }
  const auto vec = [](const std::vector<double>& x) {
    return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  };
  SerialChain chain;
  try {
    chain = make_serial_chain(joints, bodies, options.gravity,
                              {vec(lower), vec(upper), vec(velocity), vec(effort)});
  } catch (const InvalidArgument& e) {
    fail(e.what());
  }
  chain.tool_rotation = pending.R;
  chain.tool_translation = pending.p;
  return chain;
}

SerialChain from_urdf_file(const std::filesystem::path& path, const UrdfOptions& options) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("URDF: cannot open " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return from_urdf_string(text.str(), options);
}

}  // namespace mintime::models
