// The block LU of the collocation Newton matrix against a dense LU of the same matrix, and the
// solver's fallback to the sparse LU when the boundary conditions couple both ends.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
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

// Collocation-like blocks (A ~ -I, B ~ I plus random parts of the size h J), `left` separated
// left boundary rows among the others in scrambled order.
CollocationBlocks random_system(std::mt19937& rng, int n, int k, int m, int left) {
  std::normal_distribution<double> normal;
  const auto random = [&](int r, int c) {
    return Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); });
  };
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
  std::vector<int> order(n + k);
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
  return b;
}

/// Factorises b with lu and checks a solve against a dense LU of the same matrix.
void expect_solves_like_dense_lu(detail::AlmostBlockDiagonalLu& lu, const CollocationBlocks& b,
                                 std::mt19937& rng, const std::string& label) {
  ASSERT_EQ(factorize(lu, b), detail::AlmostBlockDiagonalLu::Outcome::factorised) << label;
  std::normal_distribution<double> normal;
  const int size = b.n * b.m + b.k;
  const Eigen::MatrixXd J = dense(b);
  const Eigen::VectorXd rhs = Eigen::VectorXd::NullaryExpr(size, [&] { return normal(rng); });
  Eigen::VectorXd x;
  lu.solve(rhs, x);
  const Eigen::VectorXd reference = J.partialPivLu().solve(rhs);
  EXPECT_LT((x - reference).norm(), 1e-9 * (1.0 + reference.norm())) << label;
  EXPECT_LT((J * x - rhs).norm(), 1e-9 * (1.0 + rhs.norm())) << label;
}

// Random right-hand sides (seed printed). The sizes cover row lengths with an unrolled
// elimination (padded 8 to 40) and without (4, and past 40).
TEST(AlmostBlockDiagonalLu, EqualsADenseLuOnRandomSeparatedSystems) {
  const unsigned seed = 20261213;
  std::mt19937 rng(seed);
  const int large[] = {9, 12, 12, 13, 19, 23, 24};
  for (int trial = 0; trial < 27; ++trial) {
    const int n = trial < 20 ? 2 + trial % 5 : large[trial - 20];
    const int k = trial % 2, m = 3 + trial % 20, left = 1 + trial % n;
    detail::AlmostBlockDiagonalLu lu;
    expect_solves_like_dense_lu(lu, random_system(rng, n, k, m, left), rng,
                                "seed " + std::to_string(seed) + " trial " + std::to_string(trial));
  }
}

// The factors' storage grows in chunks of stages and is handed back and forth through a pool:
// one object factorising meshes that grow and shrink, with other objects' storage released in
// between, must solve each system like a dense LU.
TEST(AlmostBlockDiagonalLu, OneObjectServesMeshesThatGrowAndShrink) {
  std::mt19937 rng(20261220);
  detail::AlmostBlockDiagonalLu lu;
  for (int m : {5, 40, 3, 70, 17, 33}) {
    {  // another factorisation's storage, released to the pool before the next one
      detail::AlmostBlockDiagonalLu other;
      expect_solves_like_dense_lu(other, random_system(rng, 6, 1, m + 3, 3), rng, "other");
    }
    expect_solves_like_dense_lu(lu, random_system(rng, 6, 1, m, 3), rng, "m " + std::to_string(m));
  }
}

TEST(StageBlocks, StagesDoNotOverlapAndReleasedChunksAreReused) {
  std::vector<const double*> chunk_starts;  // stages 0, 16, 32: one chunk each
  {
    detail::StageBlocks blocks;
    blocks.reserve(40, 7);
    for (std::size_t j = 0; j < 40; ++j)
      for (int i = 0; i < 7; ++i) blocks[j][i] = 100.0 * j + i;
    for (std::size_t j = 0; j < 40; ++j)
      for (int i = 0; i < 7; ++i) ASSERT_EQ(blocks[j][i], 100.0 * j + i);
    for (std::size_t j : {0, 16, 32}) chunk_starts.push_back(blocks[j]);
  }
  // Were the chunks freed, malloc would hand them to these allocations of the same size.
  std::vector<std::unique_ptr<double[]>> unrelated;
  for (int i = 0; i < 3; ++i) unrelated.push_back(std::make_unique<double[]>(16 * 7));
  detail::StageBlocks again;
  again.reserve(16, 7);  // one chunk of the same size: taken back from the pool
  EXPECT_NE(std::find(chunk_starts.begin(), chunk_starts.end(), again[0]), chunk_starts.end());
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

// A pivot of 1e-310 (subnormal: its reciprocal overflows) is the largest of its column, so the
// elimination picks it; the block is as good as singular and is reported so, not factorised into
// infinities. Scaled up to 1e-300, the same system factorises and solves.
TEST(AlmostBlockDiagonalLu, APivotWhoseReciprocalOverflowsIsSingular) {
  CollocationBlocks b;
  b.n = 1;
  b.k = 0;
  b.m = 2;
  b.A.assign(1, Eigen::MatrixXd::Constant(1, 1, 1e-310));
  b.B.assign(1, Eigen::MatrixXd::Constant(1, 1, 1.0));
  b.C.assign(1, Eigen::MatrixXd(1, 0));
  b.Ba.setZero(1, 1);
  b.Bb = Eigen::MatrixXd::Constant(1, 1, 1.0);
  b.Bp.resize(1, 0);
  detail::AlmostBlockDiagonalLu lu;
  using Outcome = detail::AlmostBlockDiagonalLu::Outcome;
  EXPECT_EQ(factorize(lu, b), Outcome::singular);
  b.A[0](0, 0) = 1e-300;
  ASSERT_EQ(factorize(lu, b), Outcome::factorised);
  Eigen::VectorXd x;
  lu.solve(Eigen::Vector2d(2e-300, 0.0), x);  // 1e-300 y0 + y1 = 2e-300, y1 = 0
  EXPECT_NEAR(x[0], 2.0, 1e-12);
  EXPECT_EQ(x[1], 0.0);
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
