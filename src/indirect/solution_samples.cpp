#include "mintime/indirect/solution_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mintime/core/error.hpp"
#include "pmp_point.hpp"

namespace mintime::indirect {
namespace {

/// A last multiple of the period within this share of a period of T is T itself (rounding of
/// k * period), not a sample a hair before it.
constexpr double kSameInstant = 1e-9;

}  // namespace

std::size_t sample_count(double final_time, double period) {
  check::non_negative("final time [s]", final_time);
  check::positive("sample period [s]", period);
  const double steps = std::floor(final_time / period + kSameInstant);
  // Past any count a caller could take (and past what size_t holds exactly): saturated.
  if (!(steps < 1e18)) return std::numeric_limits<std::size_t>::max();
  const auto count = static_cast<std::size_t>(steps) + 1;
  // A period longer than T takes T itself after t = 0, however much longer.
  const bool end_is_a_sample =
      steps == 0.0 ? final_time == 0.0 : final_time - steps * period <= kSameInstant * period;
  return end_is_a_sample ? count : count + 1;
}

SolutionSamples sample_solution(ocp::DifferentiableDynamics& dynamics,
                                const ocp::TimeEnergyProblem& problem,
                                const IndirectSolution& solution, double period,
                                std::size_t max_samples) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  problem.validate(nx, nu);
  if (!solution.has_solution() || solution.bvp.mesh.size() < 2 || !(solution.final_time > 0.0))
    throw InvalidArgument("sample_solution: the solution has no trajectory to sample");
  if (solution.bvp.y.rows() != 2 * nx)
    throw InvalidArgument("sample_solution: the solution is not of these dynamics");
  const double T = solution.final_time;
  const std::size_t count = sample_count(T, period);
  if (count > max_samples) {
    std::ostringstream why;
    why << "sample period " << period << " s: " << count << " samples over T = " << T
        << " s, more than the " << max_samples << " allowed";
    throw InvalidArgument(why.str());
  }
  const Trajectory cubic = solution.bvp.trajectory();  // y = (x, lam) in s = t / T
  detail::PmpPoint point(dynamics, problem, solution.eps);
  SolutionSamples out;
  out.time.resize(count);
  out.states.resize(nx, static_cast<Eigen::Index>(count));
  out.costates.resize(nx, static_cast<Eigen::Index>(count));
  out.controls.resize(nu, static_cast<Eigen::Index>(count));
  out.switching.resize(nu, static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    const double t = k + 1 == count ? T : std::min(static_cast<double>(k) * period, T);
    const auto c = static_cast<Eigen::Index>(k);
    const Eigen::VectorXd y = cubic.state(std::clamp(t / T, 0.0, 1.0));
    out.time[k] = t;
    out.states.col(c) = y.head(nx);
    out.costates.col(c) = y.tail(nx);
    point.evaluate(out.states.col(c), out.costates.col(c));
    out.controls.col(c) = point.law.u;
    out.switching.col(c) = point.sigma;
  }
  return out;
}

}  // namespace mintime::indirect
