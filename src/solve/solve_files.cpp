#include "mintime/solve/solve_files.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>

#include "mintime/core/error.hpp"
#include "mintime/io/atomic_file.hpp"

namespace mintime::solve {
namespace {

using Json = nlohmann::ordered_json;

/// A number, or null when it is not finite (JSON has no NaN).
Json num(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json vec(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) a.push_back(num(v[k]));
  return a;
}

Json mat(const Eigen::MatrixXd& M) {
  Json a = Json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) a.push_back(vec(M.row(r).transpose()));
  return a;
}

Json variables(const std::vector<Variable>& vars) {
  Json a = Json::array();
  for (const Variable& v : vars) a.push_back({{"name", v.name}, {"unit", v.unit}});
  return a;
}

Json motor_json(const models::DcMotor& m) {
  return {{"R", m.resistance},       {"L", m.inductance}, {"Ke", m.back_emf_constant},
          {"Kt", m.torque_constant}, {"N", m.gear_ratio}, {"I_m", m.rotor_inertia}};
}

/// The model as the file gave it, in SI units.
Json model_json(const io::ProblemFile& f, const BuiltProblem& built) {
  const io::ProblemModel& m = f.model;
  Json j;
  j["kind"] = std::string(io::to_string(m.kind));
  j["description"] = built.description;
  switch (m.kind) {
    case io::ModelKind::preset:
      j["preset"] = m.preset;
      if (m.preset == "pedro_two_link") {
        j["link_mass"] = m.pedro.link_mass == models::PedroArmOptions::LinkMass::uniform_rod
                             ? "uniform_rod"
                             : "point_at_tip";
        j["elbow_motor"] = m.pedro.elbow_motor == models::PedroArmOptions::ElbowMotor::at_elbow
                               ? "at_elbow"
                               : "at_base";
      }
      if (m.preset == "puma600_three_joints") j["payload"] = m.payload;
      break;
    case io::ModelKind::dh: {
      j["convention"] = m.convention == models::DhConvention::standard ? "standard" : "modified";
      Json links = Json::array();
      for (std::size_t k = 0; k < m.dh_rows.size(); ++k) {
        const auto& r = m.dh_rows[k];
        const auto& b = m.dh_bodies[k];
        links.push_back(
            {{"a", r.a},
             {"alpha", r.alpha},
             {"d", r.d},
             {"theta", r.theta},
             {"joint", r.type == models::JointType::revolute ? "revolute" : "prismatic"},
             {"mass", b.mass},
             {"com", vec(b.com)},
             {"inertia", mat(b.inertia)},
             {"effort", num(m.dh_effort[k])}});
      }
      j["links"] = links;
      break;
    }
    case io::ModelKind::urdf:
      j["urdf"] = m.urdf_file.string();
      break;
    case io::ModelKind::double_integrator:
      j["gain"] = m.gain;
      [[fallthrough]];
    case io::ModelKind::linear:
      j["A"] = mat(m.A);
      j["B"] = mat(m.B);
      break;
  }
  if (!built.joint_names.empty()) {
    j["joints"] = built.joint_names;
    j["state_form"] = built.state_form;
    j["rotor_inertia"] = m.rotor_inertia;
    j["gravity"] = vec(m.gravity);
    if (!m.motors.empty()) {
      Json motors = Json::array();
      for (const auto& motor : m.motors) motors.push_back(motor_json(motor));
      j["motors"] = motors;
    }
  }
  return j;
}

Json problem_json(const io::ProblemFile& f, const BuiltProblem& built) {
  const auto& o = built.options;
  const auto& c = built.check_limits;
  Json j;
  if (!f.name.empty()) j["name"] = f.name;
  if (!f.description.empty()) j["description"] = f.description;
  j["model"] = model_json(f, built);
  j["states"] = variables(built.states);
  j["controls"] = variables(built.controls);
  j["start"] = vec(built.problem.initial_state);
  j["target"] = vec(built.problem.final_state);
  // Free components: their values above only shaped the first guess.
  if (!built.problem.initial_free.empty()) j["start_free"] = built.problem.initial_free;
  if (!built.problem.final_free.empty()) j["target_free"] = built.problem.final_free;
  j["bounds"] = {{"lower", vec(built.problem.control_lower)},
                 {"upper", vec(built.problem.control_upper)}};
  if (!built.warnings.empty()) j["warnings"] = built.warnings;
  const Json weights = vec(built.problem.weight_vector(static_cast<int>(built.controls.size())));
  if (built.fixed_final_time > 0.0)
    j["cost"] = {{"type", "energy"}, {"final_time", built.fixed_final_time}, {"weights", weights}};
  else if (built.problem.fuel_weights.size())
    j["cost"] = {{"type", "time_fuel"},
                 {"time_weight", built.problem.time_weight},
                 {"fuel", vec(built.problem.fuel_weights)},
                 {"eps_start", o.eps_start},
                 {"eps_end", o.eps_end},
                 {"weights", weights}};
  else
    j["cost"] = {{"type", "time_energy"},
                 {"eps_start", o.eps_start},
                 {"eps_end", o.eps_end},
                 {"weights", weights}};
  j["solver"] = {{"tolerance", o.collocation.tolerance},
                 {"intermediate_tolerance", o.intermediate_tolerance},
                 {"bc_tolerance", o.collocation.bc_tolerance},
                 {"max_nodes", o.collocation.max_nodes},
                 {"initial_nodes", o.initial_nodes},
                 {"max_newton_iterations", o.collocation.max_newton_iterations},
                 {"max_mesh_iterations", o.collocation.max_mesh_iterations},
                 {"final_time_guess", o.final_time_guess},
                 {"final_time_search", o.final_time_search},
                 {"max_steps", o.max_steps},
                 {"eps_factor", o.first_factor},
                 {"min_eps_factor", o.min_factor},
                 {"max_eps_factor", o.max_factor},
                 {"max_time_rise", o.max_time_rise},
                 {"step_mesh_growth", o.step_mesh_growth},
                 {"step_mesh_slack", o.step_mesh_slack},
                 {"balanced_start", o.balanced_weights_start},
                 {"hamiltonian_homotopy", o.hamiltonian_homotopy},
                 {"moving_target_start", o.moving_target_start}};
  j["checks"] = {{"final_state_error", c.final_state_error},
                 {"hamiltonian", c.hamiltonian},
                 {"minimum_condition", c.minimum_condition}};
  return j;
}

}  // namespace

std::string summary_json(const io::ProblemFile& f, const BuiltProblem& built,
                         const SolveOutcome& outcome) {
  const indirect::IndirectSolution& s = outcome.solution;
  Json j;
  j["success"] = outcome.success();
  j["status"] = std::string(to_string(outcome.status));
  j["message"] = outcome.message;
  j["problem_file"] = f.source;
  j["trivial"] = outcome.trivial;
  // On a failure these are those of the last accepted continuation step, if any.
  const bool accepted = s.has_solution();
  j["final_time"] = outcome.trivial ? Json(0.0) : (accepted ? num(s.final_time) : Json(nullptr));
  j["eps_requested"] = built.options.eps_end;
  j["eps_reached"] = accepted ? num(s.eps) : Json(nullptr);
  j["nodes"] = outcome.trivial ? 0 : static_cast<int>(s.time.size());
  j["newton_iterations"] = s.bvp.newton_iterations;
  j["solve_seconds"] = outcome.solve_seconds;
  if (!outcome.warnings.empty()) j["warnings"] = outcome.warnings;
  if (built.sample_period > 0.0)
    j["samples"] = outcome.samples ? Json{{"file", "samples.csv"},
                                          {"period", built.sample_period},
                                          {"count", outcome.samples->time.size()}}
                                   : Json(nullptr);
  if (outcome.checked) {
    const auto& c = outcome.checks;
    const auto& l = built.check_limits;
    j["checks"] = {{"passed", outcome.checks_passed},
                   {"final_state_error", num(c.final_state_error)},
                   {"final_state_error_limit", l.final_state_error},
                   {"piecewise_final_state_error", num(c.piecewise_final_state_error)},
                   {"unstable_open_loop", outcome.unstable_open_loop},
                   {"max_abs_hamiltonian", num(c.max_abs_hamiltonian)},
                   {"max_abs_hamiltonian_limit", l.hamiltonian},
                   {"max_minimum_condition_violation", num(c.max_minimum_condition_violation)},
                   {"max_minimum_condition_violation_limit", l.minimum_condition},
                   {"seconds", outcome.check_seconds}};
    j["cost"] = {{"objective", num(c.cost.objective)},
                 {"time_term", num(c.cost.time_term)},
                 {"energy_integral", num(c.cost.energy)},
                 {"energy_term", num(c.cost.energy_term)},
                 {"fuel_term", num(c.cost.fuel)}};
    if (outcome.reference_path_energy)
      j["cost"]["guessed_path_energy"] = num(*outcome.reference_path_energy);
  } else {
    j["checks"] = nullptr;
    j["cost"] = nullptr;
  }
  Json log = Json::array();
  for (const auto& step : s.log)
    log.push_back({{"eps", num(step.eps)},
                   {"accepted", step.accepted},
                   {"final_time", num(step.final_time)},
                   {"nodes", step.nodes},
                   {"max_rms_residual", num(step.max_rms_residual)},
                   {"fixed_time", step.fixed_time},
                   {"newton_iterations", step.newton_iterations},
                   {"factorisations", step.factorisations},
                   {"seconds", num(step.seconds)},
                   {"message", step.message}});
  j["continuation"] = log;
  j["problem"] = problem_json(f, built);
  // Paths are bytes to the file system, not always UTF-8 (the problem file's text is): a byte
  // that breaks UTF-8 becomes U+FFFD rather than failing the summary after the solve.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

namespace {

/// t, states, lam_<state>, controls, sigma_<control>: one row per instant.
io::CsvTable solution_table(const BuiltProblem& built, const std::vector<double>& time,
                            const Eigen::MatrixXd& states, const Eigen::MatrixXd& costates,
                            const Eigen::MatrixXd& controls, const Eigen::MatrixXd& switching) {
  io::CsvTable table;
  table.columns.push_back("t");
  for (const auto& v : built.states) table.columns.push_back(v.name);
  for (const auto& v : built.states) table.columns.push_back("lam_" + v.name);
  for (const auto& v : built.controls) table.columns.push_back(v.name);
  for (const auto& v : built.controls) table.columns.push_back("sigma_" + v.name);
  for (std::size_t i = 0; i < time.size(); ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    std::vector<double> row{time[i]};
    for (const Eigen::MatrixXd* part : {&states, &costates, &controls, &switching})
      for (Eigen::Index r = 0; r < part->rows(); ++r) row.push_back((*part)(r, c));
    table.add_row(std::move(row));
  }
  return table;
}

}  // namespace

io::CsvTable trajectory_table(const BuiltProblem& built, const SolveOutcome& outcome) {
  const indirect::IndirectSolution& s = outcome.solution;
  return solution_table(built, s.time, s.states, s.costates, s.controls, s.switching);
}

io::CsvTable samples_table(const BuiltProblem& built, const indirect::SolutionSamples& s) {
  return solution_table(built, s.time, s.states, s.costates, s.controls, s.switching);
}

io::CsvTable continuation_table(const SolveOutcome& outcome) {
  io::CsvTable table;
  table.columns = {
      "eps",        "accepted",          "final_time",     "nodes",  "max_rms_residual",
      "fixed_time", "newton_iterations", "factorisations", "seconds"};
  for (const auto& step : outcome.solution.log) {
    table.add_row({step.eps, step.accepted ? 1.0 : 0.0, step.final_time,
                   static_cast<double>(step.nodes), step.max_rms_residual,
                   step.fixed_time ? 1.0 : 0.0, static_cast<double>(step.newton_iterations),
                   static_cast<double>(step.factorisations), step.seconds});
  }
  return table;
}

const std::vector<std::string>& result_file_names() {
  static const std::vector<std::string> names{
      "summary.json", "trajectory.csv", "samples.csv",   "continuation.csv", "states.png",
      "controls.png", "costates.png",   "switching.png", "continuation.png"};
  return names;
}

void check_outputs(const std::filesystem::path& directory, const std::filesystem::path& json,
                   const std::vector<std::filesystem::path>& inputs) {
  namespace fs = std::filesystem;
  // Conflicts first: a refused --json leaves no output directory behind.
  if (!json.empty()) {
    for (const fs::path& input : inputs)
      if (io::same_file(json, input))
        throw IoError("--json " + json.string() + ": that is " + input.string() +
                      ", an input of the problem; it is not overwritten");
    for (const auto& name : result_file_names())
      if (io::same_file(json, directory / name))
        throw IoError("--json " + json.string() + ": that is " + name + " of the results in " +
                      directory.string() + "; choose another file");
  }
  io::prepare_outputs(directory, json);
  // Results are removed before they are written (write_solve_results): a file or a symbolic link
  // at their names is replaced, anything else stays and is an error.
  for (const auto& name : result_file_names()) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(directory / name, ec);
    if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_symlink(status))
      throw IoError("cannot write " + (directory / name).string() +
                    ": something other than a file is there (a directory, device, pipe or "
                    "socket), and it is not replaced");
  }
}

std::vector<std::filesystem::path> write_solve_results(const std::filesystem::path& directory,
                                                       const io::ProblemFile& file,
                                                       const BuiltProblem& built,
                                                       const SolveOutcome& outcome) {
  namespace fs = std::filesystem;
  std::error_code ec;
  io::prepare_outputs(directory, {});
  // An earlier run's results must not sit beside this run's summary.
  for (const auto& name : result_file_names()) {
    fs::remove(directory / name, ec);
    if (ec) throw IoError("cannot remove the earlier result " + (directory / name).string());
  }
  std::vector<fs::path> written;
  const auto write = [&](const std::string& name, const std::string& content) {
    io::write_file_atomically(directory / name, content);
    written.push_back(directory / name);
  };
  if (outcome.success() && !outcome.trivial) {
    write("trajectory.csv", trajectory_table(built, outcome).to_csv());
    write("continuation.csv", continuation_table(outcome).to_csv());
    if (outcome.samples) write("samples.csv", samples_table(built, *outcome.samples).to_csv());
  }
  // Last: a summary that says success is only ever next to complete results.
  write("summary.json", summary_json(file, built, outcome));
  return written;
}

}  // namespace mintime::solve
