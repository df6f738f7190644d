// The small Cholesky factorisation (unrolled for n = 2 ... 7, looped otherwise) against Eigen's
// LLT.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "mintime/core/small_cholesky.hpp"

namespace mintime {
namespace {

TEST(SmallCholesky, SolvesLikeEigensLltForEverySize) {
  const unsigned seed = 20261220;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 9; ++n) {  // the unrolled sizes and looped ones on both sides
    const Eigen::MatrixXd G = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    const Eigen::MatrixXd A = G * G.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    SmallCholesky<double> factor;
    ASSERT_TRUE(factor.compute(A)) << "n " << n;
    EXPECT_TRUE(factor.ok());
    Eigen::VectorXd x = b;
    factor.solve_in_place(x);
    const Eigen::VectorXd reference = A.llt().solve(b);
    EXPECT_LT((x - reference).norm(), 1e-12 * (1.0 + reference.norm())) << "n " << n;
  }
}

// Columns solved side by side: each exactly as solve_in_place solves it alone, rows between the
// block's columns untouched.
TEST(SmallCholesky, SolvesColumnsSideBySideAsOneByOne) {
  std::mt19937 rng(20261222);
  std::normal_distribution<double> normal;
  for (int n = 1; n <= 9; ++n) {
    const Eigen::MatrixXd G = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
    const Eigen::MatrixXd A = G * G.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    SmallCholesky<double> factor;
    ASSERT_TRUE(factor.compute(A));
    const int columns = 5, stride = n + 2;  // two rows of other data below each column
    Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(stride, columns, [&] { return normal(rng); });
    Eigen::MatrixXd one_by_one = B;
    for (int c = 0; c < columns; ++c) factor.solve_in_place(one_by_one.col(c).data());
    factor.solve_columns_in_place(B.data(), columns, stride);
    EXPECT_EQ(B, one_by_one) << "n " << n;
  }
}

TEST(SmallCholesky, RefusesMatricesThatAreNotPositiveDefinite) {
  for (int n = 1; n <= 9; ++n) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
    A(n - 1, n - 1) = -1.0;  // the last pivot fails, after the others succeeded
    SmallCholesky<double> factor;
    EXPECT_FALSE(factor.compute(A)) << "n " << n;
    EXPECT_FALSE(factor.ok());
    EXPECT_TRUE(factor.compute(Eigen::MatrixXd::Identity(n, n)));  // and recovers
  }
}

}  // namespace
}  // namespace mintime
