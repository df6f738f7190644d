#pragma once

#include <vector>

namespace mintime::ocp {

/// Piecewise-constant open-loop control: u = levels[i] on [times[i], times[i+1]), starting at
/// times[0] = 0; after times.back() the control is 0 (the move is over).
struct BangBangSchedule {
  std::vector<double> times;   ///< switching instants, increasing, times[0] = 0 [s]
  std::vector<double> levels;  ///< control on each interval; levels.size() == times.size() - 1

  double final_time() const { return times.empty() ? 0.0 : times.back(); }
  /// Control at time t (right-continuous at the switches).
  double value(double t) const;
  /// Interval durations t_(i-1)i.
  std::vector<double> durations() const;
  /// Throws InvalidArgument unless the instants increase from 0 and the sizes agree.
  void validate() const;
};

}  // namespace mintime::ocp
