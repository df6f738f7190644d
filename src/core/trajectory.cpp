#include "mintime/core/trajectory.hpp"

#include <algorithm>
#include <sstream>

#include "mintime/core/error.hpp"
#include "mintime/core/hermite.hpp"

namespace mintime {

Trajectory::Trajectory(int state_dim, int control_dim)
    : state_dim_(state_dim), control_dim_(control_dim) {
  if (state_dim <= 0) throw InvalidArgument("Trajectory: state_dim must be > 0");
  if (control_dim < 0) throw InvalidArgument("Trajectory: control_dim must be >= 0");
}

void Trajectory::reserve(std::size_t nodes) {
  times_.reserve(nodes);
  states_.reserve(nodes * state_dim_);
  rates_.reserve(nodes * state_dim_);
  controls_.reserve(nodes * control_dim_);
}

void Trajectory::append(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& dxdt,
                        const Eigen::Ref<const Eigen::VectorXd>& u) {
  check::finite("Trajectory::append t", t);
  check::size("Trajectory::append x", state_dim_, x.size());
  check::size("Trajectory::append dxdt", state_dim_, dxdt.size());
  check::size("Trajectory::append u", control_dim_, u.size());
  if (!times_.empty() && t < times_.back()) {
    std::ostringstream message;
    message.precision(17);
    message << "Trajectory::append t: expected >= " << times_.back() << ", got " << t;
    throw InvalidArgument(message.str());
  }
  times_.push_back(t);
  states_.insert(states_.end(), x.data(), x.data() + state_dim_);
  rates_.insert(rates_.end(), dxdt.data(), dxdt.data() + state_dim_);
  controls_.insert(controls_.end(), u.data(), u.data() + control_dim_);
}

double Trajectory::initial_time() const {
  if (times_.empty()) throw InvalidArgument("Trajectory: empty");
  return times_.front();
}

double Trajectory::final_time() const {
  if (times_.empty()) throw InvalidArgument("Trajectory: empty");
  return times_.back();
}

Eigen::Map<const Eigen::VectorXd> Trajectory::state_at(std::size_t node) const {
  return {states_.data() + node * state_dim_, state_dim_};
}
Eigen::Map<const Eigen::VectorXd> Trajectory::rate_at(std::size_t node) const {
  return {rates_.data() + node * state_dim_, state_dim_};
}
Eigen::Map<const Eigen::VectorXd> Trajectory::control_at(std::size_t node) const {
  return {controls_.data() + node * control_dim_, control_dim_};
}

void Trajectory::require_inside(double t) const {
  if (times_.empty()) throw InvalidArgument("Trajectory: evaluated while empty");
  if (!(t >= times_.front() && t <= times_.back())) {
    std::ostringstream message;
    message.precision(17);
    message << "Trajectory: t expected in [" << times_.front() << ", " << times_.back() << "], got "
            << t;
    throw InvalidArgument(message.str());
  }
}

std::size_t Trajectory::segment(double t) const {
  require_inside(t);
  if (times_.size() == 1) return 0;
  auto after = std::upper_bound(times_.begin(), times_.end(), t);
  std::size_t i = static_cast<std::size_t>(after - times_.begin());
  // t at or past the final node: use the last segment of non-zero length.
  if (i >= times_.size()) i = times_.size() - 1;
  return i - 1;
}

Eigen::VectorXd Trajectory::state(double t) const {
  const std::size_t i = segment(t);
  if (times_.size() == 1 || times_[i + 1] == times_[i])
    return state_at(std::min(i + 1, size() - 1));
  const HermiteSegment segment{times_[i], times_[i + 1]};
  return segment.value(t, state_at(i), rate_at(i), state_at(i + 1), rate_at(i + 1));
}

Eigen::VectorXd Trajectory::rate(double t) const {
  const std::size_t i = segment(t);
  if (times_.size() == 1 || times_[i + 1] == times_[i]) return rate_at(std::min(i + 1, size() - 1));
  const HermiteSegment segment{times_[i], times_[i + 1]};
  return segment.derivative(t, state_at(i), rate_at(i), state_at(i + 1), rate_at(i + 1));
}

Eigen::VectorXd Trajectory::control(double t) const {
  const std::size_t i = segment(t);
  if (times_.size() == 1 || times_[i + 1] == times_[i])
    return control_at(std::min(i + 1, size() - 1));
  const double w = (t - times_[i]) / (times_[i + 1] - times_[i]);
  return (1.0 - w) * control_at(i) + w * control_at(i + 1);
}

}  // namespace mintime
