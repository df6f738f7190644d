#include "planar_two_link.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::models::detail {

namespace {

bool parallel_revolute_axes(const SerialChain& chain) {
  if (chain.dof() != 2) return false;
  for (const auto& joint : chain.joints)
    if (joint.type != JointType::revolute) return false;
  // Joint axes in the base frame at q = 0; the second turns with q1 about the first, so parallel
  // there means parallel everywhere.
  const auto& j0 = chain.joints[0];
  const auto& j1 = chain.joints[1];
  const Eigen::Vector3d a0 = j0.rotation * j0.axis;
  const Eigen::Vector3d a1 = j0.rotation * j1.rotation * j1.axis;
  return a0.dot(a1) > 1.0 - 1e-12;
}

}  // namespace

std::optional<PlanarTwoLink> PlanarTwoLink::identify(const SerialChain& chain) {
  if (!parallel_revolute_axes(chain)) return std::nullopt;
  SerialChainData<double> data(chain);
  const double quarter = std::numbers::pi / 2;
  PlanarTwoLink out;
  const auto vector = [](double a, double b) { return Eigen::VectorXd(Eigen::Vector2d(a, b)); };
  const Eigen::Matrix2d M0 = models::mass_matrix(chain, data, vector(0.0, 0.0));
  const Eigen::Matrix2d M1 = models::mass_matrix(chain, data, vector(0.0, quarter));
  out.beta_ = M0(1, 1);
  out.P_ = M0(0, 1) - out.beta_;
  out.Q_ = M1(0, 1) - out.beta_;
  out.alpha_ = M0(0, 0) - 2.0 * out.P_;
  const auto gravity = [&](double q1, double q2) {
    return Eigen::Vector2d(gravity_torques(chain, data, vector(q1, q2)));
  };
  const Eigen::Vector2d g00 = gravity(0.0, 0.0), g01 = gravity(0.0, quarter),
                        g10 = gravity(quarter, 0.0);
  out.S2_ = g00[1];
  out.C2_ = -g01[1];
  out.S1_ = g00[0] - g00[1];
  out.C1_ = -(g10[0] - g10[1]);
  out.gravity_ = out.S1_ != 0.0 || out.C1_ != 0.0 || out.S2_ != 0.0 || out.C2_ != 0.0;

  // The check: states spread over the circle, velocities and accelerations of both signs.
  struct State {
    Eigen::Vector2d q, dq, a;
  };
  const std::array<State, 4> states{{{{0.7, -1.9}, {1.3, -0.4}, {-2.1, 0.8}},
                                     {{-2.6, 2.3}, {-0.9, 2.2}, {1.7, 1.1}},
                                     {{1.9, 0.4}, {0.3, 0.6}, {0.5, -2.4}},
                                     {{3.0, -3.1}, {-1.6, -1.2}, {-0.6, -1.5}}}};
  double scale = 0.0, error = 0.0;
  for (const State& s : states) {
    const Eigen::Vector2d reference(models::inverse_dynamics(
        chain, data, Eigen::VectorXd(s.q), Eigen::VectorXd(s.dq), Eigen::VectorXd(s.a)));
    const Eigen::Vector2d closed = out.inverse_dynamics(out.at(s.q), s.dq, s.a);
    scale = std::max(scale, reference.cwiseAbs().maxCoeff());
    error = std::max(error, (closed - reference).cwiseAbs().maxCoeff());
  }
  if (!(scale > 0.0) || !(error <= 1e-10 * scale)) return std::nullopt;
  return out;
}

PlanarTwoLink::Configuration PlanarTwoLink::at(const Eigen::Vector2d& q) const {
  Configuration c;
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  c.m = P_ * c2 + Q_ * s2;
  c.dm = Q_ * c2 - P_ * s2;
  if (gravity_) {
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double c12 = c1 * c2 - s1 * s2, s12 = s1 * c2 + c1 * s2;
    c.gamma1 = S1_ * c1 - C1_ * s1;
    c.dgamma1 = -S1_ * s1 - C1_ * c1;
    c.gamma2 = S2_ * c12 - C2_ * s12;
    c.dgamma2 = -S2_ * s12 - C2_ * c12;
  }
  return c;
}

Eigen::Matrix2d PlanarTwoLink::mass_matrix(const Configuration& c) const {
  Eigen::Matrix2d M;
  M << alpha_ + 2.0 * c.m, beta_ + c.m, beta_ + c.m, beta_;
  return M;
}

Eigen::Vector2d PlanarTwoLink::inverse_dynamics(const Configuration& c, const Eigen::Vector2d& dq,
                                                const Eigen::Vector2d& a) const {
  const double coupling = beta_ + c.m;
  return {(alpha_ + 2.0 * c.m) * a[0] + coupling * a[1] +
              c.dm * (2.0 * dq[0] * dq[1] + dq[1] * dq[1]) + c.gamma1 + c.gamma2,
          coupling * a[0] + beta_ * a[1] - c.dm * dq[0] * dq[0] + c.gamma2};
}

void PlanarTwoLink::tangent(const Configuration& c, const Eigen::Vector2d& dq,
                            const Eigen::Vector2d& a, Eigen::Matrix2d& Dq,
                            Eigen::Matrix2d& Ddq) const {
  // m'' = -m.
  Dq << c.dgamma1 + c.dgamma2,
      c.dm * (2.0 * a[0] + a[1]) - c.m * (2.0 * dq[0] * dq[1] + dq[1] * dq[1]) + c.dgamma2,
      c.dgamma2, c.dm * a[0] + c.m * dq[0] * dq[0] + c.dgamma2;
  Ddq << 2.0 * c.dm * dq[1], 2.0 * c.dm * (dq[0] + dq[1]), -2.0 * c.dm * dq[0], 0.0;
}

void PlanarTwoLink::hessian(const Configuration& c, const Eigen::Vector2d& dq,
                            const Eigen::Vector2d& a, const Eigen::Vector2d& mu,
                            Eigen::Matrix<double, 6, 6>& W) const {
  // w = (q1, q2, dq1, dq2, a1, a2); m'' = -m, m''' = -m', gamma'' = -gamma.
  const double mu1 = mu[0], mu2 = mu[1];
  W.setZero();
  W(0, 0) = -mu1 * c.gamma1 - (mu1 + mu2) * c.gamma2;
  W(0, 1) = W(1, 0) = -(mu1 + mu2) * c.gamma2;
  W(1, 1) = mu1 * (-c.m * (2.0 * a[0] + a[1]) - c.dm * (2.0 * dq[0] * dq[1] + dq[1] * dq[1])) +
            mu2 * (-c.m * a[0] + c.dm * dq[0] * dq[0]) - (mu1 + mu2) * c.gamma2;
  W(1, 2) = W(2, 1) = 2.0 * c.m * (mu2 * dq[0] - mu1 * dq[1]);
  W(1, 3) = W(3, 1) = -2.0 * c.m * mu1 * (dq[0] + dq[1]);
  W(1, 4) = W(4, 1) = c.dm * (2.0 * mu1 + mu2);
  W(1, 5) = W(5, 1) = c.dm * mu1;
  W(2, 2) = -2.0 * c.dm * mu2;
  W(2, 3) = W(3, 2) = 2.0 * c.dm * mu1;
  W(3, 3) = 2.0 * c.dm * mu1;
}

}  // namespace mintime::models::detail
