#include "reproduce_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "mintime/core/error.hpp"
#include "mintime/io/atomic_file.hpp"
#include "mintime/reproduce/fanni.hpp"
#include "mintime/reproduce/kim_shin.hpp"
#include "mintime/reproduce/pedro.hpp"
#include "mintime/reproduce/reproduction_files.hpp"
#include "option_checks.hpp"
#include "plot_script.hpp"

namespace mintime::cli {
namespace {

struct ReproduceArguments {
  std::string paper;
  std::string json;
  std::string out;
  bool no_plots = false;
  bool no_tuning = false;
  bool quiet = false;
};

using Reproducer = std::function<reproduce::Reproduction(const ReproduceArguments&)>;

/// The papers `reproduce` knows, by the name users type.
const std::map<std::string, Reproducer>& reproducers() {
  static const std::map<std::string, Reproducer> table{
      {"fanni",
       [](const ReproduceArguments& args) {
         reproduce::FanniSettings settings;
         settings.tune_gains = !args.no_tuning;
         return reproduce::reproduce_fanni(settings);
       }},
      {"kim-shin", [](const ReproduceArguments&) { return reproduce::reproduce_kim_shin(); }},
      {"pedro",
       [](const ReproduceArguments& args) {
         reproduce::PedroSettings settings;
         if (!args.quiet)
           settings.progress = [](const std::string& line) { std::cout << line << std::endl; };
         return reproduce::reproduce_pedro(settings);
       }},
  };
  return table;
}

std::vector<std::string> paper_names() {
  std::vector<std::string> names;
  for (const auto& [name, reproducer] : reproducers()) names.push_back(name);
  return names;
}

/// Runs the plotting script on the CSV files; false when Python or matplotlib is missing.
bool plot(const std::string& paper, const std::string& dir, bool quiet) {
  return run_plot_script("plot_reproduction.py", {paper, dir}, quiet);
}

int run(const ReproduceArguments& args) {
  const std::string out = args.out.empty() ? "results/" + args.paper : args.out;
  // Where the results go is checked before the reproduction runs, not found unwritable after it;
  // the output directory's files are the reproduction's (their names depend on the paper).
  if (!args.json.empty() && io::same_file(io::resolved_path(args.json).parent_path(), out))
    throw IoError("--json " + args.json + ": inside the output directory " + out +
                  ", whose files are the reproduction's; choose a file elsewhere");
  io::prepare_outputs(out, args.json);
  const reproduce::Reproduction reproduction = reproducers().at(args.paper)(args);
  if (!args.quiet) {
    std::cout << reproduction.title << "\n\n" << io::records_to_text(reproduction.records);
  }
  const auto written = reproduce::write_reproduction(reproduction, out);
  if (!args.json.empty())
    io::write_file_atomically(args.json, io::records_to_json(reproduction.records));
  if (!args.quiet) {
    std::cout << "\nwrote " << written.size() << " files to " << out << "/";
    if (!args.json.empty()) std::cout << " and " << args.json;
    std::cout << "\n";
  }
  if (!args.no_plots) {
    if (!plot(args.paper, out, args.quiet)) return 3;
    if (!args.quiet) std::cout << "figures in " << out << "/\n";
  }
  return 0;
}

}  // namespace

std::function<int()> add_reproduce_command(CLI::App& app) {
  auto args = std::make_shared<ReproduceArguments>();
  CLI::App* sub = app.add_subcommand("reproduce", "Print a paper's published numbers beside ours");
  sub->add_option("paper", args->paper, "Which paper")
      ->required()
      ->check(CLI::IsMember(paper_names()));
  sub->add_option("--json", args->json, "Also write the records as JSON to this file")
      ->check(non_empty_path());
  sub->add_option("--out", args->out, "Directory for CSV, records and figures (results/<paper>)")
      ->check(non_empty_path());
  sub->add_flag("--no-plots", args->no_plots, "Do not draw the figures");
  sub->add_flag("--no-tuning", args->no_tuning,
                "Skip the optional optimisations (fanni: settling-time tuning)");
  sub->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  return [sub, args]() { return sub->parsed() ? run(*args) : -1; };
}

}  // namespace mintime::cli
