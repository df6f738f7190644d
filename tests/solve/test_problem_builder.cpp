// From problem files to solver inputs, runs and result files: SI conversion, defaults taken from
// the model, checks that need the model (with file:line:column), the trivial problem, a small
// solve end to end, and what a failed run leaves on disk.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "mintime/core/error.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/solve/problem_builder.hpp"
#include "mintime/solve/solve_files.hpp"
#include "mintime/solve/solve_problem.hpp"

namespace mintime::solve {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

BuiltProblem build(const std::string& text, const fs::path& dir = ".") {
  return build_problem(io::parse_problem_string(text, "p.yaml", dir));
}

/// The message of the InvalidArgument that building `text` throws; empty when it builds.
std::string error_of(const std::string& text, const fs::path& dir = ".") {
  try {
    build(text, dir);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, int line, const std::string& field,
                  const std::string& also = "") {
  const std::string message = error_of(text);
  SCOPED_TRACE(text);
  EXPECT_NE(message.find("p.yaml:" + std::to_string(line) + ":"), std::string::npos) << message;
  EXPECT_NE(message.find(field + ": expected"), std::string::npos) << message;
  if (!also.empty()) {
    EXPECT_NE(message.find(also), std::string::npos) << message;
  }
}

const char* const kPedro = R"(model:
  preset: pedro_two_link
start: {q: [0, 0]}
target: {q: [45, 60]}
)";

TEST(ProblemBuilder, PedroDefaultsAndDegrees) {
  const BuiltProblem b = build(kPedro);
  ASSERT_NE(b.dynamics, nullptr);
  EXPECT_EQ(b.dynamics->state_dim(), 6);  // voltage_current: the preset has motors
  EXPECT_EQ(b.state_form, "voltage_current");
  EXPECT_EQ(b.problem.control_upper, Eigen::Vector2d(12, 12));  // the preset's voltage bound
  EXPECT_EQ(b.problem.control_lower, Eigen::Vector2d(-12, -12));
  Eigen::VectorXd target = Eigen::VectorXd::Zero(6);
  target.head(2) << 45 * kDeg, 60 * kDeg;
  EXPECT_TRUE(b.problem.final_state.isApprox(target, 1e-15));
  EXPECT_TRUE(b.problem.initial_state.isZero(0.0));
  EXPECT_EQ(b.states[4].name, "i1");
  EXPECT_EQ(b.states[4].unit, "A");
  EXPECT_EQ(b.controls[0].unit, "V");
  EXPECT_EQ(b.options.eps_start, 10.0);
  EXPECT_EQ(b.options.eps_end, 0.002);
  EXPECT_FALSE(b.trivial());
  // Arms start the fixed-time problem from the quintic joint path as well.
  ASSERT_TRUE(b.options.guess_path);
  Eigen::VectorXd x, rate;
  b.options.guess_path(1.0, 2.0, x, rate);
  EXPECT_LT((x - b.problem.final_state).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ProblemBuilder, SettingsReachTheSolver) {
  const BuiltProblem b = build(std::string(kPedro) + R"(angle_unit: rad
bounds: {lower: -24, upper: [24, 20]}
cost: {eps_start: 3, eps_end: 0.1, weights: 2}
solver: {tolerance: 1e-8, bc_tolerance: 1e-10, max_nodes: 700, initial_nodes: 21,
         final_time_guess: 1.7, max_steps: 9, max_newton_iterations: 7, max_mesh_iterations: 5,
         eps_factor: 0.4, min_eps_factor: 0.1, max_eps_factor: 0.9, final_time_search: 2,
         max_time_rise: 0.01, balanced_start: false, step_mesh_growth: 4, step_mesh_slack: 50,
         hamiltonian_homotopy: false, moving_target_start: false}
checks: {hamiltonian: 1e-5}
)");
  EXPECT_DOUBLE_EQ(b.problem.final_state[1], 60.0);  // radians as written
  EXPECT_EQ(b.problem.control_upper, Eigen::Vector2d(24, 20));
  EXPECT_EQ(b.problem.weights, Eigen::Vector2d(2, 2));
  const auto& o = b.options;
  EXPECT_EQ(o.eps_start, 3.0);
  EXPECT_EQ(o.eps_end, 0.1);
  EXPECT_EQ(o.collocation.tolerance, 1e-8);
  EXPECT_EQ(o.collocation.bc_tolerance, 1e-10);
  EXPECT_EQ(o.collocation.max_nodes, 700);
  EXPECT_EQ(o.collocation.max_newton_iterations, 7);
  EXPECT_EQ(o.collocation.max_mesh_iterations, 5);
  EXPECT_EQ(o.initial_nodes, 21);
  EXPECT_EQ(o.final_time_guess, 1.7);
  EXPECT_EQ(o.max_steps, 9);
  EXPECT_EQ(o.first_factor, 0.4);
  EXPECT_EQ(o.min_factor, 0.1);
  EXPECT_EQ(o.max_factor, 0.9);
  EXPECT_EQ(o.final_time_search, 2);
  EXPECT_EQ(o.max_time_rise, 0.01);
  EXPECT_EQ(o.step_mesh_growth, 4.0);
  EXPECT_EQ(o.step_mesh_slack, 50);
  EXPECT_FALSE(o.balanced_weights_start);
  EXPECT_FALSE(o.hamiltonian_homotopy);
  EXPECT_FALSE(o.moving_target_start);
  EXPECT_EQ(b.check_limits.hamiltonian, 1e-5);
}

TEST(ProblemBuilder, StateFormsAndTheirStates) {
  const auto with_form = [](const std::string& form) {
    return "model: {preset: pedro_two_link, state_form: " + form +
           "}\nbounds: {lower: -5, upper: 5}\nstart: {q: [0, 0]}\ntarget: {q: [1, 2]}\n";
  };
  const BuiltProblem jerk = build(with_form("voltage_jerk"));
  EXPECT_EQ(jerk.dynamics->state_dim(), 6);
  EXPECT_EQ(jerk.states[5].name, "ddq2");
  EXPECT_EQ(jerk.states[5].unit, "rad/s^2");
  const BuiltProblem statics = build(with_form("voltage_static"));
  EXPECT_EQ(statics.dynamics->state_dim(), 4);
  EXPECT_EQ(statics.controls[1].unit, "V");
  const BuiltProblem torque = build(with_form("torque"));
  EXPECT_EQ(torque.dynamics->state_dim(), 4);
  // The description says where the closed form of a planar two-link arm runs: not in the jerk
  // form, nor for a three-joint arm.
  const std::string closed = "planar two-link dynamics in closed form";
  EXPECT_NE(torque.description.find(closed), std::string::npos) << torque.description;
  EXPECT_NE(statics.description.find(closed), std::string::npos) << statics.description;
  EXPECT_EQ(jerk.description.find(closed), std::string::npos) << jerk.description;
  const std::string puma =
      "model: {preset: puma600_three_joints, state_form: torque}\nstart: {q: [0, 0, 0]}\n"
      "target: {q: [1, 2, 0]}\n";
  EXPECT_EQ(build(puma).description.find(closed), std::string::npos);
  EXPECT_EQ(torque.controls[1].unit, "N m");
  EXPECT_EQ(torque.problem.control_upper, Eigen::Vector2d(5, 5));
  // The preset's chain has no torque limits: in the torque form the file must give bounds.
  expect_error(
      "model: {preset: pedro_two_link, state_form: torque}\nstart: {q: [0, 0]}\n"
      "target: {q: [1, 2]}\n",
      1, "bounds", "joint torques");
}

TEST(ProblemBuilder, SizesAgainstTheModel) {
  expect_error("model: {preset: pedro_two_link}\nstart: {q: [0, 0]}\ntarget: {q: [1, 2, 3]}\n", 3,
               "target.q", "expected 2 values");
  expect_error(
      "model: {preset: pedro_two_link}\nstart: {q: [0, 0], dq: [0]}\ntarget: {q: [1, 2]}\n", 2,
      "start.dq", "expected 2 values");
  expect_error(std::string(kPedro) + "bounds: {lower: [-1, -1, -1], upper: 1}\n", 5, "bounds.lower",
               "expected 2 values");
  expect_error(std::string(kPedro) + "cost: {weights: [1, 1, 1]}\n", 5, "cost.weights",
               "expected 2 values");
  expect_error(
      "model: {double_integrator: {}}\nbounds: {lower: -1, upper: 1}\n"
      "start: {x: [0]}\ntarget: {x: [1, 0]}\n",
      3, "start.x", "expected 2 values");
}

TEST(ProblemBuilder, StatesTheFormDoesNotHave) {
  expect_error(
      "model: {preset: pedro_two_link, state_form: torque}\nbounds: {lower: -5, upper: 5}\n"
      "start: {q: [0, 0], i: [0, 0]}\ntarget: {q: [1, 2]}\n",
      3, "start.i", "voltage_current form only");
  expect_error(
      "model: {preset: pedro_two_link}\nstart: {q: [0, 0], ddq: [0, 0]}\n"
      "target: {q: [1, 2]}\n",
      2, "start.ddq", "voltage_jerk form only");
  // A free position leaves the default (holding) currents undefined: they must be given.
  expect_error("model: {preset: pedro_two_link}\nstart: {q: [0, 0]}\ntarget: {q: [45, free]}\n", 3,
               "target.i", "currents (numbers or free)");
  const BuiltProblem b = build(
      "model: {preset: pedro_two_link}\nstart: {q: [0, 0]}\n"
      "target: {q: [45, free], i: [0, free]}\n");
  EXPECT_EQ(b.problem.final_free, (std::vector<bool>{false, true, false, false, false, true}));
}

const char* const kDhLink = R"(model:
  dh:
    links:
      - {a: 0.5, mass: 2, com: [-0.25, 0, 0], inertia: {yy: 0.04, zz: 0.04}EFFORT}
  GRAVITY
  MOTORS
  FORM
start: {q: [0]}
target: {q: [90]}
)";

std::string dh_link(const std::string& effort, const std::string& gravity,
                    const std::string& motors, const std::string& form) {
  std::string s = kDhLink;
  const auto put = [&](const std::string& key, const std::string& value) {
    s.replace(s.find(key), key.size(), value);
  };
  put("EFFORT", effort);
  put("GRAVITY", gravity);
  put("MOTORS", motors);
  put("FORM", form);
  return s;
}

TEST(ProblemBuilder, BoundsFromTheModelOrRequired) {
  const BuiltProblem b =
      build(dh_link(", effort: 7", "gravity: [0, 0, -9.81]", "rotor_inertia: true", ""));
  EXPECT_EQ(b.state_form, "torque");
  EXPECT_EQ(b.problem.control_upper[0], 7.0);
  EXPECT_EQ(b.problem.control_lower[0], -7.0);
  EXPECT_EQ(b.controls[0].unit, "N m");
  expect_error(dh_link("", "gravity: [0, 0, -9.81]", "rotor_inertia: true", ""), 1, "bounds",
               "joint torques");
  // Motors given: the voltage forms need bounds in volts from the file.
  expect_error(
      dh_link("", "gravity: [0, 0, -9.81]", "motors: {R: 1, L: 0.001, Ke: 0.1, Kt: 0.1}", ""), 1,
      "bounds", "motor voltages");
  expect_error(
      dh_link("", "gravity: [0, 0, -9.81]", "rotor_inertia: true", "state_form: voltage_static"), 7,
      "model.state_form", "without motors");
  expect_error(dh_link("", "gravity: [0, 0, -9.81]", "motors: {R: 1, Ke: 0.1, Kt: 0.1}",
                       "state_form: voltage_current") +
                   "bounds: {lower: -5, upper: 5}\n",
               6, "model.motors", "L > 0");
  expect_error(dh_link("", "gravity: [0, 0, -9.81]",
                       "motors: [{R: 1, Ke: 0.1, Kt: 0.1}, {R: 1, Ke: 0.1, Kt: 0.1}]",
                       "state_form: voltage_static") +
                   "bounds: {lower: -5, upper: 5}\n",
               6, "model.motors", "1 motors");
}

// docs/problem_file.md: the torque-driven presets carry their torque limits, so their files need
// no bounds; each bound is the chain's own effort.
TEST(ProblemBuilder, PresetsGiveTheirTorqueBounds) {
  const std::pair<std::string, models::SerialChain> presets[] = {
      {"puma600_three_joints", models::puma600_three_joints()},
      {"ur5_like", models::ur5_like()},
      {"panda_like", models::panda_like()},
      {"scara_like", models::scara_like()}};
  for (const auto& [name, chain] : presets) {
    SCOPED_TRACE(name);
    std::string start = "[0", target = "[0.01";
    for (int i = 1; i < chain.dof(); ++i) start += ", 0", target += ", 0.01";
    const BuiltProblem b =
        build("model: {preset: " + name + ", state_form: torque}\nstart: {q: " + start +
              "]}\ntarget: {q: " + target + "]}\n");
    ASSERT_EQ(b.problem.control_upper.size(), chain.dof());
    EXPECT_TRUE(chain.limits.effort.allFinite());
    EXPECT_EQ(b.problem.control_upper, chain.limits.effort);
    EXPECT_EQ(b.problem.control_lower, -chain.limits.effort);
  }
}

// In a vertical plane the default start and target currents hold the link against gravity,
// N Kt i = g(q), so that rest-to-rest means at rest at both ends.
TEST(ProblemBuilder, DefaultCurrentsHoldTheArmStill) {
  const BuiltProblem b = build(dh_link("", "gravity: [0, -9.81, 0]",
                                       "motors: {R: 1, L: 0.001, Ke: 0.1, Kt: 0.1, N: 50}", "") +
                               "bounds: {lower: -24, upper: 24}\n");
  EXPECT_EQ(b.state_form, "voltage_current");
  ASSERT_EQ(b.problem.initial_state.size(), 3);
  // At q = 0 the link lies along x with its centre of mass 0.25 m out: g = m |g| r; at q = 90 deg
  // it is upright and gravity has no moment arm.
  EXPECT_NEAR(b.problem.initial_state[2], 2 * 9.81 * 0.25 / (50 * 0.1), 1e-12);
  EXPECT_NEAR(b.problem.final_state[2], 0.0, 1e-12);
  Eigen::VectorXd f;
  Eigen::MatrixXd fx, fu;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 1.0 * b.problem.initial_state[2]);  // R i
  b.dynamics->jacobians(b.problem.initial_state, u, f, fx, fu);
  EXPECT_NEAR(f.norm(), 0.0, 1e-12);  // at rest with u = R i: an equilibrium
}

// The link's gravity moment at q = 0 is m |g| r = 2 * 9.81 * 0.25 = 4.905 N m, and none at 90 deg:
// bounds below it cannot hold the start at rest (a warning, not an error).
// eps weighs the controls in their own units: where the energy at the bounds, eps_end / 2 sum W
// u_max^2, outweighs the time term, a warning says so and gives the eps_end that does not.
TEST(ProblemBuilder, WarnsWhenEnergyOutweighsTime) {
  const auto di = [](const std::string& cost) {
    return "model: {double_integrator: {gain: 1}}\nbounds: {lower: -20, upper: 10}\n"
           "start: {x: [0, 0]}\ntarget: {x: [1, 0]}\ncost: " +
           cost + "\n";
  };
  // 0.01 / 2 * 20^2 = 2 per second against 1.
  const BuiltProblem heavy = build(di("{eps_start: 1, eps_end: 0.01}"));
  ASSERT_EQ(heavy.warnings.size(), 1u);
  EXPECT_NE(heavy.warnings[0].find("eps/2 sum W u_max^2 = 2 per second"), std::string::npos)
      << heavy.warnings[0];
  EXPECT_NE(heavy.warnings[0].find("an eps_end below 0.005"), std::string::npos)
      << heavy.warnings[0];
  EXPECT_TRUE(build(di("{eps_start: 1, eps_end: 0.004}")).warnings.empty());
  // A time weight of 5 per second outweighs the same energy; minimum energy has no time term.
  EXPECT_TRUE(
      build(di("{type: time_fuel, time_weight: 5, eps_start: 1, eps_end: 0.01}")).warnings.empty());
  EXPECT_TRUE(build(di("{type: energy, final_time: 3}")).warnings.empty());
}

// A linear model whose inputs act on nothing is invalid; one that is not controllable (Kalman's
// rank test) gets a warning, since its costates are not unique there; a controllable one none.
TEST(ProblemBuilder, LinearModelsControllability) {
  const auto linear = [](const std::string& A, const std::string& B) {
    return "model:\n  linear: {A: " + A + ", B: " + B +
           "}\nbounds: {lower: -1, upper: 1}\nstart: {x: [0, 0]}\ntarget: {x: [1, 0]}\n";
  };
  expect_error(linear("[[0, 1], [0, 0]]", "[[0], [0]]"), 2, "model.linear.B", "all zeros");
  const BuiltProblem decoupled = build(linear("[[0, 0], [0, -1]]", "[[1], [0]]"));
  ASSERT_EQ(decoupled.warnings.size(), 1u);
  EXPECT_NE(decoupled.warnings[0].find("not controllable"), std::string::npos);
  EXPECT_NE(decoupled.warnings[0].find("rank 1 of 2"), std::string::npos);
  EXPECT_TRUE(build(linear("[[0, 1], [0, 0]]", "[[0], [1]]")).warnings.empty());   // x'' = u
  EXPECT_TRUE(build(linear("[[0, 1], [-4, 0]]", "[[0], [1]]")).warnings.empty());  // oscillator
}

TEST(ProblemBuilder, WarnsWhenTheBoundsCannotHoldARestState) {
  const std::string vertical = "gravity: [0, -9.81, 0]";
  const auto replaced = [](std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
  };
  const BuiltProblem weak = build(dh_link(", effort: 4", vertical, "rotor_inertia: true", ""));
  ASSERT_EQ(weak.warnings.size(), 1u);
  EXPECT_NE(weak.warnings[0].find("start: holding"), std::string::npos) << weak.warnings[0];
  EXPECT_NE(weak.warnings[0].find("tau = (4.905)"), std::string::npos) << weak.warnings[0];
  EXPECT_NE(weak.warnings[0].find("joint 1 ([-4, 4])"), std::string::npos) << weak.warnings[0];
  EXPECT_TRUE(build(dh_link(", effort: 5", vertical, "rotor_inertia: true", "")).warnings.empty());
  // Moving at the start: nothing to hold.
  const std::string moving = replaced(dh_link(", effort: 4", vertical, "rotor_inertia: true", ""),
                                      "start: {q: [0]}", "start: {q: [0], dq: [1]}");
  EXPECT_TRUE(build(moving).warnings.empty());
  // Voltages: the holding current g / (N Kt) = 0.981 A through R = 2 Ohm needs +1.962 V (not
  // g / (N Ke) nor without R, and of that sign: the bounds are not symmetric).
  const std::string motors = "motors: {R: 2, L: 0.001, Ke: 0.2, Kt: 0.1, N: 50}";
  const std::string low_bounds = "bounds: {lower: -3, upper: 1.5}\n";
  const BuiltProblem low = build(dh_link("", vertical, motors, "") + low_bounds);
  ASSERT_EQ(low.warnings.size(), 1u);
  EXPECT_NE(low.warnings[0].find("u = (1.962) V"), std::string::npos) << low.warnings[0];
  EXPECT_TRUE(build(dh_link("", vertical, motors, "") + "bounds: {lower: -1.5, upper: 3}\n")
                  .warnings.empty());
  // Given currents: the holding one is at rest, another accelerates the arm.
  const auto with_current = [&](const std::string& i) {
    return build(replaced(dh_link("", vertical, motors, "") + low_bounds, "start: {q: [0]}",
                          "start: {q: [0], i: [" + i + "]}"));
  };
  EXPECT_EQ(with_current("0.981").warnings.size(), 1u);
  EXPECT_TRUE(with_current("0.5").warnings.empty());
  EXPECT_TRUE(with_current("free").warnings.empty());
  // The same at the target, where it may leave no solution.
  const std::string down =
      replaced(dh_link(", effort: 4", vertical, "rotor_inertia: true", ""),
               "start: {q: [0]}\ntarget: {q: [90]}", "start: {q: [90]}\ntarget: {q: [0]}");
  const BuiltProblem to_horizontal = build(down);
  ASSERT_EQ(to_horizontal.warnings.size(), 1u);
  EXPECT_NE(to_horizontal.warnings[0].find("target: holding"), std::string::npos);
  EXPECT_NE(to_horizontal.warnings[0].find("may have no solution"), std::string::npos);
  // The summary carries them.
  const io::ProblemFile file = io::parse_problem_string(down, "p.yaml");
  const auto j = nlohmann::json::parse(summary_json(file, build_problem(file), SolveOutcome{}));
  EXPECT_EQ(j["problem"]["warnings"], nlohmann::json(to_horizontal.warnings));
}

// The example arm with both joints limited to [-3, 3] rad and 5 rad/s, swinging under gravity:
// the optimal motion (the problem has no path constraints) takes each joint past both limits, and
// the result says so in a warning for each; with wider limits it stays inside, no warning.
TEST(SolveProblem, AMotionBeyondTheJointLimitsIsReported) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_joint_limits";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string arm =
      slurp(fs::path(MINTIME_SOURCE_DIR) / "examples" / "data" / "planar_two_link.urdf");
  // Both joints within [-range, range] rad and `speed` rad/s (efforts 80 and 50 N m).
  const auto urdf_with_limits = [&](const std::string& range, const std::string& speed) {
    const auto limit = [&](const char* effort) {
      std::ostringstream text;  // not "literal" + string: GCC 12 warns falsely (-Wrestrict)
      text << "<limit lower=\"-" << range << "\" upper=\"" << range << "\" effort=\"" << effort
           << "\" velocity=\"" << speed << "\"/>";
      return text.str();
    };
    std::string text = arm;
    const std::string joint = "<joint name=\"shoulder\" type=\"continuous\">";
    text.replace(text.find(joint), joint.size(), "<joint name=\"shoulder\" type=\"revolute\">");
    const std::string axis = "<axis xyz=\"0 0 1\"/>";
    text.insert(text.find(axis) + axis.size(), limit("80"));
    const std::string elbow = R"(<limit lower="-3" upper="3" effort="50" velocity="5"/>)";
    text.replace(text.find(elbow), elbow.size(), limit("50"));
    return text;
  };
  const std::string problem =
      "angle_unit: deg\nmodel: {urdf: arm.urdf, state_form: torque, gravity: [0, -9.81, 0]}\n"
      "start: {q: [0, 0]}\ntarget: {q: [30, 20]}\ncost: {eps_start: 0.1, eps_end: 0.01}\n"
      "solver: {final_time_guess: 1.0}\n";
  std::ofstream(dir / "arm.urdf") << urdf_with_limits("3", "5");
  BuiltProblem tight = build(problem, dir);
  const SolveOutcome o = solve_problem(tight);
  ASSERT_TRUE(o.success()) << o.message;
  double lowest = 0.0, fastest = 0.0;
  for (Eigen::Index i = 0; i < o.solution.states.cols(); ++i) {
    lowest = std::min(lowest, o.solution.states(0, i));
    fastest = std::max(fastest, std::abs(o.solution.states(2, i)));
  }
  ASSERT_LT(lowest, -3.0);  // the premise: the free optimum leaves the limits
  ASSERT_GT(fastest, 5.0);
  ASSERT_EQ(o.warnings.size(), 4u);  // position and speed of each joint
  std::ostringstream lowest_text;
  lowest_text.precision(6);
  lowest_text << lowest;
  EXPECT_NE(o.warnings[0].find("the position of joint 1 ('shoulder') to " + lowest_text.str() +
                               " at t = "),
            std::string::npos)
      << o.warnings[0];
  EXPECT_NE(o.warnings[0].find("beyond its limit -3"), std::string::npos) << o.warnings[0];
  EXPECT_NE(o.warnings[1].find("the speed of joint 1 ('shoulder')"), std::string::npos)
      << o.warnings[1];
  EXPECT_NE(o.warnings[2].find("the position of joint 2 ('elbow')"), std::string::npos)
      << o.warnings[2];
  EXPECT_NE(o.warnings[3].find("the speed of joint 2 ('elbow')"), std::string::npos)
      << o.warnings[3];
  const io::ProblemFile file = io::parse_problem_string(problem, "p.yaml", dir);
  const auto j = nlohmann::json::parse(summary_json(file, tight, o));
  EXPECT_EQ(j["warnings"], nlohmann::json(o.warnings));

  std::ofstream(dir / "arm.urdf") << urdf_with_limits("5", "20");
  BuiltProblem wide = build(problem, dir);
  const SolveOutcome inside = solve_problem(wide);
  ASSERT_TRUE(inside.success()) << inside.message;
  EXPECT_TRUE(inside.warnings.empty()) << inside.warnings.front();
  fs::remove_all(dir);
}

TEST(ProblemBuilder, JointLimitsAndUrdf) {
  const fs::path dir = fs::path(MINTIME_SOURCE_DIR) / "examples" / "data";
  const std::string urdf =
      "model: {urdf: planar_two_link.urdf}\nbounds: {lower: -5, upper: 5}\n"
      "start: {q: [0, 0]}\ntarget: {q: [30, TARGET]}\n";
  const auto with = [&](const std::string& t) {
    std::string s = urdf;
    s.replace(s.find("TARGET"), 6, t);
    return s;
  };
  const BuiltProblem b = build(with("60"), dir);
  EXPECT_EQ(b.dynamics->state_dim(), 4);
  EXPECT_EQ(b.joint_names, (std::vector<std::string>{"shoulder", "elbow"}));
  EXPECT_NEAR(b.problem.final_state[1], 60 * kDeg, 1e-15);
  // The elbow is limited to [-3, 3] rad; reported at the joint's own value, line 4, column 18.
  const std::string beyond = error_of(with("200"), dir);
  EXPECT_NE(beyond.find("p.yaml:4:18: target.q[1]: expected joint 2 within its limits"),
            std::string::npos)
      << beyond;
  expect_error("model: {urdf: nosuch.urdf}\nstart: {q: [0, 0]}\ntarget: {q: [1, 1]}\n", 1,
               "model.urdf", "readable URDF file");
  // Speeds at either end are held to the limits as positions are (the elbow's is 5 rad/s).
  const std::string too_fast =
      error_of(urdf.substr(0, urdf.find("target")) + "target: {q: [30, 60], dq: [0, 300]}\n", dir);
  EXPECT_NE(too_fast.find("p.yaml:4:31: target.dq[1]: expected joint 2 within its speed limit 5"),
            std::string::npos)
      << too_fast;
  EXPECT_NO_THROW(
      build(urdf.substr(0, urdf.find("target")) + "target: {q: [30, 60], dq: [0, 280]}\n", dir));
  // Without bounds the efforts must give them: the continuous shoulder has none, and is named.
  const std::string unbounded = error_of(
      "model: {urdf: planar_two_link.urdf}\nstart: {q: [0, 0]}\ntarget: {q: [30, 60]}\n", dir);
  EXPECT_NE(unbounded.find("the model gives none for joint 1 ('shoulder')"), std::string::npos)
      << unbounded;
}

TEST(ProblemBuilder, TargetEqualToStartIsTrivial) {
  BuiltProblem b = build(
      "model: {preset: pedro_two_link}\nstart: {q: [10, 20]}\n"
      "target: {q: [10, 20]}\n");
  EXPECT_TRUE(b.trivial());
  const SolveOutcome o = solve_problem(b);
  EXPECT_TRUE(o.success());
  EXPECT_TRUE(o.trivial);
  EXPECT_EQ(o.solution.final_time, 0.0);
  EXPECT_NE(o.message.find("T = 0"), std::string::npos);
  EXPECT_FALSE(o.checked);
  const auto j = nlohmann::json::parse(summary_json(
      io::parse_problem_string("model: {preset: pedro_two_link}\nstart: {q: [10, 20]}\n"
                               "target: {q: [10, 20]}\n"),
      b, o));
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["trivial"], true);
  EXPECT_EQ(j["final_time"], 0.0);
}

const char* const kDoubleIntegrator = R"(model: {double_integrator: {gain: 1}}
bounds: {lower: -1, upper: 1}
start: {x: [0, 0]}
target: {x: [1, 0]}
cost: {eps_start: 1, eps_end: 0.001}
solver: {final_time_guess: 3}
)";

// Bang-bang limit of a unit move: T = 2 s; the time-energy optimum lies just above it.
TEST(SolveProblem, DoubleIntegratorSolvesAndChecksItself) {
  const io::ProblemFile file = io::parse_problem_string(kDoubleIntegrator, "p.yaml");
  BuiltProblem b = build_problem(file);
  EXPECT_FALSE(b.options.guess_path);  // linear models: the straight line only
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_NEAR(o.solution.final_time, 2.0, 1e-5);
  EXPECT_GE(o.solution.final_time, 2.0);
  EXPECT_TRUE(o.checked);
  EXPECT_LT(o.checks.final_state_error, 1e-6);

  const io::CsvTable t = trajectory_table(b, o);
  EXPECT_EQ(t.columns,
            (std::vector<std::string>{"t", "x1", "x2", "lam_x1", "lam_x2", "u1", "sigma_u1"}));
  EXPECT_EQ(t.rows.size(), o.solution.time.size());
  EXPECT_NEAR(t.rows.back()[0], o.solution.final_time, 1e-12);

  const auto j = nlohmann::json::parse(summary_json(file, b, o));
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["status"], "success");
  EXPECT_EQ(j["eps_reached"], 0.001);
  EXPECT_EQ(j["checks"]["passed"], true);
  EXPECT_EQ(j["continuation"].size(), o.solution.log.size());
  EXPECT_EQ(j["problem"]["target"], (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(j["problem"]["model"]["kind"], "double_integrator");
}

// output.sample_period: the solution every 10 ms in samples.csv, beside the nodes' trajectory;
// a period that would take more than kMaxSamples rows gives a warning and no file, not a failure.
TEST(SolveFiles, SamplesAtTheFilesPeriod) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_solve_samples";
  fs::remove_all(dir);
  const io::ProblemFile file = io::parse_problem_string(
      std::string(kDoubleIntegrator) + "output: {sample_period: 0.01}\n", "p.yaml");
  BuiltProblem b = build_problem(file);
  EXPECT_EQ(b.sample_period, 0.01);
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  ASSERT_TRUE(o.samples);
  const double T = o.solution.final_time;
  EXPECT_EQ(o.samples->time.size(), indirect::sample_count(T, 0.01));
  EXPECT_EQ(write_solve_results(dir, file, b, o).size(), 4u);
  const io::CsvTable nodes = trajectory_table(b, o), samples = samples_table(b, *o.samples);
  EXPECT_EQ(samples.columns, nodes.columns);
  EXPECT_EQ(slurp(dir / "samples.csv"), samples.to_csv());
  EXPECT_EQ(samples.rows.back()[0], T);
  // x1 at each sample against the integral of x2 over the samples before it (trapezoidal, to
  // the rule's h^2 error): the cubic's states are consistent with its rates.
  double x1 = 0.0;
  for (std::size_t k = 1; k < samples.rows.size(); ++k) {
    const auto &a = samples.rows[k - 1], &c = samples.rows[k];
    x1 += 0.5 * (c[0] - a[0]) * (a[2] + c[2]);
    EXPECT_NEAR(c[1], x1, 2e-5) << "t = " << c[0];
  }
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(j["samples"]["count"], samples.rows.size());
  EXPECT_EQ(j["samples"]["period"], 0.01);

  b.sample_period = 1e-7;  // 2e7 samples over 2 s
  const SolveOutcome many = solve_problem(b);
  ASSERT_TRUE(many.success()) << many.message;
  EXPECT_FALSE(many.samples);
  ASSERT_FALSE(many.warnings.empty());
  EXPECT_NE(many.warnings.back().find("no samples.csv"), std::string::npos);
  EXPECT_EQ(write_solve_results(dir, file, b, many).size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "samples.csv"));  // the earlier run's is gone too
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir / "summary.json"))["samples"].is_null());
  fs::remove_all(dir);
}

// Free final velocity: full thrust all the way, T -> sqrt(2) s; the summary says which are free.
TEST(SolveProblem, FreeTargetComponent) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("target: {x: [1, 0]}"), 19, "target: {x: [1, free]}");
  const io::ProblemFile file = io::parse_problem_string(text, "p.yaml");
  BuiltProblem b = build_problem(file);
  EXPECT_EQ(b.problem.final_free, (std::vector<bool>{false, true}));
  EXPECT_TRUE(b.problem.initial_free.empty());
  EXPECT_EQ(b.problem.final_state[1], 0.0);  // the start's value, for the guess
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_NEAR(o.solution.final_time, std::sqrt(2.0), 1e-3);
  EXPECT_GE(o.solution.final_time, std::sqrt(2.0));
  const auto j = nlohmann::json::parse(summary_json(file, b, o));
  EXPECT_EQ(j["problem"]["target_free"], (std::vector<bool>{false, true}));
  EXPECT_FALSE(j["problem"].contains("start_free"));
}

// Weighted time-fuel from the file: T -> t1 + 1/t1 with t1 = sqrt(c / (c + 2)) (c = 1: 2.3094 s).
TEST(SolveProblem, TimeFuelCost) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("cost: {eps_start: 1, eps_end: 0.001}"), 36,
               "cost: {type: time_fuel, time_weight: 1, eps_start: 100, eps_end: 1e-4}");
  const io::ProblemFile file = io::parse_problem_string(text, "p.yaml");
  BuiltProblem b = build_problem(file);
  EXPECT_EQ(b.problem.time_weight, 1.0);
  EXPECT_EQ(b.problem.fuel_weights, Eigen::VectorXd::Ones(1));  // the default F = 1
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  const double t1 = std::sqrt(1.0 / 3.0);
  EXPECT_NEAR(o.solution.final_time, t1 + 1.0 / t1, 5e-3);
  const auto j = nlohmann::json::parse(summary_json(file, b, o));
  EXPECT_EQ(j["problem"]["cost"]["type"], "time_fuel");
  EXPECT_EQ(j["problem"]["cost"]["fuel"], (std::vector<double>{1.0}));
}

TEST(SolveProblem, ChecksBeyondTheirLimitsMakeAFailure) {
  BuiltProblem b = build(std::string(kDoubleIntegrator) + "checks: {final_state_error: 1e-20}\n");
  const SolveOutcome o = solve_problem(b);
  EXPECT_EQ(o.status, Status::success);
  EXPECT_FALSE(o.checks_passed);
  EXPECT_FALSE(o.success());
}

// A failed run removes an earlier run's results and writes only a summary saying it failed; a
// successful run then writes the CSV files and its summary.
TEST(SolveFiles, AFailureLeavesOnlyAFailedSummary) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_solve_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* stale : {"trajectory.csv", "states.png", "summary.json"})
    std::ofstream(dir / stale) << "from an earlier run\n";
  std::ofstream(dir / "notes.txt") << "not ours\n";

  std::string text = kDoubleIntegrator;
  text.replace(text.find("solver: {final_time_guess: 3}"), 29,
               "solver: {final_time_guess: 3, max_steps: 1}");
  const io::ProblemFile failing = io::parse_problem_string(text, "p.yaml");
  BuiltProblem b = build_problem(failing);
  const SolveOutcome o = solve_problem(b);
  ASSERT_EQ(o.status, Status::max_iterations) << o.message;
  const auto written = write_solve_results(dir, failing, b, o);
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0], dir / "summary.json");
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "states.png"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  const auto j = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["status"], "max_iterations");
  // The last accepted step: one continuation step after the first eps, short of eps_end.
  EXPECT_GT(j["eps_reached"].get<double>(), b.options.eps_end);

  const io::ProblemFile file = io::parse_problem_string(kDoubleIntegrator, "p.yaml");
  BuiltProblem good = build_problem(file);
  const SolveOutcome ok = solve_problem(good);
  ASSERT_TRUE(ok.success()) << ok.message;
  EXPECT_EQ(write_solve_results(dir, file, good, ok).size(), 3u);
  EXPECT_EQ(slurp(dir / "trajectory.csv").substr(0, 30), "t,x1,x2,lam_x1,lam_x2,u1,sigma");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "summary.json"))["success"], true);
  fs::remove_all(dir);
}

// Nothing accepted (a guess of 1e300 s: no fixed-time start converges): the summary gives no T,
// no eps and no nodes, not the guess or a diverged attempt's T.
TEST(SolveFiles, AFailureWithNothingAcceptedReportsNoTime) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("solver: {final_time_guess: 3}"), 29, "solver: {final_time_guess: 1e300}");
  const io::ProblemFile file = io::parse_problem_string(text, "p.yaml");
  BuiltProblem b = build_problem(file);
  const SolveOutcome o = solve_problem(b);
  ASSERT_NE(o.status, Status::success);
  const auto j = nlohmann::json::parse(summary_json(file, b, o));
  EXPECT_EQ(j["success"], false);
  EXPECT_TRUE(j["final_time"].is_null()) << j["final_time"];
  EXPECT_TRUE(j["eps_reached"].is_null()) << j["eps_reached"];
  EXPECT_EQ(j["nodes"], 0);
}

// Before a solve: --json may not name the problem file, a result in the output directory, or
// something that is not a regular file; an output directory that cannot be made is an error.
TEST(SolveFiles, OutputsAreCheckedBeforeTheSolve) {
  const fs::path dir = fs::temp_directory_path() / "mintime_test_check_outputs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path problem = dir / "p.yaml";
  std::ofstream(problem) << kDoubleIntegrator;
  const fs::path model = dir / "arm.urdf";
  std::ofstream(model) << "<robot/>";
  const std::vector<fs::path> inputs{problem, model};
  EXPECT_THROW(check_outputs(dir / "refused", problem, inputs), IoError);
  EXPECT_FALSE(fs::exists(dir / "refused"));  // a refused --json leaves no directory behind
  // Spelled through a directory not made yet, or relative against absolute: the same files.
  EXPECT_THROW(check_outputs(dir / "fresh", dir / "fresh" / ".." / "p.yaml", inputs), IoError);
  EXPECT_THROW(check_outputs(fs::relative(dir / "rel"), dir / "rel" / "summary.json", inputs),
               IoError);
  EXPECT_FALSE(fs::exists(dir / "fresh"));
  EXPECT_FALSE(fs::exists(dir / "rel"));
  EXPECT_NO_THROW(check_outputs(dir / "out", dir / "summary_copy.json", inputs));
  EXPECT_TRUE(fs::is_directory(dir / "out"));
  EXPECT_NO_THROW(check_outputs(dir / "out", "", inputs));
  EXPECT_THROW(check_outputs(dir / "out", model, inputs), IoError);
  fs::create_symlink("arm.urdf", dir / "model_link");
  EXPECT_THROW(check_outputs(dir / "out", dir / "model_link", inputs), IoError);
  EXPECT_THROW(check_outputs(dir / "out", dir / "out" / "trajectory.csv", inputs), IoError);
  EXPECT_THROW(check_outputs(dir / "out", dir / "out" / ".." / "out" / "summary.json", inputs),
               IoError);
  EXPECT_THROW(check_outputs(dir / "out", dir, inputs), IoError);  // a directory
  EXPECT_THROW(check_outputs(dir / "out", dir / "missing" / "s.json", inputs), IoError);
  EXPECT_THROW(check_outputs(problem / "out", "", inputs), IoError);  // under a regular file
  // At a result's name a link (even a dangling one) is replaced, a directory is not.
  fs::create_symlink("nowhere", dir / "out" / "trajectory.csv");
  EXPECT_NO_THROW(check_outputs(dir / "out", "", inputs));
  fs::create_directories(dir / "out" / "states.png");
  EXPECT_THROW(check_outputs(dir / "out", "", inputs), IoError);
  EXPECT_EQ(slurp(problem), kDoubleIntegrator);
  EXPECT_EQ(slurp(model), "<robot/>");
  fs::remove_all(dir);
}

// A two-link arm swinging up through the vertical under gravity: at tolerance 1e-6 the forward
// integration of the control misses the target by 1.2e-6 (the motion is unstable open-loop), so
// the solution is solved again from itself at 1e-7 and then passes; the same T as a solve at 1e-7
// from the start.
const char* const kSwingUp = R"(model:
  dh:
    convention: standard
    links:
      - {a: 0.5, mass: 3.0, com: [-0.25, 0, 0], inertia: {xx: 0, yy: 0.0625, zz: 0.0625}, effort: 40}
      - {a: 0.4, mass: 2.0, com: [-0.2, 0, 0], inertia: {xx: 0, yy: 0.026667, zz: 0.026667}, effort: 20}
  gravity: [0, -9.81, 0]
  state_form: torque
start: {q: [-90, 0]}
target: {q: [90, 0]}
cost: {eps_start: 0.1, eps_end: 0.001}
)";

TEST(SolveProblem, AMissedCheckIsSolvedAgainAtATighterTolerance) {
  BuiltProblem b = build(std::string(kSwingUp) + "solver: {tolerance: 1e-6}\n");
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_NE(o.message.find("solved again at tolerance 1e-07"), std::string::npos) << o.message;
  EXPECT_NE(o.solution.log.back().message.find("for the checks"), std::string::npos);
  EXPECT_LE(o.solution.bvp.max_rms_residual, 1e-7);
  EXPECT_LT(o.checks.final_state_error, 1e-6);

  BuiltProblem tight = build(std::string(kSwingUp) + "solver: {tolerance: 1e-7}\n");
  const SolveOutcome direct = solve_problem(tight);
  ASSERT_TRUE(direct.success()) << direct.message;
  EXPECT_EQ(direct.message.find("solved again"), std::string::npos) << direct.message;
  EXPECT_NEAR(o.solution.final_time, direct.solution.final_time, 1e-7);
}

/// The unit move of x'' = a x + u, |u| <= 1000, in 4 s with the least energy, with `settings`
/// (solver, checks) appended.
std::string linear_oscillator_move(const std::string& A, const std::string& settings) {
  return "model: {linear: {A: " + A + R"(, B: [[0], [1]]}}
bounds: {lower: -1000, upper: 1000}
start: {x: [0, 0]}
target: {x: [1, 0]}
cost: {type: energy, final_time: 4}
)" + settings;
}

// x'' = w^2 x + u (an inverted pendulum, linearised) moved from rest at 0 to rest at 1 in 4 s with
// the least energy: errors grow as e^(w t), by 5e8 over T, so the computed control integrated
// from the start misses the target by far more than 1e-6, while restarted from the solution at 16
// points it follows it. The run passes with a warning. The control is the closed form: with the
// modes z = x' +- w x, u = a e^(w (T - t)) + b e^(-w (T - t)), (a, b) from the Gram system of the
// two end conditions (no cancellation: G11 G22 >> T^2).
TEST(SolveProblem, AnOpenLoopUnstableMotionIsCheckedPiecewise) {
  const double w = 5.0, T = 4.0;
  const std::string inverted = "[[0, 1], [25, 0]]";
  BuiltProblem b = build(linear_oscillator_move(inverted, "solver: {tolerance: 1e-6}\n"));
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_GT(o.checks.final_state_error, 1e-3);
  EXPECT_LT(o.checks.piecewise_final_state_error, 1e-8);
  EXPECT_TRUE(o.unstable_open_loop);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("unstable open-loop"), std::string::npos) << o.warnings[0];
  EXPECT_EQ(o.message.find("solved again"), std::string::npos) << o.message;  // it would not help

  const double g11 = (std::exp(2.0 * w * T) - 1.0) / (2.0 * w),
               g22 = (1.0 - std::exp(-2.0 * w * T)) / (2.0 * w), g12 = T;
  const double det = g11 * g22 - g12 * g12;
  const double a = (g22 * w + g12 * w) / det, c = (-g11 * w - g12 * w) / det;
  const indirect::IndirectSolution& s = o.solution;
  const double peak = s.controls.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < s.controls.cols(); ++i) {
    const double t = s.time[static_cast<std::size_t>(i)];
    EXPECT_NEAR(s.controls(0, i), a * std::exp(w * (T - t)) + c * std::exp(-w * (T - t)),
                1e-8 * peak)
        << t;
  }

  // At tolerance 1e-3 the parts miss the limit too (1.9e-5): solved again, at 1e-4 and 1e-5,
  // though the error from the start alone would not have been worth it.
  BuiltProblem loose = build(linear_oscillator_move(inverted, "solver: {tolerance: 1e-3}\n"));
  const SolveOutcome again = solve_problem(loose);
  ASSERT_TRUE(again.success()) << again.message;
  EXPECT_NE(again.message.find("solved again at tolerance 0.0001"), std::string::npos)
      << again.message;
  EXPECT_NE(again.message.find("the piecewise integration met them"), std::string::npos)
      << again.message;
  EXPECT_LT(again.checks.piecewise_final_state_error, 1e-6);

  // A stable motion (the oscillator damped) is not let through by its parts: from the start it
  // misses 1e-4 by 2.4 times, piecewise it meets it, and its nodes cannot grow to do better.
  BuiltProblem stable =
      build(linear_oscillator_move("[[0, 1], [-25, -0.5]]",
                                   "solver: {tolerance: 1e-3, initial_nodes: 5, max_nodes: 120}\n"
                                   "checks: {hamiltonian: 1e-2, final_state_error: 1e-4}\n"));
  const SolveOutcome damped = solve_problem(stable);
  EXPECT_FALSE(damped.success()) << damped.message;
  EXPECT_FALSE(damped.unstable_open_loop);
  EXPECT_GT(damped.checks.final_state_error, 1e-4);
  EXPECT_LT(damped.checks.piecewise_final_state_error, 1e-4);

  // A limit below what the parts meet fails the run.
  BuiltProblem strict = build(linear_oscillator_move(
      inverted, "solver: {tolerance: 1e-6}\nchecks: {final_state_error: 1e-12}\n"));
  EXPECT_FALSE(solve_problem(strict).success());
}

// PUMA's weighted time-fuel move at tolerance 1e-5 misses the H limit (6.4e-6); solved again from
// itself at 1e-6 it meets it. The refinement there brackets a kink down to intervals shorter
// than 1e-10 of [0, 1], whose residual estimates are rounding noise, and leaves them out (when
// only intervals shorter than 1e-10 of their position were, near t = 0 they stalled it).
TEST(SolveProblem, AMissedHamiltonianCheckIsSolvedAgainPastRoundingIntervals) {
  BuiltProblem b = build(R"(model: {preset: puma600_three_joints, state_form: torque}
start: {q: [0, 0, 0]}
target: {q: [38.6, -2.54, 48.44]}
cost: {type: time_fuel, time_weight: 100, fuel: 0.6, weights: [1.1e-5, 6.3e-6, 2.5e-5], eps_start: 1000, eps_end: 0.01}
solver: {tolerance: 1e-5}
)");
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_NE(o.message.find("solved again at tolerance 1e-06 to meet the checks"), std::string::npos)
      << o.message;
  EXPECT_LT(o.checks.max_abs_hamiltonian, 1e-6);
  EXPECT_GT(o.solution.bvp.rounding_intervals, 0);
}

// A re-solve that fails says so: a two-link arm's time-fuel move under gravity misses the H limit
// (1.14e-6) at tolerance 1e-6, and at 1e-7 Newton cycles about a control that touches the edge
// of its dead zone (sigma + F about 3e-9 there), and the refinement stalls.
TEST(SolveProblem, AFailedResolveForTheChecksIsReported) {
  BuiltProblem b = build(R"(angle_unit: deg
model:
  dh:
    links:
      - {a: 0.65, mass: 5.1, com: [-0.325, 0, 0], inertia: {xx: 0, yy: 0.17956, zz: 0.17956}, effort: 174.2}
      - {a: 0.29, mass: 6.63, com: [-0.145, 0, 0], inertia: {xx: 0, yy: 0.04647, zz: 0.04647}, effort: 22.7}
  gravity: [0, -9.81, 0]
  state_form: torque
start: {q: [0, 0]}
target: {q: [-58.8, 49.0]}
cost: {type: time_fuel, fuel: 1.95, eps_start: 10, eps_end: 0.001}
solver: {tolerance: 1e-6}
)");
  const SolveOutcome o = solve_problem(b);
  EXPECT_EQ(o.status, Status::success);
  EXPECT_FALSE(o.success());
  EXPECT_NE(o.message.find("solving it again at tolerance 1e-07 to meet the checks failed: "),
            std::string::npos)
      << o.message;
  EXPECT_GT(o.checks.max_abs_hamiltonian, 1e-6);
}

// The same for minimum energy in a given T: the example's two-link move, with a final-state limit
// of 1e-10 that the tolerance 1e-6 misses (its final state is 6.5e-10 away) and 1e-7 meets.
TEST(SolveProblem, AMissedCheckOfMinimumEnergyIsSolvedAgainInTheSameTime) {
  const std::string example =
      slurp(fs::path(MINTIME_SOURCE_DIR) / "examples/problems/two_link_minimum_energy.yaml");
  BuiltProblem b = build(example + "checks: {final_state_error: 1e-10}\n");
  const SolveOutcome o = solve_problem(b);
  ASSERT_TRUE(o.success()) << o.message;
  EXPECT_NE(o.message.find("solved again at tolerance 1e-07"), std::string::npos) << o.message;
  EXPECT_TRUE(o.solution.fixed_time);
  EXPECT_EQ(o.solution.final_time, 1.5);
  EXPECT_LT(o.checks.final_state_error, 1e-10);

  std::string tighter = example;
  tighter.replace(tighter.find("tolerance: 1e-6"), 15, "tolerance: 1e-7");
  BuiltProblem tight = build(tighter);
  const SolveOutcome direct = solve_problem(tight);
  ASSERT_TRUE(direct.success()) << direct.message;
  EXPECT_NEAR(o.checks.cost.objective, direct.checks.cost.objective,
              1e-7 * direct.checks.cost.objective);
}

}  // namespace
}  // namespace mintime::solve
