#include "mintime/models/arm_guess_path.hpp"

#include <array>
#include <memory>

#include "mintime/core/error.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::models {
namespace {

/// p(s) = sum c_k s^k on [0, 1] with p, p', p'' given at both ends (derivatives in s).
struct Quintic {
  std::array<double, 6> c{};

  Quintic(double p0, double v0, double a0, double p1, double v1, double a1) {
    c[0] = p0;
    c[1] = v0;
    c[2] = 0.5 * a0;
    // The remaining three from p(1), p'(1), p''(1).
    const double r0 = p1 - p0 - v0 - 0.5 * a0, r1 = v1 - v0 - a0, r2 = a1 - a0;
    c[3] = 10.0 * r0 - 4.0 * r1 + 0.5 * r2;
    c[4] = -15.0 * r0 + 7.0 * r1 - r2;
    c[5] = 6.0 * r0 - 3.0 * r1 + 0.5 * r2;
  }

  /// The k-th derivative in s at s.
  double at(double s, int k) const {
    double sum = 0.0;
    for (int i = 5; i >= k; --i) {
      double factor = 1.0;
      for (int m = 0; m < k; ++m) factor *= i - m;
      sum = sum * s + factor * c[i];
    }
    return sum;
  }
};

}  // namespace

GuessPath quintic_arm_path(const ArmDynamics& model, const Eigen::VectorXd& x0,
                           const Eigen::VectorXd& xf) {
  const int n = model.dof(), nx = model.state_dim();
  check::size("quintic_arm_path x0", nx, x0.size());
  check::size("quintic_arm_path xf", nx, xf.size());
  const ArmStateForm form = model.form();
  const bool jerk = form == ArmStateForm::voltage_jerk;
  const bool current = form == ArmStateForm::voltage_current;
  // Per joint, in s: positions, their s-derivatives (T dq), second derivatives (T^2 ddq). The
  // quintic depends on T through the end velocities, so it is built per call.
  struct Shared {
    ArmDynamics model;
    ArmDynamics::Data data;
    Eigen::VectorXd x0, xf;
    explicit Shared(const ArmDynamics& m, Eigen::VectorXd a, Eigen::VectorXd b)
        : model(m), data(model), x0(std::move(a)), xf(std::move(b)) {}
  };
  auto shared = std::make_shared<Shared>(model, x0, xf);
  return [shared, n, nx, jerk, current](double s, double T, Eigen::VectorXd& x,
                                        Eigen::VectorXd& rate) {
    if (!(T > 0.0)) throw InvalidArgument("quintic_arm_path: expected T > 0");
    const Eigen::VectorXd &a = shared->x0, &b = shared->xf;
    x.resize(nx);
    rate.resize(nx);
    Eigen::VectorXd ddq(n), jerk_rate(n);
    for (int j = 0; j < n; ++j) {
      const double a0 = jerk ? a[2 * n + j] * T * T : 0.0, a1 = jerk ? b[2 * n + j] * T * T : 0.0;
      const Quintic p(a[j], a[n + j] * T, a0, b[j], b[n + j] * T, a1);
      x[j] = p.at(s, 0);
      x[n + j] = p.at(s, 1) / T;
      ddq[j] = p.at(s, 2) / (T * T);
      jerk_rate[j] = p.at(s, 3) / (T * T * T);
      rate[j] = x[n + j];
      rate[n + j] = ddq[j];
    }
    if (jerk) {
      x.tail(n) = ddq;
      rate.tail(n) = jerk_rate;
    }
    if (!current) return;
    // i = (ID(q, dq, ddq) + J ddq) / (N Kt), plus a linear correction to the given end currents.
    const ArmDynamics& m = shared->model;
    const auto currents = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                              const Eigen::VectorXd& acc) {
      Eigen::VectorXd i = inverse_dynamics(m.chain(), shared->data.chain, q, dq, acc);
      for (int j = 0; j < n; ++j)
        i[j] = (i[j] + m.joint_rotor_inertia(j) * acc[j]) / m.motors()[j].joint_torque_per_amp();
      return i;
    };
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd start_offset = a.tail(n) - currents(a.head(n), a.segment(n, n), zero);
    const Eigen::VectorXd end_offset = b.tail(n) - currents(b.head(n), b.segment(n, n), zero);
    const Eigen::VectorXd q = x.head(n), dq = x.segment(n, n);
    x.tail(n) = currents(q, dq, ddq) + (1.0 - s) * start_offset + s * end_offset;
    // The current rate along the path, by central differences of the same expression (a guess
    // needs no more): the joint motion to first order in dt.
    const double dt = 1e-6 * T;
    const Eigen::VectorXd ahead = currents(q + dt * dq, dq + dt * ddq, ddq + dt * jerk_rate);
    const Eigen::VectorXd behind = currents(q - dt * dq, dq - dt * ddq, ddq - dt * jerk_rate);
    rate.tail(n) = (ahead - behind) / (2.0 * dt) + (end_offset - start_offset) / T;
  };
}

}  // namespace mintime::models
