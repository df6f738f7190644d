// Six random PUMA moves each for the bare law and with the arrival box (the full few hundred run
// in the slow test, tests/control/slow/).
#include "slow/nmtf_robustness.hpp"

namespace mintime::control {
namespace {

TEST(NmtfRobustness, RandomPumaMovesSettleUnderTheBareLaw) {
  check_random_puma_moves(6, 3.0, NmtfSettings{});
}

TEST(NmtfRobustness, RandomPumaMovesSettleWithTheArrivalBox) {
  NmtfSettings settings;
  settings.hold_position = 1e-3;
  settings.hold_velocity = 0.2;
  check_random_puma_moves(6, 3.0, settings);
}

}  // namespace
}  // namespace mintime::control
