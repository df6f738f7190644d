#include "mintime/indirect/weight_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "continuation_support.hpp"
#include "homotopy_steps.hpp"
#include "mintime/core/error.hpp"

namespace mintime::indirect {

Eigen::VectorXd input_balanced_weights(ocp::DifferentiableDynamics& dynamics,
                                       const ocp::TimeEnergyProblem& problem) {
  const int nu = dynamics.control_dim();
  problem.validate(dynamics.state_dim(), nu);
  Eigen::MatrixXd fu;  // states are finite (validate): a free component holds a guess value
  dynamics.input_matrix(problem.initial_state, fu);
  const Eigen::VectorXd norms = fu.colwise().squaredNorm().transpose();
  if (norms.size() != nu || !norms.allFinite() || !(norms.minCoeff() > 0.0)) return {};
  const Eigen::VectorXd W = problem.weight_vector(nu);
  const double scale = std::exp(W.array().log().mean() - norms.array().log().mean());
  return scale * norms;
}

namespace detail {

double continue_in_cost(ocp::DifferentiableDynamics& dynamics,
                        const std::function<ocp::TimeEnergyProblem(double)>& at,
                        const IndirectSolution& from, const ContinuationOptions& options,
                        const std::string& label, IndirectSolution& out) {
  out = from;
  bvp::BvpSolution now = from.bvp;
  return follow_homotopy(
      now, options.max_steps,
      [&](double next, const bvp::BvpSolution& guess) -> std::optional<bvp::BvpSolution> {
        const ocp::TimeEnergyProblem problem = at(next);
        bvp::CollocationOptions collocation = options.collocation;
        if (next < 1.0)
          collocation.tolerance = std::max(collocation.tolerance, options.intermediate_tolerance);
        IndirectSolution attempt = solve_from_guess(dynamics, problem, out.eps, guess, collocation);
        ContinuationStep entry = attempt.log.back();
        std::ostringstream text;
        text.precision(4);
        text << label << " s = " << next << ": ";
        entry.message = text.str() + entry.message;
        options.record(out.log, std::move(entry));
        if (attempt.status != Status::success) return std::nullopt;
        std::vector<ContinuationStep> log = std::move(out.log);
        out = std::move(attempt);
        out.log = std::move(log);
        return out.bvp;
      });
}

}  // namespace detail

IndirectSolution continue_in_weights(ocp::DifferentiableDynamics& dynamics,
                                     const ocp::TimeEnergyProblem& problem,
                                     const IndirectSolution& from,
                                     const Eigen::VectorXd& from_weights,
                                     const ContinuationOptions& options) {
  const int nu = dynamics.control_dim();
  problem.validate(dynamics.state_dim(), nu);
  check::size("continue_in_weights from_weights", nu, from_weights.size());
  if (!from_weights.allFinite() || !(from_weights.minCoeff() > 0.0))
    throw InvalidArgument("continue_in_weights from_weights: expected finite values > 0");
  if (from.bvp.mesh.size() < 2 || from.bvp.p.size() != 1)
    throw InvalidArgument("continue_in_weights: expected a free-time PMP solution to start from");
  if (options.max_steps < 1) throw InvalidArgument("ContinuationOptions.max_steps: expected >= 1");
  const Eigen::ArrayXd log_from = from_weights.array().log(),
                       log_to = problem.weight_vector(nu).array().log();
  IndirectSolution out;
  const double s = detail::continue_in_cost(
      dynamics,
      [&](double next) {
        ocp::TimeEnergyProblem at = problem;  // at s = 1 the problem's own weights, not a rounding
        if (next < 1.0) at.weights = ((1.0 - next) * log_from + next * log_to).exp().matrix();
        return at;
      },
      from, options, "weights", out);
  std::ostringstream message;
  message.precision(4);
  if (s >= 1.0) {
    out.status = Status::success;
    message << "reached the problem's weights at eps = " << out.eps << ": T = " << out.final_time
            << " s on " << out.bvp.mesh.size() << " nodes";
  } else {
    out.status = Status::not_converged;
    // The weights of the last solution, which a user may take instead of the problem's.
    const Eigen::VectorXd reached = ((1.0 - s) * log_from + s * log_to).exp().matrix();
    message << "the continuation in the weights stalled at s = " << s
            << " of 1 (T = " << out.final_time << " s at eps = " << out.eps
            << " for W = " << detail::weights_text(reached)
            << ", between the start's and the problem's)";
    if (!out.log.empty()) message << ": " << out.log.back().message;
  }
  out.message = message.str();
  return out;
}

}  // namespace mintime::indirect
