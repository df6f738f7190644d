#pragma once

// ArmDerivatives for a planar two-link arm in the torque, static and current forms: the same
// identities as the general path (arm_derivatives.cpp), on the closed form, with every
// intermediate sized at compile time.

#include <Eigen/Core>
#include <array>
#include <limits>

#include "mintime/models/arm_dynamics.hpp"
#include "planar_two_link.hpp"

namespace mintime::models::detail {

/// The general path spends more on run-time-sized vectors, its model data and the dispatch between
/// its kernels than on the arithmetic of a two-joint arm, at every node and midpoint of a BVP
/// solve; this one runs the same operations (its results equal the general
/// path's on the closed form to rounding: its mass solves multiply by L's inverted diagonal)
/// without them. Not for the jerk form.
class PlanarArmDerivatives {
 public:
  PlanarArmDerivatives(const ArmDynamics& model, const PlanarTwoLink& closed_form);

  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f);
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu);
  void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lam, Eigen::VectorXd& f, Eigen::VectorXd& adjoint);
  void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu);
  void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& lam,
                    Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                    Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian);

 private:
  /// Each joint's drive constants, as ArmDynamics and its derivatives compute them.
  struct Drive {
    double rotor_inertia = 0.0;  // added to M's diagonal [kg m^2]
    double gain = 1.0;  // B: torque per unit of the linear variable [N m/N m, /V; N Kt: N m/A]
    double static_damping = 0.0;  // static form: -d tau / d dq [N m s]
    double resistance = 0.0;      // [Ohm]
    double back_emf = 0.0;        // N Ke [V s/rad]
    double inductance = 0.0;      // [H]
    // Current form: d(di/dt)/d dq [A/rad], d(di/dt)/di [1/s], d(di/dt)/du = 1 / L [A/(V s)].
    double rate_by_dq = 0.0, rate_by_current = 0.0, input_rate = 0.0;
  };

  /// The closed form's configuration and the Cholesky factor of M_eff at q, kept while q stays.
  struct MassFactor {
    Eigen::Vector2d q{std::numeric_limits<double>::quiet_NaN(), 0.0};  // NaN: never matches
    PlanarTwoLink::Configuration configuration;
    double i00 = 0.0, i10 = 0.0, i11 = 0.0;  // M_eff(q)^-1
    bool ok = false;
  };

  /// factor_ at q; false when M_eff(q) is not positive definite.
  bool factor_at(const Eigen::Vector2d& q);
  /// b <- M_eff^-1 b with the factor at the last q.
  void solve(double* b) const;
  /// f at (x, u) into f (sized), M_eff factorised at q; false (and NaN accelerations) when the
  /// factorisation fails.
  bool evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f);
  /// f, and A = da/dz (2 x nz) into A_ after evaluate (NaN when the factorisation fails).
  void implicit_jacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f);
  /// The column of z = (x, u) in which joint j's linear variable (u_j, or i_j) sits.
  int linear_index(int j) const { return current_ ? 4 + j : nx_ + j; }

  PlanarTwoLink closed_;
  ArmStateForm form_;
  bool current_;  // voltage_current: the currents are states
  int nx_;        // 4, or 6 with the currents
  std::array<Drive, 2> drive_;
  MassFactor factor_;
  Eigen::Matrix<double, 2, 8> A_;  // da/dz, its first nx + 2 columns in use
  Eigen::Vector2d a_;              // the accelerations at the last evaluate
};

}  // namespace mintime::models::detail
