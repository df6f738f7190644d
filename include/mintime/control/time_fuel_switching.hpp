#pragma once

#include <array>

namespace mintime::control {

/// One joint modelled as q'' = alpha u + beta with constant alpha > 0 and beta, bounded input
/// u- <= u <= u+ (u- < 0 < u+), driven to rest at q_f in free final time while minimising
/// integral (lambda + |u|) dt (paper 002, Problem II). lambda carries the input's unit: it is the
/// fuel (integral |u| dt) one second of travel is worth.
/// docs/derivations/time_fuel_switching_curves.md
struct TimeFuelProblem {
  double alpha = 1.0;     ///< input gain [rad/s^2 per N m] (> 0)
  double beta = 0.0;      ///< drift acceleration [rad/s^2]
  double u_lower = -1.0;  ///< u- [N m] (< 0)
  double u_upper = 1.0;   ///< u+ [N m] (> 0)
  double lambda = 1.0;    ///< time weight [N m] (> 0)

  /// Throws InvalidArgument for non-finite values, alpha <= 0, u- >= 0, u+ <= 0, lambda <= 0, or a
  /// drift the bounds cannot hold (alpha u- + beta < 0 < alpha u+ + beta is needed to stop and
  /// stay at the target).
  void validate() const;
  /// The drift as an input, b = beta / alpha [N m]: the case conditions compare lambda with it.
  double drift_input() const { return beta / alpha; }
};

/// Which synthesis applies, with b = beta / alpha (the paper writes beta for b):
/// A: lambda > |b|; B: b >= lambda (the boundary b = lambda goes to B); C: -b >= lambda.
enum class TimeFuelCase { a, b, c };

struct TimeFuelArc {
  double u = 0.0;         ///< constant input on the arc [N m]
  double duration = 0.0;  ///< [s]
};

/// The optimal open-loop continuation from a state: at most three constant arcs.
struct TimeFuelPlan {
  std::array<TimeFuelArc, 3> arcs{};
  int count = 0;      ///< arcs used
  double time = 0.0;  ///< arrival time from now [s]
  double cost = 0.0;  ///< integral (lambda + |u|) dt to arrival [N m s]
};

/// The closed-form optimal feedback of a TimeFuelProblem on the phase plane of the errors
/// z_p = q - q_f [rad] and z_v = dq [rad/s] (the target is at rest). Construction validates the
/// problem and precomputes the switching curves (all of the form z_p = k z_v^2); control() and
/// plan() then cost a few multiplications and, for plan(), three square roots. No allocation.
class TimeFuelSwitchingLaw {
 public:
  /// `coast_band`: in cases B and C the coasting final arc Gamma0 (z_p = z_v^2 / (2 beta)) is a
  /// sliding curve: u- pushes down onto it from above and u+ up onto it from below, so a law
  /// evaluated exactly would chatter between u- and u+ along it (spending fuel the ideal coast does
  /// not). States within |z_p - z_v^2/(2 beta)| <= coast_band z_v^2/(2 beta) coast instead; the
  /// coast keeps that distance constant and ends that close to the target. [-]
  explicit TimeFuelSwitchingLaw(const TimeFuelProblem& problem, double coast_band = 1e-9);
  /// The same without validation, for callers that have established validity themselves (the
  /// NMTF controller's loop); an invalid problem gives meaningless results, not an exception.
  struct Unchecked {};
  TimeFuelSwitchingLaw(const TimeFuelProblem& problem, double coast_band, Unchecked);

  /// u*(z_p, z_v). At the target itself the input that holds it, -beta / alpha.
  double control(double z_p, double z_v) const;
  /// The optimal arcs from (z_p, z_v) to the target under the constant model.
  TimeFuelPlan plan(double z_p, double z_v) const;

  TimeFuelCase synthesis_case() const { return case_; }
  const TimeFuelProblem& problem() const { return problem_; }

  /// The switching curves as z_p = k z_v^2 on the half plane named, in the problem's own frame
  /// (for plots; -inf/+inf where a curve is absent). See the derivation for their meaning.
  struct Curves {
    double final_plus;       ///< u+ arc into the target, z_v <= 0: 1 / (2 gamma+)
    double final_minus;      ///< u- arc into the target, z_v >= 0: 1 / (2 gamma-)
    double coast_start_neg;  ///< z_v < 0: case A delta+/(2 gamma+); B: 1/(2 beta); C: mirror
    double coast_start_pos;  ///< z_v > 0: case A delta-/(2 gamma-); C: 1/(2 beta); B: mirror
    double inner_neg;        ///< z_v < 0, case B only: the u+ -> coast curve Lambda
    double inner_pos;        ///< z_v > 0, case C only: the u- -> coast curve
  };
  Curves curves() const;

 private:
  enum class Region { minus, coast, plus, coast_final };
  /// The region of a state in the canonical frame (drift b >= 0).
  Region region(double p, double v) const;
  double canonical_u(Region r) const;
  void precompute();

  TimeFuelProblem problem_;
  TimeFuelCase case_;
  double sign_;  ///< +1, or -1 when the problem is mirrored (z -> -z, u -> -u) to make b >= 0
  // Canonical frame: drift b_ >= 0, bounds lo_ < 0 < up_.
  double b_, lo_, up_;
  double beta_;                      ///< alpha b_ [rad/s^2]
  double gamma_plus_, gamma_minus_;  ///< alpha (up_ + b_) > 0, alpha (lo_ + b_) < 0 [rad/s^2]
  double k_plus_, k_minus_;          ///< final arcs: 1 / (2 gamma)
  double k_delta_plus_;              ///< case A, v < 0: delta+ / (2 gamma+)
  double k_delta_minus_;             ///< case A, v > 0: delta- / (2 gamma-)
  double k_coast_;                   ///< case B: 1 / (2 beta), the coasting final arc Gamma0
  double k_lambda_;                  ///< case B, v < 0: the curve Lambda (-inf at b = lambda)
  double coast_band_;                ///< relative half-width of Gamma0's coasting band [-]
};

}  // namespace mintime::control
