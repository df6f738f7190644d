#include "mintime/control/time_fuel_switching.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mintime/core/error.hpp"

namespace mintime::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A state moving with constant acceleration a from (p, v) until it meets the curve p = k w^2.
/// Along the arc p - p0 = (w^2 - v^2) / (2 a), so w^2 (1 - 2 a k) = v^2 - 2 a p; `branch` (+1 or
/// -1) picks the sign of w. Callers only use it where 1 - 2 a k != 0 and the meeting point lies
/// ahead in time (the derivation shows which); rounding is clamped.
struct ArcEnd {
  double p, v, duration;
};

double arc_duration(double p0, double v0, double p1, double v1, double a) {
  // Constant acceleration: p1 - p0 = (v0 + v1) / 2 t = ... and v1 - v0 = a t. Use whichever
  // denominator is better conditioned (a may be 0 on a coast without drift; v0 + v1 may vanish
  // on an arc that turns round).
  double t;
  if (std::abs(v0 + v1) >= std::abs(v1 - v0)) {
    t = v0 + v1 == 0.0 ? 0.0 : 2.0 * (p1 - p0) / (v0 + v1);
  } else {
    t = (v1 - v0) / a;
  }
  return t > 0.0 ? t : 0.0;
}

ArcEnd arc_to_curve(double p, double v, double a, double k, double branch) {
  double w2 = (v * v - 2.0 * a * p) / (1.0 - 2.0 * a * k);
  if (!(w2 > 0.0)) w2 = 0.0;  // rounding, or the curve's vertex (the target) itself
  const double w = branch * std::sqrt(w2);
  const double p1 = std::isinf(k) ? p + (w2 - v * v) / (2.0 * a) : k * w2;
  return {p1, w, arc_duration(p, v, p1, w, a)};
}

void add_arc(TimeFuelPlan& plan, double u, double duration, double lambda) {
  if (!(duration > 0.0)) return;
  plan.arcs[plan.count++] = {u, duration};
  plan.time += duration;
  plan.cost += (lambda + std::abs(u)) * duration;
}

[[noreturn]] void authority_error(const TimeFuelProblem& p) {
  std::ostringstream message;
  message.precision(17);
  message << "TimeFuelProblem.beta [rad/s^2]: expected alpha u- + beta < 0 < alpha u+ + beta "
             "(the bounds must be able to stop and hold the joint at the target against the "
             "drift), got alpha u- + beta = "
          << p.alpha * p.u_lower + p.beta
          << " and alpha u+ + beta = " << p.alpha * p.u_upper + p.beta << " (beta = " << p.beta
          << ", hold input -beta/alpha = " << -p.beta / p.alpha << " N m outside [" << p.u_lower
          << ", " << p.u_upper << "])";
  throw InvalidArgument(message.str());
}

}  // namespace

void TimeFuelProblem::validate() const {
  check::positive("TimeFuelProblem.alpha [rad/s^2 per N m]", alpha);
  check::finite("TimeFuelProblem.beta [rad/s^2]", beta);
  check::finite("TimeFuelProblem.u_lower [N m]", u_lower);
  check::finite("TimeFuelProblem.u_upper [N m]", u_upper);
  if (!(u_lower < 0.0)) {
    std::ostringstream message;
    message.precision(17);
    message << "TimeFuelProblem.u_lower [N m]: expected < 0, got " << u_lower;
    throw InvalidArgument(message.str());
  }
  check::positive("TimeFuelProblem.u_upper [N m]", u_upper);
  check::positive("TimeFuelProblem.lambda [N m]", lambda);
  if (!(alpha * u_lower + beta < 0.0 && alpha * u_upper + beta > 0.0)) authority_error(*this);
}

TimeFuelSwitchingLaw::TimeFuelSwitchingLaw(const TimeFuelProblem& problem, double coast_band)
    : problem_(problem), coast_band_(coast_band) {
  problem_.validate();
  check::non_negative("TimeFuelSwitchingLaw coast_band [-]", coast_band);
  precompute();
}

TimeFuelSwitchingLaw::TimeFuelSwitchingLaw(const TimeFuelProblem& problem, double coast_band,
                                           Unchecked)
    : problem_(problem), coast_band_(coast_band) {
  precompute();
}

void TimeFuelSwitchingLaw::precompute() {
  const double b = problem_.drift_input();
  const double lambda = problem_.lambda;
  const double alpha = problem_.alpha;
  // Mirror symmetry: u*(p, v; b, u-, u+) = -u*(-p, -v; -b, -u+, -u-). Work with b >= 0 only.
  sign_ = b >= 0.0 ? 1.0 : -1.0;
  b_ = std::abs(b);
  up_ = sign_ > 0.0 ? problem_.u_upper : -problem_.u_lower;
  lo_ = sign_ > 0.0 ? problem_.u_lower : -problem_.u_upper;
  beta_ = alpha * b_;
  gamma_plus_ = alpha * (up_ + b_);
  gamma_minus_ = alpha * (lo_ + b_);
  k_plus_ = 1.0 / (2.0 * gamma_plus_);
  k_minus_ = 1.0 / (2.0 * gamma_minus_);
  k_delta_plus_ = k_delta_minus_ = k_coast_ = k_lambda_ = kInf;
  if (lambda > b_) {
    case_ = TimeFuelCase::a;
    const double delta_plus = 1.0 + 4.0 * lambda * up_ / ((lambda + b_) * (lambda + b_));
    const double delta_minus = 1.0 - 4.0 * lambda * lo_ / ((lambda - b_) * (lambda - b_));
    k_delta_plus_ = delta_plus * k_plus_;
    k_delta_minus_ = delta_minus * k_minus_;
  } else {
    case_ = sign_ > 0.0 ? TimeFuelCase::b : TimeFuelCase::c;
    k_coast_ = 1.0 / (2.0 * beta_);
    if (lambda < b_) {
      const double kappa = (b_ + lambda) / (b_ - lambda);
      k_lambda_ = kappa * kappa * k_minus_ - (kappa * kappa - 1.0) * k_coast_;
    } else {
      k_lambda_ = -kInf;  // b = lambda: the coasting region below Lambda is empty
    }
  }
}

TimeFuelSwitchingLaw::Region TimeFuelSwitchingLaw::region(double p, double v) const {
  const double v2 = v * v;
  if (case_ == TimeFuelCase::a) {
    if (v < 0.0) {
      if (p >= k_delta_plus_ * v2) return Region::minus;
      if (p > k_plus_ * v2) return Region::coast;
      return Region::plus;
    }
    if (p >= k_minus_ * v2) return Region::minus;
    if (p > k_delta_minus_ * v2) return Region::coast;
    return Region::plus;
  }
  // Case B in the canonical frame (case C is its mirror image).
  if (v >= 0.0) return p >= k_minus_ * v2 ? Region::minus : Region::coast;
  const double on_coast = k_coast_ * v2;
  if (std::abs(p - on_coast) <= coast_band_ * on_coast) return Region::coast_final;
  if (p > on_coast) return Region::minus;
  if (p >= k_lambda_ * v2) return Region::plus;
  return Region::coast;
}

double TimeFuelSwitchingLaw::canonical_u(Region r) const {
  switch (r) {
    case Region::minus:
      return lo_;
    case Region::plus:
      return up_;
    case Region::coast:
    case Region::coast_final:
      break;
  }
  return 0.0;
}

double TimeFuelSwitchingLaw::control(double z_p, double z_v) const {
  if (z_p == 0.0 && z_v == 0.0) return -problem_.beta / problem_.alpha;
  return sign_ * canonical_u(region(sign_ * z_p, sign_ * z_v));
}

TimeFuelPlan TimeFuelSwitchingLaw::plan(double z_p, double z_v) const {
  TimeFuelPlan out;
  const double p = sign_ * z_p, v = sign_ * z_v, lambda = problem_.lambda;
  if (p == 0.0 && v == 0.0) return out;
  const auto arc = [&](double u_canonical, double duration) {
    add_arc(out, sign_ * u_canonical, duration, lambda);
  };
  const Region r = region(p, v);
  if (case_ == TimeFuelCase::a) {
    if (r == Region::minus) {
      // u- to delta+ Gamma+ (v < 0), coast to Gamma+, u+ into the target.
      const ArcEnd e1 = arc_to_curve(p, v, gamma_minus_, k_delta_plus_, -1.0);
      const ArcEnd e2 = arc_to_curve(e1.p, e1.v, beta_, k_plus_, -1.0);
      arc(lo_, e1.duration);
      arc(0.0, e2.duration);
      arc(up_, -e2.v / gamma_plus_);
    } else if (r == Region::plus) {
      // u+ to delta- Gamma- (v > 0), coast to Gamma-, u- into the target.
      const ArcEnd e1 = arc_to_curve(p, v, gamma_plus_, k_delta_minus_, 1.0);
      const ArcEnd e2 = arc_to_curve(e1.p, e1.v, beta_, k_minus_, 1.0);
      arc(up_, e1.duration);
      arc(0.0, e2.duration);
      arc(lo_, -e2.v / gamma_minus_);
    } else if (v < 0.0) {
      const ArcEnd e = arc_to_curve(p, v, beta_, k_plus_, -1.0);
      arc(0.0, e.duration);
      arc(up_, -e.v / gamma_plus_);
    } else {
      const ArcEnd e = arc_to_curve(p, v, beta_, k_minus_, 1.0);
      arc(0.0, e.duration);
      arc(lo_, -e.v / gamma_minus_);
    }
    return out;
  }
  switch (r) {
    case Region::minus: {
      // u- to the coasting final arc Gamma0 (v < 0), then coast into the target.
      const ArcEnd e = arc_to_curve(p, v, gamma_minus_, k_coast_, -1.0);
      arc(lo_, e.duration);
      arc(0.0, -e.v / beta_);
      break;
    }
    case Region::coast_final:
      arc(0.0, -v / beta_);
      break;
    case Region::plus:
      if (p > k_plus_ * v * v) {
        // Between Gamma+ and Gamma0: u+ up to Gamma0, then coast into the target.
        const ArcEnd e = arc_to_curve(p, v, gamma_plus_, k_coast_, -1.0);
        arc(up_, e.duration);
        arc(0.0, -e.v / beta_);
      } else {
        // Between Lambda and Gamma+: u+ to Lambda, coast past the target to Gamma-, u-.
        const ArcEnd e1 = arc_to_curve(p, v, gamma_plus_, k_lambda_, -1.0);
        const ArcEnd e2 = arc_to_curve(e1.p, e1.v, beta_, k_minus_, 1.0);
        arc(up_, e1.duration);
        arc(0.0, e2.duration);
        arc(lo_, -e2.v / gamma_minus_);
      }
      break;
    case Region::coast: {
      const ArcEnd e = arc_to_curve(p, v, beta_, k_minus_, 1.0);
      arc(0.0, e.duration);
      arc(lo_, -e.v / gamma_minus_);
      break;
    }
  }
  return out;
}

TimeFuelSwitchingLaw::Curves TimeFuelSwitchingLaw::curves() const {
  // Canonical curves, (v < 0 half, v > 0 half).
  const bool a = case_ == TimeFuelCase::a;
  Curves c{k_plus_,
           k_minus_,
           a ? k_delta_plus_ : k_coast_,
           a ? k_delta_minus_ : -kInf,
           a ? kInf : k_lambda_,
           kInf};
  if (sign_ > 0.0) return c;
  // Mirrored: p = k v^2 in the canonical frame is p = -k v^2 on the other half plane.
  return {-c.final_minus,     -c.final_plus, -c.coast_start_pos,
          -c.coast_start_neg, -c.inner_pos,  -c.inner_neg};
}

}  // namespace mintime::control
