#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>

#include "mintime/bvp/arclength_continuation.hpp"
#include "mintime/core/error.hpp"

namespace mintime::bvp {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

// Bratu's family y'' + lambda exp(y) = 0, y(0) = y(1) = 0, with lambda the last parameter: two
// boundary rows, one short of state_dim + parameter_dim.
BvpProblem bratu_family() {
  BvpProblem P;
  P.state_dim = 2;
  P.parameter_dim = 1;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Vec> f) {
    f << y[1], -p[0] * std::exp(y[0]);
  };
  P.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Mat> J,
                      Eigen::Ref<Mat> Jp) {
    J << 0, 1, -p[0] * std::exp(y[0]), 0;
    Jp << 0, -std::exp(y[0]);
  };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0], yb[0];
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat> Bp) {
    A << 1, 0, 0, 0;
    B << 0, 0, 1, 0;
    Bp.setZero();
  };
  return P;
}

// Closed form: y = -2 ln(cosh((x - 1/2) theta / 2) / cosh(theta / 4)) with
// theta = sqrt(2 lambda) cosh(theta / 4); the lower branch's theta below the fold's 4.7987, the
// upper one's above. The fold itself is at lambda = 3.513830719.
double bratu(double lambda, bool upper, double x) {
  const auto equation = [lambda](double th) {
    return th - std::sqrt(2.0 * lambda) * std::cosh(th / 4.0);
  };
  std::uintmax_t it = 200;
  const auto root =
      upper ? boost::math::tools::bisect(equation, 4.7987, 40.0,
                                         boost::math::tools::eps_tolerance<double>(50), it)
            : boost::math::tools::bisect(equation, 0.0, 4.7987,
                                         boost::math::tools::eps_tolerance<double>(50), it);
  const double theta = 0.5 * (root.first + root.second);
  return -2.0 * std::log(std::cosh((x - 0.5) * theta / 2.0) / std::cosh(theta / 4.0));
}
constexpr double kFold = 3.513830719;

std::vector<double> uniform_mesh(int nodes) {
  std::vector<double> mesh(nodes);
  for (int i = 0; i < nodes; ++i) mesh[i] = static_cast<double>(i) / (nodes - 1);
  return mesh;
}

BvpSolution member_at(double lambda, const BvpSolution* from = nullptr) {
  CollocationOptions tight;
  tight.tolerance = 1e-8;
  if (from) return solve_bvp(family_member(bratu_family(), lambda), from->mesh, from->y, from->p);
  return solve_bvp(family_member(bratu_family(), lambda), uniform_mesh(11), Mat::Zero(2, 11),
                   Vec::Constant(1, lambda), tight);
}

// A member of the family is the problem at that lambda: the lower branch's closed form.
TEST(ArclengthContinuation, FamilyMemberSolvesTheProblemAtItsParameter) {
  const BvpSolution s = member_at(2.0);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.p[0], 2.0, 1e-12);
  const Trajectory tr = s.trajectory();
  for (double x = 0.0; x <= 1.0; x += 0.05) EXPECT_NEAR(tr.state(x)[0], bratu(2.0, false, x), 1e-6);
}

// From the lower branch at lambda = 3 and 3.1 towards lambda = 3: past the fold at 3.5138 (where
// the natural continuation in lambda has no solution) the branch comes back to lambda = 3 on its
// upper half, which the closed form confirms; the largest lambda seen is just below the fold.
TEST(ArclengthContinuation, FollowsBratuThroughItsFoldToTheUpperBranch) {
  const BvpSolution a = member_at(3.0);
  ASSERT_EQ(a.status, Status::success) << a.message;
  const BvpSolution b = member_at(3.1, &a);
  ASSERT_EQ(b.status, Status::success) << b.message;
  EXPECT_NE(solve_bvp(family_member(bratu_family(), 3.6), b.mesh, b.y, b.p).status,
            Status::success);

  ArclengthOptions options;
  options.target = 3.0;
  double highest = 0.0;
  int solves = 0;
  const ArclengthResult r = continue_by_arclength(bratu_family(), a, b, options, {},
                                                  [&](const BvpSolution&, double s, bool) {
                                                    ++solves;
                                                    if (std::isfinite(s))
                                                      highest = std::max(highest, s);
                                                  });
  ASSERT_TRUE(r.reached) << r.message;
  EXPECT_EQ(r.turns, 1);
  EXPECT_EQ(r.steps, solves);
  EXPECT_NEAR(r.solution.p[0], 3.0, 1e-12);
  EXPECT_LT(highest, kFold + 1e-6);
  EXPECT_GT(highest, kFold - 0.05);
  const Trajectory tr = r.solution.trajectory();
  for (double x = 0.0; x <= 1.0; x += 0.05) EXPECT_NEAR(tr.state(x)[0], bratu(3.0, true, x), 1e-5);
  // The lower branch is not where it ended: y(1/2) 1.24 there against 0.37 below.
  EXPECT_GT(tr.state(0.5)[0], 1.0);
}

// The branch that turns back below `lowest` stops there and says so, with its last solution;
// the same branch in mu = -lambda (s falling) stops above `highest`.
TEST(ArclengthContinuation, StopsWhereTheBranchLeavesItsBounds) {
  const BvpSolution a = member_at(3.0);
  const BvpSolution b = member_at(3.1, &a);
  ArclengthOptions options;
  options.target = 5.0;  // beyond the fold: the branch never gets there
  options.lowest = 2.0;
  const ArclengthResult r = continue_by_arclength(bratu_family(), a, b, options, {});
  EXPECT_FALSE(r.reached);
  EXPECT_LT(r.s, 2.0);
  EXPECT_EQ(r.turns, 1);
  EXPECT_NE(r.message.find("the branch left [2, inf]"), std::string::npos) << r.message;

  // y'' - mu exp(y) = 0 with mu = -lambda: from mu = -3 and -3.1 the branch runs to -3.5138
  // and comes back up, past highest = -2.
  BvpProblem falling = bratu_family();
  falling.rhs = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Vec> f) {
    f << y[1], p[0] * std::exp(y[0]);
  };
  falling.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Mat> J,
                            Eigen::Ref<Mat> Jp) {
    J << 0, 1, p[0] * std::exp(y[0]), 0;
    Jp << 0, std::exp(y[0]);
  };
  const auto negated = [](BvpSolution s) {
    s.p = -s.p;
    return s;
  };
  ArclengthOptions down;
  down.target = -5.0;
  down.lowest = -6.0;
  down.highest = -2.0;
  const ArclengthResult f = continue_by_arclength(falling, negated(a), negated(b), down, {});
  EXPECT_FALSE(f.reached);
  EXPECT_GT(f.s, -2.0);
  EXPECT_EQ(f.turns, 1);
  EXPECT_LT(f.steps, 20);
  EXPECT_NE(f.message.find("the branch left [-6, -2]"), std::string::npos) << f.message;
}

TEST(ArclengthContinuation, RejectsBadFamiliesStartsAndOptions) {
  BvpProblem plain = bratu_family();
  plain.parameter_dim = 0;
  EXPECT_THROW(family_member(plain, 1.0), InvalidArgument);
  const BvpSolution a = member_at(3.0);
  EXPECT_THROW(continue_by_arclength(plain, a, a, {}, {}), InvalidArgument);
  const ArclengthResult r = continue_by_arclength(bratu_family(), a, a, {}, {});
  EXPECT_FALSE(r.reached);
  EXPECT_NE(r.message.find("coincide"), std::string::npos) << r.message;
  ArclengthOptions bounds;
  bounds.lowest = 1.0;
  bounds.highest = 1.0;
  EXPECT_THROW(continue_by_arclength(bratu_family(), a, member_at(3.1, &a), bounds, {}),
               InvalidArgument);
  BvpSolution shifted = member_at(3.1, &a);
  for (double& t : shifted.mesh) t += 1.0;
  EXPECT_THROW(continue_by_arclength(bratu_family(), a, shifted, {}, {}), InvalidArgument);
  ArclengthOptions bad;
  bad.smallest_ratio = 0.0;
  EXPECT_THROW(continue_by_arclength(bratu_family(), a, member_at(3.1, &a), bad, {}),
               InvalidArgument);
}

}  // namespace
}  // namespace mintime::bvp
