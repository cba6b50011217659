// cost of one homeokinetic control step with learning, for n = m = 2 ... 36 (25: the long snake).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

// one learning step of an n = m brain fed by a fixed smooth signal
void BM_HomeokinesisStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  pc::Homeokinesis brain(n, n);
  std::vector<double> x(n), y(n);
  std::size_t t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      x[i] = 0.5 * std::sin(0.01 * static_cast<double>(t + 7 * i)) + 0.5 * y[i];
    brain.step(x, y);
    benchmark::DoNotOptimize(y.data());
    ++t;
  }
  state.SetLabel("n=m=" + std::to_string(n));
}

// the same without learning (frozen brain)
void BM_HomeokinesisFrozenStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  pc::Homeokinesis brain(n, n);
  std::vector<double> x(n), y(n);
  std::size_t t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      x[i] = 0.5 * std::sin(0.01 * static_cast<double>(t + 7 * i)) + 0.5 * y[i];
    brain.step_no_learning(x, y);
    benchmark::DoNotOptimize(y.data());
    ++t;
  }
}

}  // namespace

BENCHMARK(BM_HomeokinesisStep)->Arg(2)->Arg(6)->Arg(12)->Arg(18)->Arg(25)->Arg(36);
BENCHMARK(BM_HomeokinesisFrozenStep)->Arg(12)->Arg(36);

BENCHMARK_MAIN();
