#include "mintime/io/csv_table.hpp"

#include <charconv>

#include "mintime/core/error.hpp"

namespace mintime::io {

void CsvTable::add_row(std::vector<double> row) {
  check::size("CsvTable::add_row row", static_cast<long>(columns.size()),
              static_cast<long>(row.size()));
  rows.push_back(std::move(row));
}

std::string CsvTable::to_csv() const {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].find_first_of(",\"\n") != std::string::npos)
      throw InvalidArgument("CsvTable.columns: a name contains ',', '\"' or a newline");
    out += (i ? "," : "") + columns[i];
  }
  out += '\n';
  char buffer[32];
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
      out.append(buffer, end);
    }
    out += '\n';
  }
  return out;
}

}  // namespace mintime::io
