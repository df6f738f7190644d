// Collocation BVP solver: cost of one solve on fixed meshes of 100 ... 10 000 nodes (Bratu's
// problem, no refinement). The Newton iterations, factorisations and chord steps are the same on
// every mesh (counters), so time proportional to nodes means cost per iteration linear in the mesh.
#include <benchmark/benchmark.h>

#include "mintime/bvp/collocation_solver.hpp"
#include "support/bvp_examples.hpp"

namespace {

using namespace mintime::bvp;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

void BM_BratuFixedMesh(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  std::vector<double> mesh(nodes);
  for (int i = 0; i < nodes; ++i) mesh[i] = static_cast<double>(i) / (nodes - 1);
  CollocationOptions options;
  options.tolerance = 0.5;  // one pass, no refinement
  options.coarsen = false;
  options.max_nodes = nodes;
  const BvpProblem problem = mintime::testing::bratu_problem();
  BvpSolution s;
  for (auto _ : state) {
    s = solve_bvp(problem, mesh, Mat::Zero(2, nodes), Vec(0), options);
    benchmark::DoNotOptimize(s.y.data());
  }
  state.counters["newton_iterations"] = s.newton_iterations;
  state.counters["factorisations"] = s.jacobian_evaluations;
  state.counters["chord_steps"] = s.chord_steps;
  state.counters["nodes"] = nodes;
}
BENCHMARK(BM_BratuFixedMesh)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
