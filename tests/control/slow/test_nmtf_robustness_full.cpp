// 300 random PUMA moves across the workspace, with payload, in the configuration of the
// reproduction (arrival box of 1 mrad and 0.2 rad/s; about 30 s).
#include "nmtf_robustness.hpp"

namespace mintime::control {
namespace {

TEST(NmtfRobustness, ThreeHundredRandomPumaMovesSettle) {
  NmtfSettings settings;
  settings.hold_position = 1e-3;
  settings.hold_velocity = 0.2;
  check_random_puma_moves(300, 3.0, settings);
}

}  // namespace
}  // namespace mintime::control
