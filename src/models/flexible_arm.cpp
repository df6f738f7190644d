#include "mintime/models/flexible_arm.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "mintime/core/error.hpp"

namespace mintime::models {

FlexibleArm FlexibleArm::from_data(const FlexibleArmData& data) {
  check::positive("FlexibleArmData.inertia (J) [kg m^2]", data.inertia);
  check::positive("FlexibleArmData.first_pole (P) [Hz]", data.first_pole);
  check::positive("FlexibleArmData.first_zero (Z) [Hz]", data.first_zero);
  check::positive("FlexibleArmData.torque_bound (M) [N m]", data.torque_bound);
  if (!(data.first_zero < data.first_pole)) {
    std::ostringstream message;
    message << "FlexibleArmData: expected first_zero (Z) < first_pole (P), got Z = "
            << data.first_zero << " Hz and P = " << data.first_pole << " Hz";
    throw InvalidArgument(message.str());
  }
  FlexibleArm arm;
  arm.b0 = 1.0 / std::sqrt(data.inertia);
  const double ratio = data.first_pole / data.first_zero;
  arm.b1 = arm.b0 * std::sqrt(ratio * ratio - 1.0);
  arm.omega = 2.0 * std::numbers::pi * data.first_pole;
  arm.torque_bound = data.torque_bound;
  return arm;
}

void FlexibleArm::validate() const {
  check::positive("FlexibleArm.b0", b0);
  check::positive("FlexibleArm.b1", b1);
  check::positive("FlexibleArm.omega [rad/s]", omega);
  check::positive("FlexibleArm.torque_bound (M) [N m]", torque_bound);
}

LinearSystem FlexibleArm::state_space() const {
  validate();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4), B(4, 1), C = Eigen::MatrixXd::Zero(2, 4);
  A(0, 1) = 1.0;
  A(2, 3) = 1.0;
  A(3, 2) = -omega * omega;
  B << 0, b0, 0, b1;
  C << b0, 0, b1, 0, 0, b0, 0, b1;
  return {A, B, C};
}

Eigen::Vector4d FlexibleArm::rest_state(double y1) const {
  validate();
  check::finite("FlexibleArm::rest_state y1", y1);
  return {y1 / b0, 0.0, 0.0, 0.0};
}

}  // namespace mintime::models
