#pragma once

// Every model the contract tests run on: one list, the same checks for each.

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/models/urdf.hpp"

namespace mintime::testing {

struct NamedChain {
  std::string name;
  models::SerialChain chain;
};

struct NamedArm {
  std::string name;
  models::ArmDynamics model;
};

/// Paper 001's arm as URDF (link frames at the joints, unlike the DH model's distal frames).
std::string pedro_arm_urdf();

/// A planar two-link arm in awkward frames: the plane tilted against gravity, joint frames turned
/// about and shifted along the axes, centres of mass off the links' lines, full inertia tensors.
/// With `flip_second_axis` the second axis points the other way (no longer the closed form's
/// arm), with `tilt_second_axis` > 0 it leans by that angle [rad] out of parallel (not planar).
inline models::SerialChain tilted_planar_two_link(bool flip_second_axis = false,
                                                  double tilt_second_axis = 0.0) {
  using models::BodySpec;
  using models::JointSpec;
  const Eigen::Matrix3d base = (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  JointSpec shoulder{
      "shoulder", models::JointType::revolute, base, {0.1, -0.2, 0.3}, Eigen::Vector3d::UnitZ()};
  JointSpec elbow{"elbow",
                  models::JointType::revolute,
                  Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                  {0.45, 0.12, -0.07},
                  Eigen::Vector3d::UnitZ()};
  if (flip_second_axis) elbow.axis = -Eigen::Vector3d::UnitZ();
  if (tilt_second_axis > 0.0)
    elbow.axis = Eigen::Vector3d(0.0, std::sin(tilt_second_axis), std::cos(tilt_second_axis));
  const auto body = [](double mass, Eigen::Vector3d com, Eigen::Matrix3d inertia) {
    return models::RigidBodyInertia{mass, com, inertia};
  };
  Eigen::Matrix3d I1, I2;
  I1 << 0.09, 0.01, -0.02, 0.01, 0.08, 0.015, -0.02, 0.015, 0.05;
  I2 << 0.04, -0.005, 0.01, -0.005, 0.05, 0.002, 0.01, 0.002, 0.03;
  return models::make_serial_chain({shoulder, elbow},
                                   {BodySpec{"upper", body(7.0, {0.2, 0.04, 0.05}, I1)},
                                    BodySpec{"fore", body(3.5, {0.18, -0.03, -0.1}, I2)}},
                                   {0.5, -1.2, -9.6});
}

inline std::vector<NamedChain> all_chains() {
  using models::PedroArmOptions;
  PedroArmOptions point_masses;
  point_masses.link_mass = PedroArmOptions::LinkMass::point_at_tip;
  point_masses.elbow_motor = PedroArmOptions::ElbowMotor::at_base;
  return {{"pedro_rods", models::pedro_two_link_arm().chain},
          {"pedro_points", models::pedro_two_link_arm(point_masses).chain},
          {"puma600", models::puma600_three_joints()},
          {"puma600_payload", models::puma600_three_joints(2.25)},
          {"ur5_like", models::ur5_like()},
          {"panda_like", models::panda_like()},
          {"scara_like", models::scara_like()},
          {"pedro_urdf", models::from_urdf_string(pedro_arm_urdf())},
          {"tilted_planar_two_link", tilted_planar_two_link()},
          {"flipped_two_link", tilted_planar_two_link(true)}};
}

inline std::vector<NamedArm> all_arms() {
  std::vector<NamedArm> arms;
  for (auto& c : all_chains())
    arms.push_back(
        {c.name + "_torque", models::ArmDynamics(c.chain, {}, models::ArmStateForm::torque)});
  const auto pedro = models::pedro_two_link_arm();
  using F = models::ArmStateForm;
  for (auto [name, form] :
       {std::pair{"current", F::voltage_current}, std::pair{"jerk", F::voltage_jerk},
        std::pair{"static", F::voltage_static}, std::pair{"torque", F::torque}}) {
    arms.push_back(
        {std::string("pedro_") + name, models::ArmDynamics(pedro.chain, pedro.motors, form, true)});
    arms.push_back({std::string("pedro_") + name + "_no_rotor",
                    models::ArmDynamics(pedro.chain, pedro.motors, form, false)});
  }
  for (auto [name, form] :
       {std::pair{"current", F::voltage_current}, std::pair{"static", F::voltage_static}})
    arms.push_back({std::string("tilted_planar_") + name,
                    models::ArmDynamics(tilted_planar_two_link(), pedro.motors, form, true)});
  auto puma_motors = std::vector<models::DcMotor>(3, pedro.motors[0]);
  arms.push_back({"puma600_jerk", models::ArmDynamics(models::puma600_three_joints(2.25),
                                                      puma_motors, F::voltage_jerk, true)});
  return arms;
}

inline std::string pedro_arm_urdf() {
  // Hand-computed lumped bodies of PedroArmOptions{} (rods, motor 2 at the elbow):
  // body 1: 5 kg rod of 0.4 m + 6.5 kg + 13.2 kg at 0.4 m; body 2: 5 kg rod of 0.3 m + 6 kg at 0.3
  // m. Written about each link's centre of mass with its rotational inertia about z.
  const double m1 = 24.7, c1 = (5.0 * 0.2 + 19.7 * 0.4) / m1;
  const double i1 =
      5.0 * 0.16 / 12.0 + 5.0 * (0.2 - c1) * (0.2 - c1) + 19.7 * (0.4 - c1) * (0.4 - c1);
  const double m2 = 11.0, c2 = (5.0 * 0.15 + 6.0 * 0.3) / m2;
  const double i2 =
      5.0 * 0.09 / 12.0 + 5.0 * (0.15 - c2) * (0.15 - c2) + 6.0 * (0.3 - c2) * (0.3 - c2);
  const auto num = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  const auto link = [&](const char* name, double m, double c, double i) {
    return std::string("<link name=\"") + name + "\"><inertial><origin xyz=\"" + num(c) +
           " 0 0\"/><mass value=\"" + num(m) + "\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"" +
           num(i) + "\" iyz=\"0\" izz=\"" + num(i) + "\"/></inertial></link>";
  };
  return std::string("<?xml version=\"1.0\"?><robot name=\"pedro\"><link name=\"base\"/>") +
         link("upper", m1, c1, i1) + link("fore", m2, c2, i2) +
         "<link name=\"tool\"/>"
         "<joint name=\"shoulder\" type=\"continuous\"><parent link=\"base\"/><child "
         "link=\"upper\"/>"
         "<origin xyz=\"0 0 0\"/><axis xyz=\"0 0 1\"/></joint>"
         "<joint name=\"elbow\" type=\"revolute\"><parent link=\"upper\"/><child link=\"fore\"/>"
         "<origin xyz=\"0.4 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" "
         "effort=\"50\" velocity=\"5\"/></joint>"
         "<joint name=\"flange\" type=\"fixed\"><parent link=\"fore\"/><child link=\"tool\"/>"
         "<origin xyz=\"0.3 0 0\"/></joint></robot>";
}

}  // namespace mintime::testing
