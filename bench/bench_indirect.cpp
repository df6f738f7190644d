// Paper 001's whole energy-perturbation continuation (eps 10 -> 0.002, +-12 V, rest to rest
// (0, 0) -> (45, 60) deg) on one core, at two collocation tolerances; counters report the final
// mesh, the continuation attempts and the Newton iterations of the last BVP.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mintime/indirect/time_energy_solver.hpp"
#include "support/pedro_move.hpp"

namespace {

using namespace mintime;

void BM_PedroContinuation(benchmark::State& state) {
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  auto dynamics = testing::pedro_dynamics();
  const ocp::TimeEnergyProblem problem = testing::pedro_move();
  indirect::ContinuationOptions options;
  options.final_time_guess = 2.0;
  options.collocation.tolerance = tolerance;
  indirect::IndirectSolution s;
  for (auto _ : state) {
    s = indirect::solve_time_energy(dynamics, problem, options);
    // A pointer, not the double: benchmark 1.7's DoNotOptimize(T&) may clobber a double lvalue.
    benchmark::DoNotOptimize(s.states.data());
  }
  if (s.status != Status::success) state.SkipWithError(s.message.c_str());
  state.counters["T_s"] = benchmark::Counter(s.final_time);
  state.counters["nodes"] = static_cast<double>(s.bvp.mesh.size());
  state.counters["attempts"] = static_cast<double>(s.log.size());
  state.counters["newton_last_bvp"] = s.bvp.newton_iterations;
}
// Arg: -log10 of the collocation tolerance.
BENCHMARK(BM_PedroContinuation)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
