#include "fixed_time_homotopies.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "continuation_support.hpp"
#include "fixed_time_start.hpp"
#include "homotopy_steps.hpp"
#include "mintime/bvp/arclength_continuation.hpp"
#include "mintime/indirect/pmp_boundary_value_problem.hpp"

namespace mintime::indirect::detail {

namespace {

/// What a homotopy of fixed-time problems solves at one s: the problem (its target), its T and
/// the log label before the BVP's message.
struct FixedTimeStage {
  ocp::TimeEnergyProblem problem;
  double T;
  std::string label;
};

/// follow_homotopy over fixed-time BVPs from `now` (s = 0): at each s the stage at(s) solved from
/// the secant guess at `collocation` (Newton's smallest steps rather than a stop: from the last
/// stage the next is often reached only through them) on a continuation step's node budget, and
/// logged. `start_solved`: `now` was solved at this tolerance (else the first step's budget is
/// that of a guess, and steps below smallest_first_step are refused until one succeeds).
/// `failed` ends as the last step refused since the last success (none: max_steps ran out).
template <class At>
double follow_fixed_time_homotopy(ocp::DifferentiableDynamics& dynamics,
                                  const ContinuationOptions& options, double eps,
                                  const bvp::CollocationOptions& collocation, bool start_solved,
                                  double smallest_first_step, At&& at,
                                  std::vector<ContinuationStep>& log, bvp::BvpSolution& now,
                                  std::optional<bvp::BvpSolution>& failed,
                                  std::optional<std::pair<double, bvp::BvpSolution>>& previous) {
  bool solved_yet = start_solved;
  return follow_homotopy(
      now, options.max_steps,
      [&](double s, const bvp::BvpSolution& guess) -> std::optional<bvp::BvpSolution> {
        if (!solved_yet && s < smallest_first_step) return std::nullopt;
        const FixedTimeStage stage = at(s);
        bvp::CollocationOptions step = collocation;
        step.stop_without_descent = false;
        cap_step_mesh(options, guess.mesh.size(), step, solved_yet);
        bvp::BvpSolution solved =
            solve_fixed_time(dynamics, stage.problem, eps, stage.T, guess.mesh, guess.y, step);
        options.record(log, fixed_time_step(eps, stage.T, solved, stage.label + solved.message));
        if (solved.status == Status::success) {
          solved_yet = true;
          failed.reset();
          return solved;
        }
        failed = std::move(solved);
        return std::nullopt;
      },
      previous);
}

/// Where a homotopy in s stalled at `reached` with `previous` (s and solution) accepted before
/// `now`: the stall of `family`, both solutions' p their parameter at(s); none before two such
/// solutions (the holding motion that starts a moving target has no rates for the secant).
template <class At>
std::optional<HomotopyStall> stall_of(
    bvp::BvpProblem family, const std::optional<std::pair<double, bvp::BvpSolution>>& previous,
    double reached, const bvp::BvpSolution& now, At&& at) {
  if (!(reached > 0.0) || !previous || previous->second.yp.cols() != previous->second.y.cols())
    return std::nullopt;
  HomotopyStall stall;
  stall.family = std::move(family);
  stall.before = previous->second;
  stall.before.p = Eigen::VectorXd::Constant(1, at(previous->first));
  stall.now = now;
  stall.now.p = Eigen::VectorXd::Constant(1, at(reached));
  return stall;
}

/// The fixed-time problems over T as one family in T, its only parameter: the free-time BVP
/// without its H(T) row (bvp::continue_by_arclength).
bvp::BvpProblem final_time_family(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, double eps) {
  const int rows = 2 * dynamics.state_dim();
  const bvp::BvpProblem free_time = pmp_boundary_value_problem(dynamics, problem, eps, 0.0);
  bvp::BvpProblem family = free_time;
  family.boundary = [boundary = free_time.boundary, rows](
                        bvp::ConstVectorRef ya, bvp::ConstVectorRef yb, bvp::ConstVectorRef p,
                        Eigen::Ref<Eigen::VectorXd> r) {
    Eigen::VectorXd all(rows + 1);
    boundary(ya, yb, p, all);
    r = all.head(rows);
  };
  family.boundary_jacobian = [jacobian = free_time.boundary_jacobian, rows](
                                 bvp::ConstVectorRef ya, bvp::ConstVectorRef yb,
                                 bvp::ConstVectorRef p, Eigen::Ref<Eigen::MatrixXd> A,
                                 Eigen::Ref<Eigen::MatrixXd> B, Eigen::Ref<Eigen::MatrixXd> Bp) {
    Eigen::MatrixXd all_a = Eigen::MatrixXd::Zero(rows + 1, rows),
                    all_b = Eigen::MatrixXd::Zero(rows + 1, rows),
                    all_p = Eigen::MatrixXd::Zero(rows + 1, 1);
    jacobian(ya, yb, p, all_a, all_b, all_p);
    A = all_a.topRows(rows);
    B = all_b.topRows(rows);
    Bp = all_p.topRows(rows);
  };
  return family;
}

/// The fixed-time problems at (eps, T) whose target moves from `from` (s = 0) to the problem's
/// (s = 1) as one family in s, its only parameter (bvp::continue_by_arclength).
bvp::BvpProblem moving_target_family(ocp::DifferentiableDynamics& dynamics,
                                     const ocp::TimeEnergyProblem& problem, double eps, double T,
                                     const Eigen::VectorXd& from) {
  const int nx = dynamics.state_dim();
  ocp::TimeEnergyProblem start = problem;
  start.final_state = from;
  const bvp::BvpProblem at_start = pmp_boundary_value_problem(dynamics, start, eps, T);
  Eigen::VectorXd move = Eigen::VectorXd::Zero(nx);  // zero where the end state is free
  for (int i = 0; i < nx; ++i)
    if (!problem.final_is_free(i)) move[i] = problem.final_state[i] - from[i];
  bvp::BvpProblem family = at_start;
  family.parameter_dim = 1;
  // The fixed-time rhs and boundary ignore p; only the target's rows depend on s.
  family.rhs_jacobian = [jacobian = at_start.rhs_jacobian](
                            double t, bvp::ConstVectorRef y, bvp::ConstVectorRef p,
                            Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::MatrixXd> Jp) {
    jacobian(t, y, p, J, Jp);
    Jp.setZero();
  };
  family.boundary = [boundary = at_start.boundary, move, nx](
                        bvp::ConstVectorRef ya, bvp::ConstVectorRef yb, bvp::ConstVectorRef p,
                        Eigen::Ref<Eigen::VectorXd> r) {
    boundary(ya, yb, p, r);
    r.segment(nx, nx) -= p[0] * move;
  };
  family.boundary_jacobian = [jacobian = at_start.boundary_jacobian, move, nx](
                                 bvp::ConstVectorRef ya, bvp::ConstVectorRef yb,
                                 bvp::ConstVectorRef p, Eigen::Ref<Eigen::MatrixXd> A,
                                 Eigen::Ref<Eigen::MatrixXd> B, Eigen::Ref<Eigen::MatrixXd> Bp) {
    jacobian(ya, yb, p, A, B, Bp);
    Bp.setZero();
    Bp.col(0).segment(nx, nx) = -move;
  };
  return family;
}

}  // namespace

bvp::BvpSolution fixed_time_past_folds(ocp::DifferentiableDynamics& dynamics,
                                       const ocp::TimeEnergyProblem& problem,
                                       const ContinuationOptions& options, double eps, double T,
                                       const bvp::CollocationOptions& collocation,
                                       HomotopyStall stall, const std::string& label,
                                       std::vector<ContinuationStep>& log, std::string& summary) {
  bvp::CollocationOptions step = collocation;
  step.stop_without_descent = false;
  bvp::ArclengthOptions along;
  along.target = stall.target;
  along.lowest = stall.lowest;
  along.highest = stall.highest;
  // A continuation step's node budget, from the mesh each step starts on.
  along.per_step = [&options](std::size_t nodes, bvp::CollocationOptions& c) {
    cap_step_mesh(options, nodes, c, true);
  };
  const bvp::ArclengthResult branch = bvp::continue_by_arclength(
      stall.family, stall.before, stall.now, along, step,
      [&](const bvp::BvpSolution& solved, double at, bool at_target) {
        std::ostringstream text;
        text.precision(6);
        text << label << " along " << stall.what;
        if (at_target)
          text << ", at its end: ";
        else if (std::isfinite(at))
          text << ", at " << at << ": ";
        else
          text << ": ";
        const double attempt_T = stall.parameter_is_time && std::isfinite(at) ? at : T;
        options.record(log, fixed_time_step(eps, attempt_T, solved, text.str() + solved.message));
      });
  std::ostringstream why;
  why.precision(6);
  why << stall.what << " in arclength: ";
  if (!branch.reached) {
    bvp::BvpSolution out = branch.solution;  // a solution of another problem: never a success
    out.p.resize(0);
    out.linearisation.reset();  // the Newton matrix of a step's problem, not this one's
    out.status = Status::not_converged;
    out.message = why.str() + branch.message;
    return out;
  }
  bvp::BvpSolution out = solve_fixed_time(dynamics, problem, eps, T, branch.solution.mesh,
                                          branch.solution.y, collocation);
  options.record(log, fixed_time_step(eps, T, out, label + ": " + out.message));
  std::ostringstream steps;
  steps << branch.steps << " solves, the parameter turning back " << branch.turns << " time"
        << (branch.turns == 1 ? "" : "s");
  summary = steps.str();
  why << "reached its end after " << summary;
  if (out.status != Status::success)
    why << ", but the problem there failed: " << out.message;
  else
    why << ": " << out.message;
  out.message = why.str();
  return out;
}

bvp::BvpSolution fixed_time_by_moving_target(ocp::DifferentiableDynamics& dynamics,
                                             const ocp::TimeEnergyProblem& problem,
                                             const ContinuationOptions& options, double eps,
                                             double T, const bvp::CollocationOptions& collocation,
                                             const std::string& label,
                                             std::vector<ContinuationStep>& log,
                                             std::optional<HomotopyStall>* stall) {
  bvp::BvpSolution now;
  if (!holding_motion(dynamics, problem, options, eps, T, now)) {
    now.status = Status::numerical_failure;
    now.message =
        "the holding motion that starts the moving target is not finite or takes more "
        "than " +
        std::to_string(kMotionSteps) + " integration steps";
    return now;
  }
  const Eigen::VectorXd from = now.y.col(now.y.cols() - 1).head(dynamics.state_dim());
  // A first step that fails down to this share of the move fails near the holding motion
  // itself: a start the moving target does not help (smaller steps cost as much each).
  constexpr double kSmallestFirstStep = 1.0 / 16.0;
  std::optional<bvp::BvpSolution> failed;  // the last refused step, for the message
  std::optional<std::pair<double, bvp::BvpSolution>> previous;
  const double reached = follow_fixed_time_homotopy(
      dynamics, options, eps, collocation, false, kSmallestFirstStep,
      [&](double s) {
        ocp::TimeEnergyProblem moved = problem;
        moved.final_state = from + s * (problem.final_state - from);
        std::ostringstream text;
        text.precision(4);
        text << label << " with the target moved " << s << " of the way: ";
        return FixedTimeStage{std::move(moved), T, text.str()};
      },
      log, now, failed, previous);
  if (reached >= 1.0) return now;
  if (stall && (*stall = stall_of(moving_target_family(dynamics, problem, eps, T, from), previous,
                                  reached, now, [](double s) { return s; }))) {
    std::ostringstream what;
    what.precision(4);
    what << "the moving target's branch from s = " << reached;
    (*stall)->what = what.str();
  }
  // From the holding motion the failure itself is the answer; further on, the last target
  // reached (a solution of another problem, never a success).
  std::ostringstream why;
  why.precision(4);
  why << "moving the target stopped at " << reached << " of the way: ";
  bvp::BvpSolution out;
  if (reached > 0.0 || !failed) {
    out = std::move(now);
    out.status = failed ? Status::not_converged : Status::max_iterations;
    why << (failed ? "the next step failed: " + failed->message : "max_steps attempts used");
  } else {
    out = std::move(*failed);
    if (out.status == Status::success) out.status = Status::not_converged;
    why << out.message;
  }
  out.message = why.str();
  return out;
}

namespace {

/// fixed_time_by_stretching_time from the solution `now` over T = from.
bvp::BvpSolution stretch_time(ocp::DifferentiableDynamics& dynamics,
                              const ocp::TimeEnergyProblem& problem,
                              const ContinuationOptions& options, double eps, double from, double T,
                              bvp::BvpSolution now, const bvp::CollocationOptions& collocation,
                              const std::string& label, std::vector<ContinuationStep>& log,
                              std::vector<HomotopyStall>* stalls) {
  const auto time_at = [&](double s) {
    return s >= 1.0 ? T : std::pow(from, 1.0 - s) * std::pow(T, s);
  };
  std::optional<bvp::BvpSolution> failed;  // the last refused step, for the message
  std::optional<std::pair<double, bvp::BvpSolution>> previous;
  const double reached = follow_fixed_time_homotopy(
      dynamics, options, eps, collocation, true, 0.0,
      [&](double s) {
        std::ostringstream text;
        text.precision(6);
        text << label << " over T = " << time_at(s) << " s, on the way from " << from << " s: ";
        return FixedTimeStage{problem, time_at(s), text.str()};
      },
      log, now, failed, previous);
  if (reached >= 1.0) return now;
  if (std::optional<HomotopyStall> at;
      stalls &&
      (at = stall_of(final_time_family(dynamics, problem, eps), previous, reached, now, time_at))) {
    at->target = T;
    at->lowest = std::min(from, T) / 16.0;
    at->highest = 16.0 * std::max(from, T);
    at->parameter_is_time = true;
    std::ostringstream what;
    what.precision(6);
    what << "the branch in T from " << time_at(reached) << " s";
    at->what = what.str();
    stalls->push_back(std::move(*at));
  }
  std::ostringstream why;
  why.precision(6);
  why << "stretching T from " << from << " s stopped at " << time_at(reached) << " s: "
      << (failed ? "the next step failed: " + failed->message : "max_steps attempts used");
  now.status = failed ? Status::not_converged : Status::max_iterations;
  now.message = why.str();
  return now;
}

}  // namespace

bvp::BvpSolution fixed_time_by_stretching_time(ocp::DifferentiableDynamics& dynamics,
                                               const ocp::TimeEnergyProblem& problem,
                                               const ContinuationOptions& options, double eps,
                                               double T, const bvp::CollocationOptions& collocation,
                                               const std::string& label,
                                               std::vector<ContinuationStep>& log,
                                               std::vector<HomotopyStall>* stalls) {
  std::string stops;  // why each stretch that started stopped
  for (const double factor : {0.5, 2.0, 0.25, 4.0, 0.125, 8.0}) {
    if (!std::isnormal(factor * T)) continue;  // 8 T beyond the doubles, T / 8 below them
    FixedTimeGuess source{};
    std::ostringstream text;
    text.precision(6);
    text << label << " over T = " << factor * T << " s";
    bvp::BvpSolution start = fixed_time_from_guesses(dynamics, problem, options, eps, factor * T,
                                                     collocation, text.str(), log, source);
    if (start.status != Status::success) continue;
    bvp::BvpSolution s = stretch_time(dynamics, problem, options, eps, factor * T, T,
                                      std::move(start), collocation, label, log, stalls);
    if (s.status == Status::success) return s;
    stops += (stops.empty() ? "" : "; ") + s.message;
  }
  bvp::BvpSolution out;
  out.status = Status::not_converged;
  out.message =
      stops.empty() ? "no fixed-time problem over T/8 ... 8T converged from the guesses" : stops;
  return out;
}

}  // namespace mintime::indirect::detail
