#pragma once

// Mesh refinement and coarsening of the collocation solver from the residual of the continuous
// solution on each interval (bvp4c's rules, and nodes placed where a switching function changes
// sign).

#include <Eigen/Core>
#include <vector>

#include "mintime/bvp/bvp_problem.hpp"
#include "mintime/core/hermite.hpp"

namespace mintime::bvp::detail {

/// An interval shorter than 1e-10 of its position or of the whole interval [a, b] (`span`): its
/// residual estimate is rounding noise (the cubic's slope is the difference of values that agree
/// to ten digits), and splitting it further cannot help.
bool below_rounding(const HermiteSegment& seg, double span);

/// Nodes to insert: one midpoint where the residual exceeds the tolerance, two (thirds) where it
/// exceeds 100 tolerances (bvp4c's rule). Near the end (`predictive`: Newton converged and every
/// residual below 100 tolerances) an interval is instead split into as many parts as the
/// residual's h^3 decay asks for (at most 4). An interval where a switching function changes sign
/// gets a node at each sign change instead: past the kink both parts are smooth again. Returns the
/// new mesh and the guess on it.
void refine(const BvpProblem& problem, const std::vector<double>& mesh, const Eigen::MatrixXd& y,
            const Eigen::MatrixXd& f, const Eigen::VectorXd& p, const Eigen::VectorXd& rms,
            double tolerance, bool predictive, std::vector<double>& new_mesh,
            Eigen::MatrixXd& new_y);

/// Removes every node shared by two intervals that are both below tolerance / 1000, if that removes
/// at least a tenth of the nodes.
bool coarsen(std::vector<double>& mesh, Eigen::MatrixXd& y, const Eigen::VectorXd& rms,
             double tolerance);

}  // namespace mintime::bvp::detail
