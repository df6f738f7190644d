// A dozen random PUMA moves (the full few hundred run in the slow test).
#include "slow/nmtf_robustness.hpp"

namespace mintime::control {
namespace {

TEST(NmtfRobustness, RandomPumaMovesSettle) {
  check_random_puma_moves(12, 3.0);
}

}  // namespace
}  // namespace mintime::control
