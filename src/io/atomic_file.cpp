#include "mintime/io/atomic_file.hpp"

#include <fstream>
#include <random>
#include <system_error>

#include "mintime/core/error.hpp"

namespace mintime::io {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw IoError("cannot write " + path.string() + ": directory " + dir.string() +
                  " does not exist");
  std::random_device seed;
  // Appended piece by piece: "." + string trips a GCC 12 -Wrestrict false positive.
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp";
  name += std::to_string(seed());
  const fs::path temporary = dir / name;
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
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw IoError("cannot rename " + temporary.string() + " to " + path.string());
  }
}

}  // namespace mintime::io
