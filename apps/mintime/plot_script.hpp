#pragma once

#include <string>
#include <vector>

namespace mintime::cli {

/// Runs scripts/<script> (from $MINTIME_SCRIPT_DIR, else the configured script directory) with
/// Debian's /usr/bin/python3, where python3-matplotlib lives, unless $MINTIME_PYTHON says
/// otherwise. False, with the reason on stderr, when the script, Python or matplotlib is missing
/// or the script fails.
bool run_plot_script(const std::string& script, const std::vector<std::string>& arguments,
                     bool quiet);

}  // namespace mintime::cli
