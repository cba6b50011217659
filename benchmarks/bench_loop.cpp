// bench_loop.cpp: the dog_barriers loop, one control step (2 physics steps of 0.01 s) at a time,
// in the published setup (sim::dog_barriers_setup: gravity 3, control interval 2, noise 0.1,
// epsC = epsA = 0.1, delay 2, averaging 2, root normalisation):
// - BM_BareDogArena: the floor of the cost: the same dog and arena stepped with constant motor
//   targets and nothing else (no controller, no noise, no recording, no metrics);
// - BM_FullControlStep: the whole control step as the program runs it: sense, noise, controller,
//   act, physics x 2, series.csv through SeriesRecorder (to a temporary file), the metrics.
// - BM_DogTracking: how well the servos follow sine targets, and the standing height, per stepper.
// - BM_LongSnake*: the long_snake program's set-up (sim::long_snake_setup, n = m = 25, one physics
//   step per control step): its bare physics, its whole control step and its brain step alone,
//   fed the noisy sensor values of the running snake; the brain's share of the control step is
//   BM_LongSnakeBrain / BM_LongSnakeControlStep; BM_LongSnakeControlStep/1 is the same step taught
//   by a cross-motor coupling, /2 rewarded for speed and /3 rewarded with the behaviour memory
//   (docs/guided.md).
// Args: stepper (0 = step, 1 = quick), quick iterations, servo mode (0 = velocity, 1 = pid),
// QuickStep's over-relaxation in tenths (13 = ODE's 1.3, the dog's; 10 = plain Gauss-Seidel).
// Counter "x_realtime": simulated seconds per wall second.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "playful/physics/arena.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/robots/dog/program.hpp"
#include "playful/robots/snake/program.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/sim/analysis/barrier_metrics.hpp"
#include "playful/sim/analysis/metrics.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/mechanisms.hpp"
#include "playful/sim/core/memory.hpp"
#include "playful/sim/output/recorder.hpp"

namespace {

namespace ph = playful::physics;
namespace sim = playful::sim;

// the published world, with the stepper and servo mode of the benchmark's arguments
struct Setup {
  ph::WorldConfig world;
  ph::DogConfig dog;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
};

Setup published(const benchmark::State& state) {
  // the dog_barriers program's own set-up
  const auto program = sim::dog_barriers_setup();
  Setup s{program->world, program->body, program->brain, program->experiment};
  s.world.stepper = state.range(0) == 0 ? ph::Stepper::step : ph::Stepper::quick;
  s.world.quick_iterations = static_cast<int>(state.range(1));
  s.world.quick_relaxation = static_cast<double>(state.range(3)) / 10.0;
  // velocity servos in their earlier setting (the reference damping), pid servos as the dog has
  // them
  if (state.range(2) == 0) {
    s.dog.servo_mode = ph::ServoMode::velocity;
    s.dog.damping_factor = 1.0;
  }
  return s;
}

std::string label(const Setup& s) {
  std::string l = s.world.stepper == ph::Stepper::step
                      ? "step"
                      : "quick" + std::to_string(s.world.quick_iterations);
  if (s.world.stepper == ph::Stepper::quick && s.world.quick_relaxation == 1.0) l += " sor1";
  return l + (s.dog.servo_mode == ph::ServoMode::pid ? " pid" : " velocity");
}

void BM_BareDogArena(benchmark::State& state) {
  const Setup s = published(state);
  ph::World world(s.world, 1);
  ph::BarrierArena arena(world);
  ph::Dog dog(world, s.dog);
  // constant targets: the initial pose; settle for 2 s
  const std::vector<double> y(dog.motor_count(), 0.0);
  dog.act(y);
  for (int i = 0; i < 200; ++i) world.step();
  for (auto _ : state) {
    world.step();
    world.step();
  }
  state.counters["x_realtime"] =
      benchmark::Counter(0.02, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = world.last_contacts();
  state.SetLabel(label(s));
}

void BM_FullControlStep(benchmark::State& state) {
  const Setup s = published(state);
  const auto file = std::filesystem::temp_directory_path() /
                    ("playful_bench_series_" + std::to_string(getpid()) + ".csv");
  {
    ph::World world(s.world, 1);
    ph::BarrierArena arena(world);
    ph::Dog dog(world, s.dog);
    auto brain = sim::make_brain(dog.sensor_count(), dog.motor_count(), s.brain);
    sim::Experiment e(world, dog, *brain, &arena, s.experiment, 1);
    // the observers of a run: series.csv every 0.05 s, the standard, barrier and fall metrics
    sim::SeriesRecorder series(e, file, 0.05);
    sim::StandardMetrics standard(e);
    sim::BarrierMetrics crossing(arena);
    sim::FallMetrics falls;
    e.add_observer(series);
    e.add_observer(standard);
    e.add_observer(crossing);
    e.add_observer(falls);
    // past the hold
    for (int i = 0; i < 100; ++i) e.step();
    for (auto _ : state) e.step();
    state.counters["x_realtime"] =
        benchmark::Counter(0.02, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["contacts"] = world.last_contacts();
    state.SetLabel(label(s));
    series.finish();
  }
  std::filesystem::remove(file);
}

// the fidelity of a stepper: the dog stands with motors at 0 (counters stand_z: the trunk's height
// after 2 s, m; sag_30s: how much lower it stands after 30 s, m; creep_30s: the largest sensor
// value after 30 s, motor units, 0 when the servos hold the pose), and a second dog, held 0.5 m
// above the floor by its trunk, follows sine targets on every motor for 20 s (tracking_rms: RMS
// of sensor minus target, motor units); then physics steps of both are timed
void BM_DogTracking(benchmark::State& state) {
  const Setup s = published(state);
  ph::World world(s.world, 1);
  ph::BarrierArena arena(world);
  ph::Dog dog(world, s.dog);
  ph::Dog held(world, s.dog, {0, 5, 0.5}, 2);
  held.hold(true);
  std::vector<double> x(held.sensor_count(), 0.0), y(held.motor_count(), 0.0);
  dog.act(y);
  held.act(y);
  for (int i = 0; i < 200; ++i) world.step();
  const double stand_z = dog.trunk().position()[2];
  // sine targets, 0.5 Hz, amplitude 0.6, a phase apart per motor
  double err2 = 0;
  const int steps = 1000;
  std::vector<double> standing(dog.sensor_count(), 0.0);
  for (int k = 0; k < steps; ++k) {
    const double t = world.time();
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] = 0.6 * std::sin(2 * 3.141592653589793 * 0.5 * t + static_cast<double>(i));
    held.act(y);
    world.step();
    world.step();
    held.sense(x);
    for (std::size_t i = 0; i < x.size(); ++i) err2 += (x[i] - y[i]) * (x[i] - y[i]);
  }
  // 10 s more of standing, 30 s in all
  for (int k = 0; k < 1000; ++k) world.step();
  dog.sense(standing);
  double creep = 0;
  for (double v : standing) creep = std::max(creep, std::abs(v));
  const double sag = stand_z - dog.trunk().position()[2];
  for (auto _ : state) {
    world.step();
    world.step();
  }
  state.counters["stand_z"] = stand_z;
  state.counters["sag_30s"] = sag;
  state.counters["creep_30s"] = creep;
  state.counters["tracking_rms"] = std::sqrt(err2 / (steps * static_cast<double>(x.size())));
  state.SetLabel(label(s));
}

// {stepper, quick iterations, servo mode, over-relaxation x 10}: both steppers with either servo,
// QuickStep's sweeps at ODE's over-relaxation, and plain sweeps (the cheaper setting tried)
void loop_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"quick", "iters", "pid", "w10"});
  b->Args({0, 30, 0, 13})->Args({0, 30, 1, 13});
  for (int iters : {5, 8, 10, 20, 30}) b->Args({1, iters, 0, 13})->Args({1, iters, 1, 13});
  b->Args({1, 8, 1, 10})->Args({1, 10, 1, 10});
  b->Unit(benchmark::kMicrosecond);
}

// the long snake as the long_snake program builds it, its experiment run for `warmup` control
// steps from rest (the brain has taken the snake out of rest by 60 s on every tuning seed)
struct LongSnake {
  ph::WorldConfig world_config;
  ph::SnakeConfig snake_config;
  sim::BrainConfig brain_config;
  sim::ExperimentConfig experiment_config;
  sim::MechanismsConfig mechanisms;
  std::unique_ptr<ph::World> world;
  std::unique_ptr<ph::FlatFloor> floor;
  std::unique_ptr<ph::Snake> snake;
  std::unique_ptr<playful::control::Controller> brain;
  std::unique_ptr<sim::Experiment> experiment;

  // guide 0: plain; 1: taught by the shift coupling of docs/guided.md (shift 1, delay 25, gain
  // 5); 2: rewarded for speed; 3: rewarded for speed with the behaviour memory (gain 1)
  explicit LongSnake(int guide = 0) {
    // the long_snake program's own set-up
    const auto program = sim::long_snake_setup();
    world_config = program->world;
    snake_config = program->body;
    brain_config = program->brain;
    experiment_config = program->experiment;
    if (guide == 1) {
      mechanisms.guide.coupling = sim::CouplingKind::shift;
      mechanisms.guide.delay = 25;
      mechanisms.guide.gain = 5;
    }
    if (guide >= 2) {
      mechanisms.reward.kind = sim::RewardKind::speed;
      mechanisms.reward.scale = 0.05;
    }
    if (guide == 3) {
      mechanisms.memory.enabled = true;
      mechanisms.memory.gain = 1;
    }
    world = std::make_unique<ph::World>(world_config, 1);
    floor = std::make_unique<ph::FlatFloor>(*world);
    snake = std::make_unique<ph::Snake>(*world, snake_config);
    brain = sim::make_brain(snake->sensor_count(), snake->motor_count(), brain_config);
    experiment = std::make_unique<sim::Experiment>(*world, *snake, *brain, floor.get(),
                                                   experiment_config, 1);
    mechanisms.add_hooks(*experiment, 1);
  }
  double control_period() const { return experiment->control_period(); }
};

constexpr int kLongSnakeWarmup = 6000;

void BM_LongSnakeBare(benchmark::State& state) {
  LongSnake s;
  for (int i = 0; i < kLongSnakeWarmup; ++i) s.experiment->step();
  // the motors held at their last values: physics only
  const std::vector<double> y(s.experiment->motors().begin(), s.experiment->motors().end());
  s.snake->act(y);
  for (auto _ : state)
    for (int k = 0; k < s.experiment_config.control_interval; ++k) s.world->step();
  state.counters["x_realtime"] =
      benchmark::Counter(s.control_period(), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = s.world->last_contacts();
}

// arg: 0 plain, 1 taught by a cross-motor coupling, 2 rewarded, 3 rewarded with the memory
void BM_LongSnakeControlStep(benchmark::State& state) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("playful_bench_snake_" + std::to_string(getpid()) + ".csv");
  {
    const auto guide = static_cast<int>(state.range(0));
    LongSnake s(guide);
    const char* labels[] = {"plain", "coupled", "rewarded", "rewarded+memory"};
    state.SetLabel(labels[guide]);
    // the observers of a run: series.csv every 0.05 s, the standard metrics
    sim::SeriesRecorder series(*s.experiment, file, 0.05);
    sim::StandardMetrics standard(*s.experiment);
    s.experiment->add_observer(series);
    s.experiment->add_observer(standard);
    for (int i = 0; i < kLongSnakeWarmup; ++i) s.experiment->step();
    for (auto _ : state) s.experiment->step();
    state.counters["x_realtime"] =
        benchmark::Counter(s.control_period(), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["contacts"] = s.world->last_contacts();
    if (const auto* hook = s.experiment->find<sim::MemoryHook>()) {
      const auto& m = hook->memory();
      state.counters["replayed"] =
          m.windows() > 0 ? static_cast<double>(m.replay_windows()) / m.windows() : 0.0;
    }
    series.finish();
  }
  std::filesystem::remove(file);
}

void BM_LongSnakeBrain(benchmark::State& state) {
  LongSnake s;
  for (int i = 0; i < kLongSnakeWarmup; ++i) s.experiment->step();
  // 500 control steps of the moving snake's noisy sensors, replayed in turn
  const std::size_t n = s.snake->sensor_count();
  const std::size_t rows = 500;
  std::vector<double> xs(rows * n);
  for (std::size_t r = 0; r < rows; ++r) {
    s.experiment->step();
    std::copy(s.experiment->noisy_sensors().begin(), s.experiment->noisy_sensors().end(),
              xs.begin() + static_cast<std::ptrdiff_t>(r * n));
  }
  std::vector<double> y(s.snake->motor_count());
  std::size_t r = 0;
  for (auto _ : state) {
    s.brain->step(std::span<const double>(xs.data() + r * n, n), y);
    benchmark::DoNotOptimize(y.data());
    r = r + 1 == rows ? 0 : r + 1;
  }
  state.SetLabel("n=m=" + std::to_string(n));
}

BENCHMARK(BM_BareDogArena)->Apply(loop_args);
BENCHMARK(BM_FullControlStep)->Apply(loop_args);
BENCHMARK(BM_DogTracking)->Apply(loop_args);
BENCHMARK(BM_LongSnakeBare)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LongSnakeControlStep)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LongSnakeBrain)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
