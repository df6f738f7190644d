#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mintime/core/status.hpp"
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
  /// Solve each Table 2 move's true minimum time with the indirect solver (a few seconds each).
  bool minimum_time = true;
};

/// The minimum time of a rest-to-rest move of the PUMA 600's first three joints under the torque
/// bounds (300, 400, 200) N m, gravity included: Pontryagin's conditions for the time-energy cost
/// 1 + (eps/2) sum (u_j / U_j)^2 continued from eps = 1 to eps_end, started without guesses.
/// At the default eps_end the torques are within 1 % of their bounds most of the time and T*
/// agrees to 6 digits with eps_end = 1e-4 and 3e-5, which solve too (slower): near a torque that
/// meets its bound almost tangentially refinement then brackets the kink down to intervals of
/// rounding length, which the residual test leaves out (docs/derivations/collocation.md).
struct PumaMinimumTime {
  Status status = Status::not_converged;
  std::string message;
  double final_time = 0.0;  ///< T* at eps [s]
  double eps = 0.0;         ///< the smallest eps solved
  int nodes = 0;
  double final_state_error = 0.0;  ///< forward integration of the computed torques [rad, rad/s]
  double max_abs_hamiltonian = 0.0;
  double saturated_share = 0.0;  ///< share of the time with every torque within 1 % of its bound
};
PumaMinimumTime puma_minimum_time(const Eigen::VectorXd& q0, const Eigen::VectorXd& qf,
                                  double payload = 0.0, double eps_end = 2e-4);

/// Tables 2, 3 and 4 of paper 002 beside ours, the joint responses (Fig. 6) and the switching
/// curves of the three cases (Figs 1-3).
Reproduction reproduce_kim_shin(const KimShinSettings& settings = {});

}  // namespace mintime::reproduce
