// The closed-form time-fuel switching law against an independent numerical optimum: the law is
// simulated as a black box (exact parabolic arcs, switches located by bisection on the law's own
// output) and compared with a nonlinear programme over the durations of every three- and four-arc
// sequence of the levels {u-, 0, u+} (SLSQP from several starts). Neither side uses the other's
// formulas.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlopt.hpp>
#include <random>
#include <vector>

#include "mintime/control/time_fuel_switching.hpp"
#include "mintime/core/error.hpp"

namespace mintime::control {
namespace {

constexpr unsigned kSeed = 20240613;

struct Outcome {
  bool arrived = false;
  double time = 0.0;
  double cost = 0.0;
  int arcs = 0;
};

/// Characteristic length and time of a problem and initial state (for tolerances and steps).
struct Scales {
  double length, time;
};
Scales scales(const TimeFuelProblem& pr, double p0, double v0) {
  const double g = std::min(pr.alpha * pr.u_upper + pr.beta, -(pr.alpha * pr.u_lower + pr.beta));
  const double length = std::abs(p0) + v0 * v0 / g;
  return {length, std::sqrt(length / g) + std::abs(v0) / g};
}

/// Runs the law from (p0, v0): constant-input arcs propagated exactly; a change of the law's
/// output along an arc is located by bisection; the run ends when the current arc passes through
/// the target.
Outcome simulate_law(const TimeFuelSwitchingLaw& law, double p0, double v0) {
  const TimeFuelProblem& pr = law.problem();
  const Scales s = scales(pr, p0, v0);
  const double tol = 1e-8 * s.length;
  const double h = s.time / 2000.0;
  double p = p0, v = v0;
  Outcome out;
  for (int arc = 0; arc < 400; ++arc) {
    const double u = law.control(p, v);
    const double a = pr.alpha * u + pr.beta;
    ++out.arcs;
    if (a != 0.0) {
      const double t_stop = -v / a;
      if (t_stop >= 0.0) {
        const double p_stop = p + v * t_stop + 0.5 * a * t_stop * t_stop;
        if (std::abs(p_stop) <= tol) {
          out.arrived = true;
          out.time += t_stop;
          out.cost += (pr.lambda + std::abs(u)) * t_stop;
          return out;
        }
      }
    }
    const auto at = [&](double t, double& pt, double& vt) {
      pt = p + v * t + 0.5 * a * t * t;
      vt = v + a * t;
    };
    // March until the law's output changes, then bisect the last step.
    double t0 = 0.0, t1 = h, pt, vt;
    for (int k = 0;; ++k) {
      at(t1, pt, vt);
      if (law.control(pt, vt) != u) break;
      t0 = t1;
      t1 += h;
      if (k > 2'000'000) return out;  // never switches: diverged
    }
    for (int i = 0; i < 200 && t1 - t0 > 1e-15 * (1.0 + t1); ++i) {
      const double tm = 0.5 * (t0 + t1);
      at(tm, pt, vt);
      (law.control(pt, vt) == u ? t0 : t1) = tm;
    }
    at(t1, pt, vt);
    out.time += t1;
    out.cost += (pr.lambda + std::abs(u)) * t1;
    p = pt;
    v = vt;
  }
  return out;
}

/// The best cost over arc sequences of {u-, 0, u+} (3 and 4 arcs, no level repeated in a row),
/// durations found by SLSQP with the end conditions as equality constraints.
struct NlpOptimum {
  double cost = std::numeric_limits<double>::infinity();
  double time = 0.0;
  std::vector<double> levels, durations;
};

struct SequenceData {
  const TimeFuelProblem* pr;
  std::vector<double> accel, weight;  // per arc: alpha u + beta, lambda + |u|
  double p0, v0, length, speed;
};

double end_velocity(unsigned n, const double* d, double* grad, void* data) {
  const auto& s = *static_cast<SequenceData*>(data);
  double v = s.v0;
  for (unsigned k = 0; k < n; ++k) {
    v += s.accel[k] * d[k];
    if (grad) grad[k] = s.accel[k] / s.speed;
  }
  return v / s.speed;
}

double end_position(unsigned n, const double* d, double* grad, void* data) {
  const auto& s = *static_cast<SequenceData*>(data);
  double p = s.p0, v = s.v0;
  for (unsigned k = 0; k < n; ++k) {
    p += v * d[k] + 0.5 * s.accel[k] * d[k] * d[k];
    v += s.accel[k] * d[k];
  }
  if (grad) {
    // dp/dd_m = velocity at the start of arc m + a_m (d_m + durations after m).
    double before = s.v0, after = 0.0;
    for (unsigned k = 0; k < n; ++k) after += d[k];
    for (unsigned m = 0; m < n; ++m) {
      after -= d[m];
      grad[m] = (before + s.accel[m] * (d[m] + after)) / s.length;
      before += s.accel[m] * d[m];
    }
  }
  return p / s.length;
}

double arc_cost(unsigned n, const double* d, double* grad, void* data) {
  const auto& s = *static_cast<SequenceData*>(data);
  double c = 0.0;
  for (unsigned k = 0; k < n; ++k) {
    c += s.weight[k] * d[k];
    if (grad) grad[k] = s.weight[k];
  }
  return c;
}

NlpOptimum nlp_optimum(const TimeFuelProblem& pr, double p0, double v0, std::mt19937& rng) {
  const Scales sc = scales(pr, p0, v0);
  const double levels[3] = {pr.u_lower, 0.0, pr.u_upper};
  std::vector<std::vector<int>> sequences;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        if (a == b || b == c) continue;
        sequences.push_back({a, b, c});
        for (int d = 0; d < 3; ++d)
          if (d != c) sequences.push_back({a, b, c, d});
      }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  NlpOptimum best;
  for (const auto& seq : sequences) {
    const unsigned n = static_cast<unsigned>(seq.size());
    SequenceData data{&pr, {}, {}, p0, v0, sc.length, sc.length / sc.time};
    for (int i : seq) {
      data.accel.push_back(pr.alpha * levels[i] + pr.beta);
      data.weight.push_back(pr.lambda + std::abs(levels[i]));
    }
    for (int start = 0; start < 4; ++start) {
      nlopt::opt opt(nlopt::LD_SLSQP, n);
      opt.set_lower_bounds(0.0);
      opt.set_upper_bounds(200.0 * sc.time);
      opt.set_min_objective(arc_cost, &data);
      opt.add_equality_constraint(end_velocity, &data, 1e-11);
      opt.add_equality_constraint(end_position, &data, 1e-11);
      opt.set_xtol_rel(1e-12);
      opt.set_ftol_rel(1e-14);
      opt.set_maxeval(400);
      std::vector<double> d(n);
      for (auto& x : d) x = sc.time * (0.05 + 2.0 * unit(rng));
      double f = 0.0;
      try {
        opt.optimize(d, f);
      } catch (const std::exception&) {
        continue;  // roundoff-limited or failed start: another start or sequence will do
      }
      if (std::abs(end_velocity(n, d.data(), nullptr, &data)) > 1e-7 ||
          std::abs(end_position(n, d.data(), nullptr, &data)) > 1e-7)
        continue;
      f = arc_cost(n, d.data(), nullptr, &data);
      if (f < best.cost) {
        best.cost = f;
        best.time = 0.0;
        for (double x : d) best.time += x;
        best.levels.clear();
        for (int i : seq) best.levels.push_back(levels[i]);
        best.durations = d;
      }
    }
  }
  return best;
}

/// A random problem of the requested case, away from the case boundaries by 5 % of lambda.
TimeFuelProblem random_problem(TimeFuelCase wanted, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (;;) {
    TimeFuelProblem pr;
    pr.alpha = std::exp(std::log(0.1) + unit(rng) * std::log(100.0));
    pr.u_upper = 0.5 + 4.5 * unit(rng);
    pr.u_lower = -(0.5 + 4.5 * unit(rng));
    // Drift as an input strictly inside (-u+, -u-): the bounds can hold the target.
    const double b = -pr.u_upper + (pr.u_upper - pr.u_lower) * (0.03 + 0.94 * unit(rng));
    pr.beta = pr.alpha * b;
    if (wanted == TimeFuelCase::a) {
      pr.lambda = (std::abs(b) + 0.02) * std::exp(unit(rng) * std::log(500.0));
    } else {
      if ((wanted == TimeFuelCase::b) != (b > 0.0)) continue;
      pr.lambda = std::abs(b) * (0.02 + 0.96 * unit(rng));
    }
    if (std::abs(pr.lambda - std::abs(b)) < 0.05 * pr.lambda) continue;
    return pr;
  }
}

TEST(TimeFuelSwitching, FeedbackMatchesTheNumericalOptimumOnRandomProblems) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_cost = 0.0, worst_time = 0.0, worst_plan = 0.0;
  int count[3] = {0, 0, 0};
  const int n = 300;
  for (int trial = 0; trial < n; ++trial) {
    const auto wanted = static_cast<TimeFuelCase>(trial % 3);
    const TimeFuelProblem pr = random_problem(wanted, rng);
    const TimeFuelSwitchingLaw law(pr);
    ASSERT_EQ(law.synthesis_case(), wanted);
    ++count[static_cast<int>(wanted)];
    const double g = pr.alpha * std::min(pr.u_upper, -pr.u_lower);
    const double p0 = 2.0 * unit(rng);
    const double v0 = unit(rng) * std::sqrt(2.0 * g * std::abs(p0)) * 1.5;
    const Outcome sim = simulate_law(law, p0, v0);
    const NlpOptimum nlp = nlp_optimum(pr, p0, v0, rng);
    const TimeFuelPlan plan = law.plan(p0, v0);
    const std::string where = "seed " + std::to_string(kSeed) + ", trial " + std::to_string(trial) +
                              ": alpha " + std::to_string(pr.alpha) + " beta " +
                              std::to_string(pr.beta) + " u [" + std::to_string(pr.u_lower) + ", " +
                              std::to_string(pr.u_upper) + "] lambda " + std::to_string(pr.lambda) +
                              " x0 (" + std::to_string(p0) + ", " + std::to_string(v0) + ")";
    ASSERT_TRUE(sim.arrived) << where;
    ASSERT_TRUE(std::isfinite(nlp.cost)) << where;
    const double dc = (sim.cost - nlp.cost) / nlp.cost;
    const double dt = (sim.time - nlp.time) / nlp.time;
    worst_cost = std::max(worst_cost, std::abs(dc));
    worst_time = std::max(worst_time, std::abs(dt));
    EXPECT_LT(std::abs(dc), 0.01) << where << " law " << sim.cost << " nlp " << nlp.cost;
    EXPECT_LT(std::abs(dt), 0.01) << where << " law " << sim.time << " nlp " << nlp.time;
    // The law is optimal: the programme (a subset of all controls) never does better, and finds
    // the same optimum far more closely than the 1 % asked for (measured: 3e-8).
    EXPECT_GT(dc, -1e-6) << where;
    EXPECT_LT(dc, 1e-6) << where;
    // The closed-form plan is what the feedback does.
    const double dp = std::max(std::abs(plan.cost - sim.cost) / sim.cost,
                               std::abs(plan.time - sim.time) / sim.time);
    worst_plan = std::max(worst_plan, dp);
    EXPECT_LT(dp, 1e-6) << where;
  }
  std::cout << "seed " << kSeed << ", " << n << " problems (A " << count[0] << ", B " << count[1]
            << ", C " << count[2] << "): max |relative difference| law vs NLP: cost " << worst_cost
            << ", arrival time " << worst_time << "; plan vs simulated law " << worst_plan << "\n";
}

TEST(TimeFuelSwitching, BoundaryCasesReachTheTargetAtTheOptimalCost) {
  std::mt19937 rng(kSeed + 1);
  // lambda = |b| exactly (A/B and A/C boundaries, where the optimum is not unique: only the cost
  // is compared) and no drift at all.
  for (const double b : {0.7, -0.7, 0.0}) {
    TimeFuelProblem pr{2.0, 2.0 * b, -1.5, 2.0, b == 0.0 ? 0.3 : std::abs(b)};
    const TimeFuelSwitchingLaw law(pr);
    for (const auto& x0 : {std::pair{1.0, 0.0}, {-1.0, 0.5}, {0.3, -2.0}, {-0.2, 1.5}}) {
      const Outcome sim = simulate_law(law, x0.first, x0.second);
      const NlpOptimum nlp = nlp_optimum(pr, x0.first, x0.second, rng);
      ASSERT_TRUE(sim.arrived) << "b " << b;
      EXPECT_NEAR(sim.cost, nlp.cost, 1e-3 * nlp.cost) << "b " << b << " x0 " << x0.first;
      const TimeFuelPlan plan = law.plan(x0.first, x0.second);
      EXPECT_NEAR(plan.cost, sim.cost, 1e-6 * sim.cost);
    }
  }
}

TEST(TimeFuelSwitching, TimeOptimalInTheLimitOfLargeLambda) {
  // lambda -> infinity: bang-bang, the arrival time of a rest-to-rest move without drift is
  // 2 sqrt(d / a) for symmetric bounds.
  const TimeFuelSwitchingLaw law({1.0, 0.0, -2.0, 2.0, 1e9});
  const TimeFuelPlan plan = law.plan(1.0, 0.0);
  EXPECT_NEAR(plan.time, 2.0 * std::sqrt(1.0 / 2.0), 1e-6);
  ASSERT_EQ(plan.count, 3);
  EXPECT_EQ(plan.arcs[0].u, -2.0);
  EXPECT_LT(plan.arcs[1].duration, 1e-4);  // the coast shrinks to nothing
  EXPECT_EQ(plan.arcs[2].u, 2.0);
}

TEST(TimeFuelSwitching, MirrorSymmetry) {
  // u*(p, v; beta, u-, u+) = -u*(-p, -v; -beta, -u+, -u-) for every case.
  std::mt19937 rng(kSeed + 2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const TimeFuelProblem pr = random_problem(static_cast<TimeFuelCase>(trial % 3), rng);
    const TimeFuelProblem mirrored{pr.alpha, -pr.beta, -pr.u_upper, -pr.u_lower, pr.lambda};
    const TimeFuelSwitchingLaw a(pr), b(mirrored);
    const double p = unit(rng), v = unit(rng);
    EXPECT_EQ(a.control(p, v), -b.control(-p, -v));
    EXPECT_NEAR(a.plan(p, v).cost, b.plan(-p, -v).cost, 1e-12 * (1.0 + a.plan(p, v).cost));
  }
}

TEST(TimeFuelSwitching, HoldsTheTargetAndClassifiesCases) {
  const TimeFuelSwitchingLaw law({0.5, 1.0, -3.0, 3.0, 5.0});
  EXPECT_EQ(law.control(0.0, 0.0), -2.0);  // -beta/alpha holds it
  EXPECT_EQ(law.synthesis_case(), TimeFuelCase::a);
  EXPECT_EQ(TimeFuelSwitchingLaw({0.5, 1.0, -3.0, 3.0, 1.0}).synthesis_case(), TimeFuelCase::b);
  EXPECT_EQ(TimeFuelSwitchingLaw({0.5, -1.0, -3.0, 3.0, 1.0}).synthesis_case(), TimeFuelCase::c);
  EXPECT_EQ(law.plan(0.0, 0.0).count, 0);
}

TEST(TimeFuelSwitching, RejectsBadInput) {
  const auto throws_with = [](TimeFuelProblem pr, const std::string& text) {
    try {
      TimeFuelSwitchingLaw law(pr);
      ADD_FAILURE() << "no exception for " << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  throws_with({0.0, 0.0, -1.0, 1.0, 1.0}, "alpha");
  throws_with({1.0, 0.0, -1.0, 1.0, 0.0}, "lambda");
  throws_with({1.0, 0.0, -1.0, 1.0, -2.0}, "lambda");
  throws_with({1.0, 0.0, 0.5, 1.0, 1.0}, "u_lower");
  throws_with({1.0, 0.0, -1.0, -0.5, 1.0}, "u_upper");
  throws_with({1.0, std::nan(""), -1.0, 1.0, 1.0}, "beta");
  throws_with({1.0, 0.0, -1.0, 1.0, std::nan("")}, "lambda");
  // A drift of -2 rad/s^2 with u <= 1: the joint cannot be held at the target.
  throws_with({1.0, -2.0, -1.0, 1.0, 1.0}, "hold");
  throws_with({1.0, 1.0, -1.0, 1.0, 1.0}, "hold");  // b = -u-: no margin at all
}

}  // namespace
}  // namespace mintime::control
