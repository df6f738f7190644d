#include "mintime/bvp/collocation_solver.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "almost_block_diagonal.hpp"
#include "interval_blocks.hpp"
#include "mesh_refinement.hpp"
#include "mintime/core/error.hpp"
#include "mintime/core/hermite.hpp"

namespace mintime::bvp {

using detail::below_rounding;
using detail::coarsen;
using detail::refine;

void BvpProblem::validate() const {
  if (state_dim <= 0) throw InvalidArgument("BvpProblem.state_dim: expected > 0");
  if (parameter_dim < 0) throw InvalidArgument("BvpProblem.parameter_dim: expected >= 0");
  if (!rhs || !rhs_jacobian || !boundary || !boundary_jacobian)
    throw InvalidArgument(
        "BvpProblem: rhs, rhs_jacobian, boundary and boundary_jacobian are all required");
  if (switching_dim < 0) throw InvalidArgument("BvpProblem.switching_dim: expected >= 0");
  if (switching_dim > 0 && !switching)
    throw InvalidArgument("BvpProblem: switching_dim > 0 needs a switching function");
}

Trajectory BvpSolution::trajectory() const {
  Trajectory out(static_cast<int>(y.rows()), 0);
  out.reserve(mesh.size());
  const Eigen::VectorXd none(0);
  for (std::size_t i = 0; i < mesh.size(); ++i) out.append(mesh[i], y.col(i), yp.col(i), none);
  return out;
}

namespace detail {

/// What solution_derivative needs of a converged solve's last Newton matrix.
class Linearisation {
 public:
  std::vector<double> mesh;
  Eigen::MatrixXd y_mid;     // the midpoints' y at the solution
  AlmostBlockDiagonalLu lu;  // J (not for concurrent solves: it has scratch space)
};

}  // namespace detail

namespace {

/// P's rhs Jacobians df/dy and df/dp at (t, y, p) into J and Jp. Callbacks may write only the
/// non-zeros: they get zeroed buffers, unless they write every entry.
void rhs_jacobian_at(const BvpProblem& P, double t, ConstVectorRef y, ConstVectorRef p,
                     Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::MatrixXd> Jp) {
  if (!P.rhs_jacobian_writes_all) {
    J.setZero();
    Jp.setZero();
  }
  P.rhs_jacobian(t, y, p, J, Jp);
}

/// d F / d lambda of the collocation equations for a scalar lambda the rhs and boundary
/// conditions depend on: g = df/dlambda at fixed (y, p) enters each interval directly and through
/// y_mid (with the rhs Jacobian there).
void collocation_parameter_derivative(const BvpProblem& P, const std::vector<double>& t,
                                      const Eigen::MatrixXd& y, const Eigen::VectorXd& p,
                                      const Eigen::MatrixXd& y_mid, const RhsDerivative& g,
                                      const BoundaryDerivative& bc_derivative,
                                      Eigen::VectorXd& dF) {
  const int n = static_cast<int>(y.rows()), m = static_cast<int>(t.size());
  const int k = static_cast<int>(p.size());
  dF.resize(n * m + k);
  Eigen::MatrixXd G(n, m);
  for (int i = 0; i < m; ++i) g(t[i], y.col(i), p, G.col(i));
  Eigen::VectorXd g_mid(n);
  Eigen::MatrixXd Jm(n, n), Jpm(n, k);
  for (int i = 0; i + 1 < m; ++i) {
    const double h = t[i + 1] - t[i];
    rhs_jacobian_at(P, t[i] + 0.5 * h, y_mid.col(i), p, Jm, Jpm);
    g(t[i] + 0.5 * h, y_mid.col(i), p, g_mid);
    g_mid.noalias() += Jm * (-h / 8.0 * (G.col(i + 1) - G.col(i)));
    dF.segment(i * n, n) = -h / 6.0 * (G.col(i) + 4.0 * g_mid + G.col(i + 1));
  }
  Eigen::VectorXd bc(n + k);
  bc_derivative(y.col(0), y.col(m - 1), p, bc);
  dF.tail(n + k) = bc;
}

using Sparse = Eigen::SparseMatrix<double>;

/// The collocation equations on the current mesh: residuals, Jacobian, error estimates. One
/// instance serves every pass of a solve, so its buffers are allocated once.
class Collocation {
 public:
  Collocation(const BvpProblem& problem, const std::vector<double>& mesh)
      : P(problem),
        t(mesh),
        n(problem.state_dim),
        k(problem.parameter_dim),
        m(static_cast<int>(mesh.size())),
        interval_blocks(detail::interval_blocks_for(n)) {}

  /// After the mesh (the vector given to the constructor) has changed.
  void remesh() { m = static_cast<int>(t.size()); }

  int unknowns() const { return n * m + k; }
  int state_dim() const { return n; }
  int parameter_dim() const { return k; }
  int nodes() const { return m; }

  void unpack(const Eigen::VectorXd& z, Eigen::MatrixXd& y, Eigen::VectorXd& p) const {
    y = Eigen::Map<const Eigen::MatrixXd>(z.data(), n, m);
    p = z.tail(k);
  }
  Eigen::VectorXd pack(const Eigen::MatrixXd& y, const Eigen::VectorXd& p) const {
    Eigen::VectorXd z(unknowns());
    z.head(n * m) = Eigen::Map<const Eigen::VectorXd>(y.data(), n * m);
    z.tail(k) = p;
    return z;
  }

  /// f at the nodes, the midpoints' y and f, collocation residuals and bc residual in F.
  void residuals(const Eigen::MatrixXd& y, const Eigen::VectorXd& p, Eigen::VectorXd& F) {
    f.resize(n, m);
    for (int i = 0; i < m; ++i) P.rhs(t[i], y.col(i), p, f.col(i));
    y_mid.resize(n, m - 1);
    f_mid.resize(n, m - 1);
    F.resize(unknowns());
    for (int i = 0; i + 1 < m; ++i) {
      const double h = t[i + 1] - t[i];
      y_mid.col(i) = 0.5 * (y.col(i) + y.col(i + 1)) - h / 8.0 * (f.col(i + 1) - f.col(i));
      P.rhs(t[i] + 0.5 * h, y_mid.col(i), p, f_mid.col(i));
      F.segment(i * n, n) =
          y.col(i + 1) - y.col(i) - h / 6.0 * (f.col(i) + 4.0 * f_mid.col(i) + f.col(i + 1));
    }
    P.boundary(y.col(0), y.col(m - 1), p, F.tail(n + k));
  }

  /// Starts the Jacobian of residuals() at the same point (call residuals() first): the boundary
  /// rows' blocks, then interval_rows() for each interval in order, at this (y, p), which must
  /// outlive those calls.
  void begin_jacobian(const Eigen::MatrixXd& y, const Eigen::VectorXd& p) {
    at_y = &y;
    at_p = &p;
    // Callbacks may write only the non-zeros: hand them zeroed buffers.
    Ba.setZero(n + k, n);
    Bb.setZero(n + k, n);
    Bp.setZero(n + k, k);
    P.boundary_jacobian(y.col(0), y.col(m - 1), p, Ba, Bb, Bp);
    left_node = -2;
    J_scratch.resize(n, n);
    J_nodes.resize(n, 2 * n);
    Jp_nodes.resize(n, 2 * k);
    Jpm.resize(n, k);
  }
  const Eigen::MatrixXd& boundary_ya() const { return Ba; }
  const Eigen::MatrixXd& boundary_yb() const { return Bb; }
  const Eigen::MatrixXd& boundary_p() const { return Bp; }

  /// Interval j's rows [A | B | C] of the Jacobian at begin_jacobian()'s point (j = 0, 1, ... in
  /// order: only the two nodes' rhs Jacobians are kept, so memory does not grow with the mesh,
  /// and a call for j = left_node + 1 reuses node j's). With
  /// y_mid = (y_j + y_{j+1}) / 2 - h / 8 (f_{j+1} - f_j) and F_j = y_{j+1} - y_j - h / 6 (f_j +
  /// 4 f_mid + f_{j+1}), written out so that each interval costs one n x 2n product.
  void interval_rows(int j, Eigen::Ref<detail::RowMajorMatrix> rows) {
    const Eigen::MatrixXd& y = *at_y;
    const Eigen::VectorXd& p = *at_p;
    // J_nodes = [J_j | J_{j+1}], Jp_nodes = [Jp_j | Jp_{j+1}]; the state Jacobians row-major like
    // the rows they enter, so that the sums below run along contiguous storage.
    if (left_node + 1 == j) {
      J_nodes.leftCols(n) = J_nodes.rightCols(n);
      Jp_nodes.leftCols(k) = Jp_nodes.rightCols(k);
    } else {
      rhs_jacobian_at(P, t[j], y.col(j), p, J_scratch, Jp_nodes.leftCols(k));
      J_nodes.leftCols(n) = J_scratch;
    }
    rhs_jacobian_at(P, t[j + 1], y.col(j + 1), p, J_scratch, Jp_nodes.rightCols(k));
    J_nodes.rightCols(n) = J_scratch;
    left_node = j;
    const double h = t[j + 1] - t[j], h2 = h * h / 12.0;
    rhs_jacobian_at(P, t[j] + 0.5 * h, y_mid.col(j), p, J_scratch, Jpm);
    Jm = J_scratch;
    interval_blocks(n, h, Jm.data(), J_nodes.data(), rows.data(), rows.outerStride());
    // C = -h/6 (Jp_j + 4 Jpm + Jp_{j+1}) + h^2/12 Jm (Jp_{j+1} - Jp_j)
    auto C = rows.rightCols(k);
    const auto Jp_left = Jp_nodes.leftCols(k), Jp_right = Jp_nodes.rightCols(k);
    C = (-h / 6.0) * (Jp_left + 4.0 * Jpm + Jp_right);
    C.noalias() += h2 * Jm.lazyProduct(Jp_right - Jp_left);
  }

  /// d F / d lambda at the point of the last residuals() call.
  void parameter_derivative(const Eigen::MatrixXd& y, const Eigen::VectorXd& p,
                            const RhsDerivative& g, const BoundaryDerivative& bc_derivative,
                            Eigen::VectorXd& dF) const {
    collocation_parameter_derivative(P, t, y, p, y_mid, g, bc_derivative, dF);
  }

  /// The midpoints' values with a factorisation of the Newton matrix they belong to, moved out:
  /// the solve is over.
  std::shared_ptr<const detail::Linearisation> release(detail::AlmostBlockDiagonalLu lu) {
    auto out = std::make_shared<detail::Linearisation>();
    out->mesh = t;
    out->y_mid = std::move(y_mid);
    out->lu = std::move(lu);
    return out;
  }

  /// The Jacobian of residuals() at the same point as one sparse matrix (call begin_jacobian()
  /// first). Every entry of every block is stored, zero or not, so the pattern is the same on
  /// every call for this mesh and the sparse LU's symbolic analysis is done once per mesh.
  const Sparse& sparse_jacobian() {
    entries.clear();
    entries.reserve(
        static_cast<std::size_t>((m - 1) * (2 * n * n + n * k) + (n + k) * (2 * n + k)));
    const auto add = [&](int row, int col, const auto& block) {
      for (int c = 0; c < block.cols(); ++c)
        for (int r = 0; r < block.rows(); ++r) entries.emplace_back(row + r, col + c, block(r, c));
    };
    detail::RowMajorMatrix rows(n, 2 * n + k);
    for (int i = 0; i + 1 < m; ++i) {
      interval_rows(i, rows);
      add(i * n, i * n, rows.leftCols(n));
      add(i * n, (i + 1) * n, rows.middleCols(n, n));
      if (k > 0) add(i * n, n * m, rows.rightCols(k));
    }
    const int bc_row = (m - 1) * n;
    add(bc_row, 0, Ba);
    add(bc_row, (m - 1) * n, Bb);
    if (k > 0) add(bc_row, n * m, Bp);
    A.resize(unknowns(), unknowns());
    A.setFromTriplets(entries.begin(), entries.end());
    return A;
  }

  /// Converged on this mesh: collocation residuals small against the local tolerance.
  bool newton_converged(const Eigen::VectorXd& F, double tolerance, double bc_tolerance) const {
    for (int i = 0; i + 1 < m; ++i) {
      const double h = t[i + 1] - t[i];
      const double tol = 2.0 / 3.0 * h * 5e-2 * tolerance;
      for (int r = 0; r < n; ++r)
        if (!(std::abs(F[i * n + r]) < tol * (1.0 + std::abs(f_mid(r, i))))) return false;
    }
    return F.tail(n + k).cwiseAbs().maxCoeff() < bc_tolerance;
  }

  /// RMS of the relative residual of the cubic on each interval (5-point Lobatto quadrature).
  Eigen::VectorXd rms_residuals(const Eigen::MatrixXd& y, const Eigen::VectorXd& p) {
    Eigen::VectorXd out(m - 1);
    point_y.resize(n);
    point_dy.resize(n);
    point_f.resize(n);
    const auto relative = [](const auto& dy, const auto& fx) {
      return ((dy - fx).array() / (1.0 + fx.array().abs())).matrix().squaredNorm();
    };
    for (int i = 0; i + 1 < m; ++i) {
      const HermiteSegment seg{t[i], t[i + 1]};
      const double h = seg.length(), mid = t[i] + 0.5 * h, s = 0.5 * h * std::sqrt(3.0 / 7.0);
      const auto y0 = y.col(i), y1 = y.col(i + 1);
      const auto f0 = std::as_const(f).col(i), f1 = std::as_const(f).col(i + 1);
      const auto residual_at = [&](double x) {
        const auto w = seg.weights(x), dw = seg.derivative_weights(x);
        point_y = w[0] * y0 + w[1] * f0 + w[2] * y1 + w[3] * f1;
        point_dy = dw[0] * y0 + dw[1] * f0 + dw[2] * y1 + dw[3] * f1;
        P.rhs(x, point_y, p, point_f);
        return relative(point_dy, point_f);
      };
      const auto dw = seg.derivative_weights(mid);
      point_dy = dw[0] * y0 + dw[1] * f0 + dw[2] * y1 + dw[3] * f1;
      const double r_mid = relative(point_dy, f_mid.col(i));
      const double r1 = residual_at(mid + s), r2 = residual_at(mid - s);
      out[i] = std::sqrt(0.5 * (32.0 / 45.0 * r_mid + 49.0 / 90.0 * (r1 + r2)));
    }
    return out;
  }

  const Eigen::MatrixXd& node_rates() const { return f; }

 private:
  const BvpProblem& P;
  const std::vector<double>& t;
  int n, k, m;
  Eigen::MatrixXd f, y_mid, f_mid;
  std::vector<Eigen::Triplet<double>> entries;
  // interval_rows()'s rhs Jacobians at nodes left_node and left_node + 1, and at the midpoint
  detail::RowMajorMatrix J_nodes, Jm;
  Eigen::MatrixXd J_scratch, Jp_nodes, Jpm;
  int left_node = -2;
  detail::IntervalBlocks interval_blocks;  // [A | B] from the three Jacobians
  const Eigen::MatrixXd* at_y = nullptr;   // begin_jacobian()'s point
  const Eigen::VectorXd* at_p = nullptr;
  Eigen::MatrixXd Ba, Bb, Bp;                  // the boundary rows
  Eigen::VectorXd point_y, point_dy, point_f;  // the cubic and f at one quadrature point
  Sparse A;
};

/// The Newton matrix at one iterate, factorised: the block LU for separated boundary conditions
/// (the usual case), the sparse LU otherwise. Storage is reused from one factorisation to the next;
/// remesh() when the mesh changes (the sparse LU's pattern is analysed once per mesh).
class NewtonMatrix {
 public:
  void remesh() { analysed_ = false; }

  /// False when the matrix is singular. A singular block LU is not retried with the sparse LU:
  /// the same matrix, the same verdict (it happens on iterates far from any solution).
  bool factorize(Collocation& c, const Eigen::MatrixXd& y, const Eigen::VectorXd& p) {
    using Outcome = detail::AlmostBlockDiagonalLu::Outcome;
    c.begin_jacobian(y, p);
    // One pointer captured: the std::function keeps it inline, without a heap allocation.
    const Outcome outcome = blocks_lu_.factorize(
        c.state_dim(), c.parameter_dim(), c.nodes(), c.boundary_ya(), c.boundary_yb(),
        c.boundary_p(),
        [&c](int j, Eigen::Ref<detail::RowMajorMatrix> rows) { c.interval_rows(j, rows); });
    if (outcome == Outcome::singular) return false;
    structured_ = outcome == Outcome::factorised;
    if (structured_) return true;
    const Sparse& J = c.sparse_jacobian();
    if (!analysed_) {
      sparse_lu_.analyzePattern(J);
      analysed_ = true;
    }
    sparse_lu_.factorize(J);
    return sparse_lu_.info() == Eigen::Success;
  }

  /// The block LU's factorisation (the last one) taken out, when the block LU was used.
  std::optional<detail::AlmostBlockDiagonalLu> take_block_lu() {
    if (!structured_) return std::nullopt;
    return std::move(blocks_lu_);
  }

  void solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
    if (structured_)
      blocks_lu_.solve(rhs, x);
    else
      x = sparse_lu_.solve(rhs);
  }

 private:
  detail::AlmostBlockDiagonalLu blocks_lu_;
  Eigen::SparseLU<Sparse> sparse_lu_;
  bool structured_ = false, analysed_ = false;
};

struct NewtonOutcome {
  bool converged = false;
  bool singular = false;
  bool no_descent = false;  ///< the damped step found no decrease: Newton diverges from here
  int iterations = 0;
  int factorisations = 0;
  int chord_steps = 0;
};

/// Damped Newton with the affine-invariant test of Deuflhard, as in solve_bvp: the step from one
/// factorisation is judged by the size of the next Newton correction computed with it. That
/// correction is also the next chord step (the same factorisation): it is taken as is when the
/// last step was full and shrank the correction below kChordContraction of itself, where Newton
/// converges quadratically and an older Jacobian still contracts. Reusing it after every full
/// step, as BVP_SOLVER and solve_bvp do, let the iterates of paper 001's continuation wander off
/// (T -> 0.3 s from 16 s) where full Newton converges.
constexpr double kChordContraction = 0.1;

NewtonOutcome newton(Collocation& c, Eigen::MatrixXd& y, Eigen::VectorXd& p,
                     const CollocationOptions& options, NewtonMatrix& matrix, Eigen::VectorXd& F) {
  constexpr double sigma = 0.2, tau = 0.5;
  constexpr int trials = 4;
  NewtonOutcome out;
  Eigen::VectorXd z = c.pack(y, p), step, next, z_new;
  // Whether F, the residuals at the iterate, meets the tolerance: tested once per evaluation.
  const auto meets_tolerance = [&] {
    return F.allFinite() && c.newton_converged(F, options.tolerance, options.bc_tolerance);
  };
  c.residuals(y, p, F);
  bool converged = meets_tolerance();
  bool reuse = false;  // the last full step contracted fast: `next` is the chord step
  for (; out.iterations < options.max_newton_iterations && !converged; ++out.iterations) {
    if (reuse) {
      step = next;
    } else {
      ++out.factorisations;
      if (!matrix.factorize(c, y, p)) {
        out.singular = true;
        return out;
      }
      matrix.solve(-F, step);
    }
    if (!step.allFinite()) {
      out.singular = true;
      return out;
    }
    const double cost = step.squaredNorm();
    double alpha = 1.0;
    bool descent = false;
    const int tries = reuse ? 0 : trials;  // a chord step is taken whole or not at all
    for (int trial = 0; trial <= tries && !descent; ++trial) {
      z_new = z + alpha * step;
      c.unpack(z_new, y, p);
      c.residuals(y, p, F);
      // A step that lands within the tolerance is taken without the test, whose correction would
      // only be thrown away.
      converged = meets_tolerance();
      if (converged) break;
      matrix.solve(-F, next);
      descent = F.allFinite() && next.squaredNorm() < (1.0 - 2.0 * alpha * sigma) * cost;
      if (!descent) alpha *= tau;
    }
    if (!descent && !converged && reuse) {  // the chord step failed: a fresh Jacobian at the
      c.unpack(z, y, p);                    // same iterate, in the same iteration
      c.residuals(y, p, F);
      reuse = false;
      --out.iterations;
      continue;
    }
    if (!descent && !converged && options.stop_without_descent) {
      // solve_bvp takes the smallest step anyway; from a poor guess that walks the iterate far
      // away and refinement then spends thousands of nodes on it. Stop at the last good iterate.
      c.unpack(z, y, p);
      c.residuals(y, p, F);
      out.no_descent = true;
      return out;
    }
    z = z_new;
    if (reuse) ++out.chord_steps;
    reuse = !converged && alpha == 1.0 &&
            next.squaredNorm() < kChordContraction * kChordContraction * cost;
  }
  out.converged = converged;
  return out;
}

void validate(const BvpProblem& problem, const std::vector<double>& mesh, const Eigen::MatrixXd& y,
              const Eigen::VectorXd& p, const CollocationOptions& options) {
  problem.validate();
  if (mesh.size() < 2) throw InvalidArgument("solve_bvp mesh: expected at least 2 nodes");
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    check::finite("solve_bvp mesh", mesh[i]);
    if (i > 0 && !(mesh[i] > mesh[i - 1]))
      throw InvalidArgument("solve_bvp mesh: expected strictly increasing nodes (node " +
                            std::to_string(i) + ")");
  }
  check::size("solve_bvp y_guess rows (state_dim)", problem.state_dim, y.rows());
  check::size("solve_bvp y_guess columns (mesh nodes)", static_cast<long>(mesh.size()), y.cols());
  check::size("solve_bvp p_guess (parameter_dim)", problem.parameter_dim, p.size());
  if (!y.allFinite() || !p.allFinite())
    throw InvalidArgument("solve_bvp guess: expected finite values");
  const double eps = std::numeric_limits<double>::epsilon();
  if (!(options.tolerance >= 100.0 * eps && options.tolerance < 1.0))
    throw InvalidArgument("CollocationOptions.tolerance: expected in [100 eps, 1) = [" +
                          std::to_string(100.0 * eps) + ", 1), got " +
                          std::to_string(options.tolerance) +
                          " (a tolerance below that cannot be reached in double precision)");
  check::positive("CollocationOptions.bc_tolerance", options.bc_tolerance);
  if (options.max_nodes < static_cast<int>(mesh.size()))
    throw InvalidArgument("CollocationOptions.max_nodes: expected >= the initial mesh size");
  if (options.max_newton_iterations <= 0 || options.max_mesh_iterations <= 0)
    throw InvalidArgument("CollocationOptions: iteration limits must be > 0");
}

/// s.max_rms_residual and s.rounding_intervals from s.rms_residuals on s.mesh.
void measure(BvpSolution& s, double tolerance) {
  s.rounding_intervals = 0;
  if (!s.rms_residuals.allFinite()) {
    s.max_rms_residual = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  s.max_rms_residual = 0.0;
  for (Eigen::Index i = 0; i < s.rms_residuals.size(); ++i) {
    const double r = s.rms_residuals[i];
    if (!below_rounding(HermiteSegment{s.mesh[i], s.mesh[i + 1]}, s.mesh.back() - s.mesh.front()))
      s.max_rms_residual = std::max(s.max_rms_residual, r);
    else if (r > tolerance)
      ++s.rounding_intervals;
  }
}

std::string converged_message(const BvpSolution& s) {
  std::ostringstream message;
  message.precision(3);
  message << "converged: max RMS residual " << s.max_rms_residual << " on " << s.mesh.size()
          << " nodes";
  if (s.rounding_intervals > 0)
    message << " (" << s.rounding_intervals
            << " intervals shorter than 1e-10 of their position or of [a, b] left out: their "
               "residual is "
               "rounding noise)";
  return message.str();
}

constexpr double kFarResidual = 1.0;
constexpr int kStallPasses = 6;  // relative RMS residual: the iterate is no approximation

/// solve_bvp's passes (without the timing).
BvpSolution solve_on_meshes(const BvpProblem& problem, std::vector<double> mesh, Eigen::MatrixXd y,
                            Eigen::VectorXd p, const CollocationOptions& options) {
  BvpSolution s;
  // The converged solution before coarsening: if the coarser mesh misses the tolerance, it is the
  // answer (refining the coarsened mesh again would only cost passes).
  std::optional<BvpSolution> before_coarsening;
  Collocation c(problem, mesh);
  NewtonMatrix matrix;  // LU storage, reused from pass to pass
  Eigen::VectorXd F;
  double best_rms = std::numeric_limits<double>::infinity();
  int best_pass = 0;
  bool previous_converged = true;
  double previous_rms = 0.0;
  for (int pass = 0; pass < options.max_mesh_iterations; ++pass) {
    c.remesh();
    matrix.remesh();
    // On return F, and the rates in c, are those of the final (y, p).
    const NewtonOutcome newton_outcome = newton(c, y, p, options, matrix, F);
    s.newton_iterations += newton_outcome.iterations;
    s.jacobian_evaluations += newton_outcome.factorisations;
    s.chord_steps += newton_outcome.chord_steps;
    s.mesh = mesh;
    s.y = y;
    s.yp = c.node_rates();
    s.p = p;
    s.bc_residual = F.tail(problem.state_dim + problem.parameter_dim).cwiseAbs().maxCoeff();
    s.rms_residuals = c.rms_residuals(y, p);
    measure(s, options.tolerance);
    s.log.push_back({static_cast<int>(mesh.size()), newton_outcome.iterations,
                     newton_outcome.converged, s.max_rms_residual, s.bc_residual});
    const bool met =
        s.max_rms_residual <= options.tolerance && s.bc_residual <= options.bc_tolerance;
    if (before_coarsening && !met) {
      before_coarsening->newton_iterations = s.newton_iterations;
      before_coarsening->jacobian_evaluations = s.jacobian_evaluations;
      before_coarsening->chord_steps = s.chord_steps;
      before_coarsening->log = s.log;
      return *before_coarsening;
    }
    if (newton_outcome.singular || !y.allFinite() || !p.allFinite() ||
        !s.rms_residuals.allFinite()) {
      s.status = Status::numerical_failure;
      s.message =
          "the collocation Jacobian is singular or the iterate is not finite on a mesh of " +
          std::to_string(mesh.size()) + " nodes";
      return s;
    }
    // No descent on this mesh and a residual of order one: the guess is not near a solution and
    // refining would only spend nodes on it. A stalled iterate with a smaller residual goes on to
    // the residual test and refinement like any other.
    if (newton_outcome.no_descent && !(s.max_rms_residual <= kFarResidual)) {
      s.status = Status::not_converged;
      s.message = "Newton found no descent direction on a mesh of " + std::to_string(mesh.size()) +
                  " nodes (the guess is too far from a solution)";
      return s;
    }
    // Newton failed on this mesh and on the last one too, with the residual far from any solution
    // and growing: the iterates diverge, and refining would spend thousands of nodes on them.
    if (!newton_outcome.converged && !previous_converged && pass > 0 &&
        !(s.max_rms_residual <= std::max(kFarResidual, previous_rms))) {
      s.status = Status::not_converged;
      s.message =
          "Newton diverges: no convergence on the last two meshes, with the max RMS "
          "residual growing to " +
          std::to_string(s.max_rms_residual) + " on " + std::to_string(mesh.size()) + " nodes";
      return s;
    }
    previous_converged = newton_outcome.converged;
    previous_rms = s.max_rms_residual;
    // As in solve_bvp: the residual of the continuous solution decides, not Newton's own stopping
    // test (which can stall at round-off or at the kinks of saturated controls).
    if (met) {
      const bool last_pass = pass + 1 == options.max_mesh_iterations;
      if (options.coarsen && !before_coarsening && !last_pass) {
        before_coarsening = s;
        if (coarsen(mesh, y, s.rms_residuals, options.tolerance)) {
          before_coarsening->status = Status::success;
          before_coarsening->message = converged_message(s);
          continue;
        }
      }
      s.status = Status::success;
      s.message = converged_message(s);
      if (options.keep_linearisation && newton_outcome.factorisations > 0)
        if (auto lu = matrix.take_block_lu()) s.linearisation = c.release(std::move(*lu));
      return s;
    }
    if (!(s.max_rms_residual > options.tolerance)) {  // residual fine, boundary conditions not met
      s.status = Status::not_converged;
      s.message = "the boundary conditions are not met to bc_tolerance (|bc| = " +
                  std::to_string(s.bc_residual) + ")";
      return s;
    }
    std::vector<double> new_mesh;
    Eigen::MatrixXd new_y;
    const bool predictive =
        newton_outcome.converged && s.max_rms_residual < 100.0 * options.tolerance;
    refine(problem, mesh, y, s.yp, p, s.rms_residuals, options.tolerance, predictive, new_mesh,
           new_y);
    if (new_mesh.size() == mesh.size()) {
      s.status = Status::not_converged;
      s.message = "refinement found no interval to split (max RMS residual " +
                  std::to_string(s.max_rms_residual) + ")";
      return s;
    }
    // bvp4c refines until the node cap; a residual that has not halved in several passes is held
    // up by something refinement does not fix (rounding, a moving discontinuity).
    if (s.max_rms_residual < 0.5 * best_rms) {
      best_rms = s.max_rms_residual;
      best_pass = pass;
    } else if (pass - best_pass >= kStallPasses) {
      s.status = Status::not_converged;
      s.message = "mesh refinement stalled: the max RMS residual (" +
                  std::to_string(s.max_rms_residual) + ") has not halved in " +
                  std::to_string(kStallPasses) + " passes, on " + std::to_string(mesh.size()) +
                  " nodes";
      return s;
    }
    if (static_cast<int>(new_mesh.size()) > options.max_nodes) {
      s.status = Status::mesh_limit;
      s.message = "the tolerance needs more than max_nodes = " + std::to_string(options.max_nodes) +
                  " nodes (last mesh " + std::to_string(mesh.size()) + ")";
      return s;
    }
    mesh = std::move(new_mesh);
    y = std::move(new_y);
  }
  s.status = Status::max_iterations;
  s.message = "mesh refinement did not finish in max_mesh_iterations = " +
              std::to_string(options.max_mesh_iterations) + " passes";
  return s;
}

}  // namespace

BvpSolution solve_bvp(const BvpProblem& problem, std::vector<double> mesh, Eigen::MatrixXd y,
                      Eigen::VectorXd p, const CollocationOptions& options) {
  validate(problem, mesh, y, p, options);
  const auto start = std::chrono::steady_clock::now();
  BvpSolution s = solve_on_meshes(problem, std::move(mesh), std::move(y), std::move(p), options);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

SolutionDerivative solution_derivative(const BvpProblem& problem, const BvpSolution& solution,
                                       const RhsDerivative& rhs_derivative,
                                       const BoundaryDerivative& boundary_derivative) {
  problem.validate();
  if (!rhs_derivative || !boundary_derivative)
    throw InvalidArgument("solution_derivative: both derivative functions are required");
  const std::vector<double>& mesh = solution.mesh;
  if (mesh.size() < 2 || solution.y.rows() != problem.state_dim ||
      solution.y.cols() != static_cast<Eigen::Index>(mesh.size()) ||
      solution.p.size() != problem.parameter_dim)
    throw InvalidArgument("solution_derivative: the solution does not fit the problem");
  SolutionDerivative out;
  Collocation c(problem, mesh);
  Eigen::VectorXd F, dF, dz;
  const detail::Linearisation* kept = solution.linearisation.get();
  if (kept && kept->mesh == mesh && kept->y_mid.rows() == problem.state_dim) {
    collocation_parameter_derivative(problem, mesh, solution.y, solution.p, kept->y_mid,
                                     rhs_derivative, boundary_derivative, dF);
    kept->lu.solve(-dF, dz);
  } else {
    c.residuals(solution.y, solution.p, F);
    NewtonMatrix matrix;
    if (!matrix.factorize(c, solution.y, solution.p)) return out;
    c.parameter_derivative(solution.y, solution.p, rhs_derivative, boundary_derivative, dF);
    matrix.solve(-dF, dz);
  }
  if (!dz.allFinite()) return out;
  c.unpack(dz, out.dy, out.dp);
  out.status = Status::success;
  return out;
}

}  // namespace mintime::bvp
