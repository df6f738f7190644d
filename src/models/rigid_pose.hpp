#pragma once

#include <Eigen/Core>

namespace mintime::models::detail {

/// A frame pose (rotation R, origin p) for the model builders; `then` composes a pose relative to
/// this one.
struct RigidPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  RigidPose then(const RigidPose& next) const { return {R * next.R, p + R * next.p}; }
};

}  // namespace mintime::models::detail
