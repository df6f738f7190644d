#include "mintime/reproduce/pedro.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "mintime/indirect/solution_checks.hpp"
#include "mintime/indirect/time_energy_solver.hpp"
#include "mintime/models/arm_derivatives.hpp"

namespace mintime::reproduce {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format(double value, int precision = 6) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

/// One solved bound: the solution at eps_end and its self-checks.
struct BoundCase {
  double bound;  ///< [V]
  indirect::IndirectSolution solution;
  indirect::SolutionChecks checks;
};

class PedroStudy {
 public:
  explicit PedroStudy(const PedroSettings& settings)
      : settings_(settings),
        arm_(models::pedro_two_link_arm(settings.arm)),
        dynamics_(models::ArmDerivatives(
            models::ArmDynamics(arm_.chain, arm_.motors, settings.form, settings.rotor_inertia))) {
    check::positive("PedroSettings.arm.voltage_bound [V]", settings.arm.voltage_bound);
    check::positive("PedroSettings.published_final_time [s]", settings.published_final_time);
    if (!(settings.eps_floor >= 0.0 && settings.eps_floor < settings.eps_end))
      throw InvalidArgument("PedroSettings.eps_floor: expected 0 <= eps_floor < eps_end");
    for (double b : settings.round_bounds) check::positive("PedroSettings.round_bounds [V]", b);
  }

  ocp::TimeEnergyProblem problem(double bound) const {
    const double deg = std::numbers::pi / 180.0;
    const int nx = dynamics_.state_dim();
    Eigen::VectorXd target = Eigen::VectorXd::Zero(nx);
    target[0] = settings_.q1_target_deg * deg;
    target[1] = settings_.q2_target_deg * deg;
    return {Eigen::VectorXd::Zero(nx),
            target,
            Eigen::VectorXd::Constant(2, -bound),
            Eigen::VectorXd::Constant(2, bound),
            {}};
  }

  indirect::ContinuationOptions continuation(double eps_end) const {
    indirect::ContinuationOptions options;
    options.eps_start = settings_.eps_start;
    options.eps_end = eps_end;
    options.final_time_guess = 2.0;
    options.scaled_start = false;  // the paper's path, eps_start -> eps_end, for T*(eps)
    options.collocation.tolerance = settings_.tolerance;
    options.intermediate_tolerance = 0.0;  // every T(eps) on the way is a result (Fig. T*(eps))
    options.collocation.max_nodes = settings_.max_nodes;
    if (settings_.progress)
      options.progress = [this](const indirect::ContinuationStep& step) {
        settings_.progress(
            "  eps " + format(step.eps, 4) + (step.accepted ? "  T " : "  failed, T ") +
            format(step.final_time, 6) + " s  nodes " + std::to_string(step.nodes) + "  residual " +
            format(step.max_rms_residual, 2) + "  newton " +
            std::to_string(step.newton_iterations) + "  " + format(1e3 * step.seconds, 3) + " ms");
      };
    return options;
  }

  BoundCase make_case(double bound, indirect::IndirectSolution solution) {
    const auto checks = indirect::check_solution(dynamics_, problem(bound), solution);
    return {bound, std::move(solution), checks};
  }

  /// The continuation eps_start -> eps_end at the base bound.
  BoundCase base() {
    const double bound = settings_.arm.voltage_bound;
    note("continuation at +-" + format(bound) + " V");
    auto s =
        indirect::solve_time_energy(dynamics_, problem(bound), continuation(settings_.eps_end));
    if (s.status != Status::success)
      throw std::runtime_error("paper 001: the continuation at the base bound failed: " +
                               s.message);
    return make_case(bound, std::move(s));
  }

  /// The solution at eps_end for another bound, warm-started from a solved one; the bound is
  /// approached in smaller steps (halved in log) where a direct jump fails.
  std::optional<BoundCase> at_bound(const BoundCase& from, double bound, int depth = 0) {
    const auto s = indirect::solve_from_guess(dynamics_, problem(bound), settings_.eps_end,
                                              from.solution.bvp, continuation(1.0).collocation);
    if (s.status == Status::success) {
      note("  +-" + format(bound) + " V: T " + format(s.final_time) + " s on " +
           std::to_string(s.bvp.mesh.size()) + " nodes");
      return make_case(bound, s);
    }
    if (depth >= 6) return std::nullopt;
    const double middle = std::sqrt(from.bound * bound);
    const auto half = at_bound(from, middle, depth + 1);
    if (!half) return std::nullopt;
    return at_bound(*half, bound, depth + 1);
  }

  /// The bound whose T* at eps_end equals the published one: secant steps on log T against log V
  /// (T falls roughly like 1 / V), each solve warm-started from the nearest solved bound.
  std::optional<BoundCase> matching_bound(const BoundCase& base) {
    const double target = settings_.published_final_time;
    note("bound search for T* = " + format(target) + " s");
    std::vector<BoundCase> solved{base};
    double slope = -1.0;  // d log T / d log V, first estimate
    for (int iteration = 0; iteration < 12; ++iteration) {
      const BoundCase* nearest = &solved.front();
      for (const auto& c : solved)
        if (std::abs(std::log(c.solution.final_time / target)) <
            std::abs(std::log(nearest->solution.final_time / target)))
          nearest = &c;
      if (std::abs(nearest->solution.final_time - target) < 1e-7 * target) return *nearest;
      const double bound =
          nearest->bound * std::exp(std::log(target / nearest->solution.final_time) / slope);
      auto next = at_bound(*nearest, bound);
      if (!next) return std::nullopt;
      const double dlogT = std::log(next->solution.final_time / nearest->solution.final_time);
      const double dlogV = std::log(next->bound / nearest->bound);
      if (std::abs(dlogV) > 1e-12 && dlogT / dlogV < 0.0) slope = dlogT / dlogV;
      solved.push_back(std::move(*next));
    }
    return std::nullopt;
  }

  /// Below eps_end from the base solution, as far as the continuation goes.
  indirect::IndirectSolution below(const BoundCase& base) {
    note("continuation below eps = " + format(settings_.eps_end) + " at +-" + format(base.bound) +
         " V");
    auto options = continuation(settings_.eps_floor);
    options.max_steps = 40;
    return indirect::continue_time_energy(dynamics_, problem(base.bound), base.solution, options);
  }

  /// t, q, dq, ddq, the other states, u, sigma, lam at the mesh nodes.
  Series response(const std::string& name, const BoundCase& c) {
    const auto& s = c.solution;
    const int n = 2, nx = dynamics_.state_dim();
    Series out{
        name, "T* solution at eps = " + format(s.eps) + ", |u| <= " + format(c.bound) + " V", {}};
    auto& columns = out.table.columns;
    columns = {"t", "q1", "q2", "dq1", "dq2", "ddq1", "ddq2"};
    for (int j = 2 * n; j < nx; ++j)
      columns.push_back((settings_.form == models::ArmStateForm::voltage_current ? "i" : "x") +
                        std::to_string(j - 2 * n + 1));
    for (const char* prefix : {"u", "sigma"})
      for (int j = 1; j <= n; ++j) columns.push_back(prefix + std::to_string(j));
    for (int j = 1; j <= nx; ++j) columns.push_back("lam" + std::to_string(j));
    Eigen::VectorXd f;
    Eigen::MatrixXd fx, fu;
    for (std::size_t i = 0; i < s.time.size(); ++i) {
      const Eigen::VectorXd x = s.states.col(i), u = s.controls.col(i);
      dynamics_.jacobians(x, u, f, fx, fu);
      std::vector<double> row{s.time[i]};
      for (int j = 0; j < 2 * n; ++j) row.push_back(x[j]);
      for (int j = 0; j < n; ++j) row.push_back(f[n + j]);
      for (int j = 2 * n; j < nx; ++j) row.push_back(x[j]);
      for (int j = 0; j < n; ++j) row.push_back(u[j]);
      for (int j = 0; j < n; ++j) row.push_back(s.switching(j, i));
      for (int j = 0; j < nx; ++j) row.push_back(s.costates(j, i));
      out.table.add_row(std::move(row));
    }
    return out;
  }

  std::string options_note() const {
    using LM = models::PedroArmOptions::LinkMass;
    using EM = models::PedroArmOptions::ElbowMotor;
    return std::string("links ") +
           (settings_.arm.link_mass == LM::uniform_rod ? "uniform rods" : "point masses at tips") +
           ", elbow motor " +
           (settings_.arm.elbow_motor == EM::at_elbow ? "at the elbow" : "at the base") +
           (settings_.rotor_inertia ? ", N^2 I_m in M(q)" : ", no rotor inertia") +
           ", rest to rest, residual tolerance " + format(settings_.tolerance, 2);
  }

  void note(const std::string& line) const {
    if (settings_.progress) settings_.progress(line);
  }

 private:
  const PedroSettings& settings_;
  models::MotorDrivenArm arm_;
  ocp::DynamicsAdapter<models::ArmDerivatives> dynamics_;
};

void add_checks(const BoundCase& c, std::vector<io::ReproductionRecord>& records) {
  const std::string at = ", +-" + format(c.bound) + " V";
  records.push_back({"self-check: final-state error of the integrated control" + at, std::nullopt,
                     c.checks.final_state_error, "rad, rad/s, A", std::nullopt,
                     "max over components; must be < 1e-6"});
  records.push_back({"self-check: max |H| along the solution" + at, std::nullopt,
                     c.checks.max_abs_hamiltonian, "-", std::nullopt, "free T: H = 0; < 1e-6"});
  records.push_back({"self-check: minimum-condition violation" + at, std::nullopt,
                     c.checks.max_minimum_condition_violation, "V", std::nullopt,
                     "u = argmin H at every node"});
}

}  // namespace

Reproduction reproduce_pedro(const PedroSettings& settings) {
  PedroStudy study(settings);
  Reproduction out;
  out.paper = "pedro";
  out.title =
      "Pedro, Mthethwa, Nyandoro, Time-optimal control of robotic manipulators modelled with "
      "actuator dynamics";
  const std::string eps_text = "eps = " + format(settings.eps_end);
  const BoundCase base = study.base();
  const auto& b = base.solution;
  out.records.push_back({"T* at " + eps_text + ", |u| <= " + format(base.bound) + " V",
                         std::nullopt, b.final_time, "s", std::nullopt,
                         study.options_note() + "; " + std::to_string(b.bvp.mesh.size()) +
                             " nodes, " + std::to_string(b.log.size()) + " continuation attempts"});
  add_checks(base, out.records);
  out.series.push_back(study.response("solution_" + format(base.bound) + "V", base));

  for (double bound : settings.round_bounds) {
    const auto c = study.at_bound(base, bound);
    out.records.push_back({"T* at " + eps_text + ", |u| <= " + format(bound) + " V", std::nullopt,
                           c ? c->solution.final_time : kNaN, "s", std::nullopt,
                           c ? "warm start from the " + format(base.bound) + " V solution"
                             : "not solved: the warm-started BVPs failed"});
    if (c) out.series.push_back(study.response("solution_" + format(bound) + "V", *c));
  }

  if (settings.search_bound) {
    const auto match = study.matching_bound(base);
    out.records.push_back({"voltage bound that gives the published T*", std::nullopt,
                           match ? match->bound : kNaN, "V", std::nullopt,
                           "the paper states no bound; found by secant steps on log T(log V)"});
    out.records.push_back({"T* at " + eps_text + " with that bound", settings.published_final_time,
                           match ? match->solution.final_time : kNaN, "s", 1e-6,
                           "matched by the bound search: the check is the bound's plausibility"});
    if (match) {
      add_checks(*match, out.records);
      out.series.push_back(study.response("solution_matched", *match));
    }
  }

  if (settings.eps_floor > 0.0) {
    const auto deeper = study.below(base);
    io::CsvTable table{{"eps", "T"}, {}};
    bool monotone = true;
    double previous = std::numeric_limits<double>::infinity();
    for (const auto& step : deeper.log) {
      if (!step.accepted || step.fixed_time) continue;
      table.add_row({step.eps, step.final_time});
      monotone = monotone && step.final_time < previous;
      previous = step.final_time;
    }
    out.series.push_back({"final_time_vs_eps", "T* along the continuation", std::move(table)});
    out.records.push_back({"smallest eps reached", std::nullopt, deeper.eps, "-", std::nullopt,
                           deeper.status == Status::success
                               ? "reached the floor asked for"
                               : "stopped: " + deeper.message.substr(0, 160)});
    out.records.push_back(
        {"T* at the smallest eps, +-" + format(base.bound) + " V", std::nullopt, deeper.final_time,
         "s", std::nullopt,
         "eps = " + format(settings.eps_end) + " with volts is not yet the time-optimal limit"});
    out.records.push_back({"T* falls monotonically as eps falls (1 = yes)", std::nullopt,
                           monotone ? 1.0 : 0.0, "-", std::nullopt,
                           "over every accepted continuation step"});
    out.records.push_back(
        {"share of the time with both voltages within 1 % of the bound", std::nullopt,
         100.0 * indirect::saturated_time_share(study.problem(base.bound), deeper), "%",
         std::nullopt, "at the smallest eps: the controls approach bang-bang"});
  }
  return out;
}

}  // namespace mintime::reproduce
