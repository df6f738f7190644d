#include "mintime/solve/solve_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "mintime/indirect/path_energy.hpp"

namespace mintime::solve {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// NaN-safe "value <= limit".
bool within(double value, double limit) {
  return std::isfinite(value) && value <= limit;
}

/// Every check within its limit, with `final_state_error` for the final state's (the one from the
/// start, or the piecewise one).
bool passes(const indirect::SolutionChecks& c, const io::ProblemChecks& limit,
            double final_state_error) {
  return within(final_state_error, limit.final_state_error) &&
         within(c.max_abs_hamiltonian, limit.hamiltonian) &&
         within(c.max_minimum_condition_violation, limit.minimum_condition);
}

/// Tighter collocation tolerances tried when a solution misses its checks: the
/// forward integration of the control amplifies the collocation error where the motion is
/// unstable open-loop (an arm under gravity), so the tolerance that meets the residual can leave
/// the final state 1e-6 away.
constexpr double kTighterBy = 10.0;
constexpr int kTighterTries = 2;
constexpr double kTightestTolerance = 1e-10;

/// The independent checks of out.solution against built.check_limits, timed.
void check(BuiltProblem& built, SolveOutcome& out) {
  const auto start = std::chrono::steady_clock::now();
  out.checks = indirect::check_solution(*built.dynamics, built.problem, out.solution);
  out.check_seconds += seconds_since(start);
  out.checked = true;
  out.checks_passed = passes(out.checks, built.check_limits, out.checks.final_state_error);
}

/// Solves out.solution again from itself at `tolerance`, its log steps labelled and reported.
/// On success it replaces out.solution; otherwise only its log grows. False when it failed.
bool solve_again(BuiltProblem& built, SolveOutcome& out, double tolerance) {
  bvp::CollocationOptions collocation = built.options.collocation;
  collocation.tolerance = tolerance;
  const auto start = std::chrono::steady_clock::now();
  indirect::IndirectSolution again =
      out.solution.fixed_time
          ? indirect::solve_minimum_energy_from_guess(*built.dynamics, built.problem,
                                                      out.solution.final_time, out.solution.bvp,
                                                      collocation)
          : indirect::solve_from_guess(*built.dynamics, built.problem, out.solution.eps,
                                       out.solution.bvp, collocation);
  out.solve_seconds += seconds_since(start);
  std::ostringstream label;
  label << "at tolerance " << tolerance << " for the checks: ";
  for (indirect::ContinuationStep& step : again.log) {
    step.message = label.str() + step.message;
    if (built.options.progress) built.options.progress(step);
  }
  std::vector<indirect::ContinuationStep>& log = out.solution.log;
  if (again.status != Status::success) {
    log.insert(log.end(), again.log.begin(), again.log.end());
    std::ostringstream note;
    note << "; solving it again at tolerance " << tolerance
         << " to meet the checks failed: " << again.bvp.message;
    out.solution.message += note.str();
    out.message = out.solution.message;
    return false;
  }
  again.log.insert(again.log.begin(), log.begin(), log.end());
  std::ostringstream note;
  note << "; solved again at tolerance " << tolerance << " to meet the checks";
  again.message = out.solution.message + note.str();
  out.solution = std::move(again);
  out.message = out.solution.message;
  return true;
}

/// A solution whose only failed check is the final state integrated from the start, while the
/// integration restarted at kPiecewiseSegments points of it meets the limit, satisfies the
/// dynamics: the motion is unstable open-loop and amplifies the collocation error. It passes,
/// with a warning that the control applied open-loop will not reach the target. Only where the
/// error from the start is kUnstableGrowth times the piecewise one or more: a stable motion's
/// differ by the 16 parts' sum at most, and would loosen the limit by that much. `solved_again`:
/// a tighter solve replaced the solution, and the message says it was to meet the checks.
void accept_unstable_open_loop(const BuiltProblem& built, bool solved_again, SolveOutcome& out) {
  constexpr double kUnstableGrowth = 100.0;
  const io::ProblemChecks& limit = built.check_limits;
  const indirect::SolutionChecks& c = out.checks;
  if (out.checks_passed || !passes(c, limit, c.piecewise_final_state_error) ||
      !(c.final_state_error >= kUnstableGrowth * c.piecewise_final_state_error))
    return;
  out.checks_passed = true;
  out.unstable_open_loop = true;
  // The message says a tighter solve was to meet the checks: which one did.
  if (solved_again) {
    out.solution.message +=
        "; the piecewise integration met them (unstable open-loop, see warnings)";
    out.message = out.solution.message;
  }
  std::ostringstream w;
  w.precision(3);
  w << "the motion is unstable open-loop: its control integrated from the start ends "
    << c.final_state_error << " from the target (limit " << limit.final_state_error
    << "), while integrated again from the solution's state at each of "
    << indirect::kPiecewiseSegments << " equal parts of [0, T] it stays within "
    << c.piecewise_final_state_error
    << " of it: the solution satisfies the dynamics, but applied open-loop (without feedback) "
       "the control will not reach the target";
  out.warnings.push_back(w.str());
}

/// Minimum energy: the solution against the control that drives the guessed path, an admissible
/// control computed apart from the solver (indirect::path_energy): an extremal that costs more is
/// not the minimum.
void compare_with_guessed_path(BuiltProblem& built, SolveOutcome& out) {
  if (!built.options.guess_path) return;
  const std::optional<double> reference = indirect::path_energy(
      *built.dynamics, built.problem, built.options.guess_path, built.fixed_final_time);
  if (!reference) return;
  out.reference_path_energy = *reference;
  const double J = out.checks.cost.energy_term;
  if (!out.checks_passed ||
      !indirect::dearer_than_path(J, *reference, built.options.collocation.tolerance))
    return;
  std::ostringstream w;
  w.precision(6);
  w << "the solution is an extremal but not the minimum: it costs J = " << J
    << ", while the control that drives the guessed path (the quintic joint path, within the "
       "bounds) costs "
    << *reference << "; another route or another final time may reach a cheaper extremal";
  out.warnings.push_back(w.str());
}

/// Where a row of the solution goes furthest beyond [lower, upper]: by how much (0: never), its
/// value, the bound it passes and the time.
struct Excess {
  double amount = 0.0, value = 0.0, bound = 0.0, time = 0.0;
};
Excess worst_excess(const indirect::IndirectSolution& s, int row, double lower, double upper) {
  Excess worst;
  for (Eigen::Index i = 0; i < s.states.cols(); ++i) {
    const double x = s.states(row, i), below = lower - x, above = x - upper;
    if (std::max(below, above) > worst.amount)
      worst = {std::max(below, above), x, below > above ? lower : upper,
               s.time[static_cast<std::size_t>(i)]};
  }
  return worst;
}

/// A warning for each joint whose position or speed leaves its limits along the solution (at the
/// mesh nodes): the problem constrains only the start and target to them.
void warn_about_joint_limits(const BuiltProblem& built, SolveOutcome& out) {
  if (!built.joint_limits) return;
  const models::JointLimits& limits = *built.joint_limits;
  const auto report = [&](const std::string& what, int j, const Excess& e) {
    if (!(e.amount > 0.0)) return;
    std::ostringstream w;
    w.precision(6);
    w << "the motion takes the " << what << " of joint " << j + 1;
    if (static_cast<std::size_t>(j) < built.joint_names.size())
      w << " ('" << built.joint_names[static_cast<std::size_t>(j)] << "')";
    w << " to " << e.value << " at t = " << e.time << " s, beyond its limit " << e.bound
      << " (SI units): joint limits are not constraints of the problem (only the start and "
         "target are held to them)";
    out.warnings.push_back(w.str());
  };
  // An arm's state begins (q, dq), one of each per joint.
  const int n = static_cast<int>(limits.position_lower.size());
  for (int j = 0; j < n; ++j) {
    report("position", j,
           worst_excess(out.solution, j, limits.position_lower[j], limits.position_upper[j]));
    report("speed", j, worst_excess(out.solution, n + j, -limits.velocity[j], limits.velocity[j]));
  }
}

/// out.samples at built.sample_period, or a warning when there would be too many.
void sample(const BuiltProblem& built, SolveOutcome& out) {
  const double T = out.solution.final_time;
  const std::size_t count = indirect::sample_count(T, built.sample_period);
  if (count > kMaxSamples) {
    std::ostringstream w;
    // T / period, not the count, which saturates for the tiniest periods.
    w << "no samples.csv: the sample period " << built.sample_period << " s would take "
      << T / built.sample_period + 1.0 << " samples over T = " << T << " s, more than "
      << kMaxSamples;
    out.warnings.push_back(w.str());
    return;
  }
  out.samples = indirect::sample_solution(*built.dynamics, built.problem, out.solution,
                                          built.sample_period, kMaxSamples);
}

}  // namespace

SolveOutcome solve_problem(BuiltProblem& built) {
  SolveOutcome out;
  if (built.trivial()) {
    // Nothing to move: the minimum time is 0 whatever the dynamics; no BVP is posed.
    out.status = Status::success;
    out.trivial = true;
    out.message = "the target equals the start: T = 0 s, nothing to solve";
    out.solution.status = Status::success;
    out.solution.message = out.message;
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  out.solution = built.fixed_final_time > 0.0
                     ? indirect::solve_minimum_energy(*built.dynamics, built.problem,
                                                      built.fixed_final_time, built.options)
                     : indirect::solve_time_energy(*built.dynamics, built.problem, built.options);
  out.solve_seconds = seconds_since(start);
  out.status = out.solution.status;
  out.message = out.solution.message;
  if (out.status != Status::success || out.solution.bvp.mesh.size() < 2) return out;

  check(built, out);
  // A solution that misses a check is solved again from itself at a tighter tolerance (the
  // minimum condition holds at the nodes by construction: no tolerance changes it).
  const io::ProblemChecks& limit = built.check_limits;
  double tolerance = built.options.collocation.tolerance;
  bool solved_again = false;  // a tighter solve replaced the solution
  // The final-state error falls about as fast as the tolerance, or up to its square (a two-link
  // arm: 2.1e-4 to 4.7e-7 from 1e-6 to 1e-8). Where it is the only check missed and the tries
  // left cannot bring it within the limit even so (an open-loop unstable motion, for which the
  // piecewise integration decides), the solution is not solved again.
  const auto worth_a_try = [&](int attempt) {
    const indirect::SolutionChecks& c = out.checks;
    if (!within(c.piecewise_final_state_error, limit.final_state_error) ||
        !within(c.max_abs_hamiltonian, limit.hamiltonian))
      return true;
    int tries_left = 0;
    for (double t = tolerance;
         tries_left < kTighterTries - attempt && t / kTighterBy >= kTightestTolerance;
         t /= kTighterBy)
      ++tries_left;
    return c.final_state_error <= limit.final_state_error * std::pow(kTighterBy, 2 * tries_left);
  };
  for (int attempt = 0;
       attempt < kTighterTries && !out.checks_passed &&
       within(out.checks.max_minimum_condition_violation, limit.minimum_condition) &&
       tolerance / kTighterBy >= kTightestTolerance && worth_a_try(attempt);
       ++attempt) {
    tolerance /= kTighterBy;
    if (!solve_again(built, out, tolerance)) break;
    solved_again = true;
    check(built, out);
  }
  accept_unstable_open_loop(built, solved_again, out);
  if (built.fixed_final_time > 0.0) compare_with_guessed_path(built, out);
  if (!out.checks_passed) out.message += "; the solution fails its independent checks (see checks)";
  warn_about_joint_limits(built, out);
  if (built.sample_period > 0.0 && out.success()) sample(built, out);
  return out;
}

}  // namespace mintime::solve
