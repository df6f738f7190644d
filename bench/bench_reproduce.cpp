// Measures the whole reproduction of paper 003 (reproduce::reproduce_fanni): with the default
// settings, which include the settling-time gain optimisations, and with tune_gains = false.
#include <benchmark/benchmark.h>

#include "mintime/reproduce/fanni.hpp"

namespace {

using namespace mintime;

void BM_ReproduceFanni(benchmark::State& state, bool tune_gains) {
  reproduce::FanniSettings settings;
  settings.tune_gains = tune_gains;
  for (auto _ : state) {
    reproduce::Reproduction r = reproduce::reproduce_fanni(settings);
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_ReproduceFanni, default, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceFanni, no_tuning, false)->Unit(benchmark::kMillisecond);
