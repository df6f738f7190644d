#include "fixed_time_start.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "continuation_support.hpp"
#include "fixed_time_homotopies.hpp"
#include "mintime/core/error.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::indirect::detail {

namespace {

/// The control u (clamped into the box) that best fits x' = a(x) + B(x) u to `rate` at x, and
/// the factorised B'B; empty when B'B is singular (no control reaches some rate direction).
struct BestFit {
  Eigen::VectorXd u;
  Eigen::MatrixXd B;
  Eigen::LDLT<Eigen::MatrixXd> normal;
};
std::optional<BestFit> best_fit_control(ocp::DifferentiableDynamics& dynamics,
                                        const ocp::TimeEnergyProblem& problem,
                                        const Eigen::VectorXd& x, const Eigen::VectorXd& rate) {
  const int nu = dynamics.control_dim();
  Eigen::VectorXd a;
  Eigen::MatrixXd fx;
  BestFit fit;
  dynamics.jacobians(x, Eigen::VectorXd::Zero(nu), a, fx, fit.B);
  fit.normal.compute(fit.B.transpose() * fit.B);
  if (fit.normal.info() != Eigen::Success || !(fit.normal.rcond() > 1e-12)) return std::nullopt;
  fit.u = fit.normal.solve(fit.B.transpose() * (rate - a));
  if (!fit.u.allFinite()) return std::nullopt;
  fit.u = fit.u.cwiseMax(problem.control_lower).cwiseMin(problem.control_upper);
  return fit;
}

}  // namespace

Eigen::VectorXd fitting_costates(ocp::DifferentiableDynamics& dynamics,
                                 const ocp::TimeEnergyProblem& problem, double eps,
                                 const Eigen::VectorXd& x, const Eigen::VectorXd& rate) {
  const std::optional<BestFit> fit = best_fit_control(dynamics, problem, x, rate);
  if (!fit) return Eigen::VectorXd::Zero(x.size());
  const Eigen::VectorXd sigma =
      -eps * problem.weight_vector(dynamics.control_dim()).cwiseProduct(fit->u);
  const Eigen::VectorXd lam = fit->B * fit->normal.solve(sigma);
  return lam.allFinite() ? lam : Eigen::VectorXd::Zero(x.size());
}

void fixed_time_start_guess(ocp::DifferentiableDynamics& dynamics,
                            const ocp::TimeEnergyProblem& problem,
                            const ContinuationOptions& options, double eps, double T, bool use_path,
                            std::vector<double>& mesh, Eigen::MatrixXd& y) {
  const int nx = dynamics.state_dim(), m = options.initial_nodes;
  mesh.resize(m);
  y.setZero(2 * nx, m);
  const Eigen::VectorXd move = problem.final_state - problem.initial_state;
  Eigen::VectorXd x, rate = move / T;
  for (int i = 0; i < m; ++i) {
    mesh[i] = static_cast<double>(i) / (m - 1);
    if (use_path) {
      options.guess_path(mesh[i], T, x, rate);
      if (x.size() != nx || rate.size() != nx || !x.allFinite() || !rate.allFinite())
        throw InvalidArgument("ContinuationOptions.guess_path: expected finite x and rate with " +
                              std::to_string(nx) + " entries");
    } else {
      x = problem.initial_state + mesh[i] * move;
    }
    y.col(i).head(nx) = x;
    y.col(i).tail(nx) = fitting_costates(dynamics, problem, eps, x, rate);
  }
}

ContinuationStep fixed_time_step(double eps, double T, const bvp::BvpSolution& s,
                                 const std::string& message) {
  return {eps,
          s.status == Status::success,
          T,
          static_cast<int>(s.mesh.size()),
          s.max_rms_residual,
          message,
          true,
          s.newton_iterations,
          s.jacobian_evaluations,
          s.seconds};
}

bvp::BvpSolution solve_fixed_time(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, double eps, double T,
                                  std::vector<double> mesh, Eigen::MatrixXd y,
                                  const bvp::CollocationOptions& collocation) {
  if (problem.has_fuel()) {
    ocp::TimeEnergyProblem smooth = problem;
    smooth.fuel_weights.resize(0);
    bvp::BvpSolution first =
        bvp::solve_bvp(pmp_boundary_value_problem(dynamics, smooth, eps, T), std::move(mesh),
                       std::move(y), Eigen::VectorXd(0), collocation);
    if (first.status != Status::success) return first;
    bvp::BvpSolution s =
        bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, eps, T), std::move(first.mesh),
                       std::move(first.y), Eigen::VectorXd(0), collocation);
    // The work of both solves, as one attempt's.
    s.newton_iterations += first.newton_iterations;
    s.jacobian_evaluations += first.jacobian_evaluations;
    s.chord_steps += first.chord_steps;
    s.seconds += first.seconds;
    return s;
  }
  return bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, eps, T), std::move(mesh),
                        std::move(y), Eigen::VectorXd(0), collocation);
}

bool holding_motion(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                    const ContinuationOptions& options, double eps, double T,
                    bvp::BvpSolution& motion) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim(), m = options.initial_nodes;
  const std::optional<BestFit> fit =
      best_fit_control(dynamics, problem, problem.initial_state, Eigen::VectorXd::Zero(nx));
  const Eigen::VectorXd u0 = fit ? fit->u
                                 : Eigen::VectorXd::Zero(nu)
                                       .cwiseMax(problem.control_lower)
                                       .cwiseMin(problem.control_upper);
  Eigen::VectorXd x(nx), f(nx);
  ode::DenseIntegrator integrator = motion_under(dynamics, u0, problem.initial_state);
  motion.mesh.resize(m);
  motion.y.resize(2 * nx, m);
  for (int i = 0; i < m; ++i) {
    motion.mesh[i] = static_cast<double>(i) / (m - 1);
    if (i > 0 && integrator.run(motion.mesh[i] * T).status != Status::success) return false;
    x = integrator.state();
    dynamics.value(x, u0, f);
    if (!x.allFinite() || !f.allFinite()) return false;
    motion.y.col(i).head(nx) = x;
    motion.y.col(i).tail(nx) = fitting_costates(dynamics, problem, eps, x, f);
  }
  return true;
}

bvp::BvpSolution fixed_time_attempt(ocp::DifferentiableDynamics& dynamics,
                                    const ocp::TimeEnergyProblem& problem,
                                    const ContinuationOptions& options, double eps, double T,
                                    bool use_path, const bvp::CollocationOptions& collocation,
                                    const std::string& label, std::vector<ContinuationStep>& log) {
  std::vector<double> mesh;
  Eigen::MatrixXd y;
  fixed_time_start_guess(dynamics, problem, options, eps, T, use_path, mesh, y);
  // The guess is far from its solution: Newton takes its smallest steps there rather than
  // stopping.
  bvp::CollocationOptions far = collocation;
  far.stop_without_descent = false;
  const bvp::BvpSolution s =
      solve_fixed_time(dynamics, problem, eps, T, std::move(mesh), std::move(y), far);
  options.record(
      log,
      fixed_time_step(eps, T, s, label + (use_path ? " from the guess path: " : ": ") + s.message));
  return s;
}

namespace {

/// Nodes of an equally spaced mesh over T on which h |lambda| <= kStiffStep for the fastest
/// eigenvalue lambda of f_x along the straight line from start to target (under the control in
/// the box nearest zero): Lobatto IIIa is A-stable but not L-stable, and on a mesh too coarse for
/// a fast mode (a motor's L/R of a millisecond in a move of seconds) Newton converges to a
/// collocation solution far from the true one, from which the refined meshes diverge. At most
/// half of max_nodes (motor arms with L/R of 1e-5 s start on 5 000 nodes, h |lambda| near 15).
int stiff_mesh_nodes(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                     const ContinuationOptions& options, double T) {
  constexpr double kStiffStep = 4.0;
  constexpr int kSamples = 9;
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(dynamics.control_dim())
                                .cwiseMax(problem.control_lower)
                                .cwiseMin(problem.control_upper);
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  double fastest = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / (kSamples - 1);
    const Eigen::VectorXd x =
        problem.initial_state + s * (problem.final_state - problem.initial_state);
    dynamics.jacobians(x, u, f, fx, fu);
    if (!fx.allFinite()) continue;
    Eigen::EigenSolver<Eigen::MatrixXd> eigen(fx, false);
    if (eigen.info() == Eigen::Success)
      fastest = std::max(fastest, eigen.eigenvalues().cwiseAbs().maxCoeff());
  }
  const double intervals = std::ceil(T * fastest / kStiffStep);
  const double cap = options.collocation.max_nodes / 2;
  return static_cast<int>(std::min(intervals + 1.0, cap));
}

}  // namespace

bvp::BvpSolution fixed_time_from_guesses(ocp::DifferentiableDynamics& dynamics,
                                         const ocp::TimeEnergyProblem& problem,
                                         const ContinuationOptions& options, double eps, double T,
                                         const bvp::CollocationOptions& collocation,
                                         const std::string& label,
                                         std::vector<ContinuationStep>& log, FixedTimeGuess& source,
                                         bool fine_mesh) {
  const auto from_guesses = [&](const ContinuationOptions& on, const std::string& text) {
    bvp::BvpSolution s;
    for (const bool use_path : {false, true}) {
      if (use_path && !on.guess_path) break;
      s = fixed_time_attempt(dynamics, problem, on, eps, T, use_path, collocation, text, log);
      source = use_path ? FixedTimeGuess::guess_path : FixedTimeGuess::straight_line;
      if (s.status == Status::success) break;
    }
    return s;
  };
  bvp::BvpSolution s = from_guesses(options, label);
  if (s.status == Status::success) return s;
  // Only after the guesses failed on the initial mesh, so that what solves there keeps its answer.
  if (!fine_mesh) return s;
  const int fine = stiff_mesh_nodes(dynamics, problem, options, T);
  if (fine < 2 * options.initial_nodes) return s;
  ContinuationOptions finer = options;
  finer.initial_nodes = fine;
  s = from_guesses(finer, label + " on " + std::to_string(fine) + " nodes for its fastest mode");
  source = FixedTimeGuess::fine_mesh;
  return s;
}

bvp::BvpSolution fixed_time_from_nearby_or_moving_target(
    ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
    const ContinuationOptions& options, double eps, double T,
    const bvp::CollocationOptions& collocation, const std::string& label,
    const FixedTimeSolutions& nearby, std::vector<ContinuationStep>& log, FixedTimeGuess& source) {
  const auto ratio = [T](const auto& entry) { return std::abs(std::log(entry.first / T)); };
  const auto nearest =
      std::min_element(nearby.begin(), nearby.end(),
                       [&](const auto& a, const auto& b) { return ratio(a) < ratio(b); });
  if (nearest != nearby.end()) {
    bvp::BvpSolution s = solve_fixed_time(dynamics, problem, eps, T, nearest->second.mesh,
                                          nearest->second.y, collocation);
    std::ostringstream text;
    text.precision(8);
    text << label << " from the solution at T = " << nearest->first << " s: " << s.message;
    options.record(log, fixed_time_step(eps, T, s, text.str()));
    source = FixedTimeGuess::nearby_solution;
    if (s.status == Status::success) return s;
  }
  source = FixedTimeGuess::moving_target;
  return fixed_time_by_moving_target(dynamics, problem, options, eps, T, collocation, label, log);
}

}  // namespace mintime::indirect::detail
