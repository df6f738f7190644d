#include <gtest/gtest.h>

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <iostream>
#include <numbers>

#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/core/error.hpp"
#include "support/bvp_examples.hpp"

namespace mintime::bvp {
namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

std::vector<double> uniform_mesh(double a, double b, int nodes) {
  std::vector<double> mesh(nodes);
  for (int i = 0; i < nodes; ++i) mesh[i] = a + (b - a) * i / (nodes - 1);
  return mesh;
}

// y'' = -y, y(0) = 0, y(pi/2) = 1: y = sin t.
BvpProblem harmonic() {
  BvpProblem P;
  P.state_dim = 2;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) { f << y[1], -y[0]; };
  P.rhs_jacobian = [](double, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> J, Eigen::Ref<Mat>) {
    J << 0, 1, -1, 0;
  };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0], yb[0] - 1.0;
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat>) {
    A << 1, 0, 0, 0;
    B << 0, 0, 1, 0;
  };
  return P;
}

double max_error_sin(const BvpSolution& s) {
  const Trajectory tr = s.trajectory();
  double worst = 0.0;
  for (double t = 0.0; t <= std::numbers::pi / 2; t += 0.001)
    worst = std::max(worst, std::abs(tr.state(t)[0] - std::sin(t)));
  return worst;
}

TEST(CollocationSolver, LinearProblemWithKnownSolution) {
  const auto mesh = uniform_mesh(0.0, std::numbers::pi / 2, 5);
  const BvpSolution s = solve_bvp(harmonic(), mesh, Mat::Zero(2, 5), Vec(0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_LE(s.max_rms_residual, 1e-6);
  EXPECT_LT(max_error_sin(s), 1e-6);
  EXPECT_FALSE(s.log.empty());
}

// An interval shorter than 1e-10 of its position (here 1e-12 at t = 1) has a residual estimate
// made of rounding (the cubic's slope from two values that agree to 1e-12): it is left out of
// the max residual and counted, instead of failing a solve that is accurate everywhere.
TEST(CollocationSolver, IntervalsOfRoundingLengthAreLeftOutOfTheResidual) {
  std::vector<double> mesh = uniform_mesh(0.0, std::numbers::pi / 2, 21);
  mesh.insert(mesh.begin() + 11, mesh[10] + 1e-12);
  const int m = static_cast<int>(mesh.size());
  Mat guess(2, m);
  for (int i = 0; i < m; ++i) guess.col(i) << std::sin(mesh[i]), std::cos(mesh[i]);
  CollocationOptions options;
  options.tolerance = 1e-9;
  options.coarsen = false;
  const BvpSolution s = solve_bvp(harmonic(), mesh, guess, Vec(0), options);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_EQ(s.rounding_intervals, 1);
  EXPECT_NE(s.message.find("rounding noise"), std::string::npos) << s.message;
  EXPECT_GT(s.rms_residuals.maxCoeff(), options.tolerance);  // the tiny interval's estimate
  EXPECT_LE(s.max_rms_residual, options.tolerance);
  EXPECT_LT(max_error_sin(s), 1e-9);
}

// Fourth order: on a fixed uniform mesh, halving h divides the error by about 16.
TEST(CollocationSolver, FourthOrderUnderMeshHalving) {
  CollocationOptions fixed;
  fixed.tolerance = 0.5;  // accept the first mesh: no refinement
  fixed.coarsen = false;
  std::vector<double> errors;
  for (int nodes : {9, 17, 33}) {
    const BvpSolution s = solve_bvp(harmonic(), uniform_mesh(0.0, std::numbers::pi / 2, nodes),
                                    Mat::Zero(2, nodes), Vec(0), fixed);
    ASSERT_EQ(s.status, Status::success);
    ASSERT_EQ(s.mesh.size(), static_cast<std::size_t>(nodes));
    double worst = 0.0;
    for (int i = 0; i < nodes; ++i)
      worst = std::max(worst, std::abs(s.y(0, i) - std::sin(s.mesh[i])));
    errors.push_back(worst);
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 4.0, 0.3);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 4.0, 0.3);
}

// Bratu's problem y'' + exp(y) = 0, y(0) = y(1) = 0, lower branch:
// y = -2 ln(cosh((x - 1/2) theta / 2) / cosh(theta / 4)) with theta = sqrt(2) cosh(theta / 4).
double bratu_lower_branch(double x) {
  const auto theta_equation = [](double th) { return th - std::sqrt(2.0) * std::cosh(th / 4.0); };
  std::uintmax_t it = 100;
  const auto root = boost::math::tools::bisect(theta_equation, 0.0, 4.0,
                                               boost::math::tools::eps_tolerance<double>(50), it);
  const double theta = 0.5 * (root.first + root.second);
  return -2.0 * std::log(std::cosh((x - 0.5) * theta / 2.0) / std::cosh(theta / 4.0));
}

TEST(CollocationSolver, NonlinearBratuProblem) {
  const BvpSolution s =
      solve_bvp(testing::bratu_problem(), uniform_mesh(0.0, 1.0, 5), Mat::Zero(2, 5), Vec(0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  const Trajectory tr = s.trajectory();
  for (double x = 0.0; x <= 1.0; x += 0.01)
    EXPECT_NEAR(tr.state(x)[0], bratu_lower_branch(x), 1e-6) << x;
}

// Once a full Newton step shrinks the next correction tenfold, that correction (from the same
// factorisation) is taken as the next step: fewer factorisations than iterations, and the
// converged solution is the same as Newton's (the collocation residual decides convergence).
TEST(CollocationSolver, NewtonReusesTheFactorisationWhileItContractsFast) {
  CollocationOptions tight;
  tight.tolerance = 1e-10;
  const BvpSolution s = solve_bvp(testing::bratu_problem(), uniform_mesh(0.0, 1.0, 5),
                                  Mat::Zero(2, 5), Vec(0), tight);
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_GT(s.chord_steps, 0);
  EXPECT_EQ(s.jacobian_evaluations + s.chord_steps, s.newton_iterations);
  EXPECT_LE(s.max_rms_residual, 1e-10);
  const Trajectory tr = s.trajectory();
  EXPECT_NEAR(tr.state(0.5)[0], bratu_lower_branch(0.5), 1e-9);
}

// Bratu's problem past its fold has no solution. With the permissive Newton (smallest steps taken
// anyway) the iterates diverge; the solver says so after two meshes instead of refining them.
TEST(CollocationSolver, DivergingNewtonStopsEarly) {
  CollocationOptions permissive;
  permissive.stop_without_descent = false;
  const BvpSolution s = solve_bvp(testing::bratu_problem(5.0), uniform_mesh(0.0, 1.0, 11),
                                  Mat::Zero(2, 11), Vec(0), permissive);
  EXPECT_NE(s.status, Status::success);
  EXPECT_NE(s.message.find("Newton diverges"), std::string::npos) << s.message;
  EXPECT_LE(s.log.size(), 3u);
  EXPECT_FALSE(s.log.back().newton_converged);
}

// Unknown parameter: y'' + k^2 y = 0, y(0) = 0, y'(0) = k, y(1) = 0 has k = pi near a guess of 3.
TEST(CollocationSolver, UnknownParameterEigenvalue) {
  BvpProblem P;
  P.state_dim = 2;
  P.parameter_dim = 1;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Vec> f) {
    f << y[1], -p[0] * p[0] * y[0];
  };
  P.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Mat> J,
                      Eigen::Ref<Mat> Jp) {
    J << 0, 1, -p[0] * p[0], 0;
    Jp << 0, -2 * p[0] * y[0];
  };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef p, Eigen::Ref<Vec> r) {
    r << ya[0], ya[1] - p[0], yb[0];
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat> Bp) {
    A << 1, 0, 0, 1, 0, 0;
    B << 0, 0, 0, 0, 1, 0;
    Bp << 0, -1, 0;
  };
  const auto mesh = uniform_mesh(0.0, 1.0, 6);
  Mat guess(2, 6);
  for (int i = 0; i < 6; ++i)
    guess.col(i) << std::sin(3.0 * mesh[i]), 3.0 * std::cos(3.0 * mesh[i]);
  const BvpSolution s = solve_bvp(P, mesh, guess, Vec::Constant(1, 3.0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.p[0], std::numbers::pi, 1e-7);
}

// Free final time by time scaling: dx/ds = T v, dv/ds = T (u = 1), from rest at 0 to x(1) = 2 with
// v(1) = 2 gives T = 2 (x = t^2 / 2).
TEST(CollocationSolver, FreeFinalTimeByScaling) {
  BvpProblem P;
  P.state_dim = 2;
  P.parameter_dim = 1;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Vec> f) {
    f << p[0] * y[1], p[0];
  };
  P.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef p, Eigen::Ref<Mat> J,
                      Eigen::Ref<Mat> Jp) {
    J << 0, p[0], 0, 0;
    Jp << y[1], 1;
  };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0], ya[1], yb[0] - 2.0;
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat> Bp) {
    A << 1, 0, 0, 1, 0, 0;
    B << 0, 0, 0, 0, 1, 0;
    Bp.setZero();
  };
  const BvpSolution s =
      solve_bvp(P, uniform_mesh(0.0, 1.0, 4), Mat::Ones(2, 4), Vec::Constant(1, 1.0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_NEAR(s.p[0], 2.0, 1e-9);
}

// A boundary layer needs many nodes: refinement places them, and the cap is reported as such.
TEST(CollocationSolver, RefinesBoundaryLayersAndReportsTheNodeCap) {
  const double eps = 1e-3;  // eps y'' = y, y(0) = 1, y(1) = 0: a layer of width sqrt(eps) at 0
  BvpProblem P;
  P.state_dim = 2;
  P.rhs = [eps](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) {
    f << y[1], y[0] / eps;
  };
  P.rhs_jacobian = [eps](double, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> J,
                         Eigen::Ref<Mat>) { J << 0, 1, 1 / eps, 0; };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0] - 1.0, yb[0];
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat>) {
    A << 1, 0, 0, 0;
    B << 0, 0, 1, 0;
  };
  const BvpSolution s = solve_bvp(P, uniform_mesh(0.0, 1.0, 5), Mat::Zero(2, 5), Vec(0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  const double k = 1 / std::sqrt(eps);
  const Trajectory tr = s.trajectory();
  for (double x = 0.0; x <= 1.0; x += 0.01)
    EXPECT_NEAR(tr.state(x)[0], std::sinh(k * (1 - x)) / std::sinh(k), 1e-5) << x;
  // Nodes cluster in the layer.
  int in_layer = 0;
  for (double t : s.mesh) in_layer += t < 0.2;
  EXPECT_GT(in_layer, static_cast<int>(s.mesh.size()) / 2);
  EXPECT_LT(s.mesh.size(), 400u);
  CollocationOptions capped;
  capped.max_nodes = 12;
  const BvpSolution failed =
      solve_bvp(P, uniform_mesh(0.0, 1.0, 5), Mat::Zero(2, 5), Vec(0), capped);
  EXPECT_EQ(failed.status, Status::mesh_limit);
  EXPECT_EQ(failed.y.cols(), static_cast<Eigen::Index>(failed.mesh.size()));  // the last iterate
  EXPECT_NE(failed.message.find("max_nodes"), std::string::npos);
}

// A converged solution stays a success even when the pass budget leaves no room to coarsen.
TEST(CollocationSolver, ConvergedOnTheLastPassIsASuccess) {
  const auto mesh = uniform_mesh(0.0, std::numbers::pi / 2, 400);
  Mat exact(2, 400);
  for (int i = 0; i < 400; ++i) exact.col(i) << std::sin(mesh[i]), std::cos(mesh[i]);
  CollocationOptions one_pass;
  one_pass.max_mesh_iterations = 1;
  const BvpSolution s = solve_bvp(harmonic(), mesh, exact, Vec(0), one_pass);
  EXPECT_EQ(s.status, Status::success) << s.message;
}

// y' = min(y, 1), y(2) = 3 - ln 2: y = e^t / 2 until it reaches 1 at t = ln 2, then 1 + t - ln 2.
// f has a kink where y = 1, which the boundary condition at the far end places.
BvpProblem saturating_growth(bool with_switching) {
  BvpProblem P;
  P.state_dim = 1;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) {
    f[0] = std::min(y[0], 1.0);
  };
  P.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Mat> J,
                      Eigen::Ref<Mat>) { J(0, 0) = y[0] < 1.0 ? 1.0 : 0.0; };
  P.boundary = [](ConstVectorRef, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r[0] = yb[0] - (3.0 - std::log(2.0));
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat>) {
    A(0, 0) = 0.0;
    B(0, 0) = 1.0;
  };
  if (with_switching) {
    P.switching_dim = 1;
    P.switching = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> g) {
      g[0] = y[0] - 1.0;
    };
  }
  return P;
}

double saturating_growth_error(const BvpSolution& s) {
  const Trajectory tr = s.trajectory();
  const double kink = std::log(2.0);
  double worst = 0.0;
  for (double t = 0.0; t <= 2.0; t += 1e-4) {
    const double exact = t < kink ? 0.5 * std::exp(t) : 1.0 + t - kink;
    worst = std::max(worst, std::abs(tr.state(t)[0] - exact));
  }
  return worst;
}

// A node at the sign change of the switching function restores the smooth-case accuracy on both
// sides of the kink; without it the kink's interval is halved pass after pass.
TEST(CollocationSolver, NodesAtSwitchingsReplaceRepeatedHalving) {
  const auto mesh = uniform_mesh(0.0, 2.0, 5);
  Mat guess(1, 5);
  for (int i = 0; i < 5; ++i) guess(0, i) = 0.5 + mesh[i];
  CollocationOptions options;
  options.tolerance = 1e-8;
  const BvpSolution plain = solve_bvp(saturating_growth(false), mesh, guess, Vec(0), options);
  const BvpSolution kinks = solve_bvp(saturating_growth(true), mesh, guess, Vec(0), options);
  ASSERT_EQ(plain.status, Status::success) << plain.message;
  ASSERT_EQ(kinks.status, Status::success) << kinks.message;
  EXPECT_LT(saturating_growth_error(plain), 1e-7);
  EXPECT_LT(saturating_growth_error(kinks), 1e-7);
  double nearest = 1.0;
  for (double t : kinks.mesh) nearest = std::min(nearest, std::abs(t - std::log(2.0)));
  EXPECT_LT(nearest, 1e-6);
  EXPECT_LT(kinks.mesh.size(), plain.mesh.size());
  EXPECT_LE(2 * kinks.log.size(), plain.log.size());
  std::cout << "nodes " << plain.mesh.size() << " -> " << kinks.mesh.size() << ", passes "
            << plain.log.size() << " -> " << kinks.log.size() << ", nearest node to the kink "
            << nearest << "\n";
}

// y'' + lambda exp(y) = 0: Bratu with a parameter.
BvpProblem bratu(double lambda) {
  BvpProblem P = testing::bratu_problem();
  P.rhs = [lambda](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) {
    f << y[1], -lambda * std::exp(y[0]);
  };
  P.rhs_jacobian = [lambda](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Mat> J,
                            Eigen::Ref<Mat>) { J << 0, 1, -lambda * std::exp(y[0]), 0; };
  return P;
}

SolutionDerivative bratu_derivative(const BvpSolution& s) {
  return solution_derivative(
      bratu(1.0), s,
      [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> g) { g << 0, -std::exp(y[0]); },
      [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Vec> r) { r.setZero(); });
}

// The derivative of Bratu's solution in lambda equals central differences of two solves on the
// same mesh.
TEST(CollocationSolver, SolutionDerivativeEqualsDifferencesOfSolves) {
  const auto mesh = uniform_mesh(0.0, 1.0, 21);
  const BvpSolution s = solve_bvp(bratu(1.0), mesh, Mat::Zero(2, 21), Vec(0));
  ASSERT_EQ(s.status, Status::success) << s.message;
  EXPECT_FALSE(s.linearisation);  // not asked for
  const SolutionDerivative d = bratu_derivative(s);
  ASSERT_EQ(d.status, Status::success);
  CollocationOptions fixed_mesh;
  fixed_mesh.max_mesh_iterations = 1;
  fixed_mesh.coarsen = false;
  // One pass: Newton converges tightly on this mesh, the refinement after it is not taken.
  fixed_mesh.tolerance = 1e-10;
  const double delta = 1e-5;
  const BvpSolution up = solve_bvp(bratu(1.0 + delta), s.mesh, s.y, Vec(0), fixed_mesh);
  const BvpSolution down = solve_bvp(bratu(1.0 - delta), s.mesh, s.y, Vec(0), fixed_mesh);
  ASSERT_EQ(up.mesh.size(), s.mesh.size());
  ASSERT_EQ(down.mesh.size(), s.mesh.size());
  const Mat differences = (up.y - down.y) / (2.0 * delta);
  EXPECT_GT(d.dy.cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT((d.dy - differences).cwiseAbs().maxCoeff(), 1e-6);
}

// With keep_linearisation the derivative comes from the last Newton matrix, factorised at an
// iterate a few Newton steps before the solution (chord steps followed): here within 2 % of a
// fresh Jacobian's, and as a predictor within a small factor of the exact tangent.
TEST(CollocationSolver, KeptLinearisationGivesTheSolutionDerivative) {
  const auto mesh = uniform_mesh(0.0, 1.0, 21);
  CollocationOptions keep;
  keep.keep_linearisation = true;
  const BvpSolution s = solve_bvp(bratu(1.0), mesh, Mat::Zero(2, 21), Vec(0), keep);
  ASSERT_EQ(s.status, Status::success) << s.message;
  ASSERT_TRUE(s.linearisation);
  BvpSolution fresh = s;
  fresh.linearisation.reset();
  const SolutionDerivative kept = bratu_derivative(s), exact = bratu_derivative(fresh);
  ASSERT_EQ(kept.status, Status::success);
  ASSERT_EQ(exact.status, Status::success);
  const double scale = exact.dy.cwiseAbs().maxCoeff();
  const double gap = (kept.dy - exact.dy).cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 0.01);
  EXPECT_LT(gap, 2e-2 * scale);
  EXPECT_GT(gap, 1e-8 * scale);  // the kept matrix was used: it is not the solution's own
  // As a predictor for lambda = 1.1: far better than none, close to the exact tangent.
  CollocationOptions fixed_mesh;
  fixed_mesh.max_mesh_iterations = 1;
  fixed_mesh.coarsen = false;
  fixed_mesh.tolerance = 1e-10;
  const BvpSolution next = solve_bvp(bratu(1.1), s.mesh, s.y, Vec(0), fixed_mesh);
  ASSERT_EQ(next.mesh.size(), s.mesh.size());
  const auto miss = [&](const Mat& dy) { return (s.y + 0.1 * dy - next.y).cwiseAbs().maxCoeff(); };
  const double none = miss(Mat::Zero(2, 21)), with_kept = miss(kept.dy),
               with_exact = miss(exact.dy);
  EXPECT_LT(with_kept, 0.1 * none);
  EXPECT_LT(with_kept, 3.0 * with_exact);
  std::cout << "kept vs fresh Jacobian: |d dy| " << gap << " of " << scale
            << "; predictor miss at lambda 1.1: " << with_kept << " (exact tangent " << with_exact
            << ", none " << none << ")\n";

  // A failed solve keeps nothing.
  CollocationOptions one_pass = keep;
  one_pass.max_mesh_iterations = 1;
  one_pass.tolerance = 1e-10;
  const BvpSolution failed =
      solve_bvp(bratu(1.0), uniform_mesh(0.0, 1.0, 5), Mat::Zero(2, 5), Vec(0), one_pass);
  ASSERT_NE(failed.status, Status::success);
  EXPECT_FALSE(failed.linearisation);
}

TEST(CollocationSolver, RejectsBadInput) {
  const auto mesh = uniform_mesh(0.0, 1.0, 5);
  EXPECT_THROW(solve_bvp(harmonic(), mesh, Mat::Zero(3, 5), Vec(0)), InvalidArgument);
  EXPECT_THROW(solve_bvp(harmonic(), mesh, Mat::Zero(2, 4), Vec(0)), InvalidArgument);
  EXPECT_THROW(solve_bvp(harmonic(), {0.0, 0.5, 0.5, 1.0}, Mat::Zero(2, 4), Vec(0)),
               InvalidArgument);
  CollocationOptions bad;
  bad.tolerance = 1e-17;  // unreachable in double precision
  EXPECT_THROW(solve_bvp(harmonic(), mesh, Mat::Zero(2, 5), Vec(0), bad), InvalidArgument);
  bad.tolerance = std::nan("");
  EXPECT_THROW(solve_bvp(harmonic(), mesh, Mat::Zero(2, 5), Vec(0), bad), InvalidArgument);
  Mat nan_guess = Mat::Zero(2, 5);
  nan_guess(0, 2) = std::nan("");
  EXPECT_THROW(solve_bvp(harmonic(), mesh, nan_guess, Vec(0)), InvalidArgument);
  BvpProblem incomplete = harmonic();
  incomplete.boundary_jacobian = nullptr;
  EXPECT_THROW(solve_bvp(incomplete, mesh, Mat::Zero(2, 5), Vec(0)), InvalidArgument);
  BvpProblem no_switching = harmonic();
  no_switching.switching_dim = 1;  // without a switching function
  EXPECT_THROW(solve_bvp(no_switching, mesh, Mat::Zero(2, 5), Vec(0)), InvalidArgument);
}

}  // namespace
}  // namespace mintime::bvp
