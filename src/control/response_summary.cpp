#include "mintime/control/response_summary.hpp"

#include <cmath>

namespace mintime::control {

ResponseSummary summarize_response(const ClosedLoopResult& result,
                                   const models::ControlledSystem& plant, double target,
                                   double fraction) {
  const ScalarSignal y1 = ScalarSignal::output(result.trajectory, plant, 0);
  const double move = target - y1.value.front();
  ResponseSummary summary{result.status, settling_time(y1, target, move, fraction),
                          overshoot_percent(y1, target, move),
                          control_effort(result.trajectory, 0)};
  if (summary.status == Status::success && std::isnan(summary.settling_time))
    summary.status = Status::not_settled;
  return summary;
}

}  // namespace mintime::control
