#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mintime/io/csv_table.hpp"
#include "mintime/io/problem_file.hpp"
#include "mintime/solve/problem_builder.hpp"
#include "mintime/solve/solve_problem.hpp"

namespace mintime::solve {

/// The JSON summary: success, status, message, T, eps reached, nodes, checks, the continuation
/// log and the problem as solved (SI units). Numbers at full precision, NaN as null.
std::string summary_json(const io::ProblemFile& file, const BuiltProblem& built,
                         const SolveOutcome& outcome);

/// t, states, costates (lam_<state>), controls and switching functions (sigma_<control>) at the
/// mesh nodes, SI units.
io::CsvTable trajectory_table(const BuiltProblem& built, const SolveOutcome& outcome);
/// The same columns at the sampled instants (samples.csv).
io::CsvTable samples_table(const BuiltProblem& built, const indirect::SolutionSamples& samples);
/// eps, accepted (0/1), final_time, nodes, max_rms_residual, fixed_time (0/1: a fixed-time BVP
/// of the start or of a fold followed in T, whose T is given) per continuation attempt.
io::CsvTable continuation_table(const SolveOutcome& outcome);

/// Every file name write_solve_results or the plot script may put in the output directory.
const std::vector<std::string>& result_file_names();

/// Makes sure, before a solve, that its results can be written: `json`, when not empty, names
/// neither one of `inputs` (the problem file, a model file it reads) nor one of the results, and
/// can be written (io::prepare_outputs); `directory` exists (created if missing) and takes
/// files, with nothing but files or links at the results' names. Throws IoError otherwise.
void check_outputs(const std::filesystem::path& directory, const std::filesystem::path& json,
                   const std::vector<std::filesystem::path>& inputs);

/// Writes a run's results to `directory` (created if missing), each file atomically. Files of an
/// earlier run with the names of result_file_names() are removed first, so the directory never
/// mixes runs. A success writes trajectory.csv, continuation.csv and, with samples, samples.csv
/// (not for a trivial problem) and then summary.json; a failure writes only summary.json, whose
/// "success" is false and "status" names the reason. Returns the paths written. Throws IoError when
/// a file cannot be written or a stale one removed.
std::vector<std::filesystem::path> write_solve_results(const std::filesystem::path& directory,
                                                       const io::ProblemFile& file,
                                                       const BuiltProblem& built,
                                                       const SolveOutcome& outcome);

}  // namespace mintime::solve
