#pragma once

#include <Eigen/Core>
#include <functional>

namespace mintime::bvp {

using ConstVectorRef = const Eigen::Ref<const Eigen::VectorXd>&;

/// df/dlambda at fixed (t, y, p) for a scalar lambda a problem depends on (written into g).
using RhsDerivative = std::function<void(double t, ConstVectorRef y, ConstVectorRef p,
                                         Eigen::Ref<Eigen::VectorXd> g)>;
/// d bc / d lambda at fixed (ya, yb, p).
using BoundaryDerivative = std::function<void(ConstVectorRef ya, ConstVectorRef yb,
                                              ConstVectorRef p, Eigen::Ref<Eigen::VectorXd> d)>;

/// A two-point boundary value problem with unknown parameters:
///   dy/dt = f(t, y, p) on [a, b],   bc(y(a), y(b), p) = 0  (state_dim + parameter_dim equations).
/// Problem-agnostic: free final time enters by scaling time to [0, 1] (dy/ds = T f) with T a
/// parameter. Jacobians are analytic (the caller's; use AD to write them).
struct BvpProblem {
  int state_dim = 0;
  int parameter_dim = 0;
  /// f(t, y, p) written into `f` (sized state_dim).
  std::function<void(double t, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Eigen::VectorXd> f)>
      rhs;
  /// df/dy (state_dim square) and df/dp (state_dim x parameter_dim).
  std::function<void(double t, ConstVectorRef y, ConstVectorRef p,
                     Eigen::Ref<Eigen::MatrixXd> df_dy, Eigen::Ref<Eigen::MatrixXd> df_dp)>
      rhs_jacobian;
  /// rhs_jacobian writes every entry of df_dy and df_dp: the solver then hands it its buffers
  /// as they are instead of zeroed (a dense PMP Jacobian at every node and midpoint).
  bool rhs_jacobian_writes_all = false;
  /// bc(ya, yb, p) written into `residual` (state_dim + parameter_dim).
  std::function<void(ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef p,
                     Eigen::Ref<Eigen::VectorXd> residual)>
      boundary;
  /// d bc / d ya, d bc / d yb, d bc / d p.
  std::function<void(ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef p,
                     Eigen::Ref<Eigen::MatrixXd> d_ya, Eigen::Ref<Eigen::MatrixXd> d_yb,
                     Eigen::Ref<Eigen::MatrixXd> d_p)>
      boundary_jacobian;
  /// Optional: g(t, y, p), switching_dim components whose sign changes mark where f is not smooth
  /// in t (a saturated control reaching or leaving its bound). Refinement then puts a node at each
  /// sign change inside an interval that fails the tolerance: the collocation error of an interval
  /// holding a kink decays only like h^2, so halving it takes pass after pass.
  int switching_dim = 0;
  std::function<void(double t, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Eigen::VectorXd> g)>
      switching;

  /// Throws InvalidArgument for non-positive sizes, missing functions, or switching_dim > 0
  /// without a switching function.
  void validate() const;
};

}  // namespace mintime::bvp
