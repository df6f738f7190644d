#pragma once

#include <filesystem>
#include <string_view>

namespace mintime::io {

/// A path under /dev or /proc (/dev/stdout, /dev/null, /proc/self/fd/1, ...): a device or a
/// stream, written in place. Renaming a file over it would replace the device, or the file a
/// redirected descriptor writes to, under its writer.
bool is_stream_path(const std::filesystem::path& path);

/// `path` absolute, with `.`, `..` and the symbolic links of its existing part resolved: two
/// spellings of one file (relative and absolute, through a link) compare equal.
std::filesystem::path resolved_path(const std::filesystem::path& path);
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// The regular file that writing `path` replaces: `path` itself, or the file a symbolic link
/// there names (a stream path is returned as it is, and must exist: nothing is created under /dev
/// or /proc). Throws IoError when that cannot be a regular
/// file written whole: its directory is missing, the link leads nowhere, or something other than
/// a regular file (a directory, a device, a pipe, a socket) is already there and a rename would
/// put a file in its place.
std::filesystem::path writable_file(const std::filesystem::path& path);

/// Throws IoError unless a file can be created in `directory` (tried: a temporary file, removed
/// at once), so that a long computation does not end in "cannot write".
void check_can_create_files_in(const std::filesystem::path& directory);

/// Before a long computation whose results go to `directory` and, when not empty, to the file
/// `also`: creates the directory if missing and checks that files can be created there and that
/// `also` can be written (writable_file, and its directory takes files, or the stream opens).
/// Returns writable_file(also), or an empty path. Throws IoError.
std::filesystem::path prepare_outputs(const std::filesystem::path& directory,
                                      const std::filesystem::path& also);

/// Writes `content` to writable_file(path) whole or not at all: into a temporary file in the
/// same directory, flushed, then renamed over it (keeping the replaced file's permissions). A
/// stream path is written in place, a descriptor (/dev/stdout) through itself. Throws
/// IoError (and leaves no partial file) on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace mintime::io
