#include "mintime/io/reproduction_record.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

namespace mintime::io {

double ReproductionRecord::relative_difference() const {
  if (!published || *published == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (computed - *published) / std::abs(*published);
}

namespace {

nlohmann::json number_or_null(std::optional<double> value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

}  // namespace

std::string records_to_json(const std::vector<ReproductionRecord>& records) {
  nlohmann::json array = nlohmann::json::array();
  for (const auto& r : records) {
    array.push_back({{"quantity", r.quantity},
                     {"published", number_or_null(r.published)},
                     {"computed", number_or_null(r.computed)},
                     {"unit", r.unit},
                     {"tolerance", number_or_null(r.tolerance)},
                     {"note", r.note}});
  }
  return array.dump(2) + "\n";
}

std::string records_to_text(const std::vector<ReproductionRecord>& records) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-56s %13s %13s %9s  %-9s %s\n", "quantity", "published",
                "computed", "rel.diff", "unit", "note");
  out += line;
  for (const auto& r : records) {
    char published[32] = "-", difference[32] = "-";
    if (r.published) std::snprintf(published, sizeof published, "%.6g", *r.published);
    const double d = r.relative_difference();
    if (std::isfinite(d)) std::snprintf(difference, sizeof difference, "%+.2f%%", 100.0 * d);
    std::snprintf(line, sizeof line, "%-56s %13s %13.6g %9s  %-9s %s\n", r.quantity.c_str(),
                  published, r.computed, difference, r.unit.c_str(), r.note.c_str());
    out += line;
  }
  return out;
}

}  // namespace mintime::io
