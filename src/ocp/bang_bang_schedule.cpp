#include "mintime/ocp/bang_bang_schedule.hpp"

#include <algorithm>

#include "mintime/core/error.hpp"

namespace mintime::ocp {

void BangBangSchedule::validate() const {
  if (times.size() < 2) throw InvalidArgument("BangBangSchedule.times: expected >= 2 instants");
  check::size("BangBangSchedule.levels", static_cast<long>(times.size()) - 1,
              static_cast<long>(levels.size()));
  if (times.front() != 0.0) throw InvalidArgument("BangBangSchedule.times: expected times[0] = 0");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] >= times[i - 1]))
      throw InvalidArgument("BangBangSchedule.times: expected non-decreasing instants");
  for (double level : levels) check::finite("BangBangSchedule.levels", level);
}

double BangBangSchedule::value(double t) const {
  if (times.size() < 2 || t < times.front() || t >= times.back()) return 0.0;
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  return levels[static_cast<std::size_t>(after - times.begin()) - 1];
}

std::vector<double> BangBangSchedule::durations() const {
  std::vector<double> d;
  for (std::size_t i = 1; i < times.size(); ++i) d.push_back(times[i] - times[i - 1]);
  return d;
}

}  // namespace mintime::ocp
