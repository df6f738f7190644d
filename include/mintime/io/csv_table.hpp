#pragma once

#include <string>
#include <vector>

namespace mintime::io {

/// A numeric table written as CSV with a header row; numbers at round-trip precision.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Appends a row; its size must equal the number of columns.
  void add_row(std::vector<double> row);
  std::string to_csv() const;
};

}  // namespace mintime::io
