// 300 random PUMA moves across the workspace, with payload (about 30 s).
#include "nmtf_robustness.hpp"

namespace mintime::control {
namespace {

TEST(NmtfRobustness, ThreeHundredRandomPumaMovesSettle) {
  check_random_puma_moves(300, 3.0);
}

}  // namespace
}  // namespace mintime::control
