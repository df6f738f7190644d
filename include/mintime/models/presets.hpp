#pragma once

#include <vector>

#include "mintime/models/dc_motor.hpp"
#include "mintime/models/serial_chain.hpp"

namespace mintime::models {

/// The choices paper 001 leaves open for its two-link arm (docs/models/pedro_two_link.md).
struct PedroArmOptions {
  enum class LinkMass {
    uniform_rod,   ///< m1, m2 spread uniformly along each link (I = m l^2 / 12 about the centre)
    point_at_tip,  ///< m1, m2 concentrated at each link's far end
  };
  enum class ElbowMotor {
    at_elbow,  ///< motor 2 (m_m2) rides on link 1 at the elbow
    at_base,   ///< motor 2 sits at the base and drives the elbow remotely (no mass on the arm)
  };
  LinkMass link_mass = LinkMass::uniform_rod;
  ElbowMotor elbow_motor = ElbowMotor::at_elbow;
  double voltage_bound = 12.0;  ///< |u_j| <= voltage_bound [V]; the paper gives no bound
};

/// Paper 001's planar two-link arm in a horizontal plane (joint axes vertical: no gravity torque):
/// l1 = 0.4 m, l2 = 0.3 m, m1 = m2 = 5 kg, elbow joint mass m_j2 = 6.5 kg at the elbow, end
/// effector m_e = 6 kg at the tip, motors 13.2 kg (motor 1 at the base, on the axis), and the
/// Faulhaber GNM70130 motor data: R = 1.45 Ohm, L = 6 mH, Ke = 0.535 V s/rad, Kt = 0.5298 N m/A,
/// N = 10, I_m = 0.00485 kg m^2. Whether N^2 I_m enters M(q) is a choice of ArmDynamics.
struct MotorDrivenArm {
  SerialChain chain;
  std::vector<DcMotor> motors;
};
MotorDrivenArm pedro_two_link_arm(const PedroArmOptions& options = {});

/// The first three joints of the PUMA 600 (paper 002, Table 1) on the standard DH table of the
/// PUMA 560 family (Lee; Fu, Gonzalez and Lee): alpha = (-90, 0, 90) deg, a = (0, 0.4318, -0.0203)
/// m, d = (0, 0.1491, 0) m, gravity along -z0. Table 1's "inertias" are read as second moments
/// (integral of x^2, y^2, z^2 dm about the link frame), the only reading that is physical
/// (docs/models/puma600.md). Torque bounds 300, 400, 200 N m. `payload` [kg] is a point mass at
/// the wrist centre, 0.4331 m along z3.
SerialChain puma600_three_joints(double payload = 0.0);

/// A UR5-like six-joint arm (published DH table, simplified cylinder inertias), for benchmarks and
/// contract tests.
SerialChain ur5_like();
/// A Panda-like seven-joint arm (published modified DH table, simplified inertias).
SerialChain panda_like();
/// A SCARA-like RRPR arm with a prismatic third joint (standard DH); efforts 40, 20 N m, 60 N,
/// 2 N m.
SerialChain scara_like();

}  // namespace mintime::models
