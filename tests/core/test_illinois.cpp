// The Illinois bracket against a closed-form root, and the halving that keeps both ends moving.
#include <gtest/gtest.h>

#include <cmath>

#include "mintime/core/illinois.hpp"

namespace mintime {
namespace {

TEST(IllinoisBracket, FindsTheCubeRootOfTwoFromBothSides) {
  // x^3 - 2 is convex on [0, 2]: plain regula falsi keeps the end at 2 forever and converges
  // linearly from below; Illinois halves the kept end's g and moves it too.
  const auto g = [](double x) { return x * x * x - 2.0; };
  IllinoisBracket bracket{0.0, 2.0, g(0.0), g(2.0)};
  int iterations = 0;
  bool right_end_moved = false;
  while (std::abs(bracket.b - bracket.a) > 1e-12 && iterations < 100) {
    const double x = bracket.next();
    ASSERT_GT(x, std::min(bracket.a, bracket.b));
    ASSERT_LT(x, std::max(bracket.a, bracket.b));
    bracket.narrow(x, g(x));
    right_end_moved = right_end_moved || bracket.b != 2.0;
    ++iterations;
  }
  EXPECT_TRUE(right_end_moved);
  EXPECT_LT(iterations, 20);
  EXPECT_NEAR(bracket.a, std::cbrt(2.0), 1e-12);
  EXPECT_NEAR(bracket.b, std::cbrt(2.0), 1e-12);
  EXPECT_LT(bracket.ga * bracket.gb, 0.0);  // still a bracket
}

TEST(IllinoisBracket, WorksWithTheEndsInEitherOrder) {
  const auto g = [](double x) { return std::cos(x); };
  IllinoisBracket bracket{3.0, 1.0, g(3.0), g(1.0)};
  for (int k = 0; k < 40 && std::abs(bracket.b - bracket.a) > 1e-13; ++k) {
    const double x = bracket.next();
    bracket.narrow(x, g(x));
  }
  EXPECT_NEAR(0.5 * (bracket.a + bracket.b), std::acos(0.0), 1e-12);
}

}  // namespace
}  // namespace mintime
