#include "continuation_support.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mintime/core/error.hpp"
#include "pmp_point.hpp"

namespace mintime::indirect::detail {

ode::DenseIntegrator motion_under(ocp::DifferentiableDynamics& dynamics, const Eigen::VectorXd& u,
                                  const Eigen::VectorXd& x0) {
  const int n = dynamics.state_dim();
  ode::IntegratorOptions options;
  options.max_steps = kMotionSteps;
  ode::DenseIntegrator motion(
      [&dynamics, u, x = Eigen::VectorXd(n), f = Eigen::VectorXd(n)](
          double, const Eigen::Ref<const Eigen::VectorXd>& state,
          Eigen::Ref<Eigen::VectorXd> rate) mutable {
        x = state;
        dynamics.value(x, u, f);
        rate = f;
      },
      n, options);
  motion.initialize(0.0, x0);
  return motion;
}

std::string weights_text(const Eigen::VectorXd& w) {
  std::ostringstream text;
  text.precision(3);
  text << '[';
  for (Eigen::Index j = 0; j < w.size(); ++j) text << (j ? ", " : "") << w[j];
  text << ']';
  return text.str();
}

void validate_minimum_energy(ocp::DifferentiableDynamics& dynamics,
                             const ocp::TimeEnergyProblem& problem, double final_time,
                             const std::string& who) {
  problem.validate(dynamics.state_dim(), dynamics.control_dim());
  check::positive(who + " final_time [s]", final_time);
  if (problem.has_fuel())
    throw InvalidArgument(who +
                          ": minimises int u'Wu / 2; the problem's fuel_weights would add int F "
                          "|u| (clear them, or use solve_time_energy for a time-fuel cost)");
}

void validate_step_options(const ContinuationOptions& options) {
  if (options.max_steps < 1) throw InvalidArgument("ContinuationOptions.max_steps: expected >= 1");
  if (options.initial_nodes < 3)
    throw InvalidArgument("ContinuationOptions.initial_nodes: expected >= 3");
  if (!(options.step_mesh_growth >= 1.0) || options.step_mesh_slack < 0)
    throw InvalidArgument(
        "ContinuationOptions: expected step_mesh_growth >= 1 and step_mesh_slack >= 0");
}

void validate_continuation(const ContinuationOptions& options) {
  check::positive("ContinuationOptions.eps_start", options.eps_start);
  check::positive("ContinuationOptions.eps_end", options.eps_end);
  if (!(options.first_factor > 0.0 && options.first_factor < 1.0) ||
      !(options.min_factor > 0.0 && options.min_factor <= options.first_factor) ||
      !(options.max_factor < 1.0 && options.max_factor >= options.first_factor))
    throw InvalidArgument(
        "ContinuationOptions: expected 0 < min_factor <= first_factor <= max_factor < 1");
  check::positive("ContinuationOptions.final_time_guess [s]", options.final_time_guess);
  if (options.final_time_search < 0 || options.final_time_search > 100)
    throw InvalidArgument("ContinuationOptions.final_time_search: expected 0 ... 100");
  validate_step_options(options);
}

void fill_from_bvp(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                   IndirectSolution& out) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  PmpPoint point(dynamics, problem, out.eps);
  const int m = static_cast<int>(out.bvp.mesh.size());
  out.time.resize(m);
  out.states = out.bvp.y.topRows(nx);
  out.costates = out.bvp.y.bottomRows(nx);
  out.controls.resize(nu, m);
  out.switching.resize(nu, m);
  for (int i = 0; i < m; ++i) {
    out.time[i] = out.final_time * out.bvp.mesh[i];
    point.evaluate(out.states.col(i), out.costates.col(i));
    out.controls.col(i) = point.law.u;
    out.switching.col(i) = point.sigma;
  }
}

bvp::CollocationOptions collocation_at(const ContinuationOptions& options, bool last) {
  bvp::CollocationOptions c = options.collocation;
  if (!last) c.tolerance = std::max(c.tolerance, options.intermediate_tolerance);
  return c;
}

bool accepted(const bvp::BvpSolution& s) {
  return s.status == Status::success && s.p.size() == 1 && s.p[0] > 0.0;
}

Status failure_status(const bvp::BvpSolution& s) {
  return s.status == Status::success ? Status::not_converged : s.status;
}

ContinuationStep step_of(double eps, const bvp::BvpSolution& s) {
  return {eps,
          accepted(s),
          s.p.size() ? s.p[0] : 0.0,
          static_cast<int>(s.mesh.size()),
          s.max_rms_residual,
          s.message + (s.status == Status::success && !accepted(s) ? " (T <= 0)" : ""),
          false,
          s.newton_iterations,
          s.jacobian_evaluations,
          s.seconds};
}

bool trivial_transfer(const ocp::TimeEnergyProblem& problem, IndirectSolution& out) {
  if (!problem.reached_at_start()) return false;
  out.status = Status::success;
  out.message = "the target equals the start: T = 0";
  return true;
}

double end_hamiltonian(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                       double eps, const Eigen::MatrixXd& y) {
  const int nx = dynamics.state_dim();
  PmpPoint end(dynamics, problem, eps);
  const Eigen::VectorXd x1 = y.col(y.cols() - 1).head(nx), lam1 = y.col(y.cols() - 1).tail(nx);
  end.evaluate(x1, lam1);
  return ocp::hamiltonian(end.cost, end.law.u, lam1, end.f);
}

FreeTimeStart scaled_start(ocp::DifferentiableDynamics& dynamics,
                           const ocp::TimeEnergyProblem& problem, double eps, double T,
                           const bvp::BvpSolution& s) {
  const int nx = dynamics.state_dim();
  const double h0 = end_hamiltonian(dynamics, problem, eps, s.y) - problem.time_weight;
  const double k = -problem.time_weight / h0;
  FreeTimeStart start{0.0, T, s.mesh, s.y};
  if (h0 < 0.0 && k < 1e6) {
    start.eps = k * eps;
    start.y.bottomRows(nx) *= k;
    start.scaled = true;
  }
  return start;
}

double node_budget_growth(const ContinuationOptions& options, bool same_tolerance) {
  return same_tolerance ? std::sqrt(options.step_mesh_growth) : options.step_mesh_growth;
}

bool cap_step_mesh(const ContinuationOptions& options, std::size_t mesh_size,
                   bvp::CollocationOptions& collocation, bool same_tolerance) {
  const double budget =
      node_budget_growth(options, same_tolerance) * static_cast<double>(mesh_size) +
      options.step_mesh_slack;
  if (!(budget < collocation.max_nodes)) return false;
  collocation.max_nodes = static_cast<int>(budget);
  return true;
}

}  // namespace mintime::indirect::detail
