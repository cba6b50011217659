// bench_bodies.cpp: the cost of one physics step of each library body standing on a floor,
// motor targets constant after settling, with the exact (step) and iterative (quick) steppers;
// and of planar snakes of 10, 20 and 40 segments. range(0): 0 = dWorldStep, else dWorldQuickStep
// with that many iterations. BM_DogAccessors: the accessors a control step calls, without the
// physics.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "playful/robots/dog/dog.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/robots/sphere/sphere.hpp"
#include "playful/robots/wheeled/wheeled.hpp"

namespace {

using namespace playful::physics;

Stepper stepper_of(const benchmark::State& state) {
  return state.range(0) == 0 ? Stepper::step : Stepper::quick;
}

WorldConfig world_config(const benchmark::State& state, double gravity) {
  WorldConfig w;
  w.gravity = gravity;
  w.stepper = stepper_of(state);
  if (state.range(0) > 0) w.quick_iterations = static_cast<int>(state.range(0));
  return w;
}

// settles the robot for 2 s with motors at 0, then times single physics steps
template <class R>
void time_steps(benchmark::State& state, World& world, R& robot) {
  const std::vector<double> zero(robot.motor_count(), 0.0);
  robot.act(zero);
  for (int i = 0; i < 200; ++i) world.step();
  for (auto _ : state) world.step();
  state.SetLabel(stepper_of(state) == Stepper::step ? "step"
                                                    : "quick" + std::to_string(state.range(0)));
  state.counters["contacts"] = world.last_contacts();
}

// the dogs' world: range(1) = 1 for QuickStep without over-relaxation (tried for the dog)
WorldConfig dog_world(const benchmark::State& state) {
  WorldConfig w = world_config(state, 3);
  if (state.range(1) == 1) w.quick_relaxation = 1.0;
  return w;
}

void BM_Dog(benchmark::State& state) {
  World world(dog_world(state));
  world.add_ground();
  Dog dog(world, DogConfig{});
  time_steps(state, world, dog);
}

void BM_Hippodog(benchmark::State& state) {
  World world(dog_world(state));
  world.add_ground();
  Dog dog(world, hippodog_config());
  time_steps(state, world, dog);
}

void snake_bench(benchmark::State& state, SnakeKind kind, int segments) {
  World world(world_config(state, 9.81));
  world.add_ground();
  SnakeConfig c;
  c.kind = kind;
  c.segments = segments;
  Snake snake(world, c);
  time_steps(state, world, snake);
}

void BM_PlanarSnake(benchmark::State& state) {
  snake_bench(state, SnakeKind::planar, static_cast<int>(state.range(1)));
}
void BM_Snake3d(benchmark::State& state) { snake_bench(state, SnakeKind::servo3d, 10); }
void BM_FlatFootedSnake(benchmark::State& state) { snake_bench(state, SnakeKind::flatfoot, 10); }
void BM_HurlingSnake(benchmark::State& state) { snake_bench(state, SnakeKind::hurling, 10); }

void BM_Sphere(benchmark::State& state) {
  World world(world_config(state, 9.81));
  world.add_ground();
  Sphere sphere(world, SphereConfig{});
  time_steps(state, world, sphere);
}

void BM_Wheeled(benchmark::State& state) {
  World world(world_config(state, 9.81));
  world.add_ground();
  Wheeled robot(world, WheeledConfig{});
  time_steps(state, world, robot);
}

// the reads of one control step without the physics: the dog's 14 sensors (hinge angles, from the
// angle cache as after a step's servo update), the servos' joint rates, and the trunk's pose and
// position
void BM_DogAccessors(benchmark::State& state) {
  World world;
  world.add_ground();
  Dog dog(world, DogConfig{});
  std::vector<double> x(dog.sensor_count(), 0.0);
  for (int i = 0; i < 200; ++i) world.step();
  double sum = 0;
  for (auto _ : state) {
    dog.sense(x);
    for (const Servo* s : dog.servos()) sum += s->joint().velocity(s->axis());
    const Body& trunk = dog.main_body();
    sum += trunk.pose().rotation[8] + trunk.position()[0];
    benchmark::DoNotOptimize(x.data());
  }
  benchmark::DoNotOptimize(sum);
}

// range(0): 0 = Stepper::step, n > 0 = Stepper::quick with n iterations
void steppers(benchmark::internal::Benchmark* b) {
  b->ArgName("quick_iterations")->Arg(0)->Arg(10)->Arg(30)->Unit(benchmark::kMicrosecond);
}
// the dogs: both steppers, and 8 sweeps without over-relaxation (the cheaper setting tried)
void dog_steppers(benchmark::internal::Benchmark* b) {
  b->ArgNames({"quick_iterations", "sor1"})
      ->Args({0, 0})
      ->Args({10, 0})
      ->Args({30, 0})
      ->Args({8, 1});
  b->Unit(benchmark::kMicrosecond);
}
BENCHMARK(BM_Dog)->Apply(dog_steppers);
BENCHMARK(BM_Hippodog)->Apply(dog_steppers);
BENCHMARK(BM_Snake3d)->Apply(steppers);
BENCHMARK(BM_FlatFootedSnake)->Apply(steppers);
BENCHMARK(BM_HurlingSnake)->Apply(steppers);
BENCHMARK(BM_Sphere)->Apply(steppers);
BENCHMARK(BM_Wheeled)->Apply(steppers);
BENCHMARK(BM_DogAccessors);
BENCHMARK(BM_PlanarSnake)
    ->ArgsProduct({{0, 10, 30}, {10, 20, 40}})
    ->ArgNames({"quick_iterations", "segments"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
