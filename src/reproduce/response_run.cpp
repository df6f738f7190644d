#include "response_run.hpp"

#include <cmath>
#include <cstdio>

namespace mintime::reproduce {

Response run_response(const models::ControlledSystem& plant, control::FeedbackLaw& law,
                      const Eigen::VectorXd& x0, double duration, double band) {
  control::SimulationOptions options;
  options.duration = duration;
  // 1e-8 keeps settling times accurate to far more digits than the paper prints (they move by
  // < 1e-7 s between 1e-8 and 1e-10).
  options.integrator.absolute_tolerance = 1e-8;
  options.integrator.relative_tolerance = 1e-8;
  Response response{control::simulate(plant, law, x0, options), {}};
  response.summary = control::summarize_response(response.result, plant, 0.0, band);
  return response;
}

Series response_series(std::string name, std::string description, const Response& response,
                       const models::ControlledSystem& plant, int points) {
  Series series{std::move(name), std::move(description), {{"t", "y1", "y2", "u"}, {}}};
  const Trajectory& trajectory = response.result.trajectory;
  const double t0 = trajectory.initial_time(), t1 = trajectory.final_time();
  Eigen::VectorXd y(plant.output_dim());
  for (int i = 0; i < points; ++i) {
    const double t = t0 + (t1 - t0) * i / (points - 1);
    plant.output(trajectory.state(t), y);
    series.table.add_row({t, y[0], y[1], trajectory.control(t)[0]});
  }
  return series;
}

std::string format_number(double value, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

double settling_or(const Response& response, double penalty) {
  const double t = response.summary.settling_time;
  return std::isfinite(t) && response.result.status == Status::success ? t : penalty;
}

void add_record(Reproduction& reproduction, std::string quantity, std::optional<double> published,
                double computed, std::string unit, std::optional<double> tolerance,
                std::string note) {
  reproduction.records.push_back(
      {std::move(quantity), published, computed, std::move(unit), tolerance, std::move(note)});
}

}  // namespace mintime::reproduce
