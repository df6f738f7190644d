#include "mintime/io/atomic_file.hpp"

#include <fstream>
#include <random>
#include <system_error>

#include "mintime/core/error.hpp"

namespace mintime::io {

std::filesystem::path writable_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    target = fs::canonical(path, ec);
    if (ec) throw IoError("cannot write " + path.string() + ": a symbolic link to nothing");
  }
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw IoError("cannot write " + path.string() +
                  ": something other than a regular file is there (a directory, device, pipe "
                  "or socket), and it is not replaced");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw IoError("cannot write " + path.string() + ": directory " + dir.string() +
                  " does not exist");
  return target;
}

namespace {

/// A name for a temporary file beside `target` that no other writer picks.
std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  std::random_device seed;
  // Appended piece by piece: "." + string trips a GCC 12 -Wrestrict false positive.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(seed());
  return (target.has_parent_path() ? target.parent_path() : std::filesystem::path(".")) / name;
}

}  // namespace

void check_can_create_files_in(const std::filesystem::path& directory) {
  const std::filesystem::path probe = temporary_beside(directory / "mintime-write-test");
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot create files in " + directory.string());
  }
  std::error_code ec;
  std::filesystem::remove(probe, ec);
}

std::filesystem::path prepare_outputs(const std::filesystem::path& directory,
                                      const std::filesystem::path& also) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError("cannot create the output directory " + directory.string());
  check_can_create_files_in(directory);
  if (also.empty()) return {};
  const fs::path target = writable_file(also);
  check_can_create_files_in(target.has_parent_path() ? target.parent_path() : fs::path("."));
  return target;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  const fs::path target = writable_file(path);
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
