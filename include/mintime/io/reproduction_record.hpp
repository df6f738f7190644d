#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mintime::io {

/// One published number beside ours. Written to JSON as
/// {"quantity", "published", "computed", "unit", "tolerance", "note"}; absent numbers and NaN
/// are written as null.
struct ReproductionRecord {
  std::string quantity;             ///< what it is, e.g. "flexible t_f (eqs 9-10)"
  std::optional<double> published;  ///< the paper's value, if it gives one
  double computed;                  ///< ours, full precision; NaN when it could not be computed
  std::string unit;                 ///< SI unit or "-", "%"
  std::optional<double> tolerance;  ///< relative tolerance our value is tested to, if any
  std::string note;                 ///< interpretation choices, reasons for a mismatch

  /// (computed - published) / |published|; NaN when there is no published value.
  double relative_difference() const;
};

/// The records as a JSON array, numbers at full precision.
std::string records_to_json(const std::vector<ReproductionRecord>& records);

/// A fixed-width text table: quantity, published, computed, relative difference, unit, note.
std::string records_to_text(const std::vector<ReproductionRecord>& records);

}  // namespace mintime::io
