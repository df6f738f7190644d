#include "mintime/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <system_error>

#include "mintime/core/error.hpp"

namespace mintime::io {
namespace {

namespace fs = std::filesystem;

fs::path directory_of(const fs::path& file) {
  return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

/// A name for a temporary file beside `target` that no other writer picks.
fs::path temporary_beside(const fs::path& target) {
  std::random_device seed;
  // Appended piece by piece: "." + string trips a GCC 12 -Wrestrict false positive.
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp";
  name += std::to_string(seed());
  return directory_of(target) / name;
}

/// `path` absolute with `.` and `..` taken out (no link followed).
fs::path absolute_normal(const fs::path& path) {
  std::error_code ec;
  return fs::absolute(path, ec).lexically_normal();
}

/// The descriptor a path names (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N), or -1.
int descriptor_of(const fs::path& path) {
  const std::string s = absolute_normal(path).string();
  if (s == "/dev/stdout") return 1;
  if (s == "/dev/stderr") return 2;
  for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/"})
    if (s.rfind(prefix, 0) == 0 && s.size() > prefix.size() &&
        s.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
      return std::stoi(s.substr(prefix.size()));
  return -1;
}

/// Throws IoError unless the stream path can be written now: its descriptor is open, or the
/// device opens for appending (nothing written).
void check_stream_writable(const fs::path& path) {
  const int fd = descriptor_of(path);
  const bool open = fd >= 0
                        ? ::fcntl(fd, F_GETFD) != -1
                        : static_cast<bool>(std::ofstream(path, std::ios::binary | std::ios::app));
  if (!open) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
}

/// Writes `content` to a stream path: through the descriptor itself when it names one (opening
/// /dev/stdout again would truncate a file it is redirected to, and write over what the
/// descriptor writes later), else appended to the device (no truncation: nothing to cut).
void write_in_place(const fs::path& path, std::string_view content) {
  const int fd = descriptor_of(path);
  if (fd < 0) {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (out) out.flush();
    if (!out) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
    return;
  }
  std::cout.flush();  // what the program wrote before comes first
  std::cerr.flush();
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw IoError("cannot write " + path.string() + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

fs::path resolved_path(const fs::path& path) {
  const fs::path absolute = absolute_normal(path);
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute : canonical;
}

bool same_file(const fs::path& a, const fs::path& b) {
  return resolved_path(a) == resolved_path(b);
}

bool is_stream_path(const fs::path& path) {
  const std::string absolute = absolute_normal(path).string();
  return absolute.rfind("/dev/", 0) == 0 || absolute.rfind("/proc/", 0) == 0;
}

fs::path writable_file(const fs::path& path) {
  if (is_stream_path(path)) {
    std::error_code ec;
    if (!fs::exists(path, ec))
      throw IoError("cannot write " + path.string() +
                    ": nothing is there (a path under /dev or /proc is written in place, not "
                    "created)");
    return path;
  }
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
    if (!out)
      throw IoError("cannot create files in " + directory.string() + ": " + std::strerror(errno));
  }
  std::error_code ec;
  fs::remove(probe, ec);
}

fs::path prepare_outputs(const fs::path& directory, const fs::path& also) {
  std::error_code ec;
  const bool existed = fs::exists(directory, ec);
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw IoError("cannot create the output directory " + directory.string() +
                  (ec ? ": " + ec.message() : std::string(": something else is there")));
  try {
    check_can_create_files_in(directory);
    if (also.empty()) return {};
    const fs::path target = writable_file(also);
    if (is_stream_path(also))
      check_stream_writable(also);
    else
      check_can_create_files_in(directory_of(target));
    return target;
  } catch (const IoError&) {
    if (!existed) fs::remove(directory, ec);  // made here and still empty: not left behind
    throw;
  }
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
  // A file replaced keeps its permissions (a private file stays private).
  const fs::file_status before = fs::status(target, ec);
  if (fs::exists(before)) fs::permissions(temporary, before.permissions(), ec);
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw IoError("cannot rename " + temporary.string() + " to " + target.string());
  }
}

}  // namespace mintime::io
