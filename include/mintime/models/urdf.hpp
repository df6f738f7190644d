#pragma once

#include <filesystem>
#include <string>

#include "mintime/models/serial_chain.hpp"

namespace mintime::models {

struct UrdfOptions {
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in the root link's frame [m/s^2]
};

/// A serial chain from URDF text (parsed with urdfdom). Revolute, continuous and prismatic joints
/// become joints; fixed joints are merged (their child's mass into the parent body, their placement
/// into the next joint; after the last moving joint they define the tool frame). Throws
/// InvalidArgument for malformed URDF, a tree that is not a chain, floating or planar joints, a
/// moving link without <inertial>, non-physical inertia or limits with lower >= upper, naming the
/// link or joint.
SerialChain from_urdf_string(const std::string& xml, const UrdfOptions& options = {});
SerialChain from_urdf_file(const std::filesystem::path& path, const UrdfOptions& options = {});

}  // namespace mintime::models
