#pragma once

#include <vector>

#include "mintime/reproduce/reproduction.hpp"

namespace mintime::reproduce {

/// The simulations of paper 002 (Kim and Shin 1985) with every interpretation choice as a named
/// setting; docs/reproductions/kim-shin.md explains each one.
struct KimShinSettings {
  double lambda = 100.0;          ///< time weight of Table 2 and Table 4 [N m]
  double sampling_period = 1e-3;  ///< dT of Tables 2 and 3 [s]
  double eta = 0.5;               ///< averaging weight (eq. 16) [-]
  bool synchronise = true;        ///< joint synchronisation
  double hold_position = 1e-3;    ///< arrival box [rad] (NmtfSettings::hold_position)
  double hold_velocity = 0.2;     ///< arrival box [rad/s]
  double band = 0.02;             ///< settling band, fraction of each joint's move [-]
  double duration = 1.0;          ///< simulated time per move [s]
  double payload = 2.25;          ///< the paper's maximum load, for the loaded case II [kg]
  std::vector<double> table3_lambdas{10.0, 100.0, 1000.0, 100000.0};    ///< [N m]
  std::vector<double> table4_periods{0.001, 0.002, 0.005, 0.01, 0.02};  ///< [s]
  int csv_points = 1000;  ///< samples per response in the CSV files
};

/// Tables 2, 3 and 4 of paper 002 beside ours, the joint responses (Fig. 6) and the switching
/// curves of the three cases (Figs 1-3).
Reproduction reproduce_kim_shin(const KimShinSettings& settings = {});

}  // namespace mintime::reproduce
