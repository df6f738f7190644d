#include "mintime/control/response_metrics.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>

#include "mintime/core/error.hpp"
#include "mintime/core/hermite.hpp"

namespace mintime::control {
namespace {

/// Roots in (0, 1) of the derivative of the cubic Hermite segment i (in the unit variable).
std::vector<double> critical_points(const ScalarSignal& s, std::size_t i) {
  // p(u) = a u^3 + b u^2 + c u + d with h = t1 - t0 and unit time u.
  const double h = s.t[i + 1] - s.t[i];
  const double p0 = s.value[i], p1 = s.value[i + 1], m0 = s.rate[i] * h, m1 = s.rate[i + 1] * h;
  const double a = 2 * p0 + m0 - 2 * p1 + m1;
  const double b = -3 * p0 - 2 * m0 + 3 * p1 - m1;
  const double c = m0;
  // p'(u) = 3a u^2 + 2b u + c
  std::vector<double> roots;
  const double A = 3 * a, B = 2 * b, C = c;
  const double scale = std::abs(A) + std::abs(B) + std::abs(C);
  if (scale == 0.0) return roots;
  if (std::abs(A) <= 1e-14 * scale) {
    if (std::abs(B) > 0.0) roots.push_back(-C / B);
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0.0) {
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      if (q != 0.0) roots.push_back(C / q);
      roots.push_back(q / A);
    }
  }
  std::vector<double> inside;
  for (double r : roots)
    if (r > 0.0 && r < 1.0) inside.push_back(s.t[i] + r * h);
  std::sort(inside.begin(), inside.end());
  return inside;
}

double segment_value(const ScalarSignal& s, std::size_t i, double t) {
  const HermiteSegment seg{s.t[i], s.t[i + 1]};
  return seg.value(t, s.value[i], s.rate[i], s.value[i + 1], s.rate[i + 1]);
}

}  // namespace

ScalarSignal ScalarSignal::output(const Trajectory& trajectory,
                                  const models::ControlledSystem& plant, int index) {
  if (index < 0 || index >= plant.output_dim())
    throw InvalidArgument("ScalarSignal::output index: expected in [0, " +
                          std::to_string(plant.output_dim()) + "), got " + std::to_string(index));
  check::size("ScalarSignal::output trajectory state_dim", plant.state_dim(),
              trajectory.state_dim());
  ScalarSignal s;
  Eigen::VectorXd y(plant.output_dim()), dy(plant.output_dim());
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    plant.output(trajectory.state_at(i), y);
    plant.output_rate(trajectory.state_at(i), trajectory.rate_at(i), dy);
    s.t.push_back(trajectory.time(i));
    s.value.push_back(y[index]);
    s.rate.push_back(dy[index]);
  }
  return s;
}

double ScalarSignal::at(double time) const {
  if (t.empty() || time < t.front() || time > t.back())
    throw InvalidArgument("ScalarSignal::at: time outside the signal");
  const auto after = std::upper_bound(t.begin(), t.end(), time);
  std::size_t i = static_cast<std::size_t>(after - t.begin());
  if (i >= t.size()) return value.back();
  --i;
  if (t[i + 1] == t[i]) return value[i + 1];
  return segment_value(*this, i, time);
}

double settling_time(const ScalarSignal& s, double target, double move, double fraction) {
  check::finite("settling_time target", target);
  check::non_zero("settling_time move", move);
  if (!(fraction > 0.0 && fraction < 1.0))
    throw InvalidArgument("settling_time fraction: expected in (0, 1), got " +
                          std::to_string(fraction));
  if (s.t.empty()) throw InvalidArgument("settling_time: empty signal");
  const double band = fraction * std::abs(move);
  const auto outside = [&](double v) { return std::abs(v - target) - band; };
  if (outside(s.value.back()) > 0.0) return std::numeric_limits<double>::quiet_NaN();

  for (std::size_t j = s.t.size() - 1; j-- > 0;) {
    if (s.t[j + 1] == s.t[j]) continue;
    // Candidate instants: nodes and interior extrema; between consecutive candidates the cubic is
    // monotone, so each band edge is crossed at most once there.
    std::vector<double> points{s.t[j]};
    for (double c : critical_points(s, j)) points.push_back(c);
    points.push_back(s.t[j + 1]);
    for (std::size_t k = points.size() - 1; k-- > 0;) {
      const double a = points[k], b = points[k + 1];
      const double va = segment_value(s, j, a), vb = segment_value(s, j, b);
      if (outside(va) <= 0.0 && outside(vb) <= 0.0) continue;
      if (outside(vb) > 0.0) return b;  // only at a node reached from outside (degenerate)
      // Inside at b, outside somewhere in [a, b): the exit is where the edge nearest va is crossed.
      const double edge = va > target ? target + band : target - band;
      auto f = [&](double t) { return segment_value(s, j, t) - edge; };
      std::uintmax_t iterations = 200;
      auto root = boost::math::tools::toms748_solve(
          f, a, b, f(a), f(b), boost::math::tools::eps_tolerance<double>(50), iterations);
      return 0.5 * (root.first + root.second);
    }
  }
  return 0.0;
}

double overshoot_percent(const ScalarSignal& s, double target, double move) {
  check::finite("overshoot_percent target", target);
  check::non_zero("overshoot_percent move", move);
  const double direction = move > 0 ? 1.0 : -1.0;
  double worst = 0.0;
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    worst = std::max(worst, direction * (s.value[j] - target));
    if (j + 1 < s.t.size() && s.t[j + 1] > s.t[j])
      for (double c : critical_points(s, j))
        worst = std::max(worst, direction * (segment_value(s, j, c) - target));
  }
  return 100.0 * worst / std::abs(move);
}

ControlEffort control_effort(const Trajectory& trajectory, int input_index) {
  if (input_index < 0 || input_index >= trajectory.control_dim())
    throw InvalidArgument("control_effort input_index: out of range");
  ControlEffort effort{0.0, 0.0};
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double u0 = trajectory.control_at(i)[input_index];
    effort.peak = std::max(effort.peak, std::abs(u0));
    if (i + 1 == trajectory.size()) break;
    const double u1 = trajectory.control_at(i + 1)[input_index];
    const double h = trajectory.time(i + 1) - trajectory.time(i);
    if (h <= 0.0) continue;
    if ((u0 >= 0.0) == (u1 >= 0.0)) {
      effort.integral += 0.5 * h * std::abs(u0 + u1);
    } else {  // the linear piece crosses zero: two triangles
      effort.integral += 0.5 * h * (u0 * u0 + u1 * u1) / (std::abs(u0) + std::abs(u1));
    }
  }
  return effort;
}

}  // namespace mintime::control
