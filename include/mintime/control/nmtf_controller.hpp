#pragma once

#include <Eigen/Core>

#include "mintime/control/time_fuel_switching.hpp"
#include "mintime/models/serial_chain_algorithms.hpp"

namespace mintime::control {

/// Settings of the near-minimum-time-fuel controller (paper 002, section 2).
struct NmtfSettings {
  /// Time weight of the cost integral (lambda + sum |u_i|) dt [N m]; the slowest joint uses it,
  /// the synchronisation lowers it for the others.
  double lambda = 100.0;
  /// Weight of the current state's parameters in the averaged dynamics,
  /// p_bar = eta p(t) + (1 - eta) p(t_f) (eq. 16 and its footnote) [-], in [0, 1].
  double eta = 0.5;
  /// Stretch the faster joints' arrivals to the slowest joint's (docs/reproductions/kim-shin.md).
  bool synchronise = true;
  /// Smallest lambda_i / lambda the synchronisation may use [-], in (0, 1]. When a joint is still
  /// too early at that weight (a drift that helps the move makes the arrival independent of
  /// lambda), its bounds are scaled down as well.
  double min_lambda_fraction = 1e-4;
  /// How far the synchronisation may scale a joint's bounds down, as the fraction of the way
  /// from the scale s_hold that only just holds the drift to 1 that must remain:
  /// s >= s_hold + min_bound_scale (1 - s_hold) [-], in (0, 1]; 1 disables bound scaling.
  double min_bound_scale = 0.5;
  /// Arrival-time evaluations per joint and sample for the synchronisation (warm-started).
  int sync_iterations = 8;
  /// Relative mismatch of predicted arrival times the synchronisation accepts [-].
  double sync_tolerance = 1e-3;
  /// Joints are synchronised only while the slowest predicted arrival is this far away [s]: near
  /// the end the sampled loop circles the target and the predicted times no longer describe a
  /// move (stretching them would only slow the final approach).
  double sync_min_time = 0.02;
  /// Arrival box: a joint within |q_i - q_f,i| <= hold_position [rad] and |dq_i| <= hold_velocity
  /// [rad/s] counts as arrived (the paper runs the NMTF law "until the manipulator reaches the
  /// target point") and gets the input that holds it, [C(q, dq) dq + g(q)]_i of the controller's
  /// model, instead of full-torque corrections of errors the sampling cannot resolve. 0 switches
  /// it off (the bare law, which circles the target in a limit cycle).
  double hold_position = 0.0;
  double hold_velocity = 0.0;
  /// Relative width of the coasting band around Gamma0 (TimeFuelSwitchingLaw) [-].
  double coast_band = 1e-9;
  /// Throws InvalidArgument naming the field (lambda <= 0, eta outside [0, 1], NaN, ...).
  void validate() const;
};

/// Per-joint quantities of the last update (for logs, plots and tests).
struct NmtfJointState {
  double alpha = 0.0;        ///< averaged alpha_bar [rad/s^2 per N m]
  double beta = 0.0;         ///< averaged beta_bar [rad/s^2]
  double lambda = 0.0;       ///< lambda_i after synchronisation [N m]
  double bound_scale = 1.0;  ///< factor on the bounds after synchronisation [-]
  /// Predicted time to the target under (alpha_bar, beta_bar) [s]; NaN without synchronisation.
  double arrival_time = 0.0;
  bool authority_limited = false;  ///< beta_bar had to be pulled inside the bounds' authority
  bool holding = false;            ///< inside the arrival box: the holding input was applied
  TimeFuelCase synthesis_case = TimeFuelCase::a;
};

/// The NMTF feedback controller: every joint i is modelled as q_i'' = alpha_i u_i + beta_i with
///   alpha_i = [D^-1(q)]_ii,   beta_i = sum_{j != i} [D^-1]_ij u_j(k-1) - [D^-1 (C dq + g)]_i
/// (eqs 7-8; the previous sample's inputs stand in for the other joints' couplings), averaged with
/// their values at the target (at rest, held by u = g(q_f)), and driven by the closed-form
/// time-fuel switching law. All workspaces are sized at construction: update() does not allocate.
class NmtfController {
 public:
  /// `model` is the controller's own arm model (it may differ from the plant). Throws
  /// InvalidArgument for wrong sizes, non-finite values, bounds not straddling 0, or bounds that
  /// cannot hold the arm against gravity at the target.
  NmtfController(models::SerialChain model, Eigen::VectorXd u_lower, Eigen::VectorXd u_upper,
                 Eigen::VectorXd q_target, NmtfSettings settings = {});

  int dof() const { return model_.dof(); }
  const NmtfSettings& settings() const { return settings_; }
  const Eigen::VectorXd& q_target() const { return q_target_; }
  const Eigen::VectorXd& u_lower() const { return u_lower_; }
  const Eigen::VectorXd& u_upper() const { return u_upper_; }
  /// alpha_i(t_f), beta_i(t_f) at the target.
  const Eigen::VectorXd& target_alpha() const { return alpha_f_; }
  const Eigen::VectorXd& target_beta() const { return beta_f_; }
  /// g(q) of the controller's model [N m] (allocates; for set-up, not for the loop).
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) const;

  /// Starts a move: `previous_input` stands for u(-dT) [N m] (e.g. g(q0) for an arm held at rest);
  /// the synchronisation starts from lambda.
  void reset(const Eigen::Ref<const Eigen::VectorXd>& previous_input);
  /// One sample: measured q [rad], dq [rad/s] -> u [N m], then u becomes the previous input.
  void update(const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& dq, Eigen::Ref<Eigen::VectorXd> u);

  const NmtfJointState& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  /// Samples since reset() in which some joint's beta_bar was pulled inside the authority.
  long authority_limited_samples() const { return authority_limited_samples_; }

 private:
  struct Stretch {
    double lambda;       ///< [N m]
    double bound_scale;  ///< [-]
  };
  /// The one-parameter family the synchronisation searches, theta in [0, 1).
  Stretch stretch(int i, double theta) const;
  TimeFuelSwitchingLaw law(int i, const Stretch& stretch) const;
  /// theta whose predicted arrival of joint i equals `wanted` [s] (or the closest one found).
  double synchronise(int i, double wanted, double time_at_nominal);

  models::SerialChain model_;
  mutable models::SerialChainData<double> data_;
  Eigen::VectorXd u_lower_, u_upper_, q_target_;
  NmtfSettings settings_;
  Eigen::VectorXd alpha_f_, beta_f_;
  // Workspace, sized once.
  Eigen::VectorXd q_, dq_, zero_, bias_, rhs_, unit_, u_previous_, z_p_, z_v_, time_;
  Eigen::MatrixXd factor_;            ///< Cholesky factor L of D(q)
  Eigen::VectorXd inverse_diagonal_;  ///< diag D(q)^-1
  std::vector<NmtfJointState> joints_;
  std::vector<double> theta_;  ///< warm start of the synchronisation, per joint
  long authority_limited_samples_ = 0;
  bool fresh_ = true;  ///< no update since reset()
};

}  // namespace mintime::control
