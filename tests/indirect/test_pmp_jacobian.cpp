// The PMP boundary value problem's rhs Jacobian against central differences of its rhs, on every
// arm of the model factory (state dimensions the assembly kernel fixes at compile time and others
// it sizes at run time), with controls free, saturated and both.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mintime/indirect/pmp_boundary_value_problem.hpp"
#include "mintime/models/arm_derivatives.hpp"
#include "support/model_factory.hpp"
#include "support/random_state.hpp"

namespace mintime::indirect {
namespace {

using testing::kSeed;

class PmpJacobian : public ::testing::TestWithParam<testing::NamedArm> {};

/// Which controls the box leaves free at the test point: every other one, all, or none.
enum class Saturation { alternate, none, all };

/// |exact - central difference| over each column of J = d rhs / dy and Jp = d rhs / dT at (y, T),
/// with bounds that put each control's minimiser clear of its kink (free at twice the bound's
/// distance, saturated at twice the minimiser's size): a step of the differences never crosses it.
void expect_jacobian_matches(ocp::DifferentiableDynamics& dynamics, const Eigen::VectorXd& y,
                             double T, double eps, Saturation saturation) {
  const int nx = dynamics.state_dim(), nu = dynamics.control_dim();
  ocp::TimeEnergyProblem problem{Eigen::VectorXd::Zero(nx),
                                 Eigen::VectorXd::Zero(nx),
                                 Eigen::VectorXd::Constant(nu, -1e12),
                                 Eigen::VectorXd::Constant(nu, 1e12),
                                 {}};
  // The unclamped minimiser at y, from the switching functions (minimiser - lower bound).
  Eigen::VectorXd g(2 * nu);
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, T);
  pmp_boundary_value_problem(dynamics, problem, eps).switching(0.0, y, p, g);
  int free_controls = 0;
  for (int j = 0; j < nu; ++j) {
    const double unclamped = g[j] + problem.control_lower[j];
    const bool free =
        saturation == Saturation::none || (saturation == Saturation::alternate && j % 2 == 0);
    const double bound = free ? 2.0 * std::abs(unclamped) + 1.0 : 0.5 * std::abs(unclamped);
    ASSERT_GT(bound, 1e-3) << "control " << j << " has no clear saturation margin";
    problem.control_lower[j] = -bound;
    problem.control_upper[j] = bound;
    free_controls += free;
  }
  ASSERT_EQ(free_controls, saturation == Saturation::all
                               ? 0
                               : (saturation == Saturation::none ? nu : (nu + 1) / 2));
  const bvp::BvpProblem P = pmp_boundary_value_problem(dynamics, problem, eps);
  const int n = 2 * nx;
  // It writes every entry (the solver then skips zeroing them): buffers of NaN must come back
  // all finite.
  ASSERT_TRUE(P.rhs_jacobian_writes_all);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd J = Eigen::MatrixXd::Constant(n, n, nan),
                  Jp = Eigen::MatrixXd::Constant(n, 1, nan);
  P.rhs_jacobian(0.0, y, p, J, Jp);
  ASSERT_TRUE(J.allFinite() && Jp.allFinite());
  Eigen::VectorXd rhs(n), plus(n), minus(n);
  P.rhs(0.0, y, p, rhs);
  double worst = 0.0;  // the largest column error relative to the column's and the rhs's size
  for (int c = 0; c <= n; ++c) {
    const double h = 1e-6 * (1.0 + (c < n ? std::abs(y[c]) : T));
    Eigen::VectorXd yp = y, ym = y, pp = p, pm = p;
    (c < n ? yp[c] : pp[0]) += h;
    (c < n ? ym[c] : pm[0]) -= h;
    P.rhs(0.0, yp, pp, plus);
    P.rhs(0.0, ym, pm, minus);
    const Eigen::VectorXd numeric = (plus - minus) / (2.0 * h);
    const Eigen::VectorXd exact = c < n ? Eigen::VectorXd(J.col(c)) : Eigen::VectorXd(Jp.col(0));
    worst = std::max(worst, (numeric - exact).norm() / (1.0 + exact.norm() + rhs.norm()));
  }
  EXPECT_LT(worst, 1e-8) << "nx = " << nx << ", nu = " << nu << ", seed " << kSeed;
}

TEST_P(PmpJacobian, MatchesCentralDifferencesOfTheRhs) {
  const models::ArmDynamics& model = GetParam().model;
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics{models::ArmDerivatives(model)};
  std::mt19937 rng(kSeed);
  const int n = model.dof(), nx = model.state_dim();
  for (Saturation saturation : {Saturation::alternate, Saturation::none, Saturation::all}) {
    Eigen::VectorXd y(2 * nx);
    y.head(n) = testing::random_configuration(model.chain(), rng);
    y.segment(n, nx - n) = testing::random_vector(nx - n, 2.0, rng);
    y.tail(nx) = testing::random_vector(nx, 1.0, rng);
    expect_jacobian_matches(dynamics, y, 0.8, 0.05, saturation);
  }
}

INSTANTIATE_TEST_SUITE_P(AllArms, PmpJacobian, ::testing::ValuesIn(testing::all_arms()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace mintime::indirect
