// cost of one control step with learning, for n = m = 2 ... 36 (25: the long snake): the
// homeokinetic brain, frozen and learning, taught by a cross-motor coupling, and the DEP brain
// (docs/performance.md, docs/guided.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "playful/control/coupling.hpp"
#include "playful/control/dep.hpp"
#include "playful/control/homeokinesis.hpp"

namespace pc = playful::control;

namespace {

// steps of an n = m brain of type Brain fed by a fixed smooth signal, learning or frozen
template <class Brain, bool learn>
void BM_Step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Brain brain(n, n);
  std::vector<double> x(n), y(n);
  std::size_t t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      x[i] = 0.5 * std::sin(0.01 * static_cast<double>(t + 7 * i)) + 0.5 * y[i];
    if (learn)
      brain.step(x, y);
    else
      brain.step_no_learning(x, y);
    benchmark::DoNotOptimize(y.data());
    ++t;
  }
  state.SetLabel("n=m=" + std::to_string(n));
}

// the homeokinetic step taught each time by the shift coupling of its last output
void BM_HomeokinesisCoupledStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  pc::Homeokinesis brain(n, n);
  const auto coupling = pc::MotorCoupling::shift(n, 1, 0.4);
  std::vector<double> x(n), y(n), target(n);
  std::size_t t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      x[i] = 0.5 * std::sin(0.01 * static_cast<double>(t + 7 * i)) + 0.5 * y[i];
    coupling.targets(y, target);
    brain.set_motor_teaching(target, 1.0);
    brain.step(x, y);
    benchmark::DoNotOptimize(y.data());
    ++t;
  }
  state.SetLabel("n=m=" + std::to_string(n));
}

// the names the benchmark tables use
void BM_HomeokinesisStep(benchmark::State& s) { BM_Step<pc::Homeokinesis, true>(s); }
void BM_HomeokinesisFrozenStep(benchmark::State& s) { BM_Step<pc::Homeokinesis, false>(s); }
void BM_DepStep(benchmark::State& s) { BM_Step<pc::Dep, true>(s); }

}  // namespace

BENCHMARK(BM_HomeokinesisStep)->Arg(2)->Arg(6)->Arg(12)->Arg(18)->Arg(25)->Arg(36);
BENCHMARK(BM_HomeokinesisFrozenStep)->Arg(12)->Arg(36);
BENCHMARK(BM_HomeokinesisCoupledStep)->Arg(2)->Arg(6)->Arg(12)->Arg(18)->Arg(25)->Arg(36);
BENCHMARK(BM_DepStep)->Arg(2)->Arg(12)->Arg(25)->Arg(36);

BENCHMARK_MAIN();
