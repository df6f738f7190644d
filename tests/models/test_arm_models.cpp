// Hand computations against the general algorithms, URDF against DH, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/dh.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"
#include "mintime/models/urdf.hpp"
#include "support/model_factory.hpp"
#include "support/random_state.hpp"

namespace mintime::models {
namespace {

using testing::kSeed;

// The planar two-link arm's M(q) and Coriolis vector written out by hand, with lumped bodies of
// paper 001's arm (rods, motor 2 at the elbow) computed here from the paper's masses.
struct TwoLinkByHand {
  double l1 = 0.4;
  double m1 = 5.0 + 6.5 + 13.2, r1 = (5.0 * 0.2 + 19.7 * 0.4) / m1;
  double I1 = 5.0 * 0.16 / 12 + 5.0 * std::pow(0.2 - r1, 2) + 19.7 * std::pow(0.4 - r1, 2);
  double m2 = 11.0, r2 = (5.0 * 0.15 + 6.0 * 0.3) / m2;
  double I2 = 5.0 * 0.09 / 12 + 5.0 * std::pow(0.15 - r2, 2) + 6.0 * std::pow(0.3 - r2, 2);

  Eigen::Matrix2d M(double q2) const {
    const double b = m2 * l1 * r2 * std::cos(q2);
    Eigen::Matrix2d m;
    m(0, 0) = I1 + m1 * r1 * r1 + I2 + m2 * (l1 * l1 + r2 * r2) + 2 * b;
    m(0, 1) = m(1, 0) = I2 + m2 * r2 * r2 + b;
    m(1, 1) = I2 + m2 * r2 * r2;
    return m;
  }
  Eigen::Vector2d coriolis(double q2, double dq1, double dq2) const {
    const double h = m2 * l1 * r2 * std::sin(q2);
    return {-h * (2 * dq1 * dq2 + dq2 * dq2), h * dq1 * dq1};
  }
};

TEST(TwoLinkArm, ClosedFormEqualsTheGeneralAlgorithms) {
  const SerialChain chain = pedro_two_link_arm().chain;
  SerialChainData<double> data(chain);
  const TwoLinkByHand hand;
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(2, 3.0, rng);
    EXPECT_LT((mass_matrix(chain, data, q) - hand.M(q[1])).norm(), 1e-12);
    EXPECT_LT((coriolis_torques(chain, data, q, dq) - hand.coriolis(q[1], dq[0], dq[1])).norm(),
              1e-11);
    EXPECT_LT(gravity_torques(chain, data, q).norm(), 1e-12);  // horizontal plane
  }
}

TEST(TwoLinkArm, ReflectedRotorInertiaAddsNSquaredIm) {
  const auto arm = pedro_two_link_arm();
  const ArmDynamics with(arm.chain, arm.motors, ArmStateForm::torque, true);
  const ArmDynamics without(arm.chain, arm.motors, ArmStateForm::torque, false);
  EXPECT_DOUBLE_EQ(with.joint_rotor_inertia(0), 100.0 * 0.00485);
  EXPECT_EQ(without.joint_rotor_inertia(1), 0.0);
  // Same torque, more inertia: smaller acceleration from rest.
  ArmDynamics::Data a(with), b(without);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4), u = Eigen::Vector2d(1.0, 0.0), fa, fb;
  with.dynamics(a, x, u, fa);
  without.dynamics(b, x, u, fb);
  EXPECT_LT(std::abs(fa[2]), std::abs(fb[2]));
}

TEST(Urdf, TwoLinkUrdfEqualsItsDhModel) {
  const SerialChain dh = pedro_two_link_arm().chain;
  const SerialChain urdf = from_urdf_string(testing::pedro_arm_urdf());
  ASSERT_EQ(urdf.dof(), 2);
  EXPECT_EQ(urdf.joints[0].name, "shoulder");
  EXPECT_EQ(urdf.bodies[1].name, "fore");
  EXPECT_TRUE(std::isinf(urdf.limits.position_upper[0]));  // continuous
  EXPECT_EQ(urdf.limits.position_upper[1], 3.0);
  EXPECT_EQ(urdf.limits.effort[1], 50.0);
  SerialChainData<double> a(dh), b(urdf);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(dh, rng);
    const Eigen::VectorXd dq = testing::random_vector(2, 2.0, rng),
                          ddq = testing::random_vector(2, 5.0, rng);
    EXPECT_LT((mass_matrix(dh, a, q) - mass_matrix(urdf, b, q)).norm(), 1e-12);
    EXPECT_LT((inverse_dynamics(dh, a, q, dq, ddq) - inverse_dynamics(urdf, b, q, dq, ddq)).norm(),
              1e-11);
    const auto tip_dh = tool_pose(dh, q), tip_urdf = tool_pose(urdf, q);
    EXPECT_LT((tip_dh.origin - tip_urdf.origin).norm(), 1e-14);
  }
}

// PUMA 600 gravity torques against a hand computation: explicit DH matrices, centres of mass in
// world coordinates, and the gradient of m g z by central differences.
TEST(Puma600, GravityTorquesMatchAHandComputation) {
  const auto dh = [](double theta, double d, double a, double alpha) {
    Eigen::Matrix4d T;
    const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha),
                 sa = std::sin(alpha);
    T << ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1;
    return T;
  };
  const double pi = std::numbers::pi, g = 9.81;
  const auto potential = [&](const Eigen::Vector3d& q, double payload) {
    const Eigen::Matrix4d T1 = dh(q[0], 0.0, 0.0, -pi / 2);
    const Eigen::Matrix4d T2 = T1 * dh(q[1], 0.1491, 0.4318, 0.0);
    const Eigen::Matrix4d T3 = T2 * dh(q[2], 0.0, -0.0203, pi / 2);
    const auto z = [](const Eigen::Matrix4d& T, double x, double y, double zz) {
      return (T * Eigen::Vector4d(x, y, zz, 1.0))[2];
    };
    return g * (2.27 * z(T1, 0, 0, 0.075) + 15.91 * z(T2, -0.216, 0, 0) +
                11.36 * z(T3, 0, 0, 0.216) + payload * z(T3, 0, 0, 0.4331));
  };
  for (double payload : {0.0, 2.25}) {
    const SerialChain puma = puma600_three_joints(payload);
    SerialChainData<double> data(puma);
    for (const Eigen::Vector3d& q :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.785, -0.524, 2.618),
          Eigen::Vector3d(0.0, -1.047, 3.665), Eigen::Vector3d(1.0, 0.3, -0.7)}) {
      Eigen::Vector3d hand;
      for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d qp = q, qm = q;
        qp[i] += 1e-6;
        qm[i] -= 1e-6;
        hand[i] = (potential(qp, payload) - potential(qm, payload)) / 2e-6;
      }
      const Eigen::VectorXd lib = gravity_torques(puma, data, Eigen::VectorXd(q));
      EXPECT_LT((lib - hand).norm(), 1e-6 * (1.0 + hand.norm())) << q.transpose();
      EXPECT_NEAR(lib[0], 0.0, 1e-12);  // the first axis is vertical
    }
  }
  // Joint 2 horizontal arm at q = 0: the shoulder carries links 2 and 3 (a hand moment balance).
  const SerialChain puma = puma600_three_joints();
  SerialChainData<double> data(puma);
  const Eigen::VectorXd tau =
      gravity_torques(puma, data, Eigen::VectorXd(Eigen::VectorXd::Zero(3)));
  EXPECT_NEAR(std::abs(tau[1]), g * (15.91 * 0.2158 + 11.36 * (0.4318 - 0.0203)), 1e-9);
}

TEST(Puma600, Table1ReadAsPrincipalMomentsIsNotPhysical) {
  RigidBodyInertia link2{
      15.91, {-0.216, 0, 0}, Eigen::Vector3d(0.9897, 0.1237, 0.1237).asDiagonal()};
  EXPECT_THROW(link2.validate("link2"), InvalidArgument);  // 0.1237 + 0.1237 < 0.9897
  EXPECT_NO_THROW(puma600_three_joints(2.25));
  EXPECT_THROW(puma600_three_joints(-1.0), InvalidArgument);
  EXPECT_EQ(puma600_three_joints().limits.effort, Eigen::Vector3d(300, 400, 200));
}

TEST(BadInput, InertiaAndMass) {
  const std::vector<DhRow> table{{0.5, 0.0, 0.0, 0.0}};
  EXPECT_THROW(from_dh(table, DhConvention::standard, {RigidBodyInertia::point(-1.0, {0, 0, 0})}),
               InvalidArgument);
  Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, 1.0, -0.5).asDiagonal();
  try {
    from_dh(table, DhConvention::standard, {{2.0, {0, 0, 0}, indefinite}});
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("link1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("semi-definite"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d asymmetric = Eigen::Matrix3d::Identity();
  asymmetric(0, 1) = 0.3;
  EXPECT_THROW(from_dh(table, DhConvention::standard, {{2.0, {0, 0, 0}, asymmetric}}),
               InvalidArgument);
  EXPECT_THROW(from_dh(table, DhConvention::standard, {}), InvalidArgument);  // sizes
  EXPECT_THROW(from_dh({{std::nan(""), 0, 0, 0}}, DhConvention::standard,
                       {RigidBodyInertia::point(1, {0, 0, 0})}),
               InvalidArgument);
}

TEST(BadInput, MotorParameters) {
  auto arm = pedro_two_link_arm();
  auto bad = arm.motors;
  bad[0].resistance = 0.0;
  EXPECT_THROW(ArmDynamics(arm.chain, bad, ArmStateForm::voltage_current), InvalidArgument);
  bad = arm.motors;
  bad[1].torque_constant = -0.5;
  EXPECT_THROW(ArmDynamics(arm.chain, bad, ArmStateForm::voltage_jerk), InvalidArgument);
  bad = arm.motors;
  bad[0].voltage_min = 12.0;
  bad[0].voltage_max = 12.0;
  EXPECT_THROW(ArmDynamics(arm.chain, bad, ArmStateForm::voltage_static), InvalidArgument);
  bad = arm.motors;
  bad[0].inductance = 0.0;
  EXPECT_THROW(ArmDynamics(arm.chain, bad, ArmStateForm::voltage_current), InvalidArgument);
  EXPECT_NO_THROW(ArmDynamics(arm.chain, bad, ArmStateForm::voltage_static));
  EXPECT_THROW(ArmDynamics(arm.chain, {arm.motors[0]}, ArmStateForm::voltage_current),
               InvalidArgument);
  const ArmDynamics ok(arm.chain, arm.motors, ArmStateForm::voltage_jerk);
  ArmDynamics::Data data(ok);
  Eigen::VectorXd dx;
  EXPECT_THROW(ok.dynamics(data, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(2), dx),
               InvalidArgument);
  EXPECT_EQ(ok.control_lower(), Eigen::Vector2d(-12, -12));
  PedroArmOptions negative;
  negative.voltage_bound = -3.0;
  EXPECT_THROW(pedro_two_link_arm(negative), InvalidArgument);
}

TEST(BadInput, MalformedAndNonSerialUrdf) {
  EXPECT_THROW(from_urdf_string("<robot name=\"x\"><link name="), InvalidArgument);
  const std::string tree =
      "<robot name=\"t\"><link name=\"base\"/>"
      "<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"ja\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/><axis "
      "xyz=\"0 0 1\"/></joint>"
      "<joint name=\"jb\" type=\"continuous\"><parent link=\"base\"/><child link=\"b\"/><axis "
      "xyz=\"0 0 1\"/></joint></robot>";
  try {
    from_urdf_string(tree);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'base' has 2 child joints"), std::string::npos)
        << e.what();
  }
  const std::string no_inertia =
      "<robot name=\"t\"><link name=\"base\"/><link name=\"arm\"/>"
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/><axis "
      "xyz=\"0 0 1\"/></joint></robot>";
  try {
    from_urdf_string(no_inertia);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("link 'arm'"), std::string::npos) << e.what();
  }
  const std::string bad_inertia =
      "<robot name=\"t\"><link name=\"base\"/>"
      "<link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"0.1\" iyz=\"0\" izz=\"5\"/></inertial></link>"
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/><axis "
      "xyz=\"0 0 1\"/></joint></robot>";
  try {
    from_urdf_string(bad_inertia);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'arm'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangle"), std::string::npos) << e.what();
  }
  const std::string bad_limits =
      "<robot name=\"t\"><link name=\"base\"/>"
      "<link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
      "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis "
      "xyz=\"0 0 1\"/>"
      "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
  EXPECT_THROW(from_urdf_string(bad_limits), InvalidArgument);
  EXPECT_THROW(from_urdf_file("/nonexistent/robot.urdf"), InvalidArgument);
  // One arm, one attribute changed: what is wrong is named (an unreadable mass is read as 0 by
  // urdfdom, so the message says that 0 may be one); 0 for effort or velocity is "no limit".
  const std::string arm =
      "<robot name=\"t\"><link name=\"base\"/>"
      "<link name=\"arm\"><inertial><mass value=\"MASS\"/><inertia ixx=\"1\" ixy=\"0\" "
      "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis "
      "xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"EFFORT\" velocity=\"SPEED\"/>"
      "</joint></robot>";
  const auto with = [&](const std::string& mass, const std::string& effort,
                        const std::string& speed) {
    std::string text = arm;
    text.replace(text.find("MASS"), 4, mass);
    text.replace(text.find("EFFORT"), 6, effort);
    text.replace(text.find("SPEED"), 5, speed);
    return text;
  };
  const auto error_of = [](const std::string& text) {
    try {
      from_urdf_string(text);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(with("2", "10", "3")), "");
  const SerialChain unlimited = from_urdf_string(with("2", "0", "0"));
  EXPECT_TRUE(std::isinf(unlimited.limits.effort[0]));
  EXPECT_TRUE(std::isinf(unlimited.limits.velocity[0]));
  EXPECT_NE(error_of(with("2", "-10", "3")).find("joint 'j': expected limit effort >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(with("2", "10", "-3")).find("joint 'j': expected limit velocity >= 0"),
            std::string::npos);
  for (const char* mass : {"0", "-1", "nan", "eleven"})
    EXPECT_NE(error_of(with(mass, "10", "3"))
                  .find("link 'arm' (with the links fixed to it): "
                        "expected a mass > 0 kg"),
              std::string::npos)
        << mass;
  // A massless moving link is fine when a link fixed to it carries the mass.
  std::string carried = with("0", "10", "3");
  carried.replace(carried.find("</robot>"), 8,
                  "<link name=\"tool\"><inertial><mass value=\"2\"/><inertia ixx=\"1\" "
                  "ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
                  "<joint name=\"f\" type=\"fixed\"><parent link=\"arm\"/><child "
                  "link=\"tool\"/><origin xyz=\"0.5 0 0\"/></joint></robot>");
  EXPECT_EQ(error_of(carried), "");
  EXPECT_DOUBLE_EQ(from_urdf_string(carried).bodies[0].mass, 2.0);
  // So is one without <inertial> at all (massless, as URDF has it).
  std::string bare = carried;
  const std::size_t inertial = bare.find("<inertial>");
  bare.erase(inertial, bare.find("</inertial>") + 11 - inertial);
  EXPECT_EQ(error_of(bare), "");
  EXPECT_DOUBLE_EQ(from_urdf_string(bare).bodies[0].mass, 2.0);
}

TEST(Dh, ModifiedAndStandardConventionsDescribeTheSameArm) {
  // A planar 2R arm written both ways: the standard table carries a_i on row i, the modified one
  // on row i+1 (with a tool offset left out), so compare joint-space dynamics.
  const auto rod = [](double m, double l) { return RigidBodyInertia::rod(m, l, {-1, 0, 0}); };
  const SerialChain standard = from_dh({{0.4, 0, 0, 0}, {0.3, 0, 0, 0}}, DhConvention::standard,
                                       {rod(2.0, 0.4), rod(1.5, 0.3)});
  // In modified frames body i's frame sits at its joint: the rod extends along +x.
  const auto rod_forward = [](double m, double l) {
    return RigidBodyInertia::rod(m, l, {1, 0, 0});
  };
  const SerialChain modified = from_dh({{0.0, 0, 0, 0}, {0.4, 0, 0, 0}}, DhConvention::modified,
                                       {rod_forward(2.0, 0.4), rod_forward(1.5, 0.3)});
  SerialChainData<double> a(standard), b(modified);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(standard, rng);
    EXPECT_LT((mass_matrix(standard, a, q) - mass_matrix(modified, b, q)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace mintime::models
