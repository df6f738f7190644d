#pragma once

#include <Eigen/Core>
#include <cmath>

#include "mintime/control/closed_loop.hpp"
#include "mintime/control/feedback_law.hpp"
#include "mintime/control/nmtf_controller.hpp"
#include "mintime/models/serial_chain.hpp"

namespace mintime::control {

/// An NmtfController as a sampled-data FeedbackLaw on an arm plant whose output is (q, dq).
/// Every control() call is one sample (it advances the controller's memory of the previous
/// input), so it is meant for control::simulate with sampling_period > 0.
class NmtfFeedback final : public FeedbackLaw {
 public:
  /// `initial_input`: u(-dT), the input before the first sample [N m].
  NmtfFeedback(NmtfController& controller, Eigen::VectorXd initial_input);
  int input_dim() const override { return controller_.dof(); }
  int required_outputs() const override { return 2 * controller_.dof(); }
  void reset() override { controller_.reset(initial_input_); }
  void control(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
               Eigen::Ref<Eigen::VectorXd> u) const override;

 private:
  NmtfController& controller_;
  Eigen::VectorXd initial_input_;
};

struct NmtfSimulationOptions {
  double sampling_period = 1e-3;  ///< dT of the zero-order hold [s] (> 0)
  double duration = 1.0;          ///< simulated time [s]
  /// Settling band as a fraction of each joint's move (2 %): see NmtfRun::settling_time.
  double band = 0.02;
  /// Joints that move less than this are judged with the band of a move this long, so that a
  /// joint that barely moves is not held to a band narrower than the sampling can resolve [rad].
  double band_floor = 0.1;
  ode::IntegratorOptions integrator = default_integrator();
  /// Tolerances 1e-10: the plant is integrated far more accurately than the effects measured.
  static ode::IntegratorOptions default_integrator();
  void validate() const;
};

/// One simulated rest-to-rest move and its metrics.
struct NmtfRun {
  ClosedLoopResult loop;
  Eigen::VectorXd move;  ///< q_target - q_initial [rad]
  /// Largest excursion past the target in the direction of the move, % of |move| (per joint;
  /// NaN for a joint that does not move).
  Eigen::VectorXd overshoot_percent;
  /// Last instant joint i is outside target +- band max(|move_i|, band_floor) [s]; NaN when it has
  /// not settled by the end of the simulation (it is outside the band at the end).
  Eigen::VectorXd joint_settling_time;
  /// First instant joint i is inside its band (on the stored nodes, at least one per sample) [s].
  Eigen::VectorXd joint_arrival_time;
  Eigen::VectorXd fuel;        ///< integral |u_i| dt over the whole run [N m s]
  double settling_time = 0.0;  ///< max over the joints [s] (NaN when any has not settled)
  double fuel_total = 0.0;     ///< sum of fuel [N m s]
  /// integral sum |u_i| dt from 0 to the settling time: the fuel of the move itself, without the
  /// holding and the circling of the target afterwards [N m s] (NaN when not settled).
  double fuel_to_settle = 0.0;
  /// Largest |q_i - q_target_i| / max(|move_i|, band_floor) over the last 10 % of the run [-].
  double final_error = 0.0;
  bool finite = true;  ///< no NaN or infinity anywhere in the trajectory
  long authority_limited_samples = 0;
  bool settled() const { return loop.status == Status::success && std::isfinite(settling_time); }
};

/// Simulates the controller on `plant_chain` (torque inputs, gravity) from rest at q_initial to
/// the controller's target under a zero-order hold. The plant may differ from the controller's
/// model (model error, payload unknown to the controller). u(-dT) = g(q_initial) of the
/// controller's model: the arm was held at rest before the move.
NmtfRun simulate_nmtf(const models::SerialChain& plant_chain, NmtfController& controller,
                      const Eigen::VectorXd& q_initial, const NmtfSimulationOptions& options = {});

}  // namespace mintime::control
