#pragma once

// A minimum-time problem read from a YAML file (format: docs/problem_file.md). Parsing checks every
// key, type, range and size that can be checked without building the model and converts angles to
// SI; what needs the model (sizes against the number of joints, URDF contents) is checked by the
// builder (mintime/solve/problem_builder.hpp) with the same file:line:column messages.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mintime/models/arm_dynamics.hpp"
#include "mintime/models/dc_motor.hpp"
#include "mintime/models/dh.hpp"
#include "mintime/models/presets.hpp"
#include "mintime/models/rigid_body_inertia.hpp"

namespace mintime::io {

/// Where a value was written: file name and 1-based line and column.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:column" ("file" alone when the line is unknown).
  std::string to_string() const;
};

enum class ModelKind { preset, dh, urdf, double_integrator, linear };
enum class AngleUnit { degree, radian };

/// The model section. Only the members of `kind` are meaningful.
struct ProblemModel {
  ModelKind kind = ModelKind::preset;

  // preset
  std::string preset;  ///< pedro_two_link, puma600_three_joints, ur5_like, panda_like, scara_like
  models::PedroArmOptions pedro;  ///< link_mass, elbow_motor (pedro_two_link only)
  double payload = 0.0;           ///< point mass at the wrist [kg] (puma600_three_joints only)

  // dh
  models::DhConvention convention = models::DhConvention::standard;
  std::vector<models::DhRow> dh_rows;               ///< angles already in [rad]
  std::vector<models::RigidBodyInertia> dh_bodies;  ///< one per row, in DH frame i
  std::vector<double> dh_effort;                    ///< |tau_j| bound [N m] or [N]; inf if none

  // urdf
  std::filesystem::path urdf_file;  ///< resolved against the problem file's directory

  // double_integrator and linear: x' = A x + B u
  double gain = 1.0;  ///< double integrator: x2' = gain u [(state unit)/s^2 per input unit]
  Eigen::MatrixXd A;  ///< linear: state matrix [1/s]
  Eigen::MatrixXd B;  ///< linear: input matrix

  // actuation of arm models
  bool state_form_given = false;
  models::ArmStateForm state_form = models::ArmStateForm::torque;
  bool rotor_inertia = true;  ///< add N^2 I_m to the diagonal of M(q)
  /// Empty: the preset's own motors (pedro_two_link) or none. One entry: the same motor on every
  /// joint. Voltage bounds of these motors are not used: the bounds section gives them.
  std::vector<models::DcMotor> motors;
  bool gravity_given = false;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< in the base frame [m/s^2]
};

/// A start or target state as written. Empty vectors were not given. Revolute-joint components
/// are in the file's angle_unit (deg, deg/s, deg/s^2 by default) because which joints are revolute
/// is known only once the model is built (URDF); the builder converts them to SI.
/// A start or target state, block by block; NaN marks a component written `free` (left free at
/// that end).
struct ProblemBoundary {
  Eigen::VectorXd q;    ///< joint positions [angle_unit] or [m]
  Eigen::VectorXd dq;   ///< joint rates [angle_unit/s] or [m/s]
  Eigen::VectorXd i;    ///< motor currents [A] (voltage_current form)
  Eigen::VectorXd ddq;  ///< joint accelerations [angle_unit/s^2] or [m/s^2] (voltage_jerk form)
  Eigen::VectorXd x;    ///< the whole state (linear models), in the model's units
};

/// Settings of the collocation solver and the continuation (defaults as in ContinuationOptions).
struct ProblemSolver {
  double tolerance = 1e-6;     ///< RMS relative collocation residual [-], in [1e-13, 0.1]
  double bc_tolerance = 1e-9;  ///< boundary residual [state units], in [1e-14, 1e-3]
  /// Tolerance of the continuation steps before eps_end, in {0} or [1e-13, 0.1] (0: tolerance)
  double intermediate_tolerance = 1e-2;
  int max_nodes = 10000;   ///< mesh cap
  int initial_nodes = 41;  ///< first mesh
  int max_newton_iterations = 10;
  int max_mesh_iterations = 40;
  double final_time_guess = 1.0;  ///< [s]
  int final_time_search = 10;     ///< further fixed-time starts at other T
  int max_steps = 200;            ///< continuation attempts
  double eps_factor = 0.5;        ///< first eps ratio eps_(k+1)/eps_k
  double min_eps_factor = 0.05;
  double max_eps_factor = 0.98;
  double max_time_rise = 1e-4;       ///< share of T a continuation step may rise by, >= 0
  double step_mesh_growth = 16.0;    ///< a step's node budget: this times its first mesh, >= 1,
  int step_mesh_slack = 200;         ///< plus this many nodes
  bool balanced_start = true;        ///< retry with input-balanced weights when the solve fails
  bool hamiltonian_homotopy = true;  ///< unscaled start: reach free time through H(T) = (1-s) H0
  bool moving_target_start = true;   ///< failing that: fixed-time starts by moving the target
};

/// Limits the independent checks of a solution must meet for the run to count as a success.
struct ProblemChecks {
  double final_state_error = 1e-6;  ///< max |x(T) - x_f| after forward integration [state units]
  double hamiltonian = 1e-6;        ///< max |H| along the solution [-]
  double minimum_condition = 1e-6;  ///< largest violation of u = argmin H [-]
};

struct ProblemFile {
  std::string source;               ///< file name used in messages
  std::filesystem::path directory;  ///< relative paths in the file are resolved against it
  std::string name;                 ///< optional
  std::string description;          ///< optional
  AngleUnit angle_unit = AngleUnit::degree;

  ProblemModel model;
  ProblemBoundary start, target;

  /// Control bounds (V for the voltage forms, N m or N for torque, model units for linear
  /// models). Empty: the model's own. One entry: the same bound for every control.
  std::vector<double> lower, upper;

  std::string cost_type = "time_energy";  ///< "time_fuel", or "energy": in final_time
  double time_weight = 1.0;               ///< lambda [1/s], type time_fuel only
  std::vector<double> fuel;               ///< F >= 0 per control (one: all), type time_fuel
  double final_time = 0.0;                ///< [s], type energy only
  double eps_start = 10.0;                ///< first energy weight [-]
  double eps_end = 0.002;                 ///< last energy weight asked for [-]
  std::vector<double> weights;  ///< W, > 0; empty means ones; one entry: same for every control

  ProblemSolver solver;
  ProblemChecks checks;

  std::string output_directory;  ///< empty: results/<file stem>; relative to the working dir
  bool plots = true;
  double sample_period = 0.0;  ///< > 0: also samples.csv at this period [s]; 0: none

  /// Where each field was written, by path ("start.q", "model.dh.links[1].mass", "bounds"...).
  std::map<std::string, SourceLocation> locations;

  /// The location of `field`, else of its nearest written parent, else the file alone.
  SourceLocation location(const std::string& field) const;
  /// The files the problem reads besides itself (its URDF model), which no output may replace.
  std::vector<std::filesystem::path> model_files() const;
  /// Throws InvalidArgument "file:line:column: field: message" at `field`'s location.
  [[noreturn]] void fail(const std::string& field, const std::string& message) const;
};

/// Reads and validates a problem file. Throws InvalidArgument "file:line:column: field: expected
/// ..., got ..." for invalid YAML, unknown or duplicate keys, wrong types or sizes, NaN and
/// non-physical values, and IoError when the file cannot be read.
ProblemFile parse_problem_file(const std::filesystem::path& path);
/// The same from text; `source` names it in messages, relative paths resolve against `directory`.
ProblemFile parse_problem_string(const std::string& text, const std::string& source = "<string>",
                                 const std::filesystem::path& directory = ".");

std::string_view to_string(ModelKind kind);

}  // namespace mintime::io
