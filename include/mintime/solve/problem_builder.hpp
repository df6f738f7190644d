#pragma once

// From a problem file to what the indirect solver takes: dynamics, the TimeEnergyProblem and the
// continuation settings. Lives above `io` and `indirect` because ContinuationOptions belongs to
// `indirect`, which `io` must not depend on (docs/architecture.md).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/io/problem_file.hpp"
#include "mintime/models/serial_chain.hpp"
#include "mintime/ocp/dynamics_interface.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::solve {

/// A state or control component as it appears in CSV headers and the JSON summary.
struct Variable {
  std::string name;  ///< "q1", "dq1", "i1", "ddq1", "x1", "u1"
  std::string unit;  ///< SI: "rad", "m", "rad/s", "A", "V", "N m", ... ("-" for linear models)
};

struct BuiltProblem {
  std::unique_ptr<ocp::DifferentiableDynamics> dynamics;
  ocp::TimeEnergyProblem problem;         ///< start, target and bounds in SI units
  indirect::ContinuationOptions options;  ///< progress left empty: the caller sets it
  /// > 0: cost type energy, minimum energy in this time [s] (eps fixed at 1); 0: time_energy.
  double fixed_final_time = 0.0;
  io::ProblemChecks check_limits;
  /// > 0: the solution is also sampled at this period (SolveOutcome::samples) [s].
  double sample_period = 0.0;
  std::vector<Variable> states;
  std::vector<Variable> controls;
  std::vector<std::string> joint_names;  ///< arm models only
  /// The arm's joint limits (arm models only; +-infinity where there is none). Only the start and
  /// target are held to the positions: the problem has no path constraints, and a solution that
  /// leaves the limits gets a warning (SolveOutcome::warnings).
  std::optional<models::JointLimits> joint_limits;
  std::string state_form;   ///< "torque", "voltage_current", ...; "linear"
  std::string description;  ///< one line, e.g. "preset pedro_two_link, 2 joints"
  /// About the problem, not errors: e.g. a rest state that the bounds cannot hold against gravity.
  std::vector<std::string> warnings;

  /// The target equals the start exactly (free final time): the answer is T = 0 and nothing is
  /// solved. With a fixed final time the arm still has to be held for that time: never trivial.
  bool trivial() const;
};

/// Builds the model and the problem. Throws InvalidArgument "file:line:column: field: ..." for
/// what the parser could not check alone: sizes against the model's joints and controls, states
/// that the state form does not have, joint limits, missing bounds, models that do not build.
BuiltProblem build_problem(const io::ProblemFile& file);

}  // namespace mintime::solve
