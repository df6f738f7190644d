#include "mintime/reproduce/reproduction_files.hpp"

#include "mintime/core/error.hpp"
#include "mintime/io/atomic_file.hpp"

namespace mintime::reproduce {

std::vector<std::filesystem::path> write_reproduction(const Reproduction& reproduction,
                                                      const std::filesystem::path& dir) {
  io::prepare_outputs(dir, {});
  std::vector<std::filesystem::path> written;
  for (const Series& series : reproduction.series) {
    written.push_back(dir / (series.name + ".csv"));
    io::write_file_atomically(written.back(), series.table.to_csv());
  }
  written.push_back(dir / "records.json");
  io::write_file_atomically(written.back(), io::records_to_json(reproduction.records));
  written.push_back(dir / "records.txt");
  io::write_file_atomically(written.back(), io::records_to_text(reproduction.records));
  return written;
}

}  // namespace mintime::reproduce
