#pragma once

#include <functional>
#include <string>

#include "mintime/control/saturated_pd.hpp"
#include "mintime/core/status.hpp"

namespace mintime::control {

struct TuningOptions {
  enum class Algorithm { subplex, nelder_mead };
  Algorithm algorithm = Algorithm::subplex;
  /// First simplex size relative to each gain [-]; the search runs in log(k), log(rho).
  double initial_step = 0.1;
  /// Stop when a step changes every gain by less than this fraction [-] (absolute in log gain).
  double gain_tolerance = 1e-4;
  int max_evaluations = 600;
  /// false: keep k at its start value and search rho alone (where settling time is flat in k).
  bool tune_k = true;
};

struct TuningResult {
  Status status = Status::success;
  std::string message;
  PdGains gains;           ///< best gains found
  double objective;        ///< objective at gains
  PdGains start;           ///< where the search started
  double start_objective;  ///< objective there
  int evaluations = 0;
};

/// Minimises objective(gains) over positive (k, rho) with NLopt's derivative-free Subplex (or
/// Nelder-Mead), from `start`. The objective must return a finite number for every positive pair
/// (penalise unsettled responses rather than returning NaN). The best point seen is returned even
/// when the budget runs out (status max_iterations).
TuningResult tune_pd_gains(const std::function<double(const PdGains&)>& objective, PdGains start,
                           const TuningOptions& options = {});

}  // namespace mintime::control
