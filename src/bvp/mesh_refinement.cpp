#include "mesh_refinement.hpp"

#include <algorithm>
#include <cmath>

#include "mintime/core/illinois.hpp"

namespace mintime::bvp::detail {
namespace {

/// Where the switching functions change sign on one interval of the C1 cubic: each root by the
/// Illinois variant of regula falsi on g along the cubic, sorted, without near-duplicates.
class SwitchingRoots {
 public:
  SwitchingRoots(const BvpProblem& problem, const Eigen::VectorXd& p)
      : P(problem), p(p), gx(problem.switching_dim) {}

  bool enabled() const { return P.switching_dim > 0; }

  /// g at every node of the mesh.
  void at_nodes(const std::vector<double>& mesh, const Eigen::MatrixXd& y) {
    g.resize(P.switching_dim, y.cols());
    for (Eigen::Index i = 0; i < y.cols(); ++i) P.switching(mesh[i], y.col(i), p, g.col(i));
  }

  /// The nodes to insert for the roots inside (t0, t1): each root and a node 5 % of the interval
  /// either side, at least 1 % of the interval from its ends and from each other. Roots closer
  /// than that (of any components, each within 1 % of the next) count as one, at their mean. A
  /// saturated control's two kinks (where the free minimiser crosses each bound) can be far
  /// closer than 1 % at small eps: one node at their mean is where u is free, while a node at
  /// either kink can leave every collocation point with u saturated, and then the Newton matrix
  /// loses the costates (it is singular).
  const std::vector<double>& inside(const HermiteSegment& seg, int i, const Eigen::MatrixXd& y,
                                    const Eigen::MatrixXd& f) {
    nodes.clear();
    kinks.clear();
    const double h = seg.length(), gap = 1e-2 * h;
    for (int c = 0; c < P.switching_dim; ++c) {
      IllinoisBracket bracket{seg.t0, seg.t1, g(c, i), g(c, i + 1)};
      if (!(bracket.ga * bracket.gb < 0.0)) continue;
      for (int it = 0; it < 30 && bracket.b - bracket.a > 1e-6 * h; ++it) {
        const double x = bracket.next();
        P.switching(x, seg.value(x, y.col(i), f.col(i), y.col(i + 1), f.col(i + 1)), p, gx);
        if (gx[c] == 0.0) {
          bracket.a = bracket.b = x;
          break;
        }
        bracket.narrow(x, gx[c]);
      }
      kinks.push_back(0.5 * (bracket.a + bracket.b));
    }
    std::sort(kinks.begin(), kinks.end());
    for (std::size_t first = 0; first < kinks.size();) {
      std::size_t last = first;
      double sum = kinks[first];
      while (last + 1 < kinks.size() && kinks[last + 1] - kinks[last] < gap) sum += kinks[++last];
      const double root = sum / static_cast<double>(last - first + 1);
      first = last + 1;
      // The root and two close neighbours: the next Newton solve moves the kink a little, and it
      // should stay inside a short interval.
      for (double x : {root - 0.05 * h, root, root + 0.05 * h})
        if (x > seg.t0 + gap && x < seg.t1 - gap) nodes.push_back(x);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(
        std::unique(nodes.begin(), nodes.end(), [gap](double l, double r) { return r - l < gap; }),
        nodes.end());
    return nodes;
  }

 private:
  const BvpProblem& P;
  const Eigen::VectorXd& p;
  Eigen::MatrixXd g;
  Eigen::VectorXd gx;
  std::vector<double> nodes, kinks;  // the nodes to insert; the sign changes alone
};

}  // namespace

bool below_rounding(const HermiteSegment& seg, double span) {
  return seg.length() < 1e-10 * std::max({std::abs(seg.t0), std::abs(seg.t1), span});
}

/// Nodes to insert: one midpoint where the residual exceeds the tolerance, two (thirds) where it
/// exceeds 100 tolerances (bvp4c's rule). Near the end (`predictive`: Newton converged and every
/// residual below 100 tolerances) an interval is instead split into as many parts as the
/// residual's h^3 decay asks for (at most 4). An interval where a switching function changes sign
/// gets a node at each sign change instead: past the kink both parts are smooth again. Returns the
/// new mesh and the guess on it.
void refine(const BvpProblem& problem, const std::vector<double>& mesh, const Eigen::MatrixXd& y,
            const Eigen::MatrixXd& f, const Eigen::VectorXd& p, const Eigen::VectorXd& rms,
            double tolerance, bool predictive, std::vector<double>& new_mesh,
            Eigen::MatrixXd& new_y) {
  SwitchingRoots switching(problem, p);
  if (switching.enabled()) switching.at_nodes(mesh, y);
  new_mesh.clear();
  std::vector<Eigen::VectorXd> columns;
  const auto insert = [&](const HermiteSegment& seg, std::size_t i, double x) {
    new_mesh.push_back(x);
    columns.push_back(seg.value(x, y.col(i), f.col(i), y.col(i + 1), f.col(i + 1)));
  };
  for (std::size_t i = 0; i + 1 < mesh.size(); ++i) {
    new_mesh.push_back(mesh[i]);
    columns.push_back(y.col(i));
    if (!(rms[i] > tolerance)) continue;
    const HermiteSegment seg{mesh[i], mesh[i + 1]};
    if (below_rounding(seg, mesh.back() - mesh.front())) continue;
    if (switching.enabled()) {
      const std::vector<double>& at_kinks = switching.inside(seg, static_cast<int>(i), y, f);
      for (double x : at_kinks) insert(seg, i, x);
      if (!at_kinks.empty()) continue;
    }
    int extra = rms[i] >= 100.0 * tolerance ? 2 : 1;
    if (predictive)
      extra =
          std::clamp(static_cast<int>(std::ceil(std::cbrt(2.0 * rms[i] / tolerance))), 2, 4) - 1;
    for (int e = 1; e <= extra; ++e) insert(seg, i, mesh[i] + seg.length() * e / (extra + 1));
  }
  new_mesh.push_back(mesh.back());
  columns.push_back(y.col(y.cols() - 1));
  new_y.resize(y.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t i = 0; i < columns.size(); ++i) new_y.col(i) = columns[i];
}

/// Removes every node shared by two intervals that are both below tolerance / 1000, if that removes
/// at least a tenth of the nodes.
bool coarsen(std::vector<double>& mesh, Eigen::MatrixXd& y, const Eigen::VectorXd& rms,
             double tolerance) {
  std::vector<int> keep;
  keep.push_back(0);
  bool removed = false;
  for (std::size_t i = 1; i + 1 < mesh.size(); ++i) {
    const bool quiet = rms[i - 1] < 1e-3 * tolerance && rms[i] < 1e-3 * tolerance;
    if (quiet && keep.back() == static_cast<int>(i) - 1) {
      removed = true;  // drop node i; the next node is kept, so removals never touch
      continue;
    }
    keep.push_back(static_cast<int>(i));
  }
  keep.push_back(static_cast<int>(mesh.size()) - 1);
  // The merged mesh costs one more solve: worth it only when it is markedly smaller.
  if (!removed || keep.size() < 3 || keep.size() > 0.9 * static_cast<double>(mesh.size()))
    return false;
  std::vector<double> new_mesh;
  Eigen::MatrixXd new_y(y.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t j = 0; j < keep.size(); ++j) {
    new_mesh.push_back(mesh[keep[j]]);
    new_y.col(j) = y.col(keep[j]);
  }
  mesh = std::move(new_mesh);
  y = std::move(new_y);
  return true;
}

}  // namespace mintime::bvp::detail
