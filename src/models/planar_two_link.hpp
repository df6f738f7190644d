#pragma once

// Inverse dynamics of a planar two-link arm in closed form, with its first and second
// derivatives, for ArmDerivatives (docs/derivations/planar_two_link.md).

#include <Eigen/Core>
#include <optional>

#include "mintime/models/serial_chain.hpp"

namespace mintime::models::detail {

/// For a chain of two revolute joints whose axes are parallel and point the same way (a planar
/// two-link arm, whatever its frames, joint offsets, link inertias and gravity):
///   ID(q, dq, a) = M(q2) a + h(q2, dq) + g(q),
///   M = [alpha + 2 m, beta + m; beta + m, beta],  m(q2) = P cos q2 + Q sin q2,
///   h = m'(q2) [2 dq1 dq2 + dq2^2; -dq1^2],
///   g = [gamma_1(q1) + gamma_2(q1 + q2); gamma_2(q1 + q2)],  gamma_j(t) = S_j cos t - C_j sin t.
/// The spatial recursions spend 6-D algebra on what is here a few products: for paper 001's arm
/// the costate equations' derivatives are an order of magnitude cheaper this way.
class PlanarTwoLink {
 public:
  /// The closed form of `chain`, or nullopt when the chain is not such an arm. The eight
  /// constants are read off the recursions (M at two configurations, g at three), then the closed
  /// form is compared with the recursions at several states: a chain it does not reproduce to
  /// rounding is also nullopt, never an approximation.
  static std::optional<PlanarTwoLink> identify(const SerialChain& chain);

  /// The trigonometric values at one configuration, shared by the calls below.
  struct Configuration {
    double m = 0.0, dm = 0.0;            // m(q2), m'(q2)
    double gamma1 = 0.0, dgamma1 = 0.0;  // gamma_1(q1) and its derivative
    double gamma2 = 0.0, dgamma2 = 0.0;  // gamma_2(q1 + q2) and its derivative
  };
  Configuration at(const Eigen::Vector2d& q) const;

  Eigen::Matrix2d mass_matrix(const Configuration& c) const;
  /// ID(q, dq, a).
  Eigen::Vector2d inverse_dynamics(const Configuration& c, const Eigen::Vector2d& dq,
                                   const Eigen::Vector2d& a) const;
  /// dID/dq and dID/d dq at (q, dq, a) (dID/da = M).
  void tangent(const Configuration& c, const Eigen::Vector2d& dq, const Eigen::Vector2d& a,
               Eigen::Matrix2d& Dq, Eigen::Matrix2d& Ddq) const;
  /// The Hessian of mu' ID over w = (q, dq, a), 6 x 6 (its a-a block is zero).
  void hessian(const Configuration& c, const Eigen::Vector2d& dq, const Eigen::Vector2d& a,
               const Eigen::Vector2d& mu, Eigen::Matrix<double, 6, 6>& W) const;

 private:
  double alpha_ = 0.0, beta_ = 0.0, P_ = 0.0, Q_ = 0.0;
  double S1_ = 0.0, C1_ = 0.0, S2_ = 0.0, C2_ = 0.0;
  bool gravity_ = false;  // any of S_j, C_j nonzero
};

}  // namespace mintime::models::detail
