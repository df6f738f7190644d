#pragma once

#include "mintime/models/linear_system.hpp"

namespace mintime::models {

/// Rigid servo of paper 003, eq 1: dx1/dt = x2, dx2/dt = b u, |u| <= M. Output y = (x1, x2).
struct DoubleIntegrator {
  double gain;         ///< b: acceleration per unit input [(output unit)/s^2 per input unit]
  double input_bound;  ///< M: largest |u| [input unit]

  /// Throws InvalidArgument unless b > 0 and M > 0 (both finite).
  void validate() const;
  LinearSystem state_space() const;
};

}  // namespace mintime::models
