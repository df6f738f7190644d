#include "solve_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "mintime/core/status.hpp"
#include "mintime/io/atomic_file.hpp"
#include "mintime/io/problem_file.hpp"
#include "mintime/solve/problem_builder.hpp"
#include "mintime/solve/solve_files.hpp"
#include "mintime/solve/solve_problem.hpp"
#include "option_checks.hpp"
#include "plot_script.hpp"

namespace mintime::cli {
namespace {

struct SolveArguments {
  std::string problem;
  std::string out;
  std::string json;
  bool no_plots = false;
  double sample_period = 0.0;  ///< > 0: overrides the file's output.sample_period
  bool quiet = false;
  bool check_only = false;
};

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

void print_step(const indirect::ContinuationStep& s) {
  std::cout << "  eps " << format("%-11.4g", s.eps) << " T " << format("%-12.8g", s.final_time)
            << " nodes " << format("%5.0f", s.nodes) << "  residual "
            << format("%-9.2e", s.max_rms_residual) << " newton "
            << format("%3.0f", s.newton_iterations) << format(" %8.2f ms", 1e3 * s.seconds)
            << (s.accepted ? " ok  " : " FAIL ") << s.message << "\n"
            << std::flush;
}

void print_checks(const solve::SolveOutcome& o, const io::ProblemChecks& limit) {
  // `beyond`: what a value beyond its limit means (FAILED unless the run passed without it).
  const auto line = [&](const char* what, double value, double bound, const char* beyond) {
    std::cout << "  " << what << format("%10.3e", value) << "  (limit " << format("%.1e", bound)
              << ", " << (value <= bound ? "ok" : beyond) << ")\n";
  };
  // The from-the-start error of a motion unstable open-loop, decided by the piecewise one (the
  // run's warning says so); the piecewise one decides nothing where the other meets the limit.
  const char* from_start = o.unstable_open_loop ? "exceeded: unstable open-loop" : "FAILED";
  const char* piecewise = o.checks.final_state_error <= limit.final_state_error
                              ? "above: met from the start"
                              : "FAILED";
  std::cout << "checks (forward integration of the control at 1e-12, from the start and piecewise "
               "from "
            << indirect::kPiecewiseSegments << " points of the solution; H; minimum condition):\n";
  line("final-state error   ", o.checks.final_state_error, limit.final_state_error, from_start);
  line("  piecewise         ", o.checks.piecewise_final_state_error, limit.final_state_error,
       piecewise);
  line("max |H|             ", o.checks.max_abs_hamiltonian, limit.hamiltonian, "FAILED");
  line("min-condition error ", o.checks.max_minimum_condition_violation, limit.minimum_condition,
       "FAILED");
  const indirect::CostIntegrals& c = o.checks.cost;
  std::cout << "cost J = " << format("%.6g", c.objective) << " (time "
            << format("%.6g", c.time_term) << ", energy eps/2 int u'Wu dt "
            << format("%.6g", c.energy_term);
  if (c.fuel > 0.0) std::cout << ", fuel " << format("%.6g", c.fuel);
  std::cout << ")";
  if (o.reference_path_energy)
    std::cout << "; the guessed path's control: " << format("%.6g", *o.reference_path_energy);
  std::cout << "\n";
}

int run(const SolveArguments& args) {
  // Everything that can be wrong with the input is found here, before anything is written.
  const io::ProblemFile file = io::parse_problem_file(args.problem);
  solve::BuiltProblem built = solve::build_problem(file);
  if (args.sample_period > 0.0) built.sample_period = args.sample_period;
  const std::filesystem::path out =
      !args.out.empty() ? std::filesystem::path(args.out)
      : !file.output_directory.empty()
          ? std::filesystem::path(file.output_directory)
          : std::filesystem::path("results") / std::filesystem::path(args.problem).stem();
  if (!args.quiet) {
    std::cout << (file.name.empty() ? args.problem : file.name) << ": " << built.description
              << "\n  " << built.states.size() << " states, " << built.controls.size()
              << " controls; ";
    if (built.fixed_final_time > 0.0)
      std::cout << "minimum energy in T = " << built.fixed_final_time << " s";
    else
      std::cout << "eps " << built.options.eps_start << " -> " << built.options.eps_end;
    std::cout << ", tolerance " << built.options.collocation.tolerance << "\n";
    if (!args.check_only) built.options.progress = print_step;
  }
  // About the problem, so printed even with --quiet, where the solution's warnings go too.
  for (const std::string& w : built.warnings) std::cerr << "mintime: warning: " << w << "\n";
  if (args.check_only) {
    if (!args.quiet)
      std::cout << "valid" << (built.trivial() ? " (target equals start: T = 0)" : "")
                << "; nothing solved or written\n";
    return 0;
  }

  // Where the results go is checked before the solve, not found unwritable after it.
  std::vector<std::filesystem::path> inputs = file.model_files();
  inputs.push_back(args.problem);
  solve::check_outputs(out, args.json, inputs);
  const solve::SolveOutcome outcome = solve::solve_problem(built);
  const auto& s = outcome.solution;
  if (!args.quiet) {
    if (outcome.trivial) {
      std::cout << outcome.message << "\n";
    } else {
      std::cout << "status " << to_string(outcome.status) << ": " << s.message << "\n";
      const bool solved = outcome.status == Status::success;
      if (s.has_solution())
        std::cout << (solved ? "T = " : "last solution found: T = ")
                  << format("%.10g", s.final_time) << " s"
                  << (built.fixed_final_time > 0.0 ? " (given)"
                                                   : " at eps = " + format("%g", s.eps))
                  << " (" << s.time.size() << " nodes, " << format("%.3f", outcome.solve_seconds)
                  << " s)\n";
      if (outcome.checked) print_checks(outcome, built.check_limits);
    }
  }
  // About the result even when it succeeded, so printed even with --quiet.
  for (const std::string& w : outcome.warnings) std::cerr << "mintime: warning: " << w << "\n";

  const auto written = solve::write_solve_results(out, file, built, outcome);
  if (!args.json.empty())
    io::write_file_atomically(args.json, solve::summary_json(file, built, outcome));
  if (!args.quiet) {
    std::cout << "wrote " << (outcome.success() ? "" : "only the summary: ");
    for (std::size_t k = 0; k < written.size(); ++k)
      std::cout << (k ? ", " : "") << written[k].filename().string();
    std::cout << " in " << out.string() << "/";
    if (!args.json.empty()) std::cout << " and " << args.json;
    std::cout << "\n";
  }

  if (!outcome.success()) {
    // An error, so printed even with --quiet.
    const bool converged = outcome.status == Status::success;
    std::cerr << "mintime: solve failed ("
              << (converged ? std::string("checks") : std::string(to_string(outcome.status)))
              << "): " << outcome.message << "\n";
    return outcome.status != Status::success ? exit_code(outcome.status) : kExitChecksFailed;
  }
  if (file.plots && !args.no_plots && !outcome.trivial) {
    if (!run_plot_script("plot_solution.py", {out.string()}, args.quiet)) return 3;
    if (!args.quiet) std::cout << "figures in " << out.string() << "/\n";
  }
  return 0;
}

}  // namespace

std::function<int()> add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArguments>();
  CLI::App* sub = app.add_subcommand(
      "solve", "Solve a minimum-time problem file (docs/problem_file.md): summary, CSV, figures");
  sub->add_option("problem", args->problem, "Problem file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out,
                  "Directory for summary.json, CSV and figures (default: the file's "
                  "output.directory, else results/<file name>)")
      ->check(non_empty_path());
  sub->add_option("--json", args->json, "Also write the summary to this file")
      ->check(non_empty_path());
  sub->add_flag("--no-plots", args->no_plots, "Do not draw the figures");
  sub->add_option("--sample-period", args->sample_period,
                  "Also write samples.csv: the solution every this many seconds (overrides the "
                  "file's output.sample_period)")
      ->check(positive_seconds());
  sub->add_flag("--check", args->check_only,
                "Only validate the problem file and build the model; solve and write nothing");
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  return [sub, args]() { return sub->parsed() ? run(*args) : -1; };
}

}  // namespace mintime::cli
