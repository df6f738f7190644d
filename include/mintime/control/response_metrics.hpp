#pragma once

#include <vector>

#include "mintime/core/trajectory.hpp"
#include "mintime/models/controlled_system.hpp"

namespace mintime::control {

/// A scalar signal s(t) with its rate at the nodes of a trajectory; between nodes it is the cubic
/// Hermite interpolant (the trajectory's dense output mapped through the output equation).
struct ScalarSignal {
  std::vector<double> t;
  std::vector<double> value;
  std::vector<double> rate;

  /// Output `index` of `plant` along `trajectory`.
  static ScalarSignal output(const Trajectory& trajectory, const models::ControlledSystem& plant,
                             int index);
  double at(double time) const;
};

/// Settling time for a band of +-fraction |move| around the target: the last instant at which the
/// signal is outside the band, located on the dense output by root finding (not on the output
/// grid). 0 if the signal never leaves the band; NaN if it is outside the band at the last node
/// (not settled within the simulated time). move = target - initial value; fraction in (0, 1).
double settling_time(const ScalarSignal& signal, double target, double move, double fraction);

/// Largest excursion past the target in the direction of the move, as a percentage of |move|
/// (0 when the signal never crosses the target). Extrema are located exactly on the cubics.
double overshoot_percent(const ScalarSignal& signal, double target, double move);

/// Peak |u_i| and integral of |u_i| dt over the trajectory (the control is piecewise linear
/// between nodes, so both are exact for the stored control).
struct ControlEffort {
  double peak;      ///< max |u| [input unit]
  double integral;  ///< integral |u| dt [input unit s]
};
ControlEffort control_effort(const Trajectory& trajectory, int input_index = 0);

}  // namespace mintime::control
