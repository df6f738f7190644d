// Problem files: what parses, and that every bad input is refused with file:line:column, the
// field and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "mintime/core/error.hpp"
#include "mintime/io/problem_file.hpp"

namespace mintime::io {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const char* const kPedro = R"(name: paper 001
model:
  preset: {name: pedro_two_link, link_mass: point_at_tip, elbow_motor: at_base}
  state_form: voltage_jerk
  rotor_inertia: false
bounds: {lower: [-12, -10], upper: [12, 10]}
start:  {q: [0, 0], dq: [0, 0]}
target: {q: [45, 60], dq: [0, 0]}
cost: {type: time_energy, eps_start: 5, eps_end: 0.01, weights: [1, 2]}
solver: {tolerance: 1e-7, max_nodes: 5000, initial_nodes: 31, final_time_guess: 1.5}
checks: {final_state_error: 1e-7}
output: {directory: out/pedro, plots: false, sample_period: 0.001}
)";

/// The message of the InvalidArgument that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_problem_string(text, "p.yaml");
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

/// The error names the file, the line (1-based) and the field.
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

/// A valid double-integrator file with one line replaced by `line` (1-based).
std::string di_with(int number, const std::string& line) {
  std::vector<std::string> lines{"model:",
                                 "  double_integrator: {gain: 2}",
                                 "bounds: {lower: -1, upper: 1}",
                                 "start: {x: [0, 0]}",
                                 "target: {x: [1, 0]}",
                                 "cost: {eps_start: 1, eps_end: 0.01}",
                                 "solver: {tolerance: 1e-6}"};
  lines[number - 1] = line;
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

TEST(ProblemFile, ParsesEverySection) {
  const ProblemFile f = parse_problem_string(kPedro, "p.yaml", "/data");
  EXPECT_EQ(f.name, "paper 001");
  EXPECT_EQ(f.model.kind, ModelKind::preset);
  EXPECT_EQ(f.model.preset, "pedro_two_link");
  EXPECT_EQ(f.model.pedro.link_mass, models::PedroArmOptions::LinkMass::point_at_tip);
  EXPECT_EQ(f.model.pedro.elbow_motor, models::PedroArmOptions::ElbowMotor::at_base);
  EXPECT_TRUE(f.model.state_form_given);
  EXPECT_EQ(f.model.state_form, models::ArmStateForm::voltage_jerk);
  EXPECT_FALSE(f.model.rotor_inertia);
  EXPECT_EQ(f.lower, (std::vector<double>{-12, -10}));
  EXPECT_EQ(f.upper, (std::vector<double>{12, 10}));
  EXPECT_EQ(f.angle_unit, AngleUnit::degree);
  EXPECT_DOUBLE_EQ(f.target.q[1], 60.0);  // converted by the builder, which knows joint types
  EXPECT_EQ(f.eps_start, 5.0);
  EXPECT_EQ(f.eps_end, 0.01);
  EXPECT_EQ(f.weights, (std::vector<double>{1, 2}));
  EXPECT_EQ(f.solver.tolerance, 1e-7);
  EXPECT_EQ(f.solver.max_nodes, 5000);
  EXPECT_EQ(f.solver.initial_nodes, 31);
  EXPECT_EQ(f.solver.final_time_guess, 1.5);
  EXPECT_EQ(f.checks.final_state_error, 1e-7);
  EXPECT_EQ(f.checks.hamiltonian, 1e-6);  // default
  EXPECT_EQ(f.output_directory, "out/pedro");
  EXPECT_FALSE(f.plots);
  EXPECT_EQ(f.sample_period, 0.001);
  EXPECT_EQ(f.location("target.q").to_string(), "p.yaml:8:13");
  EXPECT_EQ(f.location("target.q[1]").to_string(), "p.yaml:8:18");  // each state value's own
  EXPECT_EQ(f.location("cost.weights[1]").to_string(), "p.yaml:9:65");  // else the nearest parent
}

TEST(ProblemFile, DefaultsOfAMinimalFile) {
  const ProblemFile f = parse_problem_string(di_with(7, "name: minimal"), "p.yaml");
  EXPECT_EQ(f.model.kind, ModelKind::double_integrator);
  EXPECT_EQ(f.model.B(1, 0), 2.0);
  EXPECT_EQ(f.model.A(0, 1), 1.0);
  const ProblemSolver defaults;
  EXPECT_EQ(f.solver.tolerance, defaults.tolerance);
  EXPECT_EQ(f.solver.max_nodes, defaults.max_nodes);
  EXPECT_TRUE(f.plots);
  EXPECT_TRUE(f.output_directory.empty());
  EXPECT_EQ(f.sample_period, 0.0);  // no samples.csv
}

TEST(ProblemFile, DhTableAnglesAndBodies) {
  const ProblemFile f = parse_problem_string(R"(angle_unit: deg
model:
  dh:
    convention: modified
    links:
      - {a: 0.5, alpha: 90, theta: -30, mass: 3, com: [-0.25, 0, 0],
         inertia: {xx: 0.001, yy: 0.06, zz: 0.06}, effort: 20}
      - {d: 0.2, joint: prismatic, mass: 1}
  motors: {R: 1.5, L: 0.005, Ke: 0.5, Kt: 0.5, N: 20, I_m: 1e-4}
  gravity: [0, -9.81, 0]
bounds: {lower: -10, upper: 10}
start: {q: [0, 0]}
target: {q: [10, 0.1]}
)",
                                             "p.yaml");
  ASSERT_EQ(f.model.dh_rows.size(), 2u);
  EXPECT_EQ(f.model.convention, models::DhConvention::modified);
  EXPECT_NEAR(f.model.dh_rows[0].alpha, 90 * kDeg, 1e-15);
  EXPECT_NEAR(f.model.dh_rows[0].theta, -30 * kDeg, 1e-15);
  EXPECT_EQ(f.model.dh_rows[1].type, models::JointType::prismatic);
  EXPECT_EQ(f.model.dh_bodies[0].inertia(1, 1), 0.06);
  EXPECT_EQ(f.model.dh_bodies[1].mass, 1.0);
  EXPECT_EQ(f.model.dh_effort[0], 20.0);
  EXPECT_TRUE(std::isinf(f.model.dh_effort[1]));
  ASSERT_EQ(f.model.motors.size(), 1u);
  EXPECT_EQ(f.model.motors[0].gear_ratio, 20.0);
  EXPECT_EQ(f.model.gravity.y(), -9.81);
}

TEST(ProblemFile, RadiansAndUrdfPathsRelativeToTheFile) {
  const ProblemFile f = parse_problem_string(R"(angle_unit: rad
model:
  urdf: arm.urdf
start: {q: [0, 0]}
target: {q: [1, 1]}
)",
                                             "p.yaml", "/some/dir");
  EXPECT_EQ(f.angle_unit, AngleUnit::radian);
  EXPECT_EQ(f.model.urdf_file, std::filesystem::path("/some/dir/arm.urdf"));
}

TEST(ProblemFile, UnknownAndDuplicateKeys) {
  expect_error("modle: {}\n", 1, "modle", "did you mean model?");
  expect_error(di_with(2, "  double_integrator: {gian: 2}"), 2, "model.double_integrator.gian",
               "did you mean gain?");
  expect_error(di_with(7, "solver: {tolerance: 1e-6, tolerance: 1e-5}"), 7, "solver.tolerance",
               "each key once");
  expect_error(di_with(7, "colour: blue"), 7, "colour", "unknown key");
}

TEST(ProblemFile, WrongTypesAndSizes) {
  expect_error(di_with(3, "bounds: {lower: abc, upper: 1}"), 3, "bounds.lower", "got abc");
  expect_error(di_with(3, "bounds: {lower: \"-1\", upper: 1}"), 3, "bounds.lower", "\"-1\"");
  expect_error(di_with(4, "start: {x: 0}"), 4, "start.x", "list");
  expect_error(di_with(4, "start: [0, 0]"), 4, "start", "a mapping");
  expect_error(di_with(7, "solver: {max_nodes: 55.5}"), 7, "solver.max_nodes", "an integer");
  expect_error(di_with(7, "output: {plots: maybe}"), 7, "output.plots", "true or false");
  for (const char* period : {"0", "-1e-3", ".nan", ".inf"})
    expect_error(di_with(7, std::string("output: {sample_period: ") + period + "}"), 7,
                 "output.sample_period", "a finite number > 0 [s]");
  expect_error(di_with(7, "output: {sample_period: 1 ms}"), 7, "output.sample_period",
               "a number, got 1 ms");
  expect_error(di_with(3, "bounds: {lower: [-1, -1, -1], upper: [1, 1]}"), 3, "bounds.upper",
               "3 values");
  expect_error(di_with(2, "  linear: {A: [[0, 1]], B: [[0], [1]]}"), 2, "model.linear.A", "square");
  expect_error(di_with(2, "  linear: {A: [[0, 1], [0, 0]], B: [[0]]}"), 2, "model.linear.B",
               "2 rows");
  expect_error(di_with(2, "  linear: {A: [[0, 1], [0]], B: [[0], [1]]}"), 2, "model.linear.A[1]",
               "a row of 2");
  // Text by an explicit tag is text too; YAML's own number and flag tags are what they say.
  expect_error(di_with(3, "bounds: {lower: -1, upper: !!str 1}"), 3, "bounds.upper",
               "a number, got !!str 1");
  expect_error(di_with(3, "bounds: {lower: -1, upper: !!bool 1}"), 3, "bounds.upper", "a number");
  expect_error(di_with(5, "target: {x: [1, !!str free]}"), 5, "target.x[1]", "got !!str free");
  expect_error(di_with(7, "solver: {max_nodes: !!float 500}"), 7, "solver.max_nodes", "integer");
  expect_error(di_with(3, "bounds: {lower: -1, upper: !!int 1.5}"), 3, "bounds.upper",
               "tagged !!int");
  expect_error(di_with(7, "solver: {max_nodes: !!str 500}"), 7, "solver.max_nodes", "an integer");
  expect_error(di_with(7, "output: {plots: !!str true}"), 7, "output.plots", "true or false");
  expect_error(di_with(3, "bounds: {lower: -1, upper: !custom 1}"), 3, "bounds.upper", "a number");
  EXPECT_EQ(error_of(di_with(3, "bounds: {lower: !!float -1, upper: !!int 1}")), "");
  EXPECT_EQ(error_of(di_with(5, "target: {x: [1, free]}")), "");
  EXPECT_EQ(error_of(di_with(7, "solver: {max_nodes: !!int 500}")), "");
}

// `free` in place of a number leaves the component free at that end (NaN in ProblemBoundary).
TEST(ProblemFile, FreeStateComponents) {
  const ProblemFile f = parse_problem_string(di_with(5, "target: {x: [1, free]}"), "p.yaml");
  ASSERT_EQ(f.target.x.size(), 2);
  EXPECT_EQ(f.target.x[0], 1.0);
  EXPECT_TRUE(std::isnan(f.target.x[1]));
  expect_error(di_with(5, "target: {x: [1, Free]}"), 5, "target.x[1]", "finite");
  expect_error(di_with(5, "target: {x: [1, \"free\"]}"), 5, "target.x[1]");
  expect_error(di_with(5, "target: {x: free}"), 5, "target.x", "free");
}

TEST(ProblemFile, MinimumEnergyCost) {
  const ProblemFile f =
      parse_problem_string(di_with(6, "cost: {type: energy, final_time: 2.5}"), "p.yaml");
  EXPECT_EQ(f.cost_type, "energy");
  EXPECT_EQ(f.final_time, 2.5);
  expect_error(di_with(6, "cost: {type: energy}"), 6, "cost", "final_time");
  expect_error(di_with(6, "cost: {type: energy, final_time: -1}"), 6, "cost.final_time", "> 0");
  expect_error(di_with(6, "cost: {type: energy, final_time: 1, eps_end: 0.1}"), 6, "cost.eps_end",
               "no eps");
  expect_error(di_with(6, "cost: {final_time: 1}"), 6, "cost.final_time", "type energy");
}

TEST(ProblemFile, NanInfinityAndRanges) {
  expect_error(di_with(5, "target: {x: [.nan, 0]}"), 5, "target.x[0]", "finite");
  expect_error(di_with(5, "target: {x: [1, .inf]}"), 5, "target.x[1]", "finite");
  expect_error(di_with(3, "bounds: {lower: [-1], upper: [-2]}"), 3, "bounds.upper[0]",
               "lower < upper");
  expect_error(di_with(3, "bounds: {lower: 1, upper: 1}"), 3, "bounds.upper", "lower < upper");
  expect_error(di_with(6, "cost: {eps_start: 1, eps_end: 2}"), 6, "cost.eps_end", "eps_end <=");
  expect_error(di_with(6, "cost: {eps_start: -1}"), 6, "cost.eps_start", "> 0");
  expect_error(di_with(6, "cost: {weights: [0]}"), 6, "cost.weights[0]", "weights > 0");
  expect_error(di_with(6, "cost: {type: time_optimal}"), 6, "cost.type", "time_energy");
  expect_error(di_with(6, "cost: {type: time_fuel, fuel: [-1]}"), 6, "cost.fuel[0]", ">= 0");
  expect_error(di_with(6, "cost: {type: time_fuel, time_weight: 0}"), 6, "cost.time_weight", "> 0");
  expect_error(di_with(6, "cost: {time_weight: 2}"), 6, "cost.time_weight", "time_fuel");
  expect_error(di_with(2, "  double_integrator: {gain: -2}"), 2, "model.double_integrator.gain",
               "> 0");
  expect_error(di_with(7, "solver: {initial_nodes: 50, max_nodes: 40}"), 7, "solver.max_nodes",
               "max_nodes >= initial_nodes");
  expect_error(di_with(7, "solver: {final_time_guess: 0}"), 7, "solver.final_time_guess", "> 0");
  expect_error(di_with(7, "solver: {eps_factor: 1.5}"), 7, "solver.eps_factor", "(0, 1)");
  expect_error(di_with(7, "solver: {final_time_search: -1}"), 7, "solver.final_time_search");
  expect_error(di_with(7, "solver: {final_time_search: 1.5}"), 7, "solver.final_time_search");
  expect_error(di_with(7, "solver: {max_time_rise: -0.1}"), 7, "solver.max_time_rise", ">= 0");
  expect_error(di_with(7, "solver: {step_mesh_growth: 0.5}"), 7, "solver.step_mesh_growth", ">= 1");
  expect_error(di_with(7, "solver: {step_mesh_slack: -1}"), 7, "solver.step_mesh_slack");
  expect_error(di_with(7, "solver: {max_time_rise: .nan}"), 7, "solver.max_time_rise");
  expect_error(di_with(7, "solver: {balanced_start: 1}"), 7, "solver.balanced_start");
  expect_error(di_with(7, "solver: {hamiltonian_homotopy: yes please}"), 7,
               "solver.hamiltonian_homotopy");
  expect_error(di_with(7, "solver: {moving_target_start: 0}"), 7, "solver.moving_target_start");
}

TEST(ProblemFile, UnreachableTolerance) {
  expect_error(di_with(7, "solver: {tolerance: 1e-14}"), 7, "solver.tolerance", "1e-13");
  expect_error(di_with(7, "solver: {tolerance: 2}"), 7, "solver.tolerance", "0.1");
  expect_error(di_with(7, "solver: {tolerance: 0}"), 7, "solver.tolerance");
  expect_error(di_with(7, "solver: {bc_tolerance: 1e-20}"), 7, "solver.bc_tolerance");
  expect_error(di_with(7, "solver: {intermediate_tolerance: 0.5}"), 7,
               "solver.intermediate_tolerance", "[1e-13, 0.1]");
  expect_error(di_with(7, "solver: {intermediate_tolerance: -1e-3}"), 7,
               "solver.intermediate_tolerance");
  EXPECT_EQ(parse_problem_string(di_with(7, "solver: {intermediate_tolerance: 0}"), "p.yaml")
                .solver.intermediate_tolerance,
            0.0);
}

TEST(ProblemFile, NonPhysicalParameters) {
  const std::string dh = R"(model:
  dh:
    links:
      - {a: 0.5, mass: MASS, inertia: {xx: XX, yy: 0.06, zz: 0.06}}
  MOTORS
bounds: {lower: -1, upper: 1}
start: {q: [0]}
target: {q: [1]}
)";
  const auto with = [&](const std::string& mass, const std::string& xx, const std::string& motors) {
    std::string s = dh;
    s.replace(s.find("MASS"), 4, mass);
    s.replace(s.find("XX"), 2, xx);
    s.replace(s.find("MOTORS"), 6, motors);
    return s;
  };
  EXPECT_EQ(error_of(with("3", "0.001", "rotor_inertia: true")), "");
  expect_error(with("-3", "0.001", "rotor_inertia: true"), 4, "model.dh.links[0].mass", "> 0");
  // Principal moments must satisfy the triangle inequality: 0.2 > 0.06 + 0.06.
  expect_error(with("3", "0.2", "rotor_inertia: true"), 4, "model.dh.links[0].inertia",
               "physical inertia");
  expect_error(with("3", "0.001", "motors: {R: -1, Ke: 0.5, Kt: 0.5}"), 5, "model.motors.R", "> 0");
  expect_error(with("3", "0.001", "motors: [{R: 1, Ke: 0.5, Kt: 0.5, L: -0.001}]"), 5,
               "model.motors[0].L", ">= 0");
  expect_error(with("3", "0.001", "motors: {R: 1, Kt: 0.5}"), 5, "model.motors.Ke", "required");
  expect_error(with("3", "0.001", "gravity: [0, 0]"), 5, "model.gravity", "3 numbers");
}

TEST(ProblemFile, ModelKinds) {
  expect_error(di_with(2, "  preset: pedro_two_link\n  dh: {links: []}"), 2, "model",
               "exactly one of");
  expect_error(di_with(2, "  state_form: torque"), 2, "model", "got none");
  expect_error(di_with(2, "  preset: pedro"), 2, "model.preset", "pedro_two_link");
  expect_error(di_with(2, "  preset: {name: pedro_two_link, payload: 2}"), 2,
               "model.preset.payload", "puma600_three_joints only");
  expect_error(di_with(2, "  preset: {name: ur5_like, link_mass: uniform_rod}"), 2,
               "model.preset.link_mass", "pedro_two_link only");
  expect_error(di_with(2, "  double_integrator: {}\n  state_form: torque"), 3, "model.state_form",
               "arm models only");
  expect_error(di_with(2, "  dh: {links: []}"), 2, "model.dh.links", "non-empty");
  expect_error(di_with(2, "  preset: pedro_two_link\n  state_form: voltage"), 3, "model.state_form",
               "voltage_current");
}

TEST(ProblemFile, MissingSectionsAndBadYaml) {
  expect_error(
      "model: {double_integrator: {}}\nbounds: {lower: -1, upper: 1}\nstart: {x: [0, 0]}\n", 1,
      "target", "required");
  expect_error(di_with(4, "start: {x: [0, 0}"), 4, "(YAML)", "valid YAML");
  expect_error("", 1, "(top level)", "a mapping");
  expect_error(di_with(4, "start:"), 4, "start", "got nothing");
  // An arm's start needs q; a linear model's start takes x only.
  expect_error(di_with(4, "start: {q: [0]}"), 4, "start.q", "unknown key");
}

// Text that is not UTF-8 (here Latin-1) is refused where it starts, before anything is solved:
// the summary carries the names on as JSON. A second YAML document would go unread, its keys
// unchecked, so it is refused too (an empty one after a final --- is harmless).
TEST(ProblemFile, NonUtf8TextAndASecondDocument) {
  expect_error("name: caf\xe9\n" + di_with(1, "model:"), 1, "(YAML)", "the byte 0xe9");
  expect_error(di_with(5, "target: {x: [1, 0]}  # \xc3\x28"), 5, "(YAML)", "UTF-8");
  expect_error("name: \xed\xa0\x80\n" + di_with(1, "model:"), 1, "(YAML)", "UTF-8");  // surrogate
  EXPECT_EQ(error_of("name: caf\xc3\xa9 \xe2\x9c\x93\n" + di_with(1, "model:")), "");
  expect_error(di_with(7, "solver: {tolerance: 1e-6}") + "---\ntarget: {x: [5, 0]}\n", 9, "(YAML)",
               "one document");
  // (yaml-cpp finds the unclosed list at the end of the file, line 10.)
  expect_error(di_with(7, "solver: {tolerance: 1e-6}") + "...\ngarbage: [unclosed\n", 10, "(YAML)",
               "valid YAML");
  EXPECT_EQ(error_of(di_with(7, "solver: {tolerance: 1e-6}") + "---\n"), "");
  // UTF-16 (little-endian, with its byte-order mark) is read, but not with a lone surrogate.
  const auto utf16 = [](const std::string& ascii, const std::string& tail = "") {
    std::string out = "\xff\xfe";
    for (const char c : ascii) out += std::string{c, '\0'};
    return out + tail;
  };
  const std::string file = di_with(1, "model:");
  EXPECT_EQ(error_of(utf16(file)), "");
  EXPECT_NE(error_of(utf16(file + "name: a", std::string("\x00\xd8\x0a\x00", 4)))
                .find("expected Unicode text"),
            std::string::npos);
}

// Columns count characters, as an editor shows them, not the bytes of UTF-8 (a leading
// byte-order mark is no column either); the locations kept for later errors count the same.
TEST(ProblemFile, ColumnsCountCharacters) {
  const std::string two_byte = "{name: \"\xc3\xa9\xc3\xa9\xc3\xa9\", bogus: 1}\n";  // "ééé"
  EXPECT_NE(error_of(two_byte).find("p.yaml:1:15: bogus"), std::string::npos) << error_of(two_byte);
  const std::string bom = "\xef\xbb\xbf" + two_byte;
  EXPECT_NE(error_of(bom).find("p.yaml:1:15: bogus"), std::string::npos) << error_of(bom);
  const std::string four_byte = "{name: \"\xf0\x9f\xa4\x96\", bogus: 1}\n";  // a robot emoji
  EXPECT_NE(error_of(four_byte).find("p.yaml:1:13: bogus"), std::string::npos)
      << error_of(four_byte);
  // A whole file on one line: target.q's position after the name's three two-byte characters.
  const ProblemFile f = parse_problem_string(
      "{name: \"\xc3\xa9\xc3\xa9\xc3\xa9\", model: {double_integrator: {}}, bounds: {lower: -1, "
      "upper: 1}, start: {x: [0, 0]}, target: {x: [1, 0]}}\n",
      "p.yaml");
  EXPECT_EQ(f.location("target.x").to_string(), "p.yaml:1:110");
}

TEST(ProblemFile, MissingFileIsAnIoError) {
  EXPECT_THROW(parse_problem_file("/nonexistent/problem.yaml"), IoError);
}

}  // namespace
}  // namespace mintime::io
