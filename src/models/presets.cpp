#include "mintime/models/presets.hpp"

#include <numbers>

#include "mintime/core/error.hpp"
#include "mintime/models/dh.hpp"

namespace mintime::models {
namespace {

constexpr double kPi = std::numbers::pi;

/// Second moments (integral of x^2, y^2, z^2 dm) about the frame origin, with the centre of mass,
/// as mass properties about the centre of mass.
RigidBodyInertia from_second_moments(double mass, const Eigen::Vector3d& com,
                                     const Eigen::Vector3d& moments) {
  const Eigen::Vector3d about_com = moments - mass * com.cwiseProduct(com);
  for (int k = 0; k < 3; ++k)
    if (!(about_com[k] >= 0.0)) throw std::logic_error("second moments below m c^2");
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  I(0, 0) = about_com[1] + about_com[2];
  I(1, 1) = about_com[0] + about_com[2];
  I(2, 2) = about_com[0] + about_com[1];
  return {mass, com, I};
}

/// Solid cylinder of the given mass, radius and length whose axis runs along `axis` (0, 1, 2)
/// from the frame origin, offset so that its centre lies at `com`.
RigidBodyInertia cylinder(double mass, double radius, double length, int axis,
                          const Eigen::Vector3d& com) {
  const double along = mass * radius * radius / 2.0;
  const double across = mass * (3.0 * radius * radius + length * length) / 12.0;
  Eigen::Matrix3d I = Eigen::Matrix3d::Identity() * across;
  I(axis, axis) = along;
  return {mass, com, I};
}

}  // namespace

MotorDrivenArm pedro_two_link_arm(const PedroArmOptions& options) {
  check::positive("PedroArmOptions.voltage_bound [V]", options.voltage_bound);
  const double l1 = 0.4, l2 = 0.3, m1 = 5.0, m2 = 5.0, m_joint2 = 6.5, m_end = 6.0, m_motor = 13.2;
  // DH frame i sits at the far end of link i with x along the link.
  const Eigen::Vector3d back(-1.0, 0.0, 0.0);
  const auto link = [&](double mass, double length) {
    return options.link_mass == PedroArmOptions::LinkMass::uniform_rod
               ? RigidBodyInertia::rod(mass, length, back)
               : RigidBodyInertia::point(mass, Eigen::Vector3d::Zero());
  };
  RigidBodyInertia body1 =
      link(m1, l1).combined(RigidBodyInertia::point(m_joint2, Eigen::Vector3d::Zero()));
  if (options.elbow_motor == PedroArmOptions::ElbowMotor::at_elbow)
    body1 = body1.combined(RigidBodyInertia::point(m_motor, Eigen::Vector3d::Zero()));
  const RigidBodyInertia body2 =
      link(m2, l2).combined(RigidBodyInertia::point(m_end, Eigen::Vector3d::Zero()));

  const std::vector<DhRow> table{{l1, 0.0, 0.0, 0.0}, {l2, 0.0, 0.0, 0.0}};
  MotorDrivenArm arm{from_dh(table, DhConvention::standard, {body1, body2}), {}};
  DcMotor motor;
  motor.resistance = 1.45;
  motor.inductance = 0.006;
  motor.back_emf_constant = 0.535;
  motor.torque_constant = 0.5298;
  motor.gear_ratio = 10.0;
  motor.rotor_inertia = 0.00485;
  motor.voltage_min = -options.voltage_bound;
  motor.voltage_max = options.voltage_bound;
  arm.motors = {motor, motor};
  return arm;
}

SerialChain puma600_three_joints(double payload) {
  check::non_negative("puma600_three_joints payload [kg]", payload);
  const std::vector<DhRow> table{
      {0.0, -kPi / 2, 0.0, 0.0}, {0.4318, 0.0, 0.1491, 0.0}, {-0.0203, kPi / 2, 0.0, 0.0}};
  RigidBodyInertia link3 = from_second_moments(11.36, {0.0, 0.0, 0.216}, {0.0074, 0.0074, 0.7067});
  if (payload > 0.0) link3 = link3.combined(RigidBodyInertia::point(payload, {0.0, 0.0, 0.4331}));
  const std::vector<RigidBodyInertia> bodies{
      from_second_moments(2.27, {0.0, 0.0, 0.075}, {0.00376, 0.00376, 0.0169}),
      from_second_moments(15.91, {-0.216, 0.0, 0.0}, {0.9897, 0.1237, 0.1237}), link3};
  JointLimits limits = JointLimits::unlimited(3);
  limits.effort << 300.0, 400.0, 200.0;
  return from_dh(table, DhConvention::standard, bodies, {0.0, 0.0, -9.81}, limits);
}

SerialChain ur5_like() {
  const std::vector<DhRow> table{{0.0, kPi / 2, 0.089159, 0.0}, {-0.425, 0.0, 0.0, 0.0},
                                 {-0.39225, 0.0, 0.0, 0.0},     {0.0, kPi / 2, 0.10915, 0.0},
                                 {0.0, -kPi / 2, 0.09465, 0.0}, {0.0, 0.0, 0.0823, 0.0}};
  const std::vector<RigidBodyInertia> bodies{
      cylinder(3.7, 0.06, 0.15, 1, {0.0, -0.02561, 0.00193}),
      cylinder(8.393, 0.06, 0.425, 0, {0.2125, 0.0, 0.11336}),
      cylinder(2.275, 0.05, 0.392, 0, {0.15, 0.0, 0.0265}),
      cylinder(1.219, 0.04, 0.12, 1, {0.0, -0.0018, 0.01634}),
      cylinder(1.219, 0.04, 0.12, 1, {0.0, 0.0018, 0.01634}),
      cylinder(0.1879, 0.04, 0.03, 2, {0.0, 0.0, -0.001159})};
  JointLimits limits = JointLimits::unlimited(6);
  limits.effort << 150.0, 150.0, 150.0, 28.0, 28.0, 28.0;
  return from_dh(table, DhConvention::standard, bodies, {0.0, 0.0, -9.81}, limits);
}

SerialChain panda_like() {
  const std::vector<DhRow> table{{0.0, 0.0, 0.333, 0.0},          {0.0, -kPi / 2, 0.0, 0.0},
                                 {0.0, kPi / 2, 0.316, 0.0},      {0.0825, kPi / 2, 0.0, 0.0},
                                 {-0.0825, -kPi / 2, 0.384, 0.0}, {0.0, kPi / 2, 0.0, 0.0},
                                 {0.088, kPi / 2, 0.107, 0.0}};
  const std::vector<RigidBodyInertia> bodies{cylinder(4.97, 0.06, 0.2, 2, {0.0, -0.03, -0.07}),
                                             cylinder(0.65, 0.06, 0.15, 1, {0.0, -0.07, 0.03}),
                                             cylinder(3.23, 0.05, 0.2, 2, {0.03, 0.03, -0.07}),
                                             cylinder(3.59, 0.05, 0.15, 1, {-0.05, 0.1, 0.03}),
                                             cylinder(1.23, 0.05, 0.25, 2, {0.0, 0.04, -0.1}),
                                             cylinder(1.67, 0.04, 0.1, 2, {0.05, 0.0, 0.01}),
                                             cylinder(0.74, 0.04, 0.08, 2, {0.01, 0.0, -0.03})};
  JointLimits limits = JointLimits::unlimited(7);
  limits.effort << 87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0;
  return from_dh(table, DhConvention::modified, bodies, {0.0, 0.0, -9.81}, limits);
}

SerialChain scara_like() {
  const std::vector<DhRow> table{{0.35, 0.0, 0.4, 0.0},
                                 {0.3, kPi, 0.0, 0.0},
                                 {0.0, 0.0, 0.1, 0.0, JointType::prismatic},
                                 {0.0, 0.0, 0.05, 0.0}};
  const std::vector<RigidBodyInertia> bodies{cylinder(4.0, 0.04, 0.35, 0, {-0.175, 0.0, 0.0}),
                                             cylinder(3.0, 0.04, 0.3, 0, {-0.15, 0.0, 0.0}),
                                             cylinder(0.8, 0.015, 0.3, 2, {0.0, 0.0, -0.1}),
                                             cylinder(0.3, 0.03, 0.05, 2, {0.0, 0.0, -0.02})};
  // Efforts of a small SCARA's drives: the quill's 60 N lifts its 1.1 kg about 5 g.
  JointLimits limits = JointLimits::unlimited(4);
  limits.effort << 40.0, 20.0, 60.0, 2.0;
  return from_dh(table, DhConvention::standard, bodies, {0.0, 0.0, -9.81}, limits);
}

}  // namespace mintime::models
