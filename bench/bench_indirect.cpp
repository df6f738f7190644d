// Paper 001's whole energy-perturbation continuation (eps 10 -> 0.002, +-12 V, rest to rest
// (0, 0) -> (45, 60) deg) on one core, at three collocation tolerances (steps before eps_end at
// the default intermediate tolerance 1e-2); counters report the final mesh, the continuation
// attempts, the Newton iterations of the last BVP and the model evaluations of the whole run.
// Also a continuation that crosses folds in T (a harmonic oscillator), the cost of one Newton
// iteration on paper 001's BVP against the mesh size, and the two PMP evaluations the
// continuation repeats at every node and midpoint (its rhs and rhs Jacobian).
#include <benchmark/benchmark.h>

#include <cmath>

#include <algorithm>
#include <string>

#include "mintime/indirect/pmp_boundary_value_problem.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "support/double_integrator_dynamics.hpp"
#include "support/pedro_move.hpp"

namespace {

using namespace mintime;

/// Counts the calls that cost: f with fx' lam or its Jacobians (the right-hand side) and with the
/// Hessian of lam' f (the collocation Jacobian).
class CountingDynamics final : public ocp::DifferentiableDynamics {
 public:
  explicit CountingDynamics(ocp::DifferentiableDynamics& inner) : inner_(inner) {}
  long first_order = 0, second_order_calls = 0;

  int state_dim() const override { return inner_.state_dim(); }
  int control_dim() const override { return inner_.control_dim(); }
  void value(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f) override {
    inner_.value(x, u, f);
  }
  void jacobians(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& f,
                 Eigen::MatrixXd& fx, Eigen::MatrixXd& fu) override {
    ++first_order;
    inner_.jacobians(x, u, f, fx, fu);
  }
  void value_and_adjoint(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& lam, Eigen::VectorXd& f,
                         Eigen::VectorXd& adjoint) override {
    ++first_order;
    inner_.value_and_adjoint(x, u, lam, f, adjoint);
  }
  void lagrangian_hessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& lam, Eigen::VectorXd& g,
                          Eigen::MatrixXd& H) override {
    inner_.lagrangian_hessian(x, u, lam, g, H);
  }
  void input_matrix(const Eigen::VectorXd& x, Eigen::MatrixXd& fu) override {
    inner_.input_matrix(x, fu);
  }
  void second_order(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& lam,
                    Eigen::VectorXd& f, Eigen::MatrixXd& fx, Eigen::MatrixXd& fu,
                    Eigen::VectorXd& g, Eigen::MatrixXd& H) override {
    ++second_order_calls;
    inner_.second_order(x, u, lam, f, fx, fu, g, H);
  }

 private:
  ocp::DifferentiableDynamics& inner_;
};

void BM_PedroContinuation(benchmark::State& state) {
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  auto model = testing::pedro_dynamics();
  CountingDynamics dynamics(model);
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  indirect::ContinuationOptions options;
  options.final_time_guess = 2.0;
  options.collocation.tolerance = tolerance;
  indirect::IndirectSolution s;
  long runs = 0;
  for (auto _ : state) {
    s = indirect::solve_time_energy(dynamics, problem, options);
    ++runs;
    // A pointer, not the double: benchmark 1.7's DoNotOptimize(T&) may clobber a double lvalue.
    benchmark::DoNotOptimize(s.states.data());
  }
  if (s.status != Status::success) state.SkipWithError(s.message.c_str());
  state.counters["T_s"] = benchmark::Counter(s.final_time);
  state.counters["nodes"] = static_cast<double>(s.bvp.mesh.size());
  state.counters["attempts"] = static_cast<double>(s.log.size());
  state.counters["newton_last_bvp"] = s.bvp.newton_iterations;
  state.counters["rhs_evals"] = static_cast<double>(dynamics.first_order) / runs;
  state.counters["hessian_evals"] = static_cast<double>(dynamics.second_order_calls) / runs;
}
// Arg: -log10 of the collocation tolerance.
BENCHMARK(BM_PedroContinuation)
    ->Arg(3)
    ->Arg(4)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

/// The harmonic oscillator x'' = -4 x + u, |u| <= 1, from (3, 1) to rest (eps 10 -> 1e-3,
/// tolerance 1e-6): its branch of extremals folds at each added half period of saturation, and
/// the continuation crosses the folds in T. Counters: T, the folds' fixed-time BVPs, final mesh.
void BM_OscillatorAcrossFolds(benchmark::State& state) {
  testing::DoubleIntegratorDynamics dynamics(0.0, 4.0);
  const ocp::TimeEnergyProblem problem{Eigen::Vector2d(3, 1),
                                       Eigen::Vector2d(0, 0),
                                       Eigen::VectorXd::Constant(1, -1.0),
                                       Eigen::VectorXd::Constant(1, 1.0),
                                       {}};
  indirect::ContinuationOptions options;
  options.eps_start = 10.0;
  options.eps_end = 1e-3;
  options.collocation.tolerance = 1e-6;
  indirect::IndirectSolution s;
  for (auto _ : state) {
    s = indirect::solve_time_energy(dynamics, problem, options);
    benchmark::DoNotOptimize(s.states.data());
  }
  if (s.status != Status::success) state.SkipWithError(s.message.c_str());
  state.counters["T_s"] = benchmark::Counter(s.final_time);
  state.counters["nodes"] = static_cast<double>(s.bvp.mesh.size());
  state.counters["fold_bvps"] = static_cast<double>(
      std::count_if(s.log.begin(), s.log.end(), [](const indirect::ContinuationStep& step) {
        return step.message.find("across a fold in T") != std::string::npos;
      }));
}
BENCHMARK(BM_OscillatorAcrossFolds)->Unit(benchmark::kMillisecond)->Iterations(3);

/// The cost of one Newton iteration on paper 001's PMP BVP (12 states, T) against the mesh:
/// paper 001's solution at eps = 0.002 interpolated onto m equally spaced nodes, then what an
/// iteration does there, once: the residuals, the rhs Jacobians at the nodes and midpoints, the
/// block LU of the Newton matrix and one solve (solution_derivative, which adds one evaluation of
/// d rhs / d log eps a node). Linear in m: the complexity fit reports the slope and its RMS.
void BM_PedroNewtonIteration(benchmark::State& state) {
  static const indirect::IndirectSolution solved = [] {
    auto dynamics = testing::pedro_dynamics();
    indirect::ContinuationOptions options;
    options.final_time_guess = 2.0;
    options.collocation.tolerance = 1e-4;
    return indirect::solve_time_energy(dynamics, testing::pedro_move(), options);
  }();
  if (solved.status != Status::success) {
    state.SkipWithError(solved.message.c_str());
    return;
  }
  const int nodes = static_cast<int>(state.range(0));
  auto dynamics = testing::pedro_dynamics();
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  const bvp::BvpProblem P = indirect::pmp_boundary_value_problem(dynamics, problem, solved.eps);
  const auto [rhs, bc] = indirect::pmp_log_eps_derivative(dynamics, problem, solved.eps);
  const Trajectory cubic = solved.bvp.trajectory();
  bvp::BvpSolution at;
  at.p = solved.bvp.p;
  at.mesh.resize(nodes);
  at.y.resize(solved.bvp.y.rows(), nodes);
  for (int i = 0; i < nodes; ++i) {
    at.mesh[i] = static_cast<double>(i) / (nodes - 1);
    at.y.col(i) = cubic.state(at.mesh[i]);
  }
  bvp::SolutionDerivative d;
  for (auto _ : state) {
    d = bvp::solution_derivative(P, at, rhs, bc);
    benchmark::DoNotOptimize(d.dy.data());
  }
  if (d.status != Status::success) state.SkipWithError("the Newton matrix is singular");
  state.SetComplexityN(nodes);
  state.counters["time_per_node"] = benchmark::Counter(
      nodes, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PedroNewtonIteration)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(3000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

/// A point of paper 001's continuation near eps_end: one control free, one saturated.
struct PedroPmpPoint {
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics = testing::pedro_dynamics();
  bvp::BvpProblem P = indirect::pmp_boundary_value_problem(dynamics, testing::pedro_move(), 0.01);
  Eigen::VectorXd y =
      (Eigen::VectorXd(12) << 0.3, 0.5, 1.2, -0.8, 4.0, -2.0, 0.2, -0.1, 0.05, 0.02, 3e-4, -0.3)
          .finished();
  Eigen::VectorXd p = Eigen::VectorXd::Constant(1, 0.87);
};

void BM_PedroPmpRhs(benchmark::State& state) {
  PedroPmpPoint point;
  Eigen::VectorXd dy(12);
  for (auto _ : state) {
    point.P.rhs(0.5, point.y, point.p, dy);
    benchmark::DoNotOptimize(dy.data());
  }
}
BENCHMARK(BM_PedroPmpRhs);

void BM_PedroPmpJacobian(benchmark::State& state) {
  PedroPmpPoint point;
  Eigen::MatrixXd J(12, 12), Jp(12, 1);
  for (auto _ : state) {
    J.setZero();  // as the collocation solver hands it over
    Jp.setZero();
    point.P.rhs_jacobian(0.5, point.y, point.p, J, Jp);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_PedroPmpJacobian);

}  // namespace
