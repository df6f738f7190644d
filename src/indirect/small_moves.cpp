#include "small_moves.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "continuation_support.hpp"
#include "mintime/core/status.hpp"
#include "mintime/ocp/scaled_states.hpp"
#include "mintime/ode/dense_integrator.hpp"

namespace mintime::indirect::detail {

Eigen::VectorXd small_move_scales(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem) {
  const int n = dynamics.state_dim(), nu = dynamics.control_dim();
  const Eigen::VectorXd& x0 = problem.initial_state;
  const Eigen::VectorXd move = (problem.final_state - x0).cwiseAbs();
  double largest = 0.0;  // the largest move of a state fixed at both ends
  for (int i = 0; i < n; ++i)
    if (!problem.initial_is_free(i) && !problem.final_is_free(i))
      largest = std::max(largest, move[i]);
  if (!(largest > 0.0 && largest < kSmallMove)) return {};
  // How far each state goes while the controls, each at its larger bound, carry the start as far
  // as the largest move: the size of that state in a motion of this move (a position by the
  // move, a velocity by what the push gives it over that distance, a current by its rise).
  Eigen::VectorXd push(nu);
  for (int j = 0; j < nu; ++j)
    push[j] = std::abs(problem.control_upper[j]) >= std::abs(problem.control_lower[j])
                  ? problem.control_upper[j]
                  : problem.control_lower[j];
  Eigen::VectorXd reach = Eigen::VectorXd::Zero(n);
  ode::DenseIntegrator probe = motion_under(dynamics, push, x0);
  // Doubling horizons from far below any motion's time until the move is covered.
  constexpr double kFirstHorizon = 1e-9, kLastHorizon = 1e3;
  for (double t = kFirstHorizon; t <= kLastHorizon; t *= 2.0) {
    if (probe.run(t).status != Status::success) break;
    const Eigen::VectorXd away = (probe.state() - x0).cwiseAbs();
    if (!away.allFinite()) break;
    reach = reach.cwiseMax(away);
    // Done when a state that has to move has gone as far as its move.
    if (((move.array() > 0.0) && (reach.array() >= move.array())).any()) break;
  }
  // Never larger than 1 (a state of order one is measured relative to its size already), never
  // below a state's own move, and 1 where the push does not move a state at all.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const double size = std::max(reach[i], move[i]);
    if (size > 0.0 && size < 1.0) {
      scale[i] = size;
      any = true;
    }
  }
  return any ? scale : Eigen::VectorXd();
}

namespace {

/// The solution in the original states: x = x0 + S x~, lam = S^-1 lam~ (and their rates).
void map_back(const ocp::ScaledStates& scaled, IndirectSolution& s) {
  const Eigen::VectorXd& S = scaled.scale();
  const Eigen::Index n = S.size();
  for (Eigen::Index c = 0; c < s.states.cols(); ++c) {
    s.states.col(c) = scaled.state(s.states.col(c));
    s.costates.col(c) = scaled.costate(s.costates.col(c));
  }
  bvp::BvpSolution& b = s.bvp;
  if (b.y.rows() == 2 * n) {
    for (Eigen::Index c = 0; c < b.y.cols(); ++c) {
      b.y.col(c).head(n) = scaled.state(b.y.col(c).head(n));
      b.y.col(c).tail(n) = scaled.costate(b.y.col(c).tail(n));
    }
  }
  if (b.yp.rows() == 2 * n) {
    for (Eigen::Index c = 0; c < b.yp.cols(); ++c) {
      b.yp.col(c).head(n).array() *= S.array();
      b.yp.col(c).tail(n).array() /= S.array();
    }
  }
  b.linearisation.reset();  // the scaled problem's Newton matrix
}

}  // namespace

IndirectSolution with_small_moves_scaled(ocp::DifferentiableDynamics& dynamics,
                                         const ocp::TimeEnergyProblem& problem,
                                         const ContinuationOptions& options, const Solver& solve) {
  // As posed first: in scaled states the tolerance holds relative to the move, which near
  // bang-bang can take more than the absolute one a move of 1e-5 still meets.
  IndirectSolution posed = solve(dynamics, problem, options);
  if (posed.status == Status::success || !options.scale_small_moves) return posed;
  const Eigen::VectorXd scale = small_move_scales(dynamics, problem);
  if (scale.size() == 0) return posed;
  ocp::ScaledStates scaled(dynamics, problem.initial_state, scale);
  ocp::TimeEnergyProblem in_scaled = problem;
  in_scaled.initial_state = scaled.scaled_state(problem.initial_state);
  in_scaled.final_state = scaled.scaled_state(problem.final_state);
  ContinuationOptions scaled_options = options;
  if (options.guess_path) {
    scaled_options.guess_path = [&](double s, double T, Eigen::VectorXd& x, Eigen::VectorXd& rate) {
      options.guess_path(s, T, x, rate);
      x = scaled.scaled_state(x);
      rate = rate.cwiseQuotient(scale);
    };
  }
  scaled_options.step_label = options.step_label + "scaled states: ";
  IndirectSolution out = solve(scaled, in_scaled, scaled_options);
  map_back(scaled, out);
  std::ostringstream how;
  how << "in states shifted to the start and scaled to their sizes in a move this small (largest "
         "move below "
      << kSmallMove << ")";
  // Both routes' steps, as posed first; the answer is the scaled route's when it succeeded.
  std::vector<ContinuationStep> log = std::move(posed.log);
  log.insert(log.end(), out.log.begin(), out.log.end());
  if (out.status == Status::success) {
    out.message +=
        "; solved " + how.str() + ", as the problem as posed failed (" + posed.message + ")";
    out.log = std::move(log);
    return out;
  }
  posed.message += "; " + how.str() + " it failed too: " + out.message;
  posed.log = std::move(log);
  return posed;
}

}  // namespace mintime::indirect::detail
