#pragma once

#include <filesystem>
#include <vector>

#include "mintime/reproduce/reproduction.hpp"

namespace mintime::reproduce {

/// Writes <dir>/<series>.csv for every series, <dir>/records.json and <dir>/records.txt, each file
/// whole or not at all; creates dir. Returns the paths written. Throws IoError.
std::vector<std::filesystem::path> write_reproduction(const Reproduction& reproduction,
                                                      const std::filesystem::path& dir);

}  // namespace mintime::reproduce
