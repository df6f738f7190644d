#include "plot_script.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace mintime::cli {
namespace {

std::string script_dir() {
  if (const char* env = std::getenv("MINTIME_SCRIPT_DIR")) return env;
  return MINTIME_SCRIPT_DIR;
}

std::string python() {
  if (const char* env = std::getenv("MINTIME_PYTHON")) return env;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

/// Single-quoted for sh: ' becomes '\''.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments,
                     bool quiet) {
  const std::string path = script_dir() + "/" + script;
  if (!std::filesystem::exists(path)) {
    std::cerr << "mintime: plot script not found: " << path << " (set MINTIME_SCRIPT_DIR)\n";
    return false;
  }
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string here.
  std::string command = quoted(python());
  command.append(" ").append(quoted(path));
  for (const auto& a : arguments) command.append(" ").append(quoted(a));
  if (quiet) command += " > /dev/null";
  std::cout << std::flush;  // our output first: the script writes to the same stream
  if (std::system(command.c_str()) == 0) return true;
  std::cerr << "mintime: the figures could not be drawn: the plot script failed (its error is "
               "above; it needs python3 with matplotlib); --no-plots skips them\n";
  return false;
}

}  // namespace mintime::cli
