// The unrolled and run-time-sized kernels for an interval's [A | B] against the formula written
// with dense Eigen products.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "bvp/almost_block_diagonal.hpp"
#include "bvp/interval_blocks.hpp"

namespace mintime::bvp {
namespace {

TEST(IntervalBlocks, EqualTheDenseFormulaForEveryStateDimension) {
  const unsigned seed = 20261219;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::bernoulli_distribution zero(0.5);  // sparse like a PMP Jacobian: the kernel skips zeros
  for (int n = 1; n <= 23; ++n) {
    const auto random = [&](int r, int c) {
      return detail::RowMajorMatrix::NullaryExpr(r, c,
                                                 [&] { return zero(rng) ? 0.0 : normal(rng); });
    };
    const detail::RowMajorMatrix Jm = random(n, n), nodes = random(n, 2 * n);
    const double h = 0.3;
    const Eigen::MatrixXd Jj = nodes.leftCols(n), Jj1 = nodes.rightCols(n);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd A = -I - h / 6 * Jj - h / 3 * Jm - h * h / 12 * Jm * Jj;
    const Eigen::MatrixXd B = I - h / 6 * Jj1 - h / 3 * Jm + h * h / 12 * Jm * Jj1;
    const long stride = 2 * n + 3;  // rows longer than [A | B]: the rest stays untouched
    detail::RowMajorMatrix rows = detail::RowMajorMatrix::Constant(n, stride, 7.0);
    detail::interval_blocks_for(n)(n, h, Jm.data(), nodes.data(), rows.data(), stride);
    EXPECT_LT((rows.leftCols(n) - A).cwiseAbs().maxCoeff(), 1e-13) << "n " << n;
    EXPECT_LT((rows.middleCols(n, n) - B).cwiseAbs().maxCoeff(), 1e-13) << "n " << n;
    EXPECT_TRUE((rows.rightCols(3).array() == 7.0).all()) << "n " << n;
  }
}

}  // namespace
}  // namespace mintime::bvp
