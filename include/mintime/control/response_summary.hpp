#pragma once

#include "mintime/control/closed_loop.hpp"
#include "mintime/control/response_metrics.hpp"

namespace mintime::control {

/// The figures of merit of one step response of output y1 towards `target`.
struct ResponseSummary {
  Status status;             ///< the simulation's status, or not_settled
  double settling_time;      ///< [s]; NaN when not settled within the simulated time
  double overshoot_percent;  ///< [%] of the move
  ControlEffort effort;      ///< of input 0
};

/// Settling time for a band of +-fraction of the move (e.g. 0.02), overshoot and effort.
ResponseSummary summarize_response(const ClosedLoopResult& result,
                                   const models::ControlledSystem& plant, double target,
                                   double fraction);

}  // namespace mintime::control
