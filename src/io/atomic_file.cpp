#include "mintime/io/atomic_file.hpp"

#include <fstream>
#include <random>
#include <system_error>

#include "mintime/core/error.hpp"

namespace mintime::io {
namespace {

namespace fs = std::filesystem;

/// A name for a temporary file beside `target` that no other writer picks.
fs::path temporary_beside(const fs::path& target) {
  std::random_device seed;
  // Appended piece by piece: "." + string trips a GCC 12 -Wrestrict false positive.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(seed());
  return (target.has_parent_path() ? target.parent_path() : fs::path(".")) / name;
}

fs::path directory_of(const fs::path& file) {
  return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

/// Writes `content` into the file as it is, truncated first (no temporary, no rename).
void write_in_place(const fs::path& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (out) out.flush();
  if (!out) throw IoError("cannot write " + path.string());
}

}  // namespace

bool is_stream_path(const fs::path& path) {
  std::error_code ec;
  const std::string absolute = fs::absolute(path, ec).lexically_normal().string();
  return !ec && (absolute.rfind("/dev/", 0) == 0 || absolute.rfind("/proc/", 0) == 0);
}

fs::path writable_file(const fs::path& path) {
  if (is_stream_path(path)) return path;
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    target = fs::canonical(path, ec);
    if (ec)
      throw IoError("cannot write " + path.string() + ": a symbolic link that leads to no file (" +
                    ec.message() + ")");
  }
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw IoError("cannot write " + path.string() +
                  ": something other than a regular file is there (a directory, device, pipe "
                  "or socket), and it is not replaced");
  const fs::path dir = directory_of(target);
  if (!fs::exists(dir, ec))
    throw IoError("cannot write " + path.string() + ": directory " + dir.string() +
                  " does not exist");
  if (!fs::is_directory(dir, ec))
    throw IoError("cannot write " + path.string() + ": " + dir.string() + " is not a directory");
  return target;
}

void check_can_create_files_in(const fs::path& directory) {
  const fs::path probe = temporary_beside(directory / "mintime-write-test");
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot create files in " + directory.string());
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

fs::path prepare_outputs(const fs::path& directory, const fs::path& also) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError("cannot create the output directory " + directory.string());
  check_can_create_files_in(directory);
  if (also.empty()) return {};
  const fs::path target = writable_file(also);
  if (is_stream_path(also)) {
    // Opened to append nothing: a device or descriptor that cannot be written says so now.
    if (!std::ofstream(also, std::ios::binary | std::ios::app))
      throw IoError("cannot write " + also.string());
  } else {
    check_can_create_files_in(directory_of(target));
  }
  return target;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  const fs::path target = writable_file(path);
  if (is_stream_path(path)) return write_in_place(path, content);
  std::error_code ec;
  const fs::path temporary = temporary_beside(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot create " + temporary.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, ec);
      throw IoError("cannot write " + temporary.string());
    }
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw IoError("cannot rename " + temporary.string() + " to " + target.string());
  }
}

}  // namespace mintime::io
