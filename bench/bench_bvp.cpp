// Collocation BVP solver: cost of one solve on fixed meshes of 100 ... 10 000 nodes (Bratu's
// problem, no refinement), reported per Newton iteration to show it grows linearly with the mesh.
#include <benchmark/benchmark.h>

#include <cmath>

#include "mintime/bvp/collocation_solver.hpp"

namespace {

using namespace mintime::bvp;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

BvpProblem bratu() {
  BvpProblem P;
  P.state_dim = 2;
  P.rhs = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Vec> f) {
    f << y[1], -std::exp(y[0]);
  };
  P.rhs_jacobian = [](double, ConstVectorRef y, ConstVectorRef, Eigen::Ref<Mat> J,
                      Eigen::Ref<Mat>) { J << 0, 1, -std::exp(y[0]), 0; };
  P.boundary = [](ConstVectorRef ya, ConstVectorRef yb, ConstVectorRef, Eigen::Ref<Vec> r) {
    r << ya[0], yb[0];
  };
  P.boundary_jacobian = [](ConstVectorRef, ConstVectorRef, ConstVectorRef, Eigen::Ref<Mat> A,
                           Eigen::Ref<Mat> B, Eigen::Ref<Mat>) {
    A << 1, 0, 0, 0;
    B << 0, 0, 1, 0;
  };
  return P;
}

void BM_BratuFixedMesh(benchmark::State& state) {
  const int nodes = static_cast<int>(state.range(0));
  std::vector<double> mesh(nodes);
  for (int i = 0; i < nodes; ++i) mesh[i] = static_cast<double>(i) / (nodes - 1);
  CollocationOptions options;
  options.tolerance = 0.5;  // one pass, no refinement
  options.coarsen = false;
  options.max_nodes = nodes;
  const BvpProblem problem = bratu();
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
