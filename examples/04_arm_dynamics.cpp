// Example 4: rigid-arm dynamics from a URDF file and from a DH table; DC-motor actuation in the
// paper-001 third-order form; exact Jacobians of x' = f(x, u).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/models/urdf.hpp"

int main(int argc, char** argv) {
  using namespace mintime::models;
  const std::string urdf = argc > 1 ? argv[1] : MINTIME_EXAMPLE_DATA "/planar_two_link.urdf";
  const SerialChain arm = from_urdf_file(urdf);
  SerialChainData<double> data(arm);
  const Eigen::VectorXd q = Eigen::Vector2d(0.3, 1.1), dq = Eigen::Vector2d(1.0, -0.5);
  std::cout << "URDF arm '" << urdf << "': " << arm.dof() << " joints\nM(q) =\n"
            << mass_matrix(arm, data, q)
            << "\nC(q, dq) dq = " << coriolis_torques(arm, data, q, dq).transpose() << "\n\n";

  const double deg = std::acos(-1.0) / 180.0;
  const SerialChain puma = puma600_three_joints(2.25);
  SerialChainData<double> puma_data(puma);
  const Eigen::VectorXd pose = Eigen::Vector3d(45, -30, 150) * deg;
  std::cout << "PUMA 600 with 2.25 kg payload at (45, -30, 150) deg: g(q) = "
            << gravity_torques(puma, puma_data, pose).transpose() << " N m\n\n";

  const auto pedro = pedro_two_link_arm();
  ArmDerivatives derivatives(ArmDynamics(pedro.chain, pedro.motors, ArmStateForm::voltage_jerk));
  Eigen::VectorXd x(6), u(2), f;
  x << 0.2, 0.4, 1.0, -1.0, 3.0, 2.0;  // q [rad], dq [rad/s], ddq [rad/s^2]
  u << 12.0, -12.0;                    // [V]
  Eigen::MatrixXd fx, fu;
  derivatives.jacobians(x, u, f, fx, fu);
  std::cout << "paper 001 arm, jerk form: dddq = " << f.tail(2).transpose() << " rad/s^3\ndf/du =\n"
            << fu << "\n";
  return std::isfinite(f.norm()) ? 0 : 1;
}
