#include "mintime/indirect/time_energy_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "continuation_support.hpp"
#include "fixed_time_start.hpp"
#include "homotopy_steps.hpp"
#include "mintime/core/error.hpp"

namespace mintime::indirect {

using detail::accepted;
using detail::collocation_at;
using detail::failure_status;
using detail::fill_from_bvp;
using detail::FreeTimeStart;
using detail::scaled_start;
using detail::step_of;
using detail::trivial_transfer;
using detail::validate_continuation;

void ContinuationOptions::record(std::vector<ContinuationStep>& log, ContinuationStep step) const {
  step.message = step_label + step.message;
  log.push_back(std::move(step));
  if (progress) progress(log.back());
}

namespace {

/// Where the continuation stalls at a fold of the branch of free-time extremals (T(eps) turns
/// back) or where T(eps) is so steep that short steps in eps still fail, the branch is followed
/// in T instead. The stalled solution also solves the fixed-time problem at its T (H = 0, i.e.
/// h0 = -c), and those fixed-time problems are continued to shorter T, each from the last; along
/// them H = c + h0(T), and the scaling of scaled_start turns each into an exact free-time
/// solution at eps' = eps c / -h0. The march stops where eps' is below the stalled eps and falls
/// with T at least kSteep times as fast in ratio as T (a branch of minimisers, steep enough for
/// the eps continuation again), measured between two such points in a row, and starts the
/// continuation there; failing that it starts it from the lowest such eps' seen when the march
/// ends: before eps_end (a start below it is left alone), at kShortestShare of the stalled T, or
/// at a failed step of T below kSmallestStep (docs/derivations/pmp_time_energy.md). Empty when no
/// such point is found.
std::optional<IndirectSolution> across_fold(ocp::DifferentiableDynamics& dynamics,
                                            const ocp::TimeEnergyProblem& problem,
                                            const ContinuationOptions& options,
                                            const IndirectSolution& stalled,
                                            std::vector<ContinuationStep>& log) {
  constexpr double kFirstStep = 0.01, kLargestStep = 0.05, kSmallestStep = 1e-4;
  constexpr double kShortestShare = 0.5, kSteep = 5.0;
  const double eps = stalled.eps, T_stalled = stalled.final_time;
  const bvp::CollocationOptions collocation = collocation_at(options, false);
  // Each BVP starts from a solution at this tolerance (or the stalled one, at a tighter one):
  // the small node budget of a step at the same tolerance, from the mesh it starts on.
  const auto budgeted = [&](const std::vector<double>& mesh) {
    bvp::CollocationOptions c = collocation;
    detail::cap_step_mesh(options, mesh.size(), c, true);
    return c;
  };
  bvp::BvpSolution now = stalled.bvp;
  double T = T_stalled, step = kFirstStep, last_scaled = eps;
  bool last_below = false;  // the last point's eps' was below eps and falling with T
  // A scaled fixed-time solution with eps' below eps, falling with T: the lowest, or the steep one.
  std::optional<FreeTimeStart> best;
  for (int k = 0; k < options.max_steps && step >= kSmallestStep; ++k) {
    const double next = T * (1.0 - step);
    if (next < kShortestShare * T_stalled) break;
    bvp::BvpSolution fixed =
        bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, eps, next), now.mesh, now.y,
                       Eigen::VectorXd(0), budgeted(now.mesh));
    const bool solved = fixed.status == Status::success;
    FreeTimeStart candidate =
        solved ? scaled_start(dynamics, problem, eps, next, fixed) : FreeTimeStart{};
    const double scaled =
        candidate.scaled ? candidate.eps : std::numeric_limits<double>::infinity();
    std::ostringstream text;
    text.precision(6);
    text << "across a fold in T (at eps = " << eps;
    if (solved) text << ", a free-time solution at eps = " << scaled;
    text << "): " << fixed.message;
    options.record(log, detail::fixed_time_step(eps, next, fixed, text.str()));
    if (!solved) {
      step *= 0.5;
      continue;
    }
    const bool falling = scaled < last_scaled;        // not where H >= c (no free-time solution)
    if (falling && scaled <= options.eps_end) break;  // past eps_end: the continuation's job
    const double slope = std::log(last_scaled / scaled) / std::log(T / next);
    const bool below = falling && scaled < eps;
    T = next;
    now = std::move(fixed);
    if (std::isfinite(scaled)) step = std::min(kLargestStep, 2.0 * step);
    const bool steep = below && last_below && slope >= kSteep;
    last_scaled = scaled;
    last_below = below;
    if (!below) continue;
    if (steep || !best || scaled < best->eps) best = std::move(candidate);
    if (steep) break;
  }
  if (!best) return std::nullopt;
  // An exact free-time solution at (eps', its T): solved as one to confirm it.
  IndirectSolution out;
  out.bvp = bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, best->eps), best->mesh,
                           best->y, Eigen::VectorXd::Constant(1, best->T), budgeted(best->mesh));
  options.record(log, step_of(best->eps, out.bvp));
  if (!log.back().accepted) return std::nullopt;
  out.eps = best->eps;
  out.final_time = out.bvp.p[0];
  return out;
}

}  // namespace

IndirectSolution solve_from_guess(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, double eps,
                                  const bvp::BvpSolution& guess,
                                  const bvp::CollocationOptions& collocation) {
  problem.validate(dynamics.state_dim(), dynamics.control_dim());
  IndirectSolution out;
  if (trivial_transfer(problem, out)) return out;
  if (guess.mesh.size() < 2 || guess.y.rows() != 2 * dynamics.state_dim() || guess.p.size() != 1)
    throw InvalidArgument(
        "solve_from_guess: expected a free-time PMP solution (2 nx rows, one parameter T)");
  const bvp::BvpProblem P = pmp_boundary_value_problem(dynamics, problem, eps);
  out.bvp = bvp::solve_bvp(P, guess.mesh, guess.y, guess.p, collocation);
  const bool ok = accepted(out.bvp);
  out.eps = eps;
  out.final_time = out.bvp.p[0];
  out.log.push_back(step_of(eps, out.bvp));
  out.status = ok ? Status::success : failure_status(out.bvp);
  out.message = ok ? out.bvp.message : "the BVP from the guess failed: " + out.log.back().message;
  fill_from_bvp(dynamics, problem, out);
  return out;
}

IndirectSolution solve_minimum_energy_from_guess(ocp::DifferentiableDynamics& dynamics,
                                                 const ocp::TimeEnergyProblem& problem,
                                                 double final_time, const bvp::BvpSolution& guess,
                                                 const bvp::CollocationOptions& collocation) {
  detail::validate_minimum_energy(dynamics, problem, final_time, "solve_minimum_energy_from_guess");
  if (guess.mesh.size() < 2 || guess.y.rows() != 2 * dynamics.state_dim() || guess.p.size() != 0)
    throw InvalidArgument(
        "solve_minimum_energy_from_guess: expected a fixed-time PMP solution (2 nx rows, no "
        "parameter)");
  IndirectSolution out;
  out.fixed_time = true;
  out.eps = 1.0;
  out.final_time = final_time;
  out.bvp = bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, 1.0, final_time),
                           guess.mesh, guess.y, Eigen::VectorXd(0), collocation);
  out.log.push_back(detail::fixed_time_step(1.0, final_time, out.bvp, out.bvp.message));
  out.status = out.bvp.status;
  out.message = out.status == Status::success ? out.bvp.message
                                              : "the BVP from the guess failed: " + out.bvp.message;
  fill_from_bvp(dynamics, problem, out);
  return out;
}

IndirectSolution continue_time_energy(ocp::DifferentiableDynamics& dynamics,
                                      const ocp::TimeEnergyProblem& problem,
                                      const IndirectSolution& from,
                                      const ContinuationOptions& options) {
  problem.validate(dynamics.state_dim(), dynamics.control_dim());
  validate_continuation(options);
  IndirectSolution out = from;
  if (from.bvp.mesh.empty()) {
    if (trivial_transfer(problem, out)) return out;
    throw InvalidArgument("continue_time_energy: the starting solution has no BVP solution");
  }
  // Usually eps falls to eps_end; from a start below it (a scaled start shorter than the optimum
  // at eps_end) it rises, with T rising too.
  const bool rising = from.eps < options.eps_end;
  const auto towards_end = [&](double from_eps, double factor) {
    return rising ? std::min(options.eps_end, from_eps / factor)
                  : std::max(options.eps_end, from_eps * factor);
  };
  const auto before_end = [&](double e) {
    return rising ? e < options.eps_end : e > options.eps_end;
  };
  double factor = options.first_factor;
  double eps = towards_end(from.eps, factor);
  // The solution before out.bvp, for the secant predictor in log eps.
  std::optional<std::pair<double, bvp::BvpSolution>> previous;
  std::optional<bvp::SolutionDerivative> tangent;  // of out.bvp in log eps
  // out.bvp solved at the final tolerance.
  const bool loose = options.intermediate_tolerance > options.collocation.tolerance;
  bool polished = !loose;
  // Folds crossed in T (across_fold), each a march of fixed-time BVPs; the scaling it relies on is
  // what scaled_start turns off (a continuation that follows eps literally).
  constexpr int kMaxFolds = 8;
  int folds = 0;
  std::string last_attempt, fold_note;  // for the message when the continuation stalls
  for (int step = 0; step < options.max_steps && before_end(out.eps); ++step) {
    const bvp::BvpProblem P = pmp_boundary_value_problem(dynamics, problem, eps);
    Eigen::MatrixXd y_guess = out.bvp.y;
    Eigen::VectorXd p_guess = out.bvp.p;
    if (options.predictor == Predictor::tangent) {
      if (!tangent) {
        const auto [rhs, bc] = pmp_log_eps_derivative(dynamics, problem, out.eps);
        tangent = bvp::solution_derivative(pmp_boundary_value_problem(dynamics, problem, out.eps),
                                           out.bvp, rhs, bc);
        out.bvp.linearisation.reset();
      }
      if (tangent->status == Status::success) {
        const double step_log = std::log(eps / out.eps);
        y_guess += step_log * tangent->dy;
        p_guess += step_log * tangent->dp;
        if (!(p_guess[0] > 0.0) || !y_guess.allFinite()) {
          y_guess = out.bvp.y;
          p_guess = out.bvp.p;
        }
      }
    } else if (previous) {
      // The secant in log eps: the costates change by orders of magnitude along the continuation,
      // so the previous solution alone is often outside Newton's region of convergence.
      const bvp::BvpSolution guess = detail::secant_guess(
          std::log(previous->first), previous->second, std::log(out.eps), out.bvp, std::log(eps));
      y_guess = guess.y;
      p_guess = guess.p;
    }
    // An accepted step's last Newton matrix gives the next tangent without a new Jacobian.
    bvp::CollocationOptions collocation = collocation_at(options, !before_end(eps));
    collocation.keep_linearisation = options.predictor == Predictor::tangent;
    // A step whose mesh outgrows its budget is failing; refinement would spend the whole node
    // cap on it before the step is shortened anyway.
    const double start_tolerance =
        polished ? options.collocation.tolerance : collocation_at(options, false).tolerance;
    const bool same_tolerance = !(collocation.tolerance < start_tolerance);
    const bool budgeted =
        detail::cap_step_mesh(options, out.bvp.mesh.size(), collocation, same_tolerance);
    bvp::BvpSolution s = bvp::solve_bvp(P, out.bvp.mesh, y_guess, p_guess, collocation);
    ContinuationStep attempt = step_of(eps, s);
    last_attempt = attempt.message;
    if (s.status == Status::mesh_limit && budgeted) {
      std::ostringstream why;
      why << " (the step's budget: " << detail::node_budget_growth(options, same_tolerance)
          << " times its starting mesh of " << out.bvp.mesh.size() << " nodes plus "
          << options.step_mesh_slack << ")";
      attempt.message += why.str();
    }
    if (attempt.accepted && options.max_time_rise >= 0.0 && !problem.has_fuel() &&
        (rising ? s.p[0] < out.final_time * (1.0 - options.max_time_rise)
                : s.p[0] > out.final_time * (1.0 + options.max_time_rise))) {
      attempt.accepted = false;
      std::ostringstream rejected;
      rejected.precision(6);
      rejected << "; rejected: T " << (rising ? "fell" : "rose") << " from " << out.final_time
               << " s as eps " << (rising ? "rose" : "fell") << " (another extremal)";
      attempt.message += rejected.str();
    }
    options.record(out.log, attempt);
    if (attempt.accepted) {
      previous.emplace(out.eps, std::move(out.bvp));
      tangent.reset();
      out.bvp = std::move(s);
      out.eps = eps;
      out.final_time = out.bvp.p[0];
      factor = std::max(options.min_factor, factor * factor);
      polished = !loose;
    } else {
      // A shorter step; where eps_end clamps it, shorter until it is a different eps at all.
      do factor = std::sqrt(factor);
      while (factor <= options.max_factor && towards_end(out.eps, factor) == eps);
      if (factor > options.max_factor && polished) {
        // Stalled at the final tolerance too: a fold, where the branch goes on in T.
        std::optional<IndirectSolution> beyond;
        if (!rising && !problem.has_fuel() && options.scaled_start) {
          if (folds < kMaxFolds) {
            beyond = across_fold(dynamics, problem, options, out, out.log);
            if (!beyond) fold_note = "; followed in T, the branch led below eps nowhere";
          } else {
            fold_note = "; " + std::to_string(kMaxFolds) + " folds crossed in T already";
          }
        }
        if (!beyond) break;
        ++folds;
        previous.reset();
        tangent.reset();
        out.bvp = std::move(beyond->bvp);
        out.eps = beyond->eps;
        out.final_time = beyond->final_time;
        factor = options.first_factor;
        polished = !loose;
      } else if (factor > options.max_factor) {
        // Stalled from a solution at the intermediate tolerance, on the coarse mesh fitted to it:
        // where T(eps) is steep, Newton fails from there even on short steps and succeeds from
        // the same solution on a finer mesh. It is re-solved at the final tolerance at its own
        // eps (it nearly solves that BVP already), and the steps start over from it.
        polished = true;
        bvp::BvpSolution fine =
            bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, out.eps), out.bvp.mesh,
                           out.bvp.y, out.bvp.p, options.collocation);
        ContinuationStep resolved = step_of(out.eps, fine);
        resolved.message = "at the final tolerance: " + resolved.message;
        options.record(out.log, resolved);
        last_attempt = resolved.message;
        if (!resolved.accepted) break;
        out.bvp = std::move(fine);
        out.final_time = out.bvp.p[0];
        tangent.reset();
        factor = options.first_factor;
      }
    }
    eps = towards_end(out.eps, factor);
  }
  out.bvp.linearisation.reset();
  fill_from_bvp(dynamics, problem, out);
  const int m = static_cast<int>(out.bvp.mesh.size());
  std::ostringstream message;
  message.precision(4);
  if (!before_end(out.eps)) {
    out.status = Status::success;
    message << "reached eps = " << out.eps << ": T = " << out.final_time << " s on " << m
            << " nodes";
  } else if (factor <= options.max_factor) {
    out.status = Status::max_iterations;
    message << "the continuation used its max_steps = " << options.max_steps
            << " attempts and stopped at eps = " << out.eps << " (T = " << out.final_time << " s)";
  } else {
    out.status = Status::not_converged;
    message << "continuation stalled at eps = " << out.eps << " (T = " << out.final_time
            << " s): the next step failed even with factor " << options.max_factor
            << "; last attempt: " << (last_attempt.empty() ? out.log.back().message : last_attempt)
            << fold_note;
  }
  out.message = message.str();
  return out;
}

}  // namespace mintime::indirect
