#include "mintime/bvp/arclength_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "mintime/core/error.hpp"

namespace mintime::bvp {

namespace {

/// The family with its missing last boundary row written as cb' y(b) + cp' p - c0.
BvpProblem with_linear_row(const BvpProblem& family, Eigen::VectorXd cb, Eigen::VectorXd cp,
                           double c0) {
  BvpProblem P = family;
  const int last = family.state_dim + family.parameter_dim - 1;
  P.boundary = [bc = family.boundary, cb, cp, c0, last](ConstVectorRef ya, ConstVectorRef yb,
                                                        ConstVectorRef p,
                                                        Eigen::Ref<Eigen::VectorXd> r) {
    bc(ya, yb, p, r.head(last));
    r[last] = cb.dot(yb) + cp.dot(p) - c0;
  };
  P.boundary_jacobian = [jac = family.boundary_jacobian, cb, cp, last](
                            ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef p,
                            Eigen::Ref<Eigen::MatrixXd> A, Eigen::Ref<Eigen::MatrixXd> B,
                            Eigen::Ref<Eigen::MatrixXd> Bp) {
    jac(ya, yb, p, A.topRows(last), B.topRows(last), Bp.topRows(last));
    A.row(last).setZero();
    B.row(last) = cb.transpose();
    Bp.row(last) = cp.transpose();
  };
  return P;
}

/// A point of the branch in the coordinates of the arclength: (y(b), p).
Eigen::VectorXd end_point(const BvpSolution& s) {
  Eigen::VectorXd z(s.y.rows() + s.p.size());
  z << s.y.col(s.y.cols() - 1), s.p;
  return z;
}

bool solved(const BvpSolution& s) {
  return s.status == Status::success && s.y.allFinite() && s.p.allFinite();
}

}  // namespace

BvpSolution along_secant(const BvpSolution& from, const BvpSolution& to, double r) {
  BvpSolution out = to;
  const Trajectory cubic = from.trajectory();
  for (std::size_t i = 0; i < to.mesh.size(); ++i)
    out.y.col(i) = to.y.col(i) + r * (to.y.col(i) - cubic.state(to.mesh[i]));
  out.p = to.p + r * (to.p - from.p);
  return out;
}

BvpProblem family_member(const BvpProblem& family, double s) {
  family.validate();
  if (family.parameter_dim < 1)
    throw InvalidArgument("family_member: the family needs s as its last parameter");
  check::finite("family_member s", s);
  Eigen::VectorXd cp = Eigen::VectorXd::Zero(family.parameter_dim);
  cp[family.parameter_dim - 1] = 1.0;
  return with_linear_row(family, Eigen::VectorXd::Zero(family.state_dim), std::move(cp), s);
}

ArclengthResult continue_by_arclength(const BvpProblem& family, const BvpSolution& before,
                                      const BvpSolution& now, const ArclengthOptions& options,
                                      const CollocationOptions& collocation,
                                      const ArclengthObserver& observe) {
  family.validate();
  const int n = family.state_dim, k = family.parameter_dim;
  if (k < 1)
    throw InvalidArgument("continue_by_arclength: the family needs s as its last parameter");
  for (const BvpSolution* s : {&before, &now})
    if (s->y.rows() != n || s->p.size() != k || s->mesh.size() < 2 || s->yp.cols() != s->y.cols() ||
        s->y.cols() != static_cast<Eigen::Index>(s->mesh.size()))
      throw InvalidArgument(
          "continue_by_arclength: expected two solutions of the family, with their rates");
  if (before.mesh.front() != now.mesh.front() || before.mesh.back() != now.mesh.back())
    throw InvalidArgument("continue_by_arclength: expected two solutions on the same [a, b]");
  check::finite("ArclengthOptions.target", options.target);
  if (std::isnan(options.lowest) || std::isnan(options.highest) ||
      !(options.lowest < options.highest))
    throw InvalidArgument("ArclengthOptions: expected lowest < highest");
  if (!(options.max_growth >= 1.0) || !(options.smallest_ratio > 0.0) ||
      !(options.smallest_ratio < 1.0) || options.max_steps < 1)
    throw InvalidArgument(
        "ArclengthOptions: expected max_growth >= 1, smallest_ratio in (0, 1), max_steps >= 1");

  ArclengthResult out;
  BvpSolution last = before, current = now;
  const auto s_of = [k](const BvpSolution& s) { return s.p[k - 1]; };
  // Each coordinate relative to its size where that is above 1, absolute below: costates of
  // hundreds and a parameter s in [0, 1] weigh alike.
  const auto scale = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.cwiseAbs().cwiseMax(b.cwiseAbs()).cwiseMax(1.0).cwiseInverse().eval();
  };
  const auto fail = [&](std::string why) {
    out.solution = current;
    out.s = s_of(current);
    out.message = std::move(why);
    return out;
  };
  const auto secant_length = [&](const BvpSolution& a, const BvpSolution& b) {
    const Eigen::VectorXd za = end_point(a), zb = end_point(b);
    return scale(za, zb).cwiseProduct(zb - za).norm();
  };
  const double first = secant_length(last, current);
  if (!(first > 0.0) || !std::isfinite(first))
    return fail("the two solutions that start the arclength continuation coincide");
  // Each solve's options, set from the mesh it starts on.
  const auto options_from = [&](std::size_t nodes) {
    CollocationOptions c = collocation;
    if (options.per_step) options.per_step(nodes, c);
    return c;
  };
  double length = first;
  bool succeeded_last = false;
  std::string last_failure;
  while (out.steps < options.max_steps) {
    const Eigen::VectorXd z_last = end_point(last), z_now = end_point(current);
    const Eigen::VectorXd D = scale(z_last, z_now);
    const Eigen::VectorXd secant = D.cwiseProduct(z_now - z_last);
    const double secant_norm = secant.norm();
    // tau' D (z - z_now) = length along the unit secant tau in the scaled coordinates.
    const Eigen::VectorXd c = D.cwiseProduct(secant / secant_norm);
    const BvpProblem step = with_linear_row(family, c.head(n), c.tail(k), c.dot(z_now) + length);
    const BvpSolution guess = along_secant(last, current, length / secant_norm);
    BvpSolution next =
        solve_bvp(step, guess.mesh, guess.y, guess.p, options_from(current.mesh.size()));
    ++out.steps;
    const bool ok = solved(next);
    if (observe) observe(next, ok ? s_of(next) : std::numeric_limits<double>::quiet_NaN(), false);
    if (!ok) {
      succeeded_last = false;
      last_failure = next.message;
      length *= 0.5;
      if (length < options.smallest_ratio * first) {
        std::ostringstream why;
        why.precision(4);
        why << "the arclength step shrank below " << options.smallest_ratio
            << " of the first at s = " << s_of(current) << ": " << last_failure;
        return fail(why.str());
      }
      continue;
    }
    const double s_before = s_of(last), s_now = s_of(current), s_next = s_of(next);
    if ((s_now - s_before) * (s_next - s_now) < 0.0) ++out.turns;
    const bool crossed =
        (s_now - options.target) * (s_next - options.target) <= 0.0 && s_next != s_now;
    if (crossed) {
      // The branch crosses the target between `current` and `next`: the member there, from the
      // branch interpolated linearly in s, else from the nearer end.
      const BvpProblem member = family_member(family, options.target);
      const double r = (options.target - s_now) / (s_next - s_now);
      for (const BvpSolution& from : {along_secant(current, next, r - 1.0),
                                      r >= 0.5 ? next : current, r >= 0.5 ? current : next}) {
        BvpSolution at =
            solve_bvp(member, from.mesh, from.y, from.p, options_from(from.mesh.size()));
        ++out.steps;
        const bool hit = solved(at);
        if (observe) observe(at, options.target, true);
        if (hit) {
          out.reached = true;
          out.solution = std::move(at);
          out.s = options.target;
          return out;
        }
        last_failure = at.message;
      }
    }
    last = std::move(current);
    current = std::move(next);
    if (crossed)
      return fail("the branch crosses s = " + std::to_string(options.target) +
                  " but the member there failed: " + last_failure);
    if (s_next < options.lowest || s_next > options.highest) {
      std::ostringstream why;
      why.precision(4);
      why << "the branch left [" << options.lowest << ", " << options.highest
          << "] at s = " << s_next << " after " << out.turns << " fold"
          << (out.turns == 1 ? "" : "s");
      return fail(why.str());
    }
    // Doubled after two successes in a row (after one, a step that just failed at twice this
    // length would be tried again), up to max_growth times the first.
    if (succeeded_last) length = std::min(2.0 * length, options.max_growth * first);
    succeeded_last = true;
  }
  std::ostringstream why;
  why.precision(4);
  why << options.max_steps << " arclength steps used, at s = " << s_of(current) << " after "
      << out.turns << " fold" << (out.turns == 1 ? "" : "s");
  return fail(why.str());
}

}  // namespace mintime::bvp
