#pragma once

#include <string>
#include <vector>

#include "mintime/io/csv_table.hpp"
#include "mintime/io/reproduction_record.hpp"

namespace mintime::reproduce {

/// A named time series (one response) for CSV output and plotting.
struct Series {
  std::string name;         ///< file stem, e.g. "flexible_double_line"
  std::string description;  ///< one line for people
  io::CsvTable table;
};

/// Everything one paper's reproduction produces.
struct Reproduction {
  std::string paper;  ///< short id, e.g. "fanni"
  std::string title;
  std::vector<io::ReproductionRecord> records;
  std::vector<Series> series;
};

}  // namespace mintime::reproduce
