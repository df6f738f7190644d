#include "mintime/indirect/solution_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "mintime/core/error.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::indirect {
namespace {

/// u* and f at the dense solution's scaled time s.
struct Evaluator {
  ocp::DifferentiableDynamics& dyn;
  const ocp::TimeEnergyProblem& problem;
  const Trajectory trajectory;  // of y = (x, lam) in s
  ocp::RunningCost cost;
  Eigen::VectorXd f;
  Eigen::MatrixXd fu;

  ocp::ControlLaw control_at(const Eigen::VectorXd& x, const Eigen::VectorXd& lam) {
    dyn.input_matrix(x, fu);
    return ocp::minimise_hamiltonian(fu.transpose() * lam, cost);
  }
};

/// The nodes and interval midpoints of `mesh` (in s = t / T, nodes at the even places) with
/// Simpson's weights in physical time: h T / 6 at each node of an interval, 4 h T / 6 at its
/// midpoint.
std::vector<std::pair<double, double>> simpson_points(const std::vector<double>& mesh, double T) {
  const auto interval = [&](std::size_t i) {  // length of interval i in s; 0 past the last node
    return i + 1 < mesh.size() ? mesh[i + 1] - mesh[i] : 0.0;
  };
  std::vector<std::pair<double, double>> points;
  points.reserve(2 * mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    points.emplace_back(mesh[i], T / 6.0 * ((i > 0 ? interval(i - 1) : 0.0) + interval(i)));
    if (i + 1 < mesh.size())
      points.emplace_back(0.5 * (mesh[i] + mesh[i + 1]), T / 6.0 * (4.0 * interval(i)));
  }
  return points;
}

}  // namespace

CostIntegrals cost_integrals(ocp::DifferentiableDynamics& dynamics,
                             const ocp::TimeEnergyProblem& problem, const bvp::BvpSolution& bvp,
                             double eps, double T, bool fixed_time) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  problem.validate(nx, nu);
  if (bvp.mesh.size() < 2 || bvp.y.rows() != 2 * nx || !(T > 0.0))
    throw InvalidArgument("cost_integrals: expected a PMP solution over T > 0");
  Evaluator e{dynamics, problem, bvp.trajectory(), ocp::RunningCost(problem, nu, eps), {}, {}};
  CostIntegrals cost;
  for (const auto& [at, weight] : simpson_points(bvp.mesh, T)) {
    const Eigen::VectorXd y = e.trajectory.state(at);
    const ocp::ControlLaw law = e.control_at(y.head(nx), y.tail(nx));
    cost.energy += weight * law.u.dot(e.cost.W.cwiseProduct(law.u));
    cost.fuel += weight * e.cost.fuel.dot(law.u.cwiseAbs());
  }
  cost.time_term = fixed_time ? 0.0 : problem.time_weight * T;
  cost.energy_term = 0.5 * eps * cost.energy;
  cost.objective = cost.time_term + cost.energy_term + cost.fuel;
  return cost;
}

SolutionChecks check_solution(ocp::DifferentiableDynamics& dynamics,
                              const ocp::TimeEnergyProblem& problem, const IndirectSolution& s) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  problem.validate(nx, nu);
  if (s.bvp.mesh.size() < 2 || !(s.final_time > 0.0))
    throw InvalidArgument("check_solution: the solution has no trajectory to check");
  Evaluator e{dynamics, problem, s.bvp.trajectory(), ocp::RunningCost(problem, nu, s.eps), {}, {}};
  const double T = s.final_time;

  // Forward integration with the open-loop control read off the solution.
  ode::IntegratorOptions options;
  options.absolute_tolerance = options.relative_tolerance = 1e-12;
  Eigen::VectorXd u(nu);
  ode::DenseIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dx) {
        const Eigen::VectorXd y = e.trajectory.state(std::clamp(t / T, 0.0, 1.0));
        u = e.control_at(y.head(nx), y.tail(nx)).u;
        dynamics.value(Eigen::VectorXd(x), u, e.f);
        dx = e.f;
      },
      nx, options);
  // Free start components begin where the solution put them; free target components are not
  // checked (their costates vanish there instead).
  Eigen::VectorXd start = problem.initial_state;
  for (int i = 0; i < nx; ++i)
    if (problem.initial_is_free(i)) start[i] = s.bvp.y(i, 0);
  integrator.initialize(0.0, start);
  integrator.run(T);
  SolutionChecks checks{};
  // The largest gap between `end` and the target over the fixed final components.
  const auto miss = [&](const Eigen::VectorXd& end) {
    double gap = 0.0;
    for (int i = 0; i < nx; ++i)
      if (!problem.final_is_free(i)) gap = std::max(gap, std::abs(end[i] - problem.final_state[i]));
    return gap;
  };
  checks.final_state_error = miss(integrator.state());
  checks.piecewise_final_state_error = 0.0;
  for (int k = 0; k < kPiecewiseSegments; ++k) {
    const double from = static_cast<double>(k) / kPiecewiseSegments,
                 to = static_cast<double>(k + 1) / kPiecewiseSegments;
    integrator.initialize(from * T, k == 0 ? start : e.trajectory.state(from).head(nx));
    const bool reached = integrator.run(to * T).status == Status::success;
    const double gap =
        !reached ? std::numeric_limits<double>::infinity()
        : k + 1 == kPiecewiseSegments
            ? miss(integrator.state())
            : (integrator.state() - e.trajectory.state(to).head(nx)).cwiseAbs().maxCoeff();
    // NaN-safe: a part whose integration blew up counts as an infinite gap.
    checks.piecewise_final_state_error = std::isfinite(gap)
                                             ? std::max(checks.piecewise_final_state_error, gap)
                                             : std::numeric_limits<double>::infinity();
  }

  // H at the nodes and midpoints. Free final time: H = 0 all along, on the scale of its constant
  // term 1. Fixed: H constant, measured from its value at t = 0 relative to that value (when
  // above 1).
  double reference = 0.0, scale = 1.0;
  bool first = true;
  for (const auto& point : simpson_points(s.bvp.mesh, T)) {
    const Eigen::VectorXd y = e.trajectory.state(point.first);
    const Eigen::VectorXd x = y.head(nx), lam = y.tail(nx);
    const ocp::ControlLaw law = e.control_at(x, lam);
    dynamics.value(x, law.u, e.f);
    const double H = ocp::hamiltonian(e.cost, law.u, lam, e.f);
    if (first && s.fixed_time) {
      reference = H;
      scale = std::max(1.0, std::abs(H));
    }
    first = false;
    checks.max_abs_hamiltonian =
        std::max(checks.max_abs_hamiltonian, std::abs(H - reference) / scale);
  }
  checks.cost = cost_integrals(dynamics, problem, s.bvp, s.eps, T, s.fixed_time);
  // The minimum condition at the nodes.
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    for (int j = 0; j < nu; ++j) {
      // The subgradient of L_j(u) + sigma u at u must hold 0 (and point outwards at a bound):
      // eps W u + sigma + F sign(u), with [-F, F] for the sign at u = 0 (the fuel dead zone).
      const double uj = s.controls(j, i), F = e.cost.fuel[j];
      const double g = s.eps * e.cost.W[j] * uj + s.switching(j, i);
      double violation = uj > 0.0   ? std::abs(g + F)
                         : uj < 0.0 ? std::abs(g - F)
                                    : std::max(0.0, std::abs(g) - F);
      // On a bound the one-sided derivative into the box must not descend: rightwards (sign
      // of u taken as + at 0) at the lower bound, leftwards (- at 0) at the upper.
      if (uj <= problem.control_lower[j]) violation = std::max(0.0, -(g + (uj < 0.0 ? -F : F)));
      if (uj >= problem.control_upper[j]) violation = std::max(0.0, g + (uj > 0.0 ? F : -F));
      checks.max_minimum_condition_violation =
          std::max(checks.max_minimum_condition_violation, violation);
    }
  }
  return checks;
}

double saturated_time_share(const ocp::TimeEnergyProblem& problem, const IndirectSolution& s,
                            double margin) {
  const std::vector<double>& t = s.bvp.mesh;
  if (t.size() < 2 || s.controls.cols() != static_cast<Eigen::Index>(t.size()))
    throw InvalidArgument("saturated_time_share: the solution has no controls on its mesh");
  const Eigen::VectorXd band = margin * (problem.control_upper - problem.control_lower);
  const auto saturated = [&](std::size_t i) {
    const auto u = s.controls.col(static_cast<Eigen::Index>(i)).array();
    return ((u <= (problem.control_lower + band).array()) ||
            (u >= (problem.control_upper - band).array()))
                   .all()
               ? 1.0
               : 0.0;
  };
  double share = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    share += 0.5 * (t[i + 1] - t[i]) * (saturated(i) + saturated(i + 1));
  return share / (t.back() - t.front());
}

}  // namespace mintime::indirect
