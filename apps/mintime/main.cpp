// mintime command-line tool: parses, dispatches, prints. The numerics live in the libraries.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "huge_page_heap.hpp"
#include "mintime/core/error.hpp"
#include "reproduce_command.hpp"
#include "solve_command.hpp"

int main(int argc, char** argv) {
  mintime::cli::prefer_huge_pages_for_heap();
  CLI::App app{"mintime: minimum-time motion of robot manipulators"};
  app.set_version_flag("--version", std::string("mintime ") + MINTIME_VERSION);
  app.require_subcommand(1);
  const std::function<int()> commands[] = {mintime::cli::add_reproduce_command(app),
                                           mintime::cli::add_solve_command(app)};
  // CLI11 says only "A subcommand is required" for a misspelt command or an option before it:
  // name it, and the commands.
  if (argc > 1) {
    const std::string first = argv[1];
    std::string names;
    bool known = first == "-h" || first == "--help" || first == "--version";
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == first;
      names += (names.empty() ? "" : " or ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "mintime: unknown " << (first[0] == '-' ? "option" : "command") << " '" << first
                << "' (expected a command, " << names << "; --help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (const auto& command : commands) {
      const int code = command();
      if (code >= 0) return code;
    }
  } catch (const mintime::InvalidArgument& e) {
    std::cerr << "mintime: invalid input: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mintime: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
