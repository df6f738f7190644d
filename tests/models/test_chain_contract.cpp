// The same checks on every serial chain of the model factory.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "mintime/models/inverse_dynamics_derivatives.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"
#include "mintime/ode/dense_integrator.hpp"
#include "support/model_factory.hpp"
#include "support/random_state.hpp"

namespace mintime::models {
namespace {

using testing::kSeed;

class ChainContract : public ::testing::TestWithParam<testing::NamedChain> {};

TEST_P(ChainContract, MassMatrixIsSymmetricPositiveDefinite) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd M = mass_matrix(chain, data, testing::random_configuration(chain, rng));
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm()) << "seed " << kSeed;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0)
        << "seed " << kSeed << " trial " << trial;
  }
}

TEST_P(ChainContract, ForwardDynamicsInvertsInverseDynamics) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(chain.dof(), 2.0, rng);
    const Eigen::VectorXd ddq = testing::random_vector(chain.dof(), 5.0, rng);
    const Eigen::VectorXd tau = inverse_dynamics(chain, data, q, dq, ddq);
    const Eigen::VectorXd back = forward_dynamics(chain, data, q, dq, tau);
    EXPECT_LT((back - ddq).norm(), 1e-9 * (1.0 + ddq.norm())) << "seed " << kSeed;
  }
}

// 1/2 dq' M dq (composite-rigid-body algorithm) against the sum over bodies of 1/2 v' I v.
TEST_P(ChainContract, KineticEnergyTwoWays) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(chain.dof(), 2.0, rng);
    const double bodies = kinetic_energy(chain, data, q, dq);
    const Eigen::MatrixXd M = mass_matrix(chain, data, q);
    EXPECT_NEAR(0.5 * dq.dot(M * dq), bodies, 1e-12 * (1.0 + bodies));
  }
}

// g(q) from Newton-Euler against the gradient of the potential energy (central differences).
TEST_P(ChainContract, GravityIsTheGradientOfPotentialEnergy) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd g = gravity_torques(chain, data, q);
    for (int i = 0; i < chain.dof(); ++i) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double dU = (potential_energy(chain, qp) - potential_energy(chain, qm)) / (2 * h);
      EXPECT_NEAR(g[i], dU, 1e-6 * (1.0 + g.norm())) << "joint " << i;
    }
  }
}

// Newton-Euler's C(q, dq) dq against the Lagrangian form dM/dt dq - 1/2 d(dq' M dq)/dq built from
// finite differences of the mass matrix.
TEST_P(ChainContract, CoriolisMatchesTheLagrangianForm) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  const int n = chain.dof();
  const double h = 1e-5;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(n, 2.0, rng);
    const Eigen::VectorXd c = coriolis_torques(chain, data, q, dq);
    const Eigen::MatrixXd Mp = mass_matrix(chain, data, Eigen::VectorXd(q + h * dq));
    const Eigen::MatrixXd Mm = mass_matrix(chain, data, Eigen::VectorXd(q - h * dq));
    Eigen::VectorXd lagrange = (Mp - Mm) / (2 * h) * dq;
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double Tp = dq.dot(mass_matrix(chain, data, qp) * dq);
      const double Tm = dq.dot(mass_matrix(chain, data, qm) * dq);
      lagrange[i] -= 0.5 * (Tp - Tm) / (2 * h);
    }
    EXPECT_LT((c - lagrange).norm(), 1e-6 * (1.0 + c.norm())) << "seed " << kSeed;
  }
}

TEST_P(ChainContract, InverseDynamicsRateMatchesFiniteDifferences) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(kSeed);
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(chain.dof(), 2.0, rng);
    const Eigen::VectorXd ddq = testing::random_vector(chain.dof(), 5.0, rng);
    inverse_dynamics_rate(chain, data, q, dq, ddq);
    const Eigen::VectorXd tau = data.tau, rate = data.tau_rate;
    const Eigen::VectorXd plus = inverse_dynamics(chain, data, Eigen::VectorXd(q + h * dq),
                                                  Eigen::VectorXd(dq + h * ddq), ddq);
    const Eigen::VectorXd minus = inverse_dynamics(chain, data, Eigen::VectorXd(q - h * dq),
                                                   Eigen::VectorXd(dq - h * ddq), ddq);
    EXPECT_LT((rate - (plus - minus) / (2 * h)).norm(), 1e-5 * (1.0 + rate.norm()))
        << "seed " << kSeed;
    EXPECT_LT((tau - inverse_dynamics(chain, data, q, dq, ddq)).norm(), 1e-12 * (1.0 + tau.norm()));
  }
}

// Newton-Euler at ddq = 0 moved to ddq by add_acceleration_terms (what ArmDerivatives does
// instead of a second pass) against a pass at ddq: every body's v, a, total force f and tau.
TEST_P(ChainContract, AccelerationTermsMoveNewtonEulerToAnyAcceleration) {
  const SerialChain& chain = GetParam().chain;
  const int n = chain.dof();
  SerialChainData<double> moved(chain), direct(chain);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 10; ++trial) {
    const bool gravity = trial % 2 == 0;
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(n, 2.0, rng);
    const Eigen::VectorXd ddq = testing::random_vector(n, 5.0, rng);
    inverse_dynamics(chain, moved, q, dq, zero, gravity);
    const Eigen::VectorXd at_zero = moved.tau;
    detail::add_acceleration_terms(chain, moved, ddq);
    inverse_dynamics(chain, direct, q, dq, ddq, gravity);
    // The acceleration part must matter, or the comparison proves nothing.
    ASSERT_GT((direct.tau - at_zero).norm(), 1e-3 * (1.0 + direct.tau.norm()));
    const double scale = 1e-12 * (1.0 + direct.tau.norm());
    EXPECT_LT((moved.tau - direct.tau).norm(), scale) << "seed " << kSeed << " trial " << trial;
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(moved.v[i], direct.v[i]) << "body " << i;
      EXPECT_LT((moved.a[i] - direct.a[i]).norm(), 1e-12 * (1.0 + direct.a[i].norm()))
          << "body " << i << " trial " << trial;
      EXPECT_LT((moved.f[i] - direct.f[i]).norm(), 1e-12 * (1.0 + direct.f[i].norm()))
          << "body " << i << " trial " << trial;
    }
  }
}

// Unforced, frictionless motion under gravity conserves T + U (relative drift < 1e-8 over 2 s).
TEST_P(ChainContract, EnergyIsConservedInUnforcedMotion) {
  const SerialChain& chain = GetParam().chain;
  const int n = chain.dof();
  SerialChainData<double> data(chain);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd q(n), dq(n);
  ode::IntegratorOptions options;
  options.absolute_tolerance = options.relative_tolerance = 1e-12;
  ode::DenseIntegrator integrator(
      [&](double, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> dx) {
        q = x.head(n);
        dq = x.tail(n);
        dx.head(n) = dq;
        dx.tail(n) = forward_dynamics(chain, data, q, dq, zero);
      },
      2 * n, options);
  std::mt19937 rng(kSeed);
  Eigen::VectorXd x0(2 * n);
  x0 << testing::random_configuration(chain, rng), testing::random_vector(n, 1.0, rng);
  const auto energy = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd qq = x.head(n), vv = x.tail(n);
    return kinetic_energy(chain, data, qq, vv) + potential_energy(chain, qq);
  };
  const double e0 = energy(x0);
  const double scale =
      kinetic_energy(chain, data, Eigen::VectorXd(x0.head(n)), Eigen::VectorXd(x0.tail(n))) +
      std::abs(e0) + 1.0;
  integrator.initialize(0.0, x0);
  ASSERT_EQ(integrator.run(2.0).status, Status::success);
  EXPECT_LT(std::abs(energy(integrator.state()) - e0) / scale, 1e-8) << "seed " << kSeed;
}

TEST_P(ChainContract, SizesAreChecked) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(chain.dof() + 1);
  const Eigen::VectorXd right = Eigen::VectorXd::Zero(chain.dof());
  EXPECT_THROW(inverse_dynamics(chain, data, wrong, right, right), InvalidArgument);
  EXPECT_THROW(forward_dynamics(chain, data, right, right, wrong), InvalidArgument);
  try {
    mass_matrix(chain, data, wrong);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("expected size " + std::to_string(chain.dof())),
              std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(AllChains, ChainContract, ::testing::ValuesIn(testing::all_chains()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace mintime::models

namespace mintime::models {
namespace {

class ChainDerivatives : public ::testing::TestWithParam<testing::NamedChain> {};

// The analytic tangent recursion against central differences of inverse dynamics.
TEST_P(ChainDerivatives, InverseDynamicsDerivativesMatchCentralDifferences) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  std::mt19937 rng(testing::kSeed + 7);
  const int n = chain.dof();
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(n, 2.0, rng);
    const Eigen::VectorXd ddq = testing::random_vector(n, 5.0, rng);
    Eigen::MatrixXd Dq, Ddq;
    inverse_dynamics_derivatives(chain, data, q, dq, ddq, Dq, Ddq);
    for (int c = 0; c < n; ++c) {
      Eigen::VectorXd qp = q, qm = q, vp = dq, vm = dq;
      qp[c] += h;
      qm[c] -= h;
      vp[c] += h;
      vm[c] -= h;
      const Eigen::VectorXd by_q = (Eigen::VectorXd(inverse_dynamics(chain, data, qp, dq, ddq)) -
                                    Eigen::VectorXd(inverse_dynamics(chain, data, qm, dq, ddq))) /
                                   (2 * h);
      const Eigen::VectorXd by_dq = (Eigen::VectorXd(inverse_dynamics(chain, data, q, vp, ddq)) -
                                     Eigen::VectorXd(inverse_dynamics(chain, data, q, vm, ddq))) /
                                    (2 * h);
      EXPECT_LT((by_q - Dq.col(c)).norm(), 1e-6 * (1.0 + Dq.norm())) << "q column " << c;
      EXPECT_LT((by_dq - Ddq.col(c)).norm(), 1e-6 * (1.0 + Ddq.norm())) << "dq column " << c;
    }
  }
}

// The reverse sweep against the rows of the tangent recursion and the mass matrix: mu' dID/dq,
// mu' dID/d dq and M mu, with and without gravity.
TEST_P(ChainDerivatives, InverseDynamicsGradientMatchesTheTangentRecursion) {
  const SerialChain& chain = GetParam().chain;
  SerialChainData<double> data(chain);
  InverseDynamicsAdjoints<double> adjoints;
  std::mt19937 rng(testing::kSeed + 8);
  const int n = chain.dof();
  for (int trial = 0; trial < 5; ++trial) {
    const bool gravity = trial % 2 == 0;
    const Eigen::VectorXd q = testing::random_configuration(chain, rng);
    const Eigen::VectorXd dq = testing::random_vector(n, 2.0, rng);
    const Eigen::VectorXd ddq = testing::random_vector(n, 5.0, rng);
    const Eigen::VectorXd mu = testing::random_vector(n, 1.0, rng);
    Eigen::MatrixXd Dq, Ddq;
    inverse_dynamics_derivatives(chain, data, q, dq, ddq, Dq, Ddq, gravity);
    const Eigen::MatrixXd M = mass_matrix(chain, data, q);
    Eigen::VectorXd g_q, g_dq, g_ddq;
    inverse_dynamics_gradient(chain, data, adjoints, q, dq, ddq, mu, g_q, g_dq, g_ddq, gravity);
    const double scale = 1.0 + Dq.norm() + Ddq.norm() + M.norm();
    EXPECT_LT((g_q - Dq.transpose() * mu).norm(), 1e-12 * scale) << "trial " << trial;
    EXPECT_LT((g_dq - Ddq.transpose() * mu).norm(), 1e-12 * scale) << "trial " << trial;
    EXPECT_LT((g_ddq - M * mu).norm(), 1e-12 * scale) << "trial " << trial;
  }
}

// The tangent of the reverse sweep against central differences of the sweep (an independent
// check) and against forward-mode AD of it (exact, so a tight bound), with and without gravity.
TEST_P(ChainDerivatives, InverseDynamicsHessianMatchesDerivativesOfTheGradient) {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  using VectorAD = Eigen::Matrix<AD, Eigen::Dynamic, 1>;
  const SerialChain& chain = GetParam().chain;
  const SerialChainTpl<AD> chain_ad = chain.cast<AD>();
  SerialChainData<double> data(chain);
  SerialChainData<AD> data_ad(chain_ad);
  InverseDynamicsTangents<double> tangents;
  InverseDynamicsAdjoints<double> adjoints;
  InverseDynamicsAdjoints<AD> adjoints_ad;
  std::mt19937 rng(testing::kSeed + 9);
  const int n = chain.dof(), d = 3 * n;
  const double h = 1e-6;
  for (int trial = 0; trial < 4; ++trial) {
    const bool gravity = trial % 2 == 0;
    Eigen::VectorXd w(d);
    w << testing::random_configuration(chain, rng), testing::random_vector(n, 2.0, rng),
        testing::random_vector(n, 5.0, rng);
    const Eigen::VectorXd mu = testing::random_vector(n, 1.0, rng);
    const auto gradient = [&](const Eigen::VectorXd& at) {
      Eigen::VectorXd g_q, g_dq, g_ddq, g(d);
      inverse_dynamics_gradient(chain, data, adjoints, at.head(n), at.segment(n, n), at.tail(n), mu,
                                g_q, g_dq, g_ddq, gravity);
      g << g_q, g_dq, g_ddq;
      return g;
    };
    Eigen::MatrixXd Dq, Ddq, H;
    const Eigen::VectorXd q = w.head(n), dq = w.segment(n, n), ddq = w.tail(n);
    inverse_dynamics_derivatives(chain, data, tangents, q, dq, ddq, Dq, Ddq, gravity);
    inverse_dynamics_hessian(chain, data, tangents, adjoints, dq, mu, H);
    ASSERT_EQ(H.rows(), d);
    ASSERT_EQ(H.cols(), d);
    for (int c = 0; c < d; ++c) {
      Eigen::VectorXd wp = w, wm = w;
      wp[c] += h;
      wm[c] -= h;
      const Eigen::VectorXd numeric = (gradient(wp) - gradient(wm)) / (2 * h);
      EXPECT_LT((numeric - H.col(c)).norm(), 1e-6 * (1.0 + H.norm()))
          << "column " << c << ", trial " << trial;
    }
    VectorAD q_ad(n), dq_ad(n), ddq_ad(n), mu_ad(n), g_q, g_dq, g_ddq;
    for (int j = 0; j < n; ++j) {
      q_ad[j] = AD(q[j], d, j);
      dq_ad[j] = AD(dq[j], d, n + j);
      ddq_ad[j] = AD(ddq[j], d, 2 * n + j);
      mu_ad[j] = AD(mu[j], Eigen::VectorXd::Zero(d));
    }
    inverse_dynamics_gradient(chain_ad, data_ad, adjoints_ad, q_ad, dq_ad, ddq_ad, mu_ad, g_q, g_dq,
                              g_ddq, gravity);
    Eigen::MatrixXd exact(d, d);
    for (int j = 0; j < n; ++j) {
      exact.row(j) = g_q[j].derivatives().transpose();
      exact.row(n + j) = g_dq[j].derivatives().transpose();
      exact.row(2 * n + j) = g_ddq[j].derivatives().transpose();
    }
    EXPECT_LT((exact - H).norm(), 1e-11 * (1.0 + H.norm())) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(AllChains, ChainDerivatives, ::testing::ValuesIn(testing::all_chains()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace mintime::models
