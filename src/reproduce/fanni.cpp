#include "mintime/reproduce/fanni.hpp"

#include "fanni_parts.hpp"

namespace mintime::reproduce {

Reproduction reproduce_fanni(const FanniSettings& settings) {
  Reproduction out;
  out.paper = "fanni";
  out.title =
      "Fanni, Al-Salem, Abdel-Rahman (2000), Time-optimal control of high-speed flexible-robot "
      "arm using PD algorithms";
  fanni::rigid_servo(settings, out);
  fanni::flexible_arm(settings, out);
  fanni::model_error(settings, out);
  return out;
}

}  // namespace mintime::reproduce
