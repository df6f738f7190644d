// ocp::ScaledStates against its definition x = origin + S x~, lam = S^-1 lam~: its f, Jacobians,
// adjoint and Hessian against central differences of its own f and of lam~' f~ (not against the
// formulas it is written with), and lam~' f~ = lam' f.
#include <gtest/gtest.h>

#include <random>

#include "mintime/core/error.hpp"
#include "mintime/ocp/scaled_states.hpp"
#include "support/pedro_move.hpp"
#include "support/random_state.hpp"

namespace mintime::ocp {
namespace {

using testing::kSeed;

TEST(ScaledStates, DerivativesAreThoseOfTheScaledDynamics) {
  auto inner = testing::pedro_dynamics();  // (q, dq, i): 6 states, 2 voltages
  const int n = inner.state_dim(), nu = inner.control_dim();
  std::mt19937 rng(kSeed);
  const Eigen::VectorXd origin = testing::random_vector(n, 0.5, rng);
  Eigen::VectorXd scale(n);
  // Unequal scales of a small move's states (smaller ones only make the differences' rounding
  // larger: the algebra is the same).
  scale << 1e-3, 3e-3, 1e-2, 2e-2, 0.5, 1.0;
  ScaledStates scaled(inner, origin, scale);
  const Eigen::VectorXd x = testing::random_vector(n, 1.0, rng);  // scaled: of order one
  const Eigen::VectorXd lam = testing::random_vector(n, 1.0, rng);
  const Eigen::VectorXd u = testing::random_vector(nu, 5.0, rng);

  Eigen::VectorXd f, f_inner, adjoint, gradient;
  Eigen::MatrixXd fx, fu, H;
  scaled.second_order(x, u, lam, f, fx, fu, gradient, H);
  // f~ = S^-1 f(origin + S x~), and lam~' f~ = lam' f.
  inner.value(origin + scale.cwiseProduct(x), u, f_inner);
  EXPECT_LT((f - f_inner.cwiseQuotient(scale)).norm(), 1e-12 * f.norm());
  EXPECT_NEAR(lam.dot(f), scaled.costate(lam).dot(f_inner), 1e-12 * std::abs(lam.dot(f)) + 1e-12);
  const auto lagrangian = [&](const Eigen::VectorXd& xs, const Eigen::VectorXd& us) {
    Eigen::VectorXd value;
    scaled.value(xs, us, value);
    return lam.dot(value);
  };
  for (int c = 0; c < n + nu; ++c) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x, up = u, um = u;
    (c < n ? xp[c] : up[c - n]) += h;
    (c < n ? xm[c] : um[c - n]) -= h;
    Eigen::VectorXd fp, fm, gp, gm;
    Eigen::MatrixXd a, b, Hp;
    scaled.value(xp, up, fp);
    scaled.value(xm, um, fm);
    const Eigen::VectorXd column = (fp - fm) / (2 * h);
    const Eigen::VectorXd exact =
        c < n ? Eigen::VectorXd(fx.col(c)) : Eigen::VectorXd(fu.col(c - n));
    EXPECT_LT((column - exact).norm(), 1e-6 * (1.0 + exact.norm())) << "column " << c;
    EXPECT_NEAR((lagrangian(xp, up) - lagrangian(xm, um)) / (2 * h), gradient[c],
                1e-6 * (1.0 + std::abs(gradient[c])))
        << "gradient " << c;
    scaled.lagrangian_hessian(xp, up, lam, gp, Hp);
    scaled.lagrangian_hessian(xm, um, lam, gm, Hp);
    EXPECT_LT(((gp - gm) / (2 * h) - H.col(c)).norm(), 1e-6 * (1.0 + H.col(c).norm()))
        << "Hessian column " << c;
  }
  // The cheaper entry points agree with second_order.
  Eigen::VectorXd f2;
  scaled.value_and_adjoint(x, u, lam, f2, adjoint);
  EXPECT_LT((f2 - f).norm(), 1e-14 * f.norm());
  EXPECT_LT((adjoint - fx.transpose() * lam).norm(), 1e-12 * (1.0 + adjoint.norm()));
  Eigen::MatrixXd B;
  scaled.input_matrix(x, B);
  EXPECT_LT((B - fu).norm(), 1e-14 * (1.0 + fu.norm()));
  // The maps between the states.
  EXPECT_LT((scaled.scaled_state(scaled.state(x)) - x).norm(), 1e-12);
  EXPECT_LT((scaled.costate(lam).cwiseProduct(scale) - lam).norm(), 1e-15 * lam.norm());
  EXPECT_THROW(ScaledStates(inner, origin, Eigen::VectorXd::Zero(n)), InvalidArgument);
  EXPECT_THROW(ScaledStates(inner, origin, Eigen::VectorXd::Ones(n - 1)), InvalidArgument);
}

}  // namespace
}  // namespace mintime::ocp
