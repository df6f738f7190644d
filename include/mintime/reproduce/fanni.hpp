#pragma once

#include <vector>

#include "mintime/models/flexible_arm.hpp"
#include "mintime/reproduce/reproduction.hpp"

namespace mintime::reproduce {

/// The setups of paper 003 (Fanni, Al-Salem, Abdel-Rahman 2000) with every interpretation choice
/// as a named setting; docs/reproductions/fanni.md explains each one.
struct FanniSettings {
  // Rigid servo of section 2.
  double rigid_gain = 1.0;      ///< b [1/s^2 per input unit]
  double rigid_bound = 5.0;     ///< M [input unit]
  double rigid_x1_0 = 10.0;     ///< x1(0) [output unit]
  double rigid_k_high = 300.0;  ///< "high gain" of Figs 1-2 and Table 1
  double rigid_k_low = 10.0;    ///< "low gain" of Figs 1-2
  double rigid_duration = 4.5;  ///< simulated time [s]

  // Flexible arm of section 3.
  models::FlexibleArmData arm{0.151, 211.5, 92.9, 15.0};
  double y1_0 = 0.31415926535897932;  ///< pi/10 [rad]
  /// k of the double-line law (stated); also used for the single-line and rigid PD laws, for
  /// which the paper gives no k.
  double flexible_k = 125.0;
  double flexible_duration = 0.3;      ///< simulated time for the PD laws [s]
  double optimal_pole_duration = 1.2;  ///< simulated time for the optimal-pole PD law [s]

  // Section 4: model error and bang-bang followed by PD.
  double b0_error = 0.05;  ///< plant b0 = (1 + b0_error) * nominal b0; b1 and omega unchanged
  std::vector<double> fig14_b0_errors{0.10, 0.20, 0.30};
  double handover_fraction = 0.9;  ///< PD takes over after this fraction of t_f

  double band = 0.02;      ///< settling band as a fraction of the move (2 %)
  bool tune_gains = true;  ///< run the settling-time optimisations (Table 1, Table 2's [6,8])
  int csv_points = 1500;   ///< samples per response in the CSV files
};

/// Computes every published number of paper 003 beside ours, and the responses of its figures.
Reproduction reproduce_fanni(const FanniSettings& settings = {});

}  // namespace mintime::reproduce
