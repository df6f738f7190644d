#pragma once

// A one-parameter family of BVPs followed through folds (turning points) by pseudo-arclength
// continuation: where the natural continuation in the family's parameter s stalls because the
// branch of solutions turns back in s, the branch is followed in its length instead, with s one
// more unknown (docs/derivations/collocation.md, *Arclength continuation*).

#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include "mintime/bvp/collocation_solver.hpp"

namespace mintime::bvp {

/// `to` + r (`to` - `from`) on to's mesh, `from` through its C1 cubic (it needs its rates): r > 0
/// extrapolates along the secant through the two solutions, r in [-1, 0] interpolates between
/// them (r = -1 is `from`). Their parameters likewise.
BvpSolution along_secant(const BvpSolution& from, const BvpSolution& to, double r);

/// A family member's problem: `family` takes s as its last unknown parameter and its boundary
/// writes one row fewer than state_dim + parameter_dim; the member at s adds the row p.back() = s.
BvpProblem family_member(const BvpProblem& family, double s);

struct ArclengthOptions {
  double target = 1.0;  ///< the s to reach
  /// The branch is given up where s leaves [lowest, highest] (it turned back to where it came
  /// from, or runs away from the target).
  double lowest = 0.0;
  double highest = std::numeric_limits<double>::infinity();
  int max_steps = 100;           ///< arclength steps (each one BVP solve)
  double max_growth = 16.0;      ///< the step length at most this times the first one
  double smallest_ratio = 1e-3;  ///< ... and at least this times it, or the continuation stops
  /// Optional: adjusts each solve's options to the mesh it starts from (a node budget).
  std::function<void(std::size_t start_nodes, CollocationOptions&)> per_step;
};

/// One solve along the branch (arclength steps, and the last solves of the member at target):
/// `s` the family's parameter of the solution, NaN where an arclength step failed, the target
/// for the member's solves (`at_target`, whose status says whether they succeeded).
using ArclengthObserver = std::function<void(const BvpSolution& solved, double s, bool at_target)>;

struct ArclengthResult {
  bool reached = false;  ///< `solution` solves the member at options.target
  BvpSolution solution;  ///< on success that member; else the last solution along the branch
  double s = 0.0;        ///< s of `solution`
  int steps = 0;         ///< BVP solves in all
  int turns = 0;         ///< folds passed (sign changes of ds along the branch)
  std::string message;   ///< why it stopped, when it did not reach target
};

/// Follows the branch through `before` and `now` (solutions of the family on the same [a, b]: s in
/// p.back(), before the nearer end of the branch) beyond `now`, each step along the secant of the
/// last two solutions in the scaled (y(b), p) space, until s crosses options.target; there the
/// member at target is solved from the branch between the two solutions around it. Both ends'
/// values determine a solution of an initial value problem, so (y(b), p) parametrise the branch,
/// and a row on y(b) and p keeps separated boundary conditions separated (the block LU).
ArclengthResult continue_by_arclength(const BvpProblem& family, const BvpSolution& before,
                                      const BvpSolution& now, const ArclengthOptions& options,
                                      const CollocationOptions& collocation,
                                      const ArclengthObserver& observe = {});

}  // namespace mintime::bvp
