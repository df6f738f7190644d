#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mintime/bvp/collocation_solver.hpp"
#include "mintime/indirect/pmp_boundary_value_problem.hpp"
#include "mintime/ocp/time_energy_problem.hpp"

namespace mintime::indirect {

/// One step of the energy-perturbation continuation.
struct ContinuationStep {
  double eps;
  bool accepted;
  double final_time;  ///< [s], of this attempt
  int nodes;
  double max_rms_residual;
  std::string message;
  /// A fixed-time BVP (T = final_time, not a result): a start of the search over T, a step of a
  /// moving target, or of a fold followed in T (at the stalled eps)
  bool fixed_time = false;
  int newton_iterations = 0;  ///< of the attempt's BVP, over all its meshes
  int factorisations = 0;     ///< of its Newton matrix
  double seconds = 0.0;       ///< wall time of its BVP solve [s]
};

/// How a continuation step guesses the next solution from the last one.
enum class Predictor {
  tangent,  ///< Euler step along d(solution)/d(log eps) (from the step's kept Newton matrix)
  secant,   ///< linear extrapolation in log eps through the last two solutions
};

struct ContinuationOptions {
  double eps_start = 10.0;    ///< first eps (large: smooth, unsaturated controls)
  double eps_end = 0.002;     ///< last eps asked for
  double first_factor = 0.5;  ///< eps_(k+1) = factor eps_k; adapted: squared after a success (down
                              ///< to min_factor), square-rooted after a failure
  double min_factor = 0.05;
  double max_factor = 0.98;  ///< continuation stops when a retry would need a larger factor
  int max_steps = 200;
  double final_time_guess = 1.0;  ///< [s], for the first BVP
  /// Further attempts of the fixed-time start at other T when it fails at final_time_guess or,
  /// with scaled_start, cannot be scaled into a free-time solution above eps_end: T walks
  /// outwards (x2, /2, x4, ...) and bisects between the converged starts that bound it, and
  /// between each of them and the nearest T that failed (docs/derivations/pmp_time_energy.md).
  /// When none of them converged from the guessed paths, six more further out (x64, /64, x256,
  /// /256, x1024, /1024); none with 0.
  int final_time_search = 10;
  /// Start the free-time continuation where the fixed-time start is already an exact free-time
  /// solution: eps and the costates scaled together until H = 0 (see solve_time_energy). False
  /// follows eps_start -> eps_end literally (as a paper's continuation does).
  bool scaled_start = true;
  /// Where the start is not scaled (a fuel term, scaled_start false, or no T short enough to
  /// scale) and the free-time BVP from the fixed-time start fails: reach it through
  /// H(T) = (1 - s) H0 instead, s = 0 -> 1 (H0 the start's constant H), then continue in eps.
  bool hamiltonian_homotopy = true;
  /// When the continuation fails from every fixed-time start found from the guesses (or none
  /// converges): search the starts again, each fixed-time problem from the nearest one solved or
  /// by moving its target from where the motion that holds the start ends (slower).
  bool moving_target_start = true;
  int initial_nodes = 41;
  /// The path that starts the fixed-time problem: states x and rates dx/dt at s = t / T in [0, 1]
  /// for a motion lasting T. Empty: the straight line from start to target (rate (xf - x0) / T).
  /// For arms, models::quintic_arm_path moves the joints with velocities that match.
  std::function<void(double s, double T, Eigen::VectorXd& x, Eigen::VectorXd& rate)> guess_path;
  bvp::CollocationOptions collocation{};
  /// Collocation tolerance of the steps before eps_end (never below collocation.tolerance): they
  /// only need to start the next step, and a loose tolerance keeps their meshes small. 0 solves
  /// every step at collocation.tolerance (when each T(eps) along the way is a result). Where the
  /// continuation stalls, the solution it stalled at is re-solved at collocation.tolerance and
  /// the steps start over from its finer mesh.
  double intermediate_tolerance = 1e-2;
  Predictor predictor = Predictor::tangent;
  /// Along a branch of local minimisers T falls as eps falls (dT/d eps = -eps dE/d eps >= 0, E
  /// the energy integral; docs/derivations/pmp_time_energy.md): a step whose T rises by more than
  /// this share of the last T has jumped to another, worse extremal, and is retried shorter.
  /// Negative: no such test. Not applied with a fuel term, where T may rise as eps falls.
  double max_time_rise = 1e-4;
  /// A continuation step's node budget: step_mesh_growth times the mesh it starts from plus
  /// step_mesh_slack (within collocation.max_nodes). A step whose refinement outgrows it is
  /// failing (a fold, or a layer the next eps does not have) and is retried shorter instead of
  /// spending the node cap first. From the intermediate tolerance to the final one a mesh grows
  /// up to about ten times; a step at the tolerance its start was solved at (the steps before
  /// eps_end, those of a moving target after its first) gets the square root of this growth
  /// (converged ones grow by at most 2.6 times). Not applied to the re-solve of a stalled step at
  /// the final tolerance.
  double step_mesh_growth = 16.0;
  int step_mesh_slack = 200;
  /// When the continuation with the problem's weights W fails: solve again with input-balanced
  /// weights (input_balanced_weights, the controls' cost scaled by their effect on the rates),
  /// then continue in the weights to W at eps_end (continue_in_weights). Skipped where the
  /// balanced weights are W up to a factor 10 in shape.
  bool balanced_weights_start = true;
  /// Where the problem as posed fails and every state moves by less than 0.01 (its units): solve
  /// again in states shifted to the start and scaled to their sizes in the move
  /// (ocp::ScaledStates). The collocation's residuals are relative to 1 + |f|, nearly absolute for
  /// such states, where fixed-time starts "converge" at T no control reaches. The solution is
  /// returned in the original states.
  bool scale_small_moves = true;
  /// Called after every attempt (eps, T, nodes, residual); empty for quiet.
  std::function<void(const ContinuationStep&)> progress;
  /// Put before the message of every step logged and reported under these options (which route
  /// of the solver the step belongs to); empty for none.
  std::string step_label;

  /// Appends `step` to `log`, its message after step_label, and reports it to progress.
  void record(std::vector<ContinuationStep>& log, ContinuationStep step) const;
};

struct IndirectSolution {
  Status status = Status::not_converged;
  std::string message;
  double eps = 0.0;           ///< the smallest eps solved
  double final_time = 0.0;    ///< T at that eps [s]
  std::vector<double> time;   ///< physical time at the mesh nodes [s]
  Eigen::MatrixXd states;     ///< nx x nodes
  Eigen::MatrixXd costates;   ///< nx x nodes
  Eigen::MatrixXd controls;   ///< nu x nodes (the minimiser of H)
  Eigen::MatrixXd switching;  ///< sigma = fu' lam, nu x nodes
  std::vector<ContinuationStep> log;
  bvp::BvpSolution bvp;     ///< the last accepted BVP solution (scaled time s in [0, 1])
  bool fixed_time = false;  ///< T given (solve_minimum_energy): H is constant, not zero

  /// A step was accepted, so eps, final_time and the trajectory are a solution's (on a failure,
  /// the last accepted one's); otherwise final_time is at most a guess or a failed attempt's.
  bool has_solution() const { return eps > 0.0 && !time.empty(); }
};

/// Energy-perturbation continuation eps_start -> eps_end (paper 001), each step started from the
/// previous solution. No costate guess is needed: the first step solves the fixed-time
/// (T = final_time_guess) problem from states interpolated linearly and costates that make u* the
/// control fitting that line best; its solution then starts the free-time problem, at the eps
/// where it is one exactly when options.scaled_start (H = 1 + h0 is constant along it, and scaling
/// eps and the costates by -1 / h0 leaves u* unchanged and makes H = 0). When the continuation
/// fails from that start, it runs from the other starts found (and from the guess path at each T
/// where the straight line converged) until one reaches eps_end. Where that fails, the same with
/// input-balanced weights (options.balanced_weights_start), then both again with fixed-time
/// starts found by moving the target (options.moving_target_start); with a fuel term, where all
/// of those fail, the problem without it by the same routes to eps_end and the fuel weights then
/// raised from 0 to theirs there. Returns the last accepted
/// solution with the log of every route (on failure the partial solution that came nearest
/// eps_end among the problem's weights' routes); status success only when eps_end was reached.
IndirectSolution solve_time_energy(ocp::DifferentiableDynamics& dynamics,
                                   const ocp::TimeEnergyProblem& problem,
                                   const ContinuationOptions& options = {});

/// The continuation from an earlier solution `from` (at from.eps) to options.eps_end (down, or up
/// when from.eps is below it), each
/// step started from the previous one (options.eps_start and the start options are not used).
/// Where it stalls on the way down (with options.scaled_start, no fuel term), the branch is
/// followed in T across the fold and the continuation goes on from there
/// (docs/derivations/pmp_time_energy.md). The log continues from's log; status success only when
/// eps_end was reached.
IndirectSolution continue_time_energy(ocp::DifferentiableDynamics& dynamics,
                                      const ocp::TimeEnergyProblem& problem,
                                      const IndirectSolution& from,
                                      const ContinuationOptions& options = {});

/// Minimum energy in a given time T: J = integral of (1/2) u'Wu dt over [0, T] with the problem's
/// bounds and end conditions (paper 001's cost without its time term; eps = 1 in the result). One
/// fixed-time BVP from the straight line with fitted costates, from options.guess_path if that
/// fails (both again on a mesh fine enough for the fastest mode of f_x where that is much finer
/// than initial_nodes), and where those fail (options.moving_target_start) by moving the target,
/// then through other final times (from T/2, 2T, ... to T), their steps at
/// options.intermediate_tolerance; options.collocation sets the tolerance of the answer
/// (initial_nodes, guess_path, max_steps, step_mesh_growth/slack and progress are the other
/// options used). The status is not success when no route converges (a T too short for the
/// bounds has no solution).
IndirectSolution solve_minimum_energy(ocp::DifferentiableDynamics& dynamics,
                                      const ocp::TimeEnergyProblem& problem, double final_time,
                                      const ContinuationOptions& options = {});

/// One free-time BVP at eps started from an earlier PMP solution (its mesh, y and T): the warm
/// start of parameter studies (another bound, target or model) without a new continuation.
IndirectSolution solve_from_guess(ocp::DifferentiableDynamics& dynamics,
                                  const ocp::TimeEnergyProblem& problem, double eps,
                                  const bvp::BvpSolution& guess,
                                  const bvp::CollocationOptions& collocation = {});

/// One minimum-energy BVP over the given final_time started from an earlier fixed-time PMP
/// solution (its mesh and y): solve_minimum_energy's answer again at another tolerance, or for a
/// nearby problem.
IndirectSolution solve_minimum_energy_from_guess(ocp::DifferentiableDynamics& dynamics,
                                                 const ocp::TimeEnergyProblem& problem,
                                                 double final_time, const bvp::BvpSolution& guess,
                                                 const bvp::CollocationOptions& collocation = {});

}  // namespace mintime::indirect
