#pragma once

#include <filesystem>
#include <string_view>

namespace mintime::io {

/// Writes `content` to `path` whole or not at all: into a temporary file in the same directory,
/// flushed, then renamed over `path`. Throws IoError (and leaves no partial file) on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace mintime::io
