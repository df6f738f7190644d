#include "mintime/indirect/pmp_boundary_value_problem.hpp"

#include <memory>
#include <vector>

#include "mintime/core/error.hpp"
#include "pmp_jacobian.hpp"
#include "pmp_point.hpp"

namespace mintime::indirect {

using detail::PmpPoint;

bvp::BvpProblem pmp_boundary_value_problem(ocp::DifferentiableDynamics& dynamics,
                                           const ocp::TimeEnergyProblem& problem, double eps,
                                           double fixed_time, double end_hamiltonian) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  problem.validate(nx, nu);
  check::positive("eps (energy perturbation)", eps);
  auto point = std::make_shared<PmpPoint>(dynamics, problem, eps);
  check::non_negative("fixed_time [s]", fixed_time);
  const bool free_time = fixed_time == 0.0;
  bvp::BvpProblem P;
  P.state_dim = 2 * nx;
  P.parameter_dim = free_time ? 1 : 0;
  const auto final_time = [free_time, fixed_time](bvp::ConstVectorRef p) {
    return free_time ? p[0] : fixed_time;
  };
  P.rhs = [point, nx, final_time](double, bvp::ConstVectorRef y, bvp::ConstVectorRef p,
                                  Eigen::Ref<Eigen::VectorXd> dy) {
    point->split(y);
    point->evaluate(point->x, point->lam);
    const double T = final_time(p);
    dy.head(nx) = T * point->f;
    dy.tail(nx) = -T * point->adjoint;
  };
  P.rhs_jacobian = [point, nx, final_time, free_time, jacobian = detail::PmpJacobian(nx)](
                       double, bvp::ConstVectorRef y, bvp::ConstVectorRef p,
                       Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::MatrixXd> Jp) {
    point->split(y);
    point->evaluate(point->x, point->lam, true);
    jacobian(final_time(p), point->fx, point->fu, point->H, point->law.du_dsigma, J);
    if (free_time) {
      Jp.col(0).head(nx) = point->f;
      Jp.col(0).tail(nx) = -point->adjoint;
    }
  };
  // Every entry of J (all four blocks) and of Jp (f and -fx' lam) is written above.
  P.rhs_jacobian_writes_all = true;
  // The unclamped minimiser minus each bound, and with a fuel term sigma -+ F at the edges of
  // its dead zone: u* has a kink where one of them changes sign.
  const bool fuel = problem.has_fuel();
  P.switching_dim = (fuel ? 4 : 2) * nu;
  P.switching = [point, nx, nu, fuel](double, bvp::ConstVectorRef y, bvp::ConstVectorRef,
                                      Eigen::Ref<Eigen::VectorXd> g) {
    point->split(y);
    point->switching_at(point->x, point->lam);
    const ocp::RunningCost& c = point->cost;
    for (int j = 0; j < nu; ++j) {
      const double free = c.unclamped_minimiser(point->sigma[j], j);
      g[j] = free - c.lower[j];
      g[nu + j] = free - c.upper[j];
      if (fuel) {  // constant where F_j = 0: no dead zone, no kink
        g[2 * nu + j] = c.fuel[j] > 0.0 ? point->sigma[j] - c.fuel[j] : 1.0;
        g[3 * nu + j] = c.fuel[j] > 0.0 ? point->sigma[j] + c.fuel[j] : 1.0;
      }
    }
  };
  const Eigen::VectorXd x0 = problem.initial_state, xf = problem.final_state;
  // Row i at each end: x_i minus its value where component i is fixed, lam_i where it is free
  // (transversality); as the index of y it constrains.
  std::vector<int> start_index(nx), end_index(nx);
  for (int i = 0; i < nx; ++i) {
    start_index[i] = problem.initial_is_free(i) ? nx + i : i;
    end_index[i] = problem.final_is_free(i) ? nx + i : i;
  }
  check::finite("end_hamiltonian", end_hamiltonian);
  P.boundary = [point, nx, x0, xf, start_index, end_index, free_time, end_hamiltonian](
                   bvp::ConstVectorRef ya, bvp::ConstVectorRef yb, bvp::ConstVectorRef,
                   Eigen::Ref<Eigen::VectorXd> r) {
    for (int i = 0; i < nx; ++i) {
      r[i] = start_index[i] == i ? ya[i] - x0[i] : ya[start_index[i]];
      r[nx + i] = end_index[i] == i ? yb[i] - xf[i] : yb[end_index[i]];
    }
    if (!free_time) return;
    const Eigen::VectorXd x = yb.head(nx), lam = yb.tail(nx);
    point->evaluate(x, lam);
    r[2 * nx] = ocp::hamiltonian(point->cost, point->law.u, lam, point->f) - end_hamiltonian;
  };
  P.boundary_jacobian = [point, nx, start_index, end_index, free_time](
                            bvp::ConstVectorRef, bvp::ConstVectorRef yb, bvp::ConstVectorRef,
                            Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::MatrixXd> B,
                            Eigen::Ref<Eigen::MatrixXd> Bp) {
    A.setZero();
    B.setZero();
    Bp.setZero();
    for (int i = 0; i < nx; ++i) {
      A(i, start_index[i]) = 1.0;
      B(nx + i, end_index[i]) = 1.0;
    }
    if (!free_time) return;
    const Eigen::VectorXd x = yb.head(nx), lam = yb.tail(nx);
    point->evaluate(x, lam);
    // Envelope theorem: dH/du = 0 (or u saturated and fixed) at the minimiser.
    B.row(2 * nx).head(nx) = point->adjoint.transpose();
    B.row(2 * nx).tail(nx) = point->f.transpose();
  };
  return P;
}

/// d/d(log eps) of the PMP right-hand side and boundary conditions at fixed (y, T), for the
/// tangent predictor: u* = clamp(-sigma / (eps W)) moves by du = -u on its free components, and
/// f and fx' lam are affine in u, so one more evaluation at u + du gives their change exactly; H(1)
/// changes by eps u'Wu / 2 (the envelope theorem).
std::pair<bvp::RhsDerivative, bvp::BoundaryDerivative> pmp_log_eps_derivative(
    ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem, double eps) {
  const int nx = dynamics.state_dim();
  auto point = std::make_shared<PmpPoint>(dynamics, problem, eps);
  auto moved = std::make_shared<std::pair<Eigen::VectorXd, Eigen::VectorXd>>();  // f, fx' lam
  bvp::RhsDerivative rhs = [point, moved, nx](double, bvp::ConstVectorRef y, bvp::ConstVectorRef p,
                                              Eigen::Ref<Eigen::VectorXd> g) {
    point->split(y);
    point->evaluate(point->x, point->lam);
    const Eigen::VectorXd du =
        (point->law.du_dsigma.array() != 0.0).select(-point->law.u, 0.0 * point->law.u);
    if (!(du.array() != 0.0).any()) {
      g.setZero();
      return;
    }
    point->dyn.value_and_adjoint(point->x, point->law.u + du, point->lam, moved->first,
                                 moved->second);
    g.head(nx) = p[0] * (moved->first - point->f);
    g.tail(nx) = -p[0] * (moved->second - point->adjoint);
  };
  bvp::BoundaryDerivative bc = [point, nx](bvp::ConstVectorRef, bvp::ConstVectorRef yb,
                                           bvp::ConstVectorRef, Eigen::Ref<Eigen::VectorXd> d) {
    d.setZero();
    const Eigen::VectorXd x = yb.head(nx), lam = yb.tail(nx);
    point->evaluate(x, lam);
    const ocp::RunningCost& c = point->cost;
    d[2 * nx] = 0.5 * c.eps * point->law.u.dot(c.W.cwiseProduct(point->law.u));
  };
  return {rhs, bc};
}

}  // namespace mintime::indirect
