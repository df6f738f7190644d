// The block LU of the collocation Newton matrix against a dense LU of the same matrix, and the
// solver's fallback to the sparse LU when the boundary conditions couple both ends.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "bvp/almost_block_diagonal.hpp"
#include "mintime/bvp/collocation_solver.hpp"

namespace mintime::bvp {
namespace {

/// The blocks of one Newton matrix (n states, k parameters, m nodes).
struct CollocationBlocks {
  int n = 0, k = 0, m = 0;
  std::vector<Eigen::MatrixXd> A, B, C;  // per interval: n x n, n x n, n x k
  Eigen::MatrixXd Ba, Bb, Bp;            // boundary rows: (n + k) x n, (n + k) x n, (n + k) x k
};

/// Factorises b with the block LU, streaming its interval rows (and checking their order).
detail::AlmostBlockDiagonalLu::Outcome factorize(detail::AlmostBlockDiagonalLu& lu,
                                                 const CollocationBlocks& b) {
  int expected = 0;
  return lu.factorize(b.n, b.k, b.m, b.Ba, b.Bb, b.Bp,
                      [&](int j, Eigen::Ref<detail::RowMajorMatrix> rows) {
                        EXPECT_EQ(j, expected++);
                        rows.leftCols(b.n) = b.A[j];
                        rows.middleCols(b.n, b.n) = b.B[j];
                        rows.rightCols(b.k) = b.C[j];
                      });
}

Eigen::MatrixXd dense(const CollocationBlocks& b) {
  const int n = b.n, k = b.k, m = b.m;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n * m + k, n * m + k);
  for (int i = 0; i + 1 < m; ++i) {
    J.block(i * n, i * n, n, n) = b.A[i];
    J.block(i * n, (i + 1) * n, n, n) = b.B[i];
    J.block(i * n, n * m, n, k) = b.C[i];
  }
  const int r = (m - 1) * n;
  J.block(r, 0, n + k, n) = b.Ba;
  J.block(r, (m - 1) * n, n + k, n) = b.Bb;
  J.block(r, n * m, n + k, k) = b.Bp;
  return J;
}

// Collocation-like blocks (A ~ -I, B ~ I plus random parts of the size h J), separated boundary
// rows in scrambled order, with a parameter; random right-hand sides (seed printed). The sizes
// cover row lengths with an unrolled elimination (padded 8 to 40) and without (4, and past 40).
TEST(AlmostBlockDiagonalLu, EqualsADenseLuOnRandomSeparatedSystems) {
  const unsigned seed = 20261213;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const auto random = [&](int r, int c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); });
  };
  const int large[] = {9, 12, 12, 13, 19, 23, 24};
  for (int trial = 0; trial < 27; ++trial) {
    const int n = trial < 20 ? 2 + trial % 5 : large[trial - 20];
    const int k = trial % 2, m = 3 + trial % 20, left = 1 + trial % n;
    CollocationBlocks b;
    b.n = n;
    b.k = k;
    b.m = m;
    const double h = 0.5;  // large enough that pivoting matters
    for (int i = 0; i + 1 < m; ++i) {
      b.A.push_back(-Eigen::MatrixXd::Identity(n, n) + h * random(n, n));
      b.B.push_back(Eigen::MatrixXd::Identity(n, n) + h * random(n, n));
      b.C.push_back(random(n, k));
    }
    b.Ba.setZero(n + k, n);
    b.Bb.setZero(n + k, n);
    b.Bp.setZero(n + k, k);
    std::vector<int> order(n + k);  // left and right rows in scrambled order
    for (int r = 0; r < n + k; ++r) order[r] = r;
    std::shuffle(order.begin(), order.end(), rng);
    for (int r = 0; r < n + k; ++r) {
      const int row = order[r];
      if (r < left) {
        b.Ba.row(row) = random(1, n);
      } else {
        b.Bb.row(row) = random(1, n);
        b.Bp.row(row) = random(1, k);
      }
    }
    detail::AlmostBlockDiagonalLu lu;
    ASSERT_EQ(factorize(lu, b), detail::AlmostBlockDiagonalLu::Outcome::factorised)
        << "seed " << seed << " trial " << trial;
    const Eigen::MatrixXd J = dense(b);
    const Eigen::VectorXd rhs = random(n * m + k, 1);
    Eigen::VectorXd x;
    lu.solve(rhs, x);
    const Eigen::VectorXd reference = J.partialPivLu().solve(rhs);
    EXPECT_LT((x - reference).norm(), 1e-9 * (1.0 + reference.norm()))
        << "seed " << seed << " trial " << trial;
    EXPECT_LT((J * x - rhs).norm(), 1e-9 * (1.0 + rhs.norm()));
  }
}

TEST(AlmostBlockDiagonalLu, RefusesCoupledBoundaryRowsAndSingularMatrices) {
  CollocationBlocks b;
  b.n = 1;
  b.k = 0;
  b.m = 3;
  b.A.assign(2, Eigen::MatrixXd::Constant(1, 1, -1.0));
  b.B.assign(2, Eigen::MatrixXd::Constant(1, 1, 1.0));
  b.C.assign(2, Eigen::MatrixXd(1, 0));
  b.Ba = Eigen::MatrixXd::Constant(1, 1, 1.0);
  b.Bb = Eigen::MatrixXd::Constant(1, 1, 1.0);  // y(0) + y(1): not separated
  b.Bp.resize(1, 0);
  detail::AlmostBlockDiagonalLu lu;
  using Outcome = detail::AlmostBlockDiagonalLu::Outcome;
  EXPECT_EQ(factorize(lu, b), Outcome::not_separated);
  b.Bb.setZero();
  b.Ba.setZero();  // a zero boundary row: singular
  EXPECT_EQ(factorize(lu, b), Outcome::singular);
}

// Two identical left boundary rows: the matrix is singular, and the last block has an exact zero
// pivot whatever the interval blocks (its rcond estimate alone can miss that).
TEST(AlmostBlockDiagonalLu, DependentBoundaryRowsAreSingular) {
  std::mt19937 rng(20261214);
  std::normal_distribution<double> normal;
  const auto random = [&](int r, int c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); });
  };
  for (int trial = 0; trial < 20; ++trial) {
    CollocationBlocks b;
    b.n = 3;
    b.k = 0;
    b.m = 4;
    for (int i = 0; i + 1 < b.m; ++i) {
      b.A.push_back(-Eigen::MatrixXd::Identity(3, 3) + 0.5 * random(3, 3));
      b.B.push_back(Eigen::MatrixXd::Identity(3, 3) + 0.5 * random(3, 3));
      b.C.push_back(Eigen::MatrixXd(3, 0));
    }
    b.Ba.setZero(3, 3);
    b.Bb.setZero(3, 3);
    b.Bp.resize(3, 0);
    b.Ba.row(0) = random(1, 3);
    b.Ba.row(1) = b.Ba.row(0);
    b.Bb.row(2) = random(1, 3);
    detail::AlmostBlockDiagonalLu lu;
    EXPECT_EQ(factorize(lu, b), detail::AlmostBlockDiagonalLu::Outcome::singular) << trial;
  }
}

// y' = y with y(0) + y(1) = 1 + e couples both ends: the solver falls back to the sparse LU and
// still finds y = exp(t).
TEST(CollocationSolver, NonSeparatedBoundaryConditionsStillSolve) {
  BvpProblem P;
  P.state_dim = 1;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Eigen::VectorXd> f) {
    f[0] = y[0];
  };
  P.rhs_jacobian = [](double, ConstVectorRef, ConstVectorRef, Eigen::Ref<Eigen::MatrixXd> J,
                      Eigen::Ref<Eigen::MatrixXd>) { J(0, 0) = 1.0; };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef,
                  Eigen::Ref<Eigen::VectorXd> r) { r[0] = ya[0] + yb[0] - 1.0 - std::exp(1.0); };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef,
                           Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::MatrixXd> B,
                           Eigen::Ref<Eigen::MatrixXd>) {
    A(0, 0) = 1.0;
    B(0, 0) = 1.0;
  };
  std::vector<double> mesh(11);
  for (int i = 0; i < 11; ++i) mesh[i] = i / 10.0;
  const BvpSolution s = solve_bvp(P, mesh, Eigen::MatrixXd::Zero(1, 11), Eigen::VectorXd(0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  for (std::size_t i = 0; i < s.mesh.size(); ++i) EXPECT_NEAR(s.y(0, i), std::exp(s.mesh[i]), 1e-6);
}

}  // namespace
}  // namespace mintime::bvp
