#include "mintime/core/error.hpp"

#include <cmath>
#include <sstream>

namespace mintime::check {
namespace {

[[noreturn]] void fail(std::string_view field, std::string_view expected, double got) {
  std::ostringstream message;
  message.precision(17);
  message << field << ": expected " << expected << ", got " << got;
  throw InvalidArgument(message.str());
}

}  // namespace

void finite(std::string_view field, double value) {
  if (!std::isfinite(value)) fail(field, "a finite number", value);
}

void positive(std::string_view field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) fail(field, "a finite number > 0", value);
}

void non_negative(std::string_view field, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) fail(field, "a finite number >= 0", value);
}

void non_zero(std::string_view field, double value) {
  if (!std::isfinite(value) || value == 0.0) fail(field, "a finite non-zero number", value);
}

void ordered(std::string_view field, double lower, double upper) {
  finite(std::string(field) + " (lower)", lower);
  finite(std::string(field) + " (upper)", upper);
  if (!(lower < upper)) {
    std::ostringstream message;
    message.precision(17);
    message << field << ": expected lower < upper, got lower = " << lower
            << " and upper = " << upper;
    throw InvalidArgument(message.str());
  }
}

void size_mismatch(std::string_view field, long expected, long actual) {
  std::ostringstream message;
  message << field << ": expected size " << expected << ", got " << actual;
  throw InvalidArgument(message.str());
}

}  // namespace mintime::check
