#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/reproduce/reproduction.hpp"

namespace mintime::reproduce {

/// The setup of paper 001 (Pedro, Mthethwa, Nyandoro) with every choice the paper leaves open as a
/// named setting; docs/reproductions/pedro.md explains each one.
struct PedroSettings {
  models::PedroArmOptions arm;  ///< link masses, elbow motor; arm.voltage_bound is the base bound
  bool rotor_inertia = true;    ///< N^2 I_m in M(q)
  /// (q, dq, i): the paper's third-order model in an equivalent, better conditioned state.
  models::ArmStateForm form = models::ArmStateForm::voltage_current;
  double q1_target_deg = 45.0;  ///< rest to rest from (0, 0) [deg]
  double q2_target_deg = 60.0;  ///< [deg]
  double eps_start = 10.0;      ///< paper: 10 -> 0.002
  double eps_end = 0.002;
  double tolerance =
      1e-5;  ///< collocation residual; 1e-4 leaves |H| near 5e-6, over the checks' 1e-6
  double published_final_time = 1.1058;          ///< [s], the paper's t_f* at eps = 0.002
  bool search_bound = true;                      ///< find the bound that gives published_final_time
  std::vector<double> round_bounds{24.0, 48.0};  ///< [V], besides arm.voltage_bound
  /// Continue below eps_end from the base solution down to this eps (0: skip).
  double eps_floor = 1e-5;
  int max_nodes = 4000;
  /// Called after every continuation attempt with a one-line description; empty for quiet.
  std::function<void(const std::string&)> progress;
};

/// T* of paper 001's move at eps_end for the base bound and the round bounds, the bound that
/// reproduces the published T*, T* as eps falls below eps_end, each solution's self-checks, and the
/// responses of Figs 2-5 (angles, velocities, accelerations, voltages, costates, switching
/// functions).
Reproduction reproduce_pedro(const PedroSettings& settings = {});

}  // namespace mintime::reproduce
