#pragma once

#include "mintime/reproduce/fanni.hpp"

namespace mintime::reproduce::fanni {

/// Section 2: rigid servo, Figs 1-2 and 4, Table 1.
void rigid_servo(const FanniSettings& settings, Reproduction& out);
/// Section 3: bang-bang solution, switching points and slopes, Figs 7-12, optimal-pole gains.
void flexible_arm(const FanniSettings& settings, Reproduction& out);
/// Section 4: model error in b0, bang-bang then PD, Table 2, Figs 13-14.
void model_error(const FanniSettings& settings, Reproduction& out);

}  // namespace mintime::reproduce::fanni
