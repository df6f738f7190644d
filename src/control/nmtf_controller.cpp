#include "mintime/control/nmtf_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "mintime/core/error.hpp"
#include "mintime/core/illinois.hpp"

namespace mintime::control {
namespace {

/// Margin kept between the averaged drift (as an input, -beta/alpha) and the bounds when the
/// authority has to be enforced, as a fraction of u+ - u- [-].
constexpr double kAuthorityMargin = 1e-3;
/// Largest stretch parameter tried (theta = 1 is the authority limit itself) [-].
constexpr double kMaxTheta = 0.999;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

void NmtfSettings::validate() const {
  check::positive("NmtfSettings.lambda [N m]", lambda);
  check::finite("NmtfSettings.eta [-]", eta);
  if (!(eta >= 0.0 && eta <= 1.0)) {
    std::ostringstream message;
    message << "NmtfSettings.eta [-]: expected in [0, 1], got " << eta;
    throw InvalidArgument(message.str());
  }
  check::positive("NmtfSettings.min_lambda_fraction [-]", min_lambda_fraction);
  if (!(min_lambda_fraction <= 1.0)) {
    std::ostringstream message;
    message << "NmtfSettings.min_lambda_fraction [-]: expected in (0, 1], got "
            << min_lambda_fraction;
    throw InvalidArgument(message.str());
  }
  if (sync_iterations < 1)
    throw InvalidArgument("NmtfSettings.sync_iterations: expected >= 1, got " +
                          std::to_string(sync_iterations));
  check::positive("NmtfSettings.sync_tolerance [-]", sync_tolerance);
  check::positive("NmtfSettings.min_bound_scale [-]", min_bound_scale);
  if (!(min_bound_scale <= 1.0))
    throw InvalidArgument("NmtfSettings.min_bound_scale [-]: expected in (0, 1], got " +
                          std::to_string(min_bound_scale));
  check::non_negative("NmtfSettings.coast_band [-]", coast_band);
  check::non_negative("NmtfSettings.sync_min_time [s]", sync_min_time);
  check::non_negative("NmtfSettings.hold_position [rad]", hold_position);
  check::non_negative("NmtfSettings.hold_velocity [rad/s]", hold_velocity);
}

NmtfController::NmtfController(models::SerialChain model, Eigen::VectorXd u_lower,
                               Eigen::VectorXd u_upper, Eigen::VectorXd q_target,
                               NmtfSettings settings)
    : model_(std::move(model)),
      data_(model_),
      u_lower_(std::move(u_lower)),
      u_upper_(std::move(u_upper)),
      q_target_(std::move(q_target)),
      settings_(settings) {
  settings_.validate();
  const int n = model_.dof();
  check::size("NmtfController u_lower", n, u_lower_.size());
  check::size("NmtfController u_upper", n, u_upper_.size());
  check::size("NmtfController q_target", n, q_target_.size());
  for (int i = 0; i < n; ++i) {
    // Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "[" + to_string(i).
    std::string j = "[";
    j += std::to_string(i);
    j += "]";
    check::finite("NmtfController q_target" + j + " [rad]", q_target_[i]);
    check::ordered("NmtfController bounds" + j + " [N m]", u_lower_[i], u_upper_[i]);
    if (!(u_lower_[i] < 0.0 && u_upper_[i] > 0.0)) {
      std::ostringstream message;
      message << "NmtfController bounds" << j << " [N m]: expected u_lower < 0 < u_upper, got ["
              << u_lower_[i] << ", " << u_upper_[i] << "]";
      throw InvalidArgument(message.str());
    }
  }
  q_.resize(n);
  dq_.resize(n);
  zero_ = Eigen::VectorXd::Zero(n);
  bias_.resize(n);
  rhs_.resize(n);
  unit_.resize(n);
  u_previous_.resize(n);
  z_p_.resize(n);
  z_v_.resize(n);
  time_.resize(n);
  factor_ = Eigen::MatrixXd::Zero(n, n);
  inverse_diagonal_.resize(n);
  joints_.resize(static_cast<std::size_t>(n));
  theta_.assign(static_cast<std::size_t>(n), 0.0);

  // The target at rest, held by u = g(q_f): alpha_f = [D^-1]_ii and, since D^-1 (u_f - g) = 0,
  // beta_f = -alpha_f g_i(q_f). The bounds must be able to hold it.
  const Eigen::VectorXd g = gravity(q_target_);
  const Eigen::MatrixXd M = models::mass_matrix(model_, data_, q_target_);
  const Eigen::MatrixXd inverse = M.inverse();
  alpha_f_.resize(n);
  beta_f_.resize(n);
  for (int i = 0; i < n; ++i) {
    alpha_f_[i] = inverse(i, i);
    beta_f_[i] = -alpha_f_[i] * g[i];
    if (!(g[i] > u_lower_[i] && g[i] < u_upper_[i])) {
      std::ostringstream message;
      message.precision(10);
      message << "NmtfController bounds[" << i << "] [N m]: cannot hold the arm against gravity at "
              << "the target: joint " << i << " needs g = " << g[i]
              << " N m strictly inside the bounds, got [" << u_lower_[i] << ", " << u_upper_[i]
              << "]";
      throw InvalidArgument(message.str());
    }
  }
  reset(g);
}

Eigen::VectorXd NmtfController::gravity(const Eigen::VectorXd& q) const {
  check::size("NmtfController::gravity q", dof(), q.size());
  return models::gravity_torques(model_, data_, q);
}

void NmtfController::reset(const Eigen::Ref<const Eigen::VectorXd>& previous_input) {
  check::size("NmtfController::reset previous_input", dof(), previous_input.size());
  for (int i = 0; i < dof(); ++i)
    check::finite("NmtfController::reset previous_input", previous_input[i]);
  u_previous_ = previous_input;
  std::fill(theta_.begin(), theta_.end(), 0.0);
  authority_limited_samples_ = 0;
  fresh_ = true;
}

NmtfController::Stretch NmtfController::stretch(int i, double theta) const {
  // theta in [0, 1/2]: lambda_i from lambda down to min_fraction lambda (geometrically), bounds as
  // given; theta in [1/2, 1]: lambda_i at the floor, bounds scaled by s from 1 down towards the
  // smallest scale that still holds the drift (where the predicted arrival goes to infinity).
  const NmtfJointState& j = joints_[static_cast<std::size_t>(i)];
  const double floor = std::log(settings_.min_lambda_fraction);
  if (theta <= 0.5) return {settings_.lambda * std::exp(2.0 * theta * floor), 1.0};
  const double b = j.beta / j.alpha;
  const double s_hold = std::max({0.0, b / -u_lower_[i], -b / u_upper_[i]});
  const double s_min = s_hold + settings_.min_bound_scale * (1.0 - s_hold);
  return {settings_.lambda * settings_.min_lambda_fraction,
          1.0 - (2.0 * theta - 1.0) * (1.0 - s_min)};
}

TimeFuelSwitchingLaw NmtfController::law(int i, const Stretch& st) const {
  const NmtfJointState& s = joints_[static_cast<std::size_t>(i)];
  // Valid by construction: alpha > 0 (a positive definite mass matrix), the drift pulled inside
  // the (scaled) bounds' authority, lambda > 0: no need to validate inside the loop.
  return TimeFuelSwitchingLaw(
      {s.alpha, s.beta, st.bound_scale * u_lower_[i], st.bound_scale * u_upper_[i], st.lambda},
      settings_.coast_band, TimeFuelSwitchingLaw::Unchecked{});
}

double NmtfController::synchronise(int i, double wanted, double time_at_nominal) {
  // T_i(theta) = wanted on theta in [0, 1): T_i grows with theta (less weight on time, then less
  // authority) and tends to infinity at theta = 1; it may jump where the synthesis changes case.
  // From the previous sample's theta (whose answer changes little from one sample to the next) a
  // bracket is grown geometrically towards the root, then narrowed by regula falsi (Illinois).
  const double tolerance = settings_.sync_tolerance * wanted;
  // The first sample of a move has no warm start: it may take the iterations of a cold solve.
  const int budget = fresh_ ? std::max(settings_.sync_iterations, 60) : settings_.sync_iterations;
  const auto f = [&](double theta) {
    return law(i, stretch(i, theta)).plan(z_p_[i], z_v_[i]).time - wanted;
  };
  double a = std::clamp(theta_[static_cast<std::size_t>(i)], 0.0, kMaxTheta);
  double fa = a == 0.0 ? time_at_nominal - wanted : f(a);
  int evaluations = a == 0.0 ? 0 : 1;
  double best = a, best_f = std::abs(fa);
  if (best_f <= tolerance) return a;
  // Grow [a, b] until f changes sign (f < 0: too early, go up; f > 0: too late, go down).
  const double direction = fa < 0.0 ? 1.0 : -1.0;
  double step = 1e-3, b = a, fb = fa;
  while (evaluations < budget) {
    b = std::clamp(a + direction * step, 0.0, kMaxTheta);
    if (b == a) return best;  // at an end of the family: as close as this joint can get
    fb = b == 0.0 ? time_at_nominal - wanted : f(b);
    ++evaluations;
    if (std::abs(fb) < best_f) {
      best = b;
      best_f = std::abs(fb);
    }
    if (best_f <= tolerance) return best;
    if ((fb > 0.0) != (fa > 0.0)) break;
    a = b;
    fa = fb;
    step *= 8.0;
  }
  // Illinois inside the bracket; a bracket narrower than 1e-9 holds a jump, not a root.
  IllinoisBracket bracket{a, b, fa, fb};
  while (evaluations < budget && std::abs(bracket.b - bracket.a) > 1e-9) {
    const double m = bracket.next();
    const double fm = f(m);
    ++evaluations;
    if (std::abs(fm) < best_f) {
      best = m;
      best_f = std::abs(fm);
    }
    if (best_f <= tolerance) break;
    bracket.narrow(m, fm);
  }
  return best;
}

void NmtfController::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& dq,
                            Eigen::Ref<Eigen::VectorXd> u) {
  const int n = dof();
  q_ = q;
  dq_ = dq;
  // D(q), and C(q, dq) dq + g(q) from one Newton-Euler pass with zero acceleration.
  models::update_kinematics(model_, data_, q_);
  models::detail::newton_euler_pass(model_, data_, dq_, zero_, true);
  bias_ = data_.tau;
  models::detail::composite_rigid_body_pass(model_, data_);
  // D = L L'. diag(D^-1)_i = |L^-1 e_i|^2 (one forward substitution per joint) and
  // rhs = D^-1 (u(k-1) - C dq - g), the acceleration the previous inputs would give now.
  const Eigen::MatrixXd& D = data_.M;
  for (int j = 0; j < n; ++j) {
    double d = D(j, j);
    for (int k = 0; k < j; ++k) d -= factor_(j, k) * factor_(j, k);
    if (!(d > 0.0)) {  // not a physical model state: hold the last input
      u = u_previous_;
      return;
    }
    factor_(j, j) = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double x = D(i, j);
      for (int k = 0; k < j; ++k) x -= factor_(i, k) * factor_(j, k);
      factor_(i, j) = x / factor_(j, j);
    }
  }
  for (int j = 0; j < n; ++j) {
    // y = L^-1 e_j has zeros above j.
    double sum = 0.0;
    for (int i = j; i < n; ++i) {
      double y = i == j ? 1.0 : 0.0;
      for (int k = j; k < i; ++k) y -= factor_(i, k) * unit_[k];
      unit_[i] = y / factor_(i, i);
      sum += unit_[i] * unit_[i];
    }
    inverse_diagonal_[j] = sum;
  }
  rhs_ = u_previous_ - bias_;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) rhs_[i] -= factor_(i, k) * rhs_[k];
    rhs_[i] /= factor_(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) rhs_[i] -= factor_(k, i) * rhs_[k];
    rhs_[i] /= factor_(i, i);
  }

  const double eta = settings_.eta;
  bool limited = false;
  double slowest = 0.0;
  for (int i = 0; i < n; ++i) {
    NmtfJointState& s = joints_[static_cast<std::size_t>(i)];
    const double alpha = inverse_diagonal_[i];
    const double beta = rhs_[i] - alpha * u_previous_[i];
    s.alpha = eta * alpha + (1.0 - eta) * alpha_f_[i];
    s.beta = eta * beta + (1.0 - eta) * beta_f_[i];
    // The law needs alpha u- + beta < 0 < alpha u+ + beta. At the target this holds (checked at
    // construction); on the way large couplings can break it for a sample: then the drift is
    // pulled just inside the bounds (the joint does its best against it).
    const double margin = kAuthorityMargin * (u_upper_[i] - u_lower_[i]);
    const double b = s.beta / s.alpha;
    const double b_clamped = std::clamp(b, -u_upper_[i] + margin, -u_lower_[i] - margin);
    s.authority_limited = b_clamped != b;
    if (s.authority_limited) {
      s.beta = s.alpha * b_clamped;
      limited = true;
    }
    z_p_[i] = q_[i] - q_target_[i];
    z_v_[i] = dq_[i];
    s.lambda = settings_.lambda;
    s.bound_scale = 1.0;
    const TimeFuelSwitchingLaw nominal = law(i, {s.lambda, 1.0});
    // The predicted arrival only serves the synchronisation (and the diagnostics it fills).
    time_[i] = settings_.synchronise ? nominal.plan(z_p_[i], z_v_[i]).time : kNaN;
    u[i] = nominal.control(z_p_[i], z_v_[i]);
    s.synthesis_case = nominal.synthesis_case();
    s.arrival_time = time_[i];
    slowest = std::max(slowest, time_[i]);
  }
  if (limited) ++authority_limited_samples_;

  for (int i = 0; i < n; ++i) {
    NmtfJointState& s = joints_[static_cast<std::size_t>(i)];
    if (settings_.synchronise && slowest >= settings_.sync_min_time &&
        time_[i] < slowest * (1.0 - settings_.sync_tolerance)) {
      const double theta = synchronise(i, slowest, time_[i]);
      theta_[static_cast<std::size_t>(i)] = theta;
      const Stretch st = stretch(i, theta);
      s.lambda = st.lambda;
      s.bound_scale = st.bound_scale;
      const TimeFuelSwitchingLaw stretched = law(i, st);
      s.arrival_time = stretched.plan(z_p_[i], z_v_[i]).time;
      s.synthesis_case = stretched.synthesis_case();
      u[i] = stretched.control(z_p_[i], z_v_[i]);
    } else {
      theta_[static_cast<std::size_t>(i)] = 0.0;
    }
    s.holding = std::abs(z_p_[i]) <= settings_.hold_position &&
                std::abs(z_v_[i]) <= settings_.hold_velocity;
    if (s.holding) u[i] = std::clamp(bias_[i], u_lower_[i], u_upper_[i]);
  }
  u_previous_ = u;
  fresh_ = false;
}

}  // namespace mintime::control
