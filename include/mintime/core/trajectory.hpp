#pragma once

#include <Eigen/Core>
#include <vector>

namespace mintime {

/// A time history of states x(t) [state units], their rates dx/dt and controls u(t), with dense
/// output between the stored nodes.
///
/// States are interpolated by cubic Hermite polynomials built from x and dx/dt at the two ends of
/// each segment (fourth-order accurate, the order of the Dormand-Prince dense output that fills the
/// nodes); controls are interpolated linearly. Two nodes may share a time: that marks a jump (a
/// switch of the control or a new sample of a zero-order hold), and evaluation at that instant
/// returns the value after the jump.
class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(int state_dim, int control_dim);

  /// Appends a node. `t` must not precede the last node's time; sizes must match the dimensions.
  void append(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& dxdt,
              const Eigen::Ref<const Eigen::VectorXd>& u);
  void reserve(std::size_t nodes);

  int state_dim() const { return state_dim_; }
  int control_dim() const { return control_dim_; }
  std::size_t size() const { return times_.size(); }
  bool empty() const { return times_.empty(); }
  double initial_time() const;
  double final_time() const;

  const std::vector<double>& times() const { return times_; }
  double time(std::size_t node) const { return times_.at(node); }
  Eigen::Map<const Eigen::VectorXd> state_at(std::size_t node) const;
  Eigen::Map<const Eigen::VectorXd> rate_at(std::size_t node) const;
  Eigen::Map<const Eigen::VectorXd> control_at(std::size_t node) const;

  /// Dense output; t must lie in [initial_time(), final_time()].
  Eigen::VectorXd state(double t) const;
  Eigen::VectorXd rate(double t) const;
  Eigen::VectorXd control(double t) const;

  /// Index i of the segment [t_i, t_{i+1}] used at time t (the last one when t hits a jump).
  std::size_t segment(double t) const;

 private:
  void require_inside(double t) const;

  int state_dim_ = 0;
  int control_dim_ = 0;
  std::vector<double> times_;
  std::vector<double> states_;
  std::vector<double> rates_;
  std::vector<double> controls_;
};

}  // namespace mintime
