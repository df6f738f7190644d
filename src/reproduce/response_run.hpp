#pragma once

#include <optional>
#include <string>

#include "mintime/control/closed_loop.hpp"
#include "mintime/control/response_summary.hpp"
#include "mintime/reproduce/reproduction.hpp"

namespace mintime::reproduce {

/// One simulated step response towards y1 = 0 with its summary.
struct Response {
  control::ClosedLoopResult result;
  control::ResponseSummary summary;
};

/// Continuous-time closed loop with the reproduction's integrator settings.
Response run_response(const models::ControlledSystem& plant, control::FeedbackLaw& law,
                      const Eigen::VectorXd& x0, double duration, double band);

/// The response as a table t, y1, y2, u at `points` uniformly spaced instants.
Series response_series(std::string name, std::string description, const Response& response,
                       const models::ControlledSystem& plant, int points);

/// Settling time, or `penalty` when the response does not settle (keeps optimisers finite).
double settling_or(const Response& response, double penalty);

/// Shortest decimal text of a number with `digits` significant digits, e.g. "125", "0.47".
std::string format_number(double value, int digits = 6);

/// Appends a record.
void add_record(Reproduction& reproduction, std::string quantity, std::optional<double> published,
                double computed, std::string unit, std::optional<double> tolerance,
                std::string note = {});

}  // namespace mintime::reproduce
