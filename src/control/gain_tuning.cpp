#include "mintime/control/gain_tuning.hpp"

#include <cmath>
#include <limits>
#include <nlopt.hpp>

#include "mintime/core/error.hpp"

namespace mintime::control {

TuningResult tune_pd_gains(const std::function<double(const PdGains&)>& objective, PdGains start,
                           const TuningOptions& options) {
  if (!objective) throw InvalidArgument("tune_pd_gains: objective is empty");
  start.validate();
  check::positive("TuningOptions.initial_step", options.initial_step);
  check::positive("TuningOptions.gain_tolerance", options.gain_tolerance);
  if (options.max_evaluations <= 0)
    throw InvalidArgument("TuningOptions.max_evaluations: expected > 0");

  TuningResult result;
  result.start = start;
  result.start_objective = objective(start);
  check::finite("tune_pd_gains objective at the start", result.start_objective);
  result.gains = start;
  result.objective = result.start_objective;

  struct Context {
    const std::function<double(const PdGains&)>* objective;
    TuningResult* result;
    double fixed_k;  // NaN when k is searched
  } context{&objective, &result, options.tune_k ? std::nan("") : start.k};
  // Search variables: (log k, log rho), or log rho alone.
  const auto f = [](unsigned n, const double* z, double*, void* data) -> double {
    auto& c = *static_cast<Context*>(data);
    const PdGains gains =
        n == 2 ? PdGains{std::exp(z[0]), std::exp(z[1])} : PdGains{c.fixed_k, std::exp(z[0])};
    const double value = (*c.objective)(gains);
    ++c.result->evaluations;
    if (!std::isfinite(value)) return std::numeric_limits<double>::max();
    if (value < c.result->objective) {
      c.result->objective = value;
      c.result->gains = gains;
    }
    return value;
  };

  const auto algorithm = options.algorithm == TuningOptions::Algorithm::subplex
                             ? nlopt::LN_SBPLX
                             : nlopt::LN_NELDERMEAD;
  const unsigned n = options.tune_k ? 2 : 1;
  nlopt::opt opt(algorithm, n);
  opt.set_min_objective(f, &context);
  opt.set_xtol_abs(options.gain_tolerance);
  opt.set_maxeval(options.max_evaluations);
  opt.set_initial_step(std::vector<double>(n, std::log1p(options.initial_step)));
  std::vector<double> z = options.tune_k
                              ? std::vector<double>{std::log(start.k), std::log(start.rho)}
                              : std::vector<double>{std::log(start.rho)};
  double best = 0.0;
  try {
    const nlopt::result code = opt.optimize(z, best);
    result.status = code == nlopt::MAXEVAL_REACHED ? Status::max_iterations : Status::success;
    result.message = code == nlopt::MAXEVAL_REACHED ? "evaluation budget reached"
                                                    : "converged (gains tolerance)";
  } catch (const std::exception& e) {
    result.status = Status::not_converged;
    result.message = std::string("NLopt stopped: ") + e.what();
  }
  return result;
}

}  // namespace mintime::control
