#include "fixed_time_start.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "continuation_support.hpp"
#include "homotopy_steps.hpp"
#include "mintime/bvp/arclength_continuation.hpp"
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

namespace {

/// The fixed-time problem at (eps, T) solved from (mesh, y). A fuel term's dead zone makes
/// u* = 0 with du*/dsigma = 0 wherever the guess needs little control, and Newton's matrix
/// singular: the same problem without it comes first.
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

/// The motion from the start over T under the constant control u0 that best holds the start
/// (least squares of f(x0, u0) = 0, clamped into the box), on options.initial_nodes equally
/// spaced nodes, with costates fitting u0: an arm at rest stays where it is, held against gravity;
/// a start that no control in the box holds drifts (an oscillator swings, an arm falls). Without
/// drift (u0 = 0, zero costates) it solves the fixed-time problem whose target is where it ends
/// exactly; holding against gravity, nearly. False when the motion is not finite.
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

}  // namespace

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
    Eigen::MatrixXd all_a(rows + 1, rows), all_b(rows + 1, rows), all_p(rows + 1, 1);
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
                                       std::vector<ContinuationStep>& log) {
  bvp::CollocationOptions step = collocation;
  step.stop_without_descent = false;
  cap_step_mesh(options, stall.now.mesh.size(), step, true);
  bvp::ArclengthOptions along;
  along.target = stall.target;
  along.lowest = stall.lowest;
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
        options.record(log, fixed_time_step(eps, T, solved, text.str() + solved.message));
      });
  std::ostringstream why;
  why.precision(6);
  why << stall.what << " in arclength: ";
  if (!branch.reached) {
    bvp::BvpSolution out = branch.solution;  // a solution of another problem: never a success
    out.p.resize(0);
    out.status = Status::not_converged;
    out.message = why.str() + branch.message;
    return out;
  }
  bvp::BvpSolution out = solve_fixed_time(dynamics, problem, eps, T, branch.solution.mesh,
                                          branch.solution.y, collocation);
  options.record(log, fixed_time_step(eps, T, out, label + ": " + out.message));
  why << "reached its end after " << branch.steps << " solves, " << branch.turns << " fold"
      << (branch.turns == 1 ? "" : "s") << " passed";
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
  // Two solved steps (the holding motion that starts it has no rates) for an arclength to go on
  // from.
  if (stall && reached > 0.0 && previous &&
      previous->second.yp.cols() == previous->second.y.cols()) {
    HomotopyStall& at = stall->emplace();
    at.family = moving_target_family(dynamics, problem, eps, T, from);
    at.before = previous->second;
    at.before.p = Eigen::VectorXd::Constant(1, previous->first);
    at.now = now;
    at.now.p = Eigen::VectorXd::Constant(1, reached);
    std::ostringstream what;
    what.precision(4);
    what << "the moving target's branch from s = " << reached;
    at.what = what.str();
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
  if (stalls && reached > 0.0 && previous) {
    HomotopyStall at;
    at.family = final_time_family(dynamics, problem, eps);
    at.target = T;
    at.lowest = std::min(from, T) / 16.0;
    at.before = previous->second;
    at.before.p = Eigen::VectorXd::Constant(1, time_at(previous->first));
    at.now = now;
    at.now.p = Eigen::VectorXd::Constant(1, time_at(reached));
    std::ostringstream what;
    what.precision(6);
    what << "the branch in T from " << time_at(reached) << " s";
    at.what = what.str();
    stalls->push_back(std::move(at));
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
