#include "mintime/indirect/time_energy_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "continuation_support.hpp"
#include "fixed_time_homotopies.hpp"
#include "fixed_time_start.hpp"
#include "homotopy_steps.hpp"
#include "mintime/core/error.hpp"
#include "mintime/indirect/path_energy.hpp"
#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/weight_continuation.hpp"
#include "small_moves.hpp"

namespace mintime::indirect {

using detail::collocation_at;
using detail::end_hamiltonian;
using detail::failure_status;
using detail::fill_from_bvp;
using detail::FreeTimeStart;
using detail::scaled_start;
using detail::step_of;
using detail::trivial_transfer;
using detail::validate_continuation;
using detail::validate_step_options;
using detail::weights_text;

namespace {

/// From a fixed-time solution to the free-time problem where the scaling does not apply (a fuel
/// term's dead zone |sigma| <= F does not scale with the costates; h0 >= 0; scaled_start off):
/// the free-time BVP with the boundary condition H(T) = (1 - s) H0, H0 the fixed-time solution's
/// constant H, for s from 0 (the fixed-time solution itself, at its T) to 1, where it is the
/// free-time problem at start.eps (solved at the final tolerance when that is eps_end).
/// The first BVP with H(T) = 0 asks Newton to move T and rescale every costate at once; this
/// moves them a step at a time (detail::HomotopySteps). Empty when s = 1 is not reached.
std::optional<IndirectSolution> hamiltonian_homotopy(ocp::DifferentiableDynamics& dynamics,
                                                     const ocp::TimeEnergyProblem& problem,
                                                     const ContinuationOptions& options,
                                                     const FreeTimeStart& start,
                                                     std::vector<ContinuationStep>& log) {
  const double h0 = end_hamiltonian(dynamics, problem, start.eps, start.y);
  if (!std::isfinite(h0)) return std::nullopt;
  bvp::BvpSolution now;
  now.mesh = start.mesh;
  now.y = start.y;
  now.p = Eigen::VectorXd::Constant(1, start.T);
  const double reached = detail::follow_homotopy(
      now, options.max_steps,
      [&](double next, const bvp::BvpSolution& guess) -> std::optional<bvp::BvpSolution> {
        const bvp::BvpProblem P =
            pmp_boundary_value_problem(dynamics, problem, start.eps, 0.0, (1.0 - next) * h0);
        bvp::BvpSolution solved =
            bvp::solve_bvp(P, guess.mesh, guess.y, guess.p,
                           collocation_at(options, next >= 1.0 && start.eps == options.eps_end));
        ContinuationStep entry = step_of(start.eps, solved);
        std::ostringstream label;
        label.precision(4);
        label << "H(T) = " << (1.0 - next) * h0 << " (s = " << next << "): ";
        entry.message = label.str() + entry.message;
        options.record(log, std::move(entry));
        if (!log.back().accepted) return std::nullopt;
        return solved;
      });
  if (reached < 1.0) return std::nullopt;
  IndirectSolution out;
  out.bvp = std::move(now);
  out.eps = start.eps;
  out.final_time = out.bvp.p[0];
  return out;
}

/// The first free-time BVP from `start` (still far from its solution when the scaling does not
/// apply), then the continuation to eps_end; the log goes on from `log`. With `homotopy` (start
/// is an unscaled fixed-time solution) a failed first BVP is tried again through
/// hamiltonian_homotopy. A failure of the first BVP is reported after `failure_prefix`.
IndirectSolution free_time_from(ocp::DifferentiableDynamics& dynamics,
                                const ocp::TimeEnergyProblem& problem,
                                const ContinuationOptions& options, const FreeTimeStart& start,
                                std::vector<ContinuationStep> log,
                                const std::string& failure_prefix = "", bool homotopy = false) {
  IndirectSolution out;
  out.log = std::move(log);
  const bvp::BvpProblem P = pmp_boundary_value_problem(dynamics, problem, start.eps);
  bvp::CollocationOptions first = collocation_at(options, start.eps == options.eps_end);
  first.stop_without_descent = false;
  out.bvp = bvp::solve_bvp(P, start.mesh, start.y, Eigen::VectorXd::Constant(1, start.T), first);
  options.record(out.log, step_of(start.eps, out.bvp));
  out.eps = start.eps;
  out.final_time = out.bvp.p[0];
  if (out.log.back().accepted) return continue_time_energy(dynamics, problem, out, options);
  std::ostringstream message;
  message.precision(4);
  message << failure_prefix << "the first free-time BVP (eps = " << start.eps
          << ") failed: " << out.log.back().message;
  if (homotopy) {
    if (std::optional<IndirectSolution> free =
            hamiltonian_homotopy(dynamics, problem, options, start, out.log)) {
      free->log = std::move(out.log);
      return continue_time_energy(dynamics, problem, *free, options);
    }
    message << "; through H(T) = (1 - s) H0 from the fixed-time start it failed too";
  }
  out.status = failure_status(out.bvp);
  out.message = message.str();
  return out;
}

/// The T of the next fixed-time start. Converged starts bound it: one too short for the scaling
/// (its scaled eps far below eps_end) from below, one too long (h0 >= 0) from above, and T then
/// bisects geometrically. A start that does not converge tells no side (T too short for the
/// bounds, or so long that the minimum-energy motion strays far from the guess): T walks outwards
/// from the guess, x2, /2, x4, /4, ..., inside the bounds; with one bound known, it first bisects
/// between that bound and the nearest failure beyond it. With failures between the two bounds, T
/// bisects between each bound and the failure nearest to it, the sides in turn, the too-short one
/// first (its neighbours scale to eps just above eps_end): near a converged start Newton is most
/// likely to converge again. 0 when nothing is left to try.
class FinalTimeSearch {
 public:
  explicit FinalTimeSearch(double guess) : guess_(guess), tried_{guess} {}
  void too_short(double T) { low_ = std::max(low_, T); }
  void too_long(double T) { high_ = std::min(high_, T); }
  void failed(double T) { failures_.push_back(T); }
  /// Every T handed out, the guess first.
  const std::vector<double>& tried() const { return tried_; }
  /// After the walk, further out: x64, /64, x256, /256, x1024, /1024 of the guess (inside the
  /// bounds, not tried yet); 0 when those are used up.
  double far() {
    const double T = outwards(far_, 6, 2, 6);
    return T > 0.0 ? take(T) : 0.0;
  }

  double next() {
    double above = kInf, below = 0.0;  // the nearest failures between the bounds
    for (const double T : failures_) {
      if (T > low_ && T < high_) {
        above = std::min(above, T);
        below = std::max(below, T);
      }
    }
    // Each side's bisection point; not finite or 0 where that side has nothing to bisect.
    const double from_low = std::sqrt(low_ * std::min(above, high_));
    const double from_high = std::sqrt(std::max(below, low_) * high_);
    const bool low_side = std::isfinite(from_low) && from_low > 0.0;
    const bool high_side = std::isfinite(from_high) && from_high > 0.0;
    double T = 0.0;
    if (!low_side && !high_side) {
      T = walk();
    } else if (low_side && high_side && from_low != from_high) {
      const double first = low_turn_ ? from_low : from_high;
      T = fresh(first) ? first : low_turn_ ? from_high : from_low;
      low_turn_ = T == from_high;
    } else {
      T = low_side ? from_low : from_high;
    }
    return fresh(T) ? take(T) : 0.0;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kApart = 1.01;  // closer T give the same answer

  /// Inside the bounds, a normal number, and not within kApart of a T already tried.
  bool fresh(double T) const {
    return std::isnormal(T) && T > low_ && T < high_ &&
           std::none_of(tried_.begin(), tried_.end(),
                        [&](double t) { return std::max(t, T) < kApart * std::min(t, T); });
  }
  double take(double T) {
    tried_.push_back(T);
    return T;
  }
  /// The next fresh T of x2, /2, x4, /4, ... around the guess; 0 past 2^100 either way.
  double walk() { return outwards(walk_, 1, 1, 200); }
  /// The next fresh T of guess x 2^e, guess / 2^e for e = first, first + step, ..., `count` of
  /// them in all; `index` counts those handed out or skipped. 0 when they are used up.
  double outwards(int& index, int first, int step, int count) const {
    while (index < count) {
      const int k = index++;
      const double factor = std::ldexp(1.0, first + step * (k / 2));
      const double T = k % 2 == 0 ? guess_ * factor : guess_ / factor;
      if (fresh(T)) return T;
    }
    return 0.0;
  }

  double guess_, low_ = 0.0, high_ = kInf;
  std::vector<double> failures_, tried_;
  int walk_ = 0, far_ = 0;
  bool low_turn_ = true;  // whose bisection comes next, with failures between the bounds
};

/// The fixed-time starts searched over T, each from guessed paths (or, `warm`, from the nearest
/// fixed-time solution found and by moving the target), then the continuation from the best one;
/// the log goes on from `earlier`.
IndirectSolution search_starts_and_continue(ocp::DifferentiableDynamics& dynamics,
                                            const ocp::TimeEnergyProblem& problem,
                                            const ContinuationOptions& options, bool warm,
                                            std::vector<ContinuationStep> earlier) {
  IndirectSolution out;
  out.log = std::move(earlier);
  // The fixed-time start is searched over T (FinalTimeSearch): a T too short for the bounds has
  // no solution (the controls saturate everywhere and Newton's matrix is singular); a T too long
  // (h0 >= 0, e.g. holding an arm against gravity costs energy over time) cannot be scaled into
  // a free-time solution, and the free-time solve from it can land on an extremal that is no
  // minimiser; under gravity the minimum-energy motion of a long T also strays far from any guess.
  // A fuel term's dead zone |sigma| <= F does not scale with the costates: no scaled start.
  const bool scaling = options.scaled_start && !problem.has_fuel();
  FinalTimeSearch search(options.final_time_guess);
  std::optional<FreeTimeStart> start;
  // Scaled past eps_end, a start is a solution below it, from which the continuation could rise
  // to eps_end: kept in case no T gives one above (rising from near bang-bang is harder).
  std::vector<FreeTimeStart> below_end;
  std::vector<double> straight_line;     // T whose start came from the straight line
  detail::FixedTimeSolutions converged;  // warm: the fixed-time solutions found, guesses at other T
  bool falling = false;                  // start scaled above eps_end
  for (int attempt = 0;; ++attempt) {
    // Past the search's budget with nothing converged at any T from the guessed paths: further
    // out (a long move under weak bounds, or a short one, takes a T the walk did not reach). Not
    // with warm starts, whose moving targets at such T cost far more than a guess, and not on the
    // meshes for a fast mode, which grow with T (an arm the bounds cannot hold spent 23 of 33 s
    // failing on 5 000 nodes at T = 64 to 1 024 s; 10 s without).
    const bool within_budget = attempt <= options.final_time_search;
    if (!within_budget && (start || warm || options.final_time_search == 0)) break;
    const double T = attempt == 0    ? options.final_time_guess
                     : within_budget ? search.next()
                                     : search.far();
    if (!(T > 0.0)) break;
    detail::FixedTimeGuess source{};
    const bvp::CollocationOptions collocation = collocation_at(options, false);
    const bvp::BvpSolution fixed =
        warm ? detail::fixed_time_from_nearby_or_moving_target(
                   dynamics, problem, options, options.eps_start, T, collocation,
                   "fixed-time start", converged, out.log, source)
             : detail::fixed_time_from_guesses(dynamics, problem, options, options.eps_start, T,
                                               collocation, "fixed-time start", out.log, source,
                                               within_budget);
    if (fixed.status != Status::success) {
      search.failed(T);
      continue;
    }
    // Not scaled: solved at eps_start as it is (the last one, when none scales).
    start = FreeTimeStart{options.eps_start, T, fixed.mesh, fixed.y};
    if (!scaling) break;
    if (source == detail::FixedTimeGuess::straight_line) straight_line.push_back(T);
    if (warm) converged.emplace_back(T, fixed);
    FreeTimeStart scaled = scaled_start(dynamics, problem, options.eps_start, T, fixed);
    if (scaled.eps > options.eps_end) {
      start = std::move(scaled);
      falling = true;
      break;
    }
    if (scaled.eps > 0.0)
      search.too_short(T);
    else
      search.too_long(T);
    if (scaled.eps > 1e-6 * options.eps_end) below_end.push_back(std::move(scaled));
  }
  const auto closest_first = [](const FreeTimeStart& a, const FreeTimeStart& b) {
    return a.eps > b.eps;
  };
  std::stable_sort(below_end.begin(), below_end.end(), closest_first);
  if (!falling && !below_end.empty()) {
    start = std::move(below_end.front());
    below_end.erase(below_end.begin());
  }
  if (!start) {
    std::ostringstream prefix;
    prefix.precision(4);
    prefix << "no fixed-time start converged, for T =";
    for (const double T : search.tried()) prefix << ' ' << T;
    prefix << " s (is the target reachable within the bounds? a final_time_guess near the "
              "expected time helps)";
    if (warm) {
      out.status = Status::numerical_failure;
      out.message = prefix.str();
      return out;
    }
    // The free-time problem from the guess, once.
    start = FreeTimeStart{options.eps_start, options.final_time_guess, {}, {}};
    detail::fixed_time_start_guess(dynamics, problem, options, options.eps_start,
                                   options.final_time_guess, false, start->mesh, start->y);
    prefix << ", and ";
    return free_time_from(dynamics, problem, options, *start, std::move(out.log), prefix.str());
  }
  IndirectSolution first = free_time_from(dynamics, problem, options, *start, std::move(out.log),
                                          "", !start->scaled && options.hamiltonian_homotopy);
  if (first.status == Status::success || !scaling) return first;

  // No start converged above eps_end, or the continuation failed from the one that did (from
  // below, a branch of extremals can fold back short of eps_end). Other extremals may reach it:
  // the guess path at each T where the straight line converged (it often lands on another
  // extremal there), then the starts kept below eps_end, each once, closest to eps_end first.
  std::vector<ContinuationStep> log = std::move(first.log);
  std::vector<FreeTimeStart> above_end;
  if (options.guess_path) {
    for (const double T : straight_line) {
      const bvp::BvpSolution fixed = detail::fixed_time_attempt(
          dynamics, problem, options, options.eps_start, T, true, collocation_at(options, false),
          "another fixed-time start", log);
      if (fixed.status != Status::success) continue;
      FreeTimeStart scaled = scaled_start(dynamics, problem, options.eps_start, T, fixed);
      if (scaled.eps > options.eps_end)
        above_end.push_back(std::move(scaled));
      else if (scaled.eps > 1e-6 * options.eps_end)
        below_end.push_back(std::move(scaled));
    }
  }
  // Above eps_end the nearest first (the shortest continuation), then the nearest below it.
  std::stable_sort(above_end.begin(), above_end.end(),
                   [](const FreeTimeStart& a, const FreeTimeStart& b) { return a.eps < b.eps; });
  std::stable_sort(below_end.begin(), below_end.end(), closest_first);
  above_end.insert(above_end.end(), std::make_move_iterator(below_end.begin()),
                   std::make_move_iterator(below_end.end()));
  for (const FreeTimeStart& other : above_end) {
    IndirectSolution s = free_time_from(dynamics, problem, options, other, std::move(log));
    if (s.status == Status::success) return s;
    log = std::move(s.log);
  }
  first.log = std::move(log);
  if (!above_end.empty())
    first.message += "; from " + std::to_string(above_end.size()) + " further start" +
                     (above_end.size() == 1 ? "" : "s") + " the continuation failed too";
  return first;
}

/// solve_time_energy with the problem's weights only, its fixed-time starts from guessed paths or
/// (`warm`) from nearby solutions and moving targets; the log goes on from `earlier`.
IndirectSolution solve_with_given_weights(ocp::DifferentiableDynamics& dynamics,
                                          const ocp::TimeEnergyProblem& problem,
                                          const ContinuationOptions& options, bool warm,
                                          std::vector<ContinuationStep> earlier = {}) {
  problem.validate(dynamics.state_dim(), dynamics.control_dim());
  validate_continuation(options);
  if (!(options.eps_end <= options.eps_start))
    throw InvalidArgument("ContinuationOptions: expected eps_end <= eps_start");
  IndirectSolution out;
  if (trivial_transfer(problem, out)) return out;
  return search_starts_and_continue(dynamics, problem, options, warm, std::move(earlier));
}

/// The log of `earlier` followed by the steps `later` added after `from_size` entries of its own.
void append_log(std::vector<ContinuationStep>& earlier, const IndirectSolution& later,
                std::size_t from_size) {
  earlier.insert(earlier.end(), later.log.begin() + static_cast<std::ptrdiff_t>(from_size),
                 later.log.end());
}

/// solve_time_energy's second route, after the first (`given`, with the problem's weights)
/// failed: the continuation with `balanced` weights to eps_end, then the weights changed to the
/// problem's there (continue_in_weights); where that stalls (a fold in the weights, typical where
/// eps_end still weighs energy heavily), the balanced continuation goes on to kLowerEps eps_end,
/// where the controls are near bang-bang and the weights matter little, changes them there (both
/// at the intermediate tolerance) and rises back to eps_end with the problem's weights.
IndirectSolution through_balanced_weights(ocp::DifferentiableDynamics& dynamics,
                                          const ocp::TimeEnergyProblem& problem,
                                          const ContinuationOptions& options,
                                          const Eigen::VectorXd& balanced,
                                          const IndirectSolution& given, bool warm) {
  constexpr double kLowerEps = 1e-2;
  ContinuationOptions labelled = options;
  labelled.step_label = options.step_label + "balanced weights: ";
  ocp::TimeEnergyProblem balanced_problem = problem;
  balanced_problem.weights = balanced;
  std::ostringstream route;
  route.precision(4);
  const std::string starts = warm ? " and fixed-time starts by moving the target" : "";
  // given's message already tells the earlier routes where they are the warm ones' predecessors.
  if (warm)
    route << given.message;
  else
    route << "the problem's weights failed (" << given.message << ")";
  route << "; with input-balanced weights W = " << weights_text(balanced) << starts << ": ";
  std::vector<ContinuationStep> log = given.log;
  // Unless the problem's weights are reached, the answer is the first route's failure: what the
  // other routes found is for other weights.
  const auto failed = [&](const std::string& why) {
    IndirectSolution out = given;
    out.log = log;
    out.message = route.str() + why;
    return out;
  };
  IndirectSolution first = solve_with_given_weights(dynamics, balanced_problem, labelled, warm, {});
  append_log(log, first, 0);
  first.log.clear();
  if (first.status != Status::success) return failed(first.message);
  route << "reached eps = " << first.eps << ", then ";
  IndirectSolution out = continue_in_weights(dynamics, problem, first, balanced, options);
  append_log(log, out, 0);
  // A success says first what it reached, then how.
  const std::string why_balanced =
      (warm ? "its fixed-time start found by moving the target, " : "") +
      std::string("as the problem's weights failed: ") + given.message;
  if (out.status == Status::success) {
    out.log = std::move(log);
    out.message += "; started with input-balanced weights W = " + weights_text(balanced) +
                   " and changed to the problem's at eps_end, " + why_balanced;
    return out;
  }
  // The detour below eps_end only has to start the rise back, as the steps before eps_end do: at
  // their tolerance, folds are crossed on meshes a fraction of the final tolerance's.
  ContinuationOptions detour = options;
  if (options.intermediate_tolerance > 0.0)
    detour.collocation.tolerance =
        std::max(options.collocation.tolerance, options.intermediate_tolerance);
  ContinuationOptions lower = labelled;
  lower.eps_end = kLowerEps * options.eps_end;
  lower.collocation = detour.collocation;
  std::ostringstream through;
  through.precision(4);
  through << out.message << "; on to eps = " << lower.eps_end << " instead: ";
  const IndirectSolution deeper = continue_time_energy(dynamics, balanced_problem, first, lower);
  append_log(log, deeper, 0);
  if (deeper.status != Status::success) return failed(through.str() + deeper.message);
  const IndirectSolution changed = continue_in_weights(dynamics, problem, deeper, balanced, detour);
  append_log(log, changed, deeper.log.size());
  if (changed.status != Status::success) return failed(through.str() + changed.message);
  IndirectSolution from = changed;
  from.log.clear();
  out = continue_time_energy(dynamics, problem, from, options);
  append_log(log, out, 0);
  out.log = std::move(log);
  if (out.status == Status::success) {
    std::ostringstream how;
    how.precision(4);
    how << "; started with input-balanced weights W = " << weights_text(balanced)
        << ", changed to the problem's at eps = " << lower.eps_end
        << " and rose back to eps_end with them, " << why_balanced;
    out.message += how.str();
    return out;
  }
  through << changed.message << ", then with them back up: " << out.message;
  out.message = route.str() + through.str();  // a partial result for the problem's weights
  return out;
}

/// solve_time_energy on the problem as it is given (no scaling), without its last route.
IndirectSolution solve_by_starts(ocp::DifferentiableDynamics& dynamics,
                                 const ocp::TimeEnergyProblem& problem,
                                 const ContinuationOptions& options) {
  // The routes from the cheapest: starts from guessed paths with the problem's weights, then with
  // input-balanced ones, then starts from moving targets, with either.
  IndirectSolution out = solve_with_given_weights(dynamics, problem, options, false);
  if (out.status == Status::success) return out;
  Eigen::VectorXd balanced;
  if (options.balanced_weights_start) {
    // Weights within a factor kCloseWeights of each other in shape make the same start problem.
    constexpr double kCloseWeights = 10.0;
    balanced = input_balanced_weights(dynamics, problem);
    if (balanced.size() != 0) {
      const Eigen::ArrayXd ratio =
          balanced.array() / problem.weight_vector(balanced.size()).array();
      if (ratio.maxCoeff() < kCloseWeights * ratio.minCoeff()) balanced.resize(0);
    }
  }
  if (balanced.size() != 0) {
    out = through_balanced_weights(dynamics, problem, options, balanced, out, false);
    if (out.status == Status::success) return out;
  }
  if (!options.moving_target_start) return out;
  IndirectSolution warm = solve_with_given_weights(dynamics, problem, options, true, out.log);
  if (warm.status == Status::success) {
    warm.message +=
        "; from a fixed-time start found by moving the target, as those from "
        "guessed paths failed: " +
        out.message;
    return warm;
  }
  // The partial result that came nearer eps_end stands, with both messages and the whole log.
  // (A solution is filled only where a free-time BVP converged: a failed first BVP has none.)
  const auto distance = [&](const IndirectSolution& s) {
    return s.time.empty() ? std::numeric_limits<double>::infinity()
                          : std::abs(std::log(s.eps / options.eps_end));
  };
  std::string message =
      out.message + "; from fixed-time starts found by moving the target: " + warm.message;
  std::vector<ContinuationStep> log = std::move(warm.log);  // the earlier routes' steps first
  if (distance(warm) < distance(out)) out = std::move(warm);
  out.log = std::move(log);
  out.message = std::move(message);
  if (balanced.size() != 0)
    return through_balanced_weights(dynamics, problem, options, balanced, out, true);
  return out;
}

/// solve_time_energy's last route for a cost with fuel, after the others failed (`given`): the
/// problem without its fuel term to eps_end (its starts meet no dead zone |sigma| <= F, where
/// du*/dsigma = 0), then the fuel weights raised from 0 to F there (continue_in_cost). `given`,
/// with what this route reached, where it fails.
IndirectSolution through_rising_fuel(ocp::DifferentiableDynamics& dynamics,
                                     const ocp::TimeEnergyProblem& problem,
                                     const ContinuationOptions& options, IndirectSolution given) {
  ocp::TimeEnergyProblem smooth = problem;
  smooth.fuel_weights.resize(0);
  ContinuationOptions labelled = options;
  labelled.step_label = options.step_label + "without fuel: ";
  IndirectSolution first = solve_by_starts(dynamics, smooth, labelled);
  std::vector<ContinuationStep> log = std::move(given.log);
  append_log(log, first, 0);
  std::ostringstream how;
  how.precision(4);
  if (first.status != Status::success) {
    given.log = std::move(log);
    given.message += "; without its fuel term it failed too: " + first.message;
    return given;
  }
  first.log.clear();
  IndirectSolution out;
  const Eigen::VectorXd F = problem.fuel_weights;
  const double s = detail::continue_in_cost(
      dynamics,
      [&](double next) {
        ocp::TimeEnergyProblem at = problem;  // at s = 1 the problem's own F, not a rounding
        if (next < 1.0) at.fuel_weights = next * F;
        return at;
      },
      first, options, "fuel", out);
  append_log(log, out, 0);
  out.log = std::move(log);
  if (s >= 1.0) {
    out.status = Status::success;
    how << "reached eps = " << out.eps << ": T = " << out.final_time << " s on "
        << out.bvp.mesh.size() << " nodes; the fuel term raised from 0 there, after the problem "
        << "without it " << first.message << ", as the problem with it failed: " << given.message;
    out.message = how.str();
    return out;
  }
  how << "; without its fuel term it reached eps = " << first.eps
      << ", but raising the fuel from there stalled at s = " << s << " of 1";
  if (!out.log.empty()) how << ": " << out.log.back().message;
  given.log = std::move(out.log);
  given.message += how.str();
  return given;
}

/// solve_time_energy on the problem as it is given (no scaling).
IndirectSolution solve_time_energy_as_posed(ocp::DifferentiableDynamics& dynamics,
                                            const ocp::TimeEnergyProblem& problem,
                                            const ContinuationOptions& options) {
  IndirectSolution out = solve_by_starts(dynamics, problem, options);
  if (out.status == Status::success || !problem.has_fuel()) return out;
  return through_rising_fuel(dynamics, problem, options, std::move(out));
}

/// (1/2) int u'Wu dt of a minimum-energy BVP solution over T, as its checks will measure it.
double energy_of(ocp::DifferentiableDynamics& dynamics, const ocp::TimeEnergyProblem& problem,
                 const bvp::BvpSolution& s, double T) {
  return cost_integrals(dynamics, problem, s, 1.0, T, true).energy_term;
}

/// solve_minimum_energy on the problem as it is given (no scaling).
IndirectSolution minimum_energy_as_posed(ocp::DifferentiableDynamics& dynamics,
                                         const ocp::TimeEnergyProblem& problem, double final_time,
                                         const ContinuationOptions& options) {
  detail::validate_minimum_energy(dynamics, problem, final_time, "solve_minimum_energy");
  validate_step_options(options);
  IndirectSolution out;
  out.fixed_time = true;
  out.eps = 1.0;  // J = int (1/2) u'Wu: the time term is a constant T
  out.final_time = final_time;
  detail::FixedTimeGuess source{};
  out.bvp = detail::fixed_time_from_guesses(dynamics, problem, options, 1.0, final_time,
                                            options.collocation, "minimum energy", out.log, source);
  // An extremal that costs more than the control driving the guessed path (path_energy, where
  // that control is admissible) is not the minimum: the slower routes then look for a cheaper one.
  const std::optional<double> reference =
      options.guess_path ? path_energy(dynamics, problem, options.guess_path, final_time)
                         : std::nullopt;
  const double tolerance = options.collocation.tolerance;
  const auto costs_more = [&](double J) {
    return reference && dearer_than_path(J, *reference, tolerance);
  };
  std::optional<double> best;  // the energy of out.bvp, where that is a solution
  if (out.bvp.status == Status::success) best = energy_of(dynamics, problem, out.bvp, final_time);
  std::string route;  // how the slower routes went, where they were tried
  if ((!best || costs_more(*best)) && options.moving_target_start) {
    // Each route at the intermediate tolerance, then the answer at the final one from it: the
    // target moved from where the holding motion ends, then T stretched from another one, then
    // either followed in arclength past where it stalled. The cheapest answer is kept; the
    // first that costs no more than the guessed path's control ends the search.
    std::string why_slower = best ? ", as the guessed paths' extremal cost more than the guessed "
                                    "path's control"
                                  : ", as the guessed paths failed";
    std::string stops;  // why each route stopped
    const auto answer_from = [&](const bvp::BvpSolution& reached, const std::string& how) {
      if (reached.status != Status::success) {
        stops += "; " + reached.message;
        return false;
      }
      bvp::BvpSolution answer =
          bvp::solve_bvp(pmp_boundary_value_problem(dynamics, problem, 1.0, final_time),
                         reached.mesh, reached.y, Eigen::VectorXd(0), options.collocation);
      options.record(out.log, detail::fixed_time_step(
                                  1.0, final_time, answer,
                                  "minimum energy at the final tolerance: " + answer.message));
      if (answer.status != Status::success) {
        stops += "; " + how + " it converged at the intermediate tolerance, but not at the " +
                 "final one from there: " + answer.message;
        return false;
      }
      const double J = energy_of(dynamics, problem, answer, final_time);
      if (best && !dearer_than_path(*best, J, tolerance)) {  // no cheaper beyond the noise
        stops += "; " + how + " it reached an extremal no cheaper";
        return false;
      }
      if (best) {
        std::ostringstream dearer;
        dearer.precision(6);
        dearer << ", as the extremal found before cost more (J = " << *best
               << ") than the guessed path's control (" << *reference << ")";
        why_slower = dearer.str();
      }
      best = J;
      out.bvp = std::move(answer);
      route = "; " + how + why_slower;
      return !costs_more(*best);
    };
    const bvp::CollocationOptions intermediate = collocation_at(options, false);
    std::optional<detail::HomotopyStall> target_stall;
    std::vector<detail::HomotopyStall> stalls;  // the moving target's, then the stretches'
    bool done = answer_from(
        detail::fixed_time_by_moving_target(dynamics, problem, options, 1.0, final_time,
                                            intermediate, "minimum energy", out.log, &target_stall),
        "from a moving target");
    done = done || answer_from(detail::fixed_time_by_stretching_time(
                                   dynamics, problem, options, 1.0, final_time, intermediate,
                                   "minimum energy", out.log, &stalls),
                               "through other final times");
    if (target_stall) stalls.insert(stalls.begin(), std::move(*target_stall));
    for (detail::HomotopyStall& stall : stalls) {
      if (done) break;
      const std::string what = stall.what;
      std::string summary;
      const bvp::BvpSolution past =
          detail::fixed_time_past_folds(dynamics, problem, options, 1.0, final_time, intermediate,
                                        std::move(stall), "minimum energy", out.log, summary);
      done = answer_from(
          past, "from " + what + " in arclength (" + summary + "), past where its steps stalled");
    }
    if (!best)
      route = stops;
    else if (costs_more(*best))
      route += "; no route found an extremal cheaper than the guessed path's control" + stops;
  }
  out.status = out.bvp.status;
  std::ostringstream T;  // %g-like: a T of 1e-9 s is not "0.000000"
  T.precision(6);
  T << final_time;
  out.message =
      out.status == Status::success
          ? "minimum energy in T = " + T.str() + " s: " + out.bvp.message + route
          : "the minimum-energy BVP (T = " + T.str() + " s) failed: " + out.bvp.message + route;
  fill_from_bvp(dynamics, problem, out);
  return out;
}

}  // namespace

IndirectSolution solve_time_energy(ocp::DifferentiableDynamics& dynamics,
                                   const ocp::TimeEnergyProblem& problem,
                                   const ContinuationOptions& options) {
  return detail::with_small_moves_scaled(dynamics, problem, options, solve_time_energy_as_posed);
}

IndirectSolution solve_minimum_energy(ocp::DifferentiableDynamics& dynamics,
                                      const ocp::TimeEnergyProblem& problem, double final_time,
                                      const ContinuationOptions& options) {
  return detail::with_small_moves_scaled(
      dynamics, problem, options,
      [final_time](ocp::DifferentiableDynamics& d, const ocp::TimeEnergyProblem& p,
                   const ContinuationOptions& o) {
        return minimum_energy_as_posed(d, p, final_time, o);
      });
}

}  // namespace mintime::indirect
