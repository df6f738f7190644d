#include "mintime/solve/problem_builder.hpp"

#include <Eigen/LU>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "linear_dynamics.hpp"
#include "mintime/core/error.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "mintime/models/arm_guess_path.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"
#include "mintime/models/urdf.hpp"

namespace mintime::solve {
namespace {

using models::ArmStateForm;

std::string form_name(ArmStateForm form) {
  switch (form) {
    case ArmStateForm::torque:
      return "torque";
    case ArmStateForm::voltage_current:
      return "voltage_current";
    case ArmStateForm::voltage_jerk:
      return "voltage_jerk";
    case ArmStateForm::voltage_static:
      return "voltage_static";
  }
  return "?";
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// A per-control list from the file: one entry means the same for all, else one per control.
Eigen::VectorXd per_control(const io::ProblemFile& f, const std::vector<double>& v,
                            const std::string& field, int n) {
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v[0]);
  if (static_cast<int>(v.size()) != n)
    f.fail(field, "expected " + std::to_string(n) +
                      " values (one per control) or one for all, got " + std::to_string(v.size()));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

void check_size(const io::ProblemFile& f, const Eigen::VectorXd& v, const std::string& field, int n,
                const std::string& what) {
  if (v.size() != n)
    f.fail(field, "expected " + std::to_string(n) + " values (" + what + "), got " +
                      std::to_string(v.size()));
}

struct Arm {
  models::SerialChain chain;
  std::vector<models::DcMotor> motors;
  bool own_voltage_bounds = false;  ///< the motors carry the model's voltage bounds (presets)
  std::string description;
};

Arm arm_model(const io::ProblemFile& f) {
  const io::ProblemModel& m = f.model;
  Arm arm;
  try {
    switch (m.kind) {
      case io::ModelKind::preset:
        if (m.preset == "pedro_two_link") {
          const models::MotorDrivenArm pedro = models::pedro_two_link_arm(m.pedro);
          arm.chain = pedro.chain;
          arm.motors = pedro.motors;
          arm.own_voltage_bounds = true;
        } else if (m.preset == "puma600_three_joints") {
          arm.chain = models::puma600_three_joints(m.payload);
        } else if (m.preset == "ur5_like") {
          arm.chain = models::ur5_like();
        } else if (m.preset == "panda_like") {
          arm.chain = models::panda_like();
        } else {
          arm.chain = models::scara_like();
        }
        if (m.gravity_given) arm.chain.gravity = m.gravity;
        arm.description = "preset " + m.preset;
        break;
      case io::ModelKind::dh: {
        models::JointLimits limits =
            models::JointLimits::unlimited(static_cast<int>(m.dh_rows.size()));
        for (std::size_t j = 0; j < m.dh_effort.size(); ++j) limits.effort[j] = m.dh_effort[j];
        arm.chain = models::from_dh(m.dh_rows, m.convention, m.dh_bodies, m.gravity, limits);
        arm.description =
            std::string("DH table (") +
            (m.convention == models::DhConvention::standard ? "standard" : "modified") + ")";
        break;
      }
      case io::ModelKind::urdf:
        if (!std::filesystem::is_regular_file(m.urdf_file))
          f.fail("model.urdf", "expected a readable URDF file, got " + m.urdf_file.string() +
                                   " (paths are relative to the problem file)");
        arm.chain = models::from_urdf_file(m.urdf_file, {m.gravity});
        arm.description = "URDF " + m.urdf_file.filename().string();
        break;
      default:
        break;
    }
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    // Messages that already point into the file pass through unchanged.
    if (what.rfind(f.source + ":", 0) == 0) throw;
    f.fail("model." + std::string(io::to_string(m.kind)),
           "expected a model that builds, got: " + what);
  }
  const int n = arm.chain.dof();
  if (!m.motors.empty()) {
    if (m.motors.size() != 1 && static_cast<int>(m.motors.size()) != n)
      f.fail("model.motors", "expected " + std::to_string(n) +
                                 " motors (one per joint) or one for all, got " +
                                 std::to_string(m.motors.size()));
    arm.motors.assign(m.motors.begin(), m.motors.end());
    if (arm.motors.size() == 1) arm.motors.assign(n, m.motors.front());
    arm.own_voltage_bounds = false;
  }
  arm.description += ", " + std::to_string(n) + " joints";
  return arm;
}

/// Converts the revolute components of a joint-space vector from the file's angle unit to rad.
Eigen::VectorXd to_si(const io::ProblemFile& f, const models::SerialChain& chain,
                      Eigen::VectorXd v) {
  if (f.angle_unit != io::AngleUnit::degree) return v;
  for (int j = 0; j < chain.dof(); ++j)
    if (chain.joints[j].type == models::JointType::revolute) v[j] *= std::numbers::pi / 180.0;
  return v;
}

/// Components written `free` (NaN from the parser) become free at their end, with the other end's
/// value (0 when free at both) as the value that shapes the first guess.
void mark_free_components(ocp::TimeEnergyProblem& problem) {
  Eigen::VectorXd &x0 = problem.initial_state, &xf = problem.final_state;
  const Eigen::Index nx = x0.size();
  if (x0.array().isNaN().any()) problem.initial_free.assign(nx, false);
  if (xf.array().isNaN().any()) problem.final_free.assign(nx, false);
  for (Eigen::Index i = 0; i < nx; ++i) {
    const bool start_free = std::isnan(x0[i]), end_free = std::isnan(xf[i]);
    if (start_free) problem.initial_free[i] = true;
    if (end_free) problem.final_free[i] = true;
    if (start_free && end_free) x0[i] = xf[i] = 0.0;
    if (start_free) x0[i] = xf[i];
    if (end_free) xf[i] = x0[i];
  }
}

/// The state (q, dq[, i or ddq]) of a start or target section. Unset rates are zero; unset currents
/// hold the arm still against gravity, i = g(q) / (N Kt).
Eigen::VectorXd arm_state(const io::ProblemFile& f, const io::ProblemBoundary& b,
                          const std::string& section, const Arm& arm, ArmStateForm form) {
  const int n = arm.chain.dof();
  check_size(f, b.q, section + ".q", n, "one per joint");
  const Eigen::VectorXd q = to_si(f, arm.chain, b.q);
  const auto& lim = arm.chain.limits;
  for (int j = 0; j < n; ++j)
    if (!std::isnan(q[j]) && !(q[j] >= lim.position_lower[j] && q[j] <= lim.position_upper[j]))
      f.fail(section + ".q[" + std::to_string(j) + "]",
             "expected joint " + std::to_string(j + 1) + " within its limits [" +
                 number(lim.position_lower[j]) + ", " + number(lim.position_upper[j]) +
                 "] (SI units), got " + number(q[j]));
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
  if (b.dq.size()) {
    check_size(f, b.dq, section + ".dq", n, "one per joint");
    dq = to_si(f, arm.chain, b.dq);
    for (int j = 0; j < n; ++j)
      if (!std::isnan(dq[j]) && !(std::abs(dq[j]) <= lim.velocity[j]))
        f.fail(section + ".dq[" + std::to_string(j) + "]",
               "expected joint " + std::to_string(j + 1) + " within its speed limit " +
                   number(lim.velocity[j]) + " (SI units), got " + number(dq[j]));
  }
  const bool has_current = form == ArmStateForm::voltage_current;
  const bool has_acceleration = form == ArmStateForm::voltage_jerk;
  if (b.i.size() && !has_current)
    f.fail(section + ".i",
           "expected no currents: they are states of the voltage_current form "
           "only, got them with the " +
               form_name(form) + " form");
  if (b.ddq.size() && !has_acceleration)
    f.fail(section + ".ddq",
           "expected no accelerations: they are states of the voltage_jerk "
           "form only, got them with the " +
               form_name(form) + " form");
  Eigen::VectorXd x(has_current || has_acceleration ? 3 * n : 2 * n);
  x.head(n) = q;
  x.segment(n, n) = dq;
  if (has_current) {
    if (b.i.size()) {
      check_size(f, b.i, section + ".i", n, "one per motor");
      x.tail(n) = b.i;
    } else {
      // The holding current depends on every position: a free one leaves it undefined, and
      // freeing the currents would let the arm arrive without holding itself.
      if (q.array().isNaN().any())
        f.fail(section + ".i",
               "expected currents (numbers or free) when a position is free: their default, "
               "the holding current, depends on the positions, got none");
      models::SerialChainData<double> data(arm.chain);
      const Eigen::VectorXd g = models::gravity_torques(arm.chain, data, q);
      for (int j = 0; j < n; ++j) x[2 * n + j] = g[j] / arm.motors[j].joint_torque_per_amp();
    }
  }
  if (has_acceleration) {
    x.tail(n).setZero();
    if (b.ddq.size()) {
      check_size(f, b.ddq, section + ".ddq", n, "one per joint");
      x.tail(n) = to_si(f, arm.chain, b.ddq);
    }
  }
  return x;
}

/// A warning when the bounds cannot hold the arm at rest in a start or target state that is at rest
/// (q given, dq = 0, and ddq = 0 in the jerk form or i the holding current g / (N Kt) in the
/// current form): the holding input is g(q) as torques, or R g / (N Kt) as voltages (the holding
/// current at zero speed, di/dt = 0). Such a target is reached, if at all, only in passing, and a
/// rest-to-rest solve usually finds nothing: the warning says why before the solver fails.
void warn_if_not_holdable(const Arm& arm, ArmStateForm form, const Eigen::VectorXd& state,
                          const std::string& section, const Eigen::VectorXd& lower,
                          const Eigen::VectorXd& upper, std::vector<std::string>& warnings) {
  const int n = arm.chain.dof();
  const Eigen::VectorXd q = state.head(n);
  const bool at_rest = q.allFinite() && (state.segment(n, n).array() == 0.0).all() &&
                       (form != ArmStateForm::voltage_jerk || (state.tail(n).array() == 0.0).all());
  if (!at_rest) return;
  models::SerialChainData<double> data(arm.chain);
  Eigen::VectorXd hold = models::gravity_torques(arm.chain, data, q);
  if (form == ArmStateForm::voltage_current)
    for (int j = 0; j < n; ++j) {  // other currents accelerate the arm: it is not at rest
      const double current = hold[j] / arm.motors[j].joint_torque_per_amp();
      if (!(std::abs(state[2 * n + j] - current) <= 1e-9 * (1.0 + std::abs(current)))) return;
    }
  const bool voltage = form != ArmStateForm::torque;
  if (voltage)
    for (int j = 0; j < n; ++j)
      hold[j] *= arm.motors[j].resistance / arm.motors[j].joint_torque_per_amp();
  std::string outside;
  for (int j = 0; j < n; ++j)
    if (!(hold[j] >= lower[j] && hold[j] <= upper[j]))
      outside += (outside.empty() ? "" : ", ") + std::to_string(j + 1) + " ([" + number(lower[j]) +
                 ", " + number(upper[j]) + "])";
  if (outside.empty()) return;
  std::ostringstream values;
  values.precision(4);
  for (int j = 0; j < n; ++j) values << (j ? ", " : "") << hold[j];
  warnings.push_back(
      section + ": holding the arm at rest there against gravity needs " +
      (voltage ? "u = (" : "tau = (") + values.str() +
      (voltage ? ") V" : ") (N m, N for prismatic joints)") + ", outside the bounds on joint " +
      outside + ": it cannot stay at rest there" +
      (section == "target" ? ", and a move that ends at rest may have no solution" : ""));
}

void build_arm(const io::ProblemFile& f, BuiltProblem& out) {
  Arm arm = arm_model(f);
  const int n = arm.chain.dof();
  const ArmStateForm form =
      f.model.state_form_given
          ? f.model.state_form
          : (arm.motors.empty() ? ArmStateForm::torque : ArmStateForm::voltage_current);
  const bool voltage = form != ArmStateForm::torque;
  if (voltage && arm.motors.empty())
    f.fail("model.state_form",
           "expected torque for a model without motors (or give "
           "model.motors), got " +
               form_name(form));
  if (form == ArmStateForm::voltage_current || form == ArmStateForm::voltage_jerk)
    for (int j = 0; j < n; ++j)
      if (!(arm.motors[j].inductance > 0.0))
        f.fail(
            f.model.motors.empty() ? "model.state_form" : "model.motors",
            "expected L > 0 for motor " + std::to_string(j + 1) + " with the " + form_name(form) +
                " form (voltage_static neglects L), got L = " + number(arm.motors[j].inductance));

  // Control bounds: the file's, else the model's own (preset motor voltages, joint efforts).
  Eigen::VectorXd lower(n), upper(n);
  if (!f.lower.empty()) {
    lower = per_control(f, f.lower, "bounds.lower", n);
    upper = per_control(f, f.upper, "bounds.upper", n);
  } else if (voltage && arm.own_voltage_bounds) {
    for (int j = 0; j < n; ++j)
      lower[j] = arm.motors[j].voltage_min, upper[j] = arm.motors[j].voltage_max;
  } else if (!voltage && arm.chain.limits.effort.allFinite()) {
    upper = arm.chain.limits.effort;
    lower = -upper;
  } else {
    // Name the joints without a limit: the file to fix may be the model's, not this one.
    std::ostringstream message;
    message << "expected bounds {lower, upper} on the "
            << (voltage ? "motor voltages [V]" : "joint torques [N m] or forces [N]")
            << ": the model gives none";
    std::vector<int> missing;
    if (!voltage)
      for (int j = 0; j < n; ++j)
        if (!std::isfinite(arm.chain.limits.effort[j])) missing.push_back(j);
    if (!missing.empty()) {
      message << " for joint" << (missing.size() > 1 ? "s " : " ");
      for (std::size_t k = 0; k < missing.size(); ++k)
        message << (k ? ", " : "") << missing[k] + 1 << " ('"
                << arm.chain.joints[static_cast<std::size_t>(missing[k])].name << "')";
      message << " (no effort limit)";
    }
    message << ", got nothing";
    f.fail("bounds", message.str());
  }
  if (voltage)
    for (int j = 0; j < n; ++j)
      arm.motors[j].voltage_min = lower[j], arm.motors[j].voltage_max = upper[j];

  out.problem.initial_state = arm_state(f, f.start, "start", arm, form);
  out.problem.final_state = arm_state(f, f.target, "target", arm, form);
  warn_if_not_holdable(arm, form, out.problem.initial_state, "start", lower, upper, out.warnings);
  warn_if_not_holdable(arm, form, out.problem.final_state, "target", lower, upper, out.warnings);
  mark_free_components(out.problem);
  out.problem.control_lower = lower;
  out.problem.control_upper = upper;
  bool closed_form = false;
  try {
    models::ArmDynamics dynamics(arm.chain, arm.motors, form, f.model.rotor_inertia);
    out.options.guess_path =
        models::quintic_arm_path(dynamics, out.problem.initial_state, out.problem.final_state);
    models::ArmDerivatives derivatives(std::move(dynamics));
    closed_form = derivatives.closed_form();
    out.dynamics =
        std::make_unique<ocp::DynamicsAdapter<models::ArmDerivatives>>(std::move(derivatives));
  } catch (const InvalidArgument& e) {
    f.fail("model", std::string("expected a model that builds, got: ") + e.what());
  }

  // Names and units.
  for (int j = 0; j < n; ++j) out.joint_names.push_back(arm.chain.joints[j].name);
  out.joint_limits = arm.chain.limits;
  const auto joint_unit = [&](int j, const std::string& rate) {
    return (arm.chain.joints[j].type == models::JointType::revolute ? "rad" : "m") + rate;
  };
  for (int j = 0; j < n; ++j)
    out.states.push_back({"q" + std::to_string(j + 1), joint_unit(j, "")});
  for (int j = 0; j < n; ++j)
    out.states.push_back({"dq" + std::to_string(j + 1), joint_unit(j, "/s")});
  if (form == ArmStateForm::voltage_current)
    for (int j = 0; j < n; ++j) out.states.push_back({"i" + std::to_string(j + 1), "A"});
  if (form == ArmStateForm::voltage_jerk)
    for (int j = 0; j < n; ++j)
      out.states.push_back({"ddq" + std::to_string(j + 1), joint_unit(j, "/s^2")});
  for (int j = 0; j < n; ++j)
    out.controls.push_back(
        {"u" + std::to_string(j + 1),
         voltage ? "V" : (arm.chain.joints[j].type == models::JointType::revolute ? "N m" : "N")});
  out.state_form = form_name(form);
  out.description = arm.description + ", " + out.state_form + " form" +
                    (arm.motors.empty() ? ""
                                        : (f.model.rotor_inertia ? ", rotor inertia N^2 I_m in M"
                                                                 : ", rotor inertia neglected")) +
                    (closed_form ? ", planar two-link dynamics in closed form" : "");
}

void build_linear(const io::ProblemFile& f, BuiltProblem& out) {
  const Eigen::MatrixXd& A = f.model.A;
  const Eigen::MatrixXd& B = f.model.B;
  const int nx = static_cast<int>(A.rows()), nu = static_cast<int>(B.cols());
  check_size(f, f.start.x, "start.x", nx, "one per state");
  check_size(f, f.target.x, "target.x", nx, "one per state");
  if (f.lower.empty())
    f.fail("bounds",
           "expected bounds {lower, upper} on the inputs: a linear model has none, got "
           "nothing");
  out.problem.initial_state = f.start.x;
  out.problem.final_state = f.target.x;
  mark_free_components(out.problem);
  out.problem.control_lower = per_control(f, f.lower, "bounds.lower", nu);
  out.problem.control_upper = per_control(f, f.upper, "bounds.upper", nu);
  if (B.isZero(0.0))
    f.fail("model.linear.B",
           "expected an input matrix with an entry that is not 0 (no input "
           "acts on the states), got all zeros");
  // Kalman's test: [B, AB, ..., A^(n-1) B] of full rank. Off the controllable subspace no target
  // is reachable, and on it the costates along the uncontrollable directions are not unique: the
  // Newton matrix of the indirect method is singular either way.
  Eigen::MatrixXd reach(nx, nx * nu), power = B;
  for (int k = 0; k < nx; ++k) {
    reach.middleCols(k * nu, nu) = power;
    power = A * power;
  }
  Eigen::FullPivLU<Eigen::MatrixXd> kalman(reach);
  kalman.setThreshold(1e-10);
  if (kalman.rank() < nx) {
    std::ostringstream w;  // (a stream: GCC 12 warns falsely on "literal" + std::string)
    w << "the linear model is not controllable ([B, AB, ..., A^" << nx - 1 << " B] has rank "
      << kalman.rank() << " of " << nx
      << "): a target off its controllable subspace cannot be reached, and on it the costates "
         "along the other directions are not unique, which the indirect method's Newton matrix "
         "cannot take there: the solve may fail (remove the uncontrollable states)";
    out.warnings.push_back(w.str());
  }
  out.dynamics = std::make_unique<LinearDynamics>(A, B);
  for (int k = 0; k < nx; ++k) out.states.push_back({"x" + std::to_string(k + 1), "-"});
  for (int k = 0; k < nu; ++k) out.controls.push_back({"u" + std::to_string(k + 1), "-"});
  out.state_form = "linear";
  out.description = f.model.kind == io::ModelKind::double_integrator
                        ? "double integrator x2' = " + number(f.model.gain) + " u"
                        : "linear x' = A x + B u, " + std::to_string(nx) + " states, " +
                              std::to_string(nu) + " inputs";
}

/// eps weighs the controls in their own units: where eps_end / 2 sum_j W_j u_max,j^2, the energy
/// rate with every control at its larger bound, exceeds the time term's rate c, the optimum
/// stays inside the bounds and T well above the minimum time, which a user asking for it by a
/// small-looking eps_end would not expect.
void warn_if_energy_outweighs_time(BuiltProblem& out) {
  const ocp::TimeEnergyProblem& p = out.problem;
  const Eigen::VectorXd W = p.weight_vector(static_cast<int>(p.control_lower.size()));
  const double full =
      W.dot(p.control_lower.cwiseAbs().cwiseMax(p.control_upper.cwiseAbs()).cwiseAbs2());
  const double rate = 0.5 * out.options.eps_end * full;
  if (!(rate > p.time_weight)) return;
  std::ostringstream w;
  w.precision(3);
  w << "at eps_end = " << out.options.eps_end
    << " the energy term with the controls at their bounds, eps/2 sum W u_max^2 = " << rate
    << " per second, outweighs the time term (" << p.time_weight
    << " per second): the optimum stays inside the bounds and T above the minimum time; an "
       "eps_end below "
    << 2.0 * p.time_weight / full << " approaches it (eps weighs the controls in their own units)";
  out.warnings.push_back(w.str());
}

}  // namespace

bool BuiltProblem::trivial() const {
  return fixed_final_time == 0.0 && problem.reached_at_start();
}

BuiltProblem build_problem(const io::ProblemFile& f) {
  BuiltProblem out;
  if (f.model.kind == io::ModelKind::linear || f.model.kind == io::ModelKind::double_integrator)
    build_linear(f, out);
  else
    build_arm(f, out);
  const int nu = static_cast<int>(out.controls.size());
  if (!f.weights.empty()) out.problem.weights = per_control(f, f.weights, "cost.weights", nu);
  if (f.cost_type == "time_fuel") {
    out.problem.time_weight = f.time_weight;
    out.problem.fuel_weights = per_control(f, f.fuel, "cost.fuel", nu);
  }
  // The file's checks already passed; this catches anything the problem itself refuses.
  try {
    out.problem.validate(out.dynamics->state_dim(), out.dynamics->control_dim());
  } catch (const InvalidArgument& e) {
    f.fail("model", std::string("expected a consistent problem, got: ") + e.what());
  }

  indirect::ContinuationOptions& o = out.options;
  const bool energy = f.cost_type == "energy";
  out.fixed_final_time = energy ? f.final_time : 0.0;
  o.eps_start = energy ? 1.0 : f.eps_start;
  o.eps_end = energy ? 1.0 : f.eps_end;
  o.first_factor = f.solver.eps_factor;
  o.min_factor = f.solver.min_eps_factor;
  o.max_factor = f.solver.max_eps_factor;
  o.max_steps = f.solver.max_steps;
  o.final_time_guess = f.solver.final_time_guess;
  o.final_time_search = f.solver.final_time_search;
  o.max_time_rise = f.solver.max_time_rise;
  o.step_mesh_growth = f.solver.step_mesh_growth;
  o.step_mesh_slack = f.solver.step_mesh_slack;
  o.balanced_weights_start = f.solver.balanced_start;
  o.hamiltonian_homotopy = f.solver.hamiltonian_homotopy;
  o.moving_target_start = f.solver.moving_target_start;
  o.initial_nodes = f.solver.initial_nodes;
  o.collocation.tolerance = f.solver.tolerance;
  o.intermediate_tolerance = f.solver.intermediate_tolerance;
  o.collocation.bc_tolerance = f.solver.bc_tolerance;
  o.collocation.max_nodes = f.solver.max_nodes;
  o.collocation.max_newton_iterations = f.solver.max_newton_iterations;
  o.collocation.max_mesh_iterations = f.solver.max_mesh_iterations;
  out.check_limits = f.checks;
  out.sample_period = f.sample_period;
  if (!energy) warn_if_energy_outweighs_time(out);
  return out;
}

}  // namespace mintime::solve
