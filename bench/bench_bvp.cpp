// Collocation BVP solver: cost of one solve on fixed meshes of 100 ... 10 000 nodes (Bratu's
// problem, no refinement), reported per Newton iteration to show it grows linearly with the mesh.
#include <benchmark/benchmark.h>

#include <cmath>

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
  int iterations = 0;
  for (auto _ : state) {
    const BvpSolution s = solve_bvp(problem, mesh, Mat::Zero(2, nodes), Vec(0), options);
    iterations = std::max(1, s.jacobian_evaluations);
    benchmark::DoNotOptimize(s.y.data());
  }
  state.counters["factorisations"] = iterations;
  state.counters["nodes"] = nodes;
}
BENCHMARK(BM_BratuFixedMesh)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
