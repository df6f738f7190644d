// Rigid-body dynamics: forward dynamics (RNEA + CRBA + Cholesky) and its exact Jacobians by
// forward-mode AD for 2, 3, 6 and 7 joints; the costate Hessian, costate adjoint and input matrix
// of paper 001's jerk-form arm; the Jacobians, costate adjoints (value_and_adjoint) and costate
// Hessians of the current form (what the indirect solver calls per node).
#include <benchmark/benchmark.h>

#include <random>

#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/dynamics_derivatives.hpp"
#include "mintime/models/presets.hpp"

namespace {

using namespace mintime::models;

SerialChain chain_with(int dof) {
  switch (dof) {
    case 2:
      return pedro_two_link_arm().chain;
    case 3:
      return puma600_three_joints(2.25);
    case 6:
      return ur5_like();
    default:
      return panda_like();
  }
}

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (auto& x : v) x = unit(rng);
  return v;
}

void BM_ForwardDynamics(benchmark::State& state) {
  const SerialChain chain = chain_with(static_cast<int>(state.range(0)));
  SerialChainData<double> data(chain);
  const int n = chain.dof();
  const Eigen::VectorXd q = random_vector(n, 1), dq = random_vector(n, 2),
                        tau = random_vector(n, 3);
  for (auto _ : state) benchmark::DoNotOptimize(forward_dynamics(chain, data, q, dq, tau).data());
}
BENCHMARK(BM_ForwardDynamics)->Arg(2)->Arg(3)->Arg(6)->Arg(7);

void BM_InverseDynamics(benchmark::State& state) {
  const SerialChain chain = chain_with(static_cast<int>(state.range(0)));
  SerialChainData<double> data(chain);
  const int n = chain.dof();
  const Eigen::VectorXd q = random_vector(n, 1), dq = random_vector(n, 2),
                        ddq = random_vector(n, 3);
  for (auto _ : state) benchmark::DoNotOptimize(inverse_dynamics(chain, data, q, dq, ddq).data());
}
BENCHMARK(BM_InverseDynamics)->Arg(2)->Arg(3)->Arg(6)->Arg(7);

/// Jacobian of x' = f(x, tau), x = (q, dq), with a given derivative engine.
template <class Engine>
void jacobian_benchmark(benchmark::State& state) {
  const SerialChain chain = chain_with(static_cast<int>(state.range(0)));
  Engine derivatives(ArmDynamics(chain, {}, ArmStateForm::torque));
  const int n = chain.dof();
  const Eigen::VectorXd x = random_vector(2 * n, 4), u = random_vector(n, 5);
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  for (auto _ : state) {
    derivatives.jacobians(x, u, f, fx, fu);
    benchmark::DoNotOptimize(fx.data());
  }
}

// ArmDerivatives: implicit-function identity with the analytic tangent recursion of Newton-Euler.
void BM_ForwardDynamicsJacobian(benchmark::State& state) {
  jacobian_benchmark<ArmDerivatives>(state);
}
BENCHMARK(BM_ForwardDynamicsJacobian)
    ->Arg(2)
    ->Arg(3)
    ->Arg(6)
    ->Arg(7)
    ->Unit(benchmark::kMicrosecond);

// Forward-mode AD of the whole of f (the generic engine for user dynamics).
void BM_ForwardDynamicsJacobianWholeAD(benchmark::State& state) {
  jacobian_benchmark<DynamicsDerivatives<ArmDynamicsTpl>>(state);
}
BENCHMARK(BM_ForwardDynamicsJacobianWholeAD)->Arg(2)->Arg(6)->Unit(benchmark::kMicrosecond);

ArmDynamics pedro(ArmStateForm form) {
  const auto arm = pedro_two_link_arm();
  return ArmDynamics(arm.chain, arm.motors, form, true);
}

void BM_PedroJerkDynamics(benchmark::State& state) {
  const ArmDynamics model = pedro(ArmStateForm::voltage_jerk);
  ArmDynamics::Data data(model);
  const Eigen::VectorXd x = random_vector(6, 6), u = random_vector(2, 7);
  Eigen::VectorXd dx(6);
  for (auto _ : state) {
    model.dynamics(data, x, u, dx);
    benchmark::DoNotOptimize(dx.data());
  }
}
BENCHMARK(BM_PedroJerkDynamics);

void BM_PedroJerkJacobian(benchmark::State& state) {
  ArmDerivatives derivatives(pedro(ArmStateForm::voltage_jerk));
  const Eigen::VectorXd x = random_vector(6, 6), u = random_vector(2, 7);
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  for (auto _ : state) {
    derivatives.jacobians(x, u, f, fx, fu);
    benchmark::DoNotOptimize(fx.data());
  }
}
BENCHMARK(BM_PedroJerkJacobian)->Unit(benchmark::kMicrosecond);

void BM_PedroJerkLagrangianHessian(benchmark::State& state) {
  ArmDerivatives derivatives(pedro(ArmStateForm::voltage_jerk));
  const Eigen::VectorXd x = random_vector(6, 6), u = random_vector(2, 7), lam = random_vector(6, 8);
  Eigen::VectorXd g;
  Eigen::MatrixXd H;
  for (auto _ : state) {
    derivatives.lagrangian_hessian(x, u, lam, g, H);
    benchmark::DoNotOptimize(H.data());
  }
}
BENCHMARK(BM_PedroJerkLagrangianHessian)->Unit(benchmark::kMicrosecond);

void BM_PedroJerkValueAndAdjoint(benchmark::State& state) {
  ArmDerivatives derivatives(pedro(ArmStateForm::voltage_jerk));
  const Eigen::VectorXd x = random_vector(6, 6), u = random_vector(2, 7), lam = random_vector(6, 8);
  Eigen::VectorXd f, adjoint;
  for (auto _ : state) {
    derivatives.value_and_adjoint(x, u, lam, f, adjoint);
    benchmark::DoNotOptimize(f.data());
    benchmark::DoNotOptimize(adjoint.data());
  }
}
BENCHMARK(BM_PedroJerkValueAndAdjoint)->Unit(benchmark::kMicrosecond);

void BM_PedroJerkInputMatrix(benchmark::State& state) {
  ArmDerivatives derivatives(pedro(ArmStateForm::voltage_jerk));
  const Eigen::VectorXd x = random_vector(6, 6);
  Eigen::MatrixXd fu;
  for (auto _ : state) {
    derivatives.input_matrix(x, fu);
    benchmark::DoNotOptimize(fu.data());
  }
}
BENCHMARK(BM_PedroJerkInputMatrix)->Unit(benchmark::kMicrosecond);

/// The arm of paper 001 in the current form (what the indirect solver calls) or, with a dof
/// argument other than 2, a DC-motor chain of that size in the same form.
ArmDynamics current_form_arm(int dof) {
  if (dof == 2) return pedro(ArmStateForm::voltage_current);
  const SerialChain chain = chain_with(dof);
  const auto motor = pedro_two_link_arm().motors.front();
  return ArmDynamics(chain, std::vector<DcMotor>(dof, motor), ArmStateForm::voltage_current, true);
}

/// ArmDerivatives of current_form_arm(range(0)); range(1) = 1 keeps the spatial recursions where
/// the closed form of a planar two-link arm would apply (the label says which ran).
ArmDerivatives current_form_derivatives(benchmark::State& state) {
  ArmDerivatives out(
      current_form_arm(static_cast<int>(state.range(0))),
      state.range(1) ? ArmDerivatives::Kernel::recursive : ArmDerivatives::Kernel::automatic);
  state.SetLabel(out.closed_form() ? "closed form" : "recursions");
  return out;
}

void BM_CurrentFormJacobians(benchmark::State& state) {
  ArmDerivatives derivatives = current_form_derivatives(state);
  const int nx = derivatives.state_dim(), nu = derivatives.control_dim();
  const Eigen::VectorXd x = random_vector(nx, 6), u = random_vector(nu, 7);
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  for (auto _ : state) {
    derivatives.jacobians(x, u, f, fx, fu);
    benchmark::DoNotOptimize(fx.data());
    benchmark::DoNotOptimize(fu.data());
  }
}
BENCHMARK(BM_CurrentFormJacobians)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({6, 0})
    ->Unit(benchmark::kMicrosecond);

void BM_CurrentFormValueAndAdjoint(benchmark::State& state) {
  ArmDerivatives derivatives = current_form_derivatives(state);
  const int nx = derivatives.state_dim(), nu = derivatives.control_dim();
  const Eigen::VectorXd x = random_vector(nx, 6), u = random_vector(nu, 7),
                        lam = random_vector(nx, 8);
  Eigen::VectorXd f, adjoint;
  for (auto _ : state) {
    derivatives.value_and_adjoint(x, u, lam, f, adjoint);
    benchmark::DoNotOptimize(f.data());
    benchmark::DoNotOptimize(adjoint.data());
  }
}
BENCHMARK(BM_CurrentFormValueAndAdjoint)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({6, 0})
    ->Unit(benchmark::kMicrosecond);

void BM_CurrentFormSecondOrder(benchmark::State& state) {
  ArmDerivatives derivatives = current_form_derivatives(state);
  const int nx = derivatives.state_dim(), nu = derivatives.control_dim();
  const Eigen::VectorXd x = random_vector(nx, 6), u = random_vector(nu, 7),
                        lam = random_vector(nx, 8);
  Eigen::VectorXd f, g;
  Eigen::MatrixXd fx, fu, H;
  for (auto _ : state) {
    derivatives.second_order(x, u, lam, f, fx, fu, g, H);
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(H.data());
  }
}
BENCHMARK(BM_CurrentFormSecondOrder)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({6, 0})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
