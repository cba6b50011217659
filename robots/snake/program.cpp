// program.cpp: the snakes' programs: snake (planar, servo3d, flatfoot or hurling, by snake.kind)
// and long_snake (25 servos on alternating axes), each on a flat floor.
#include "playful/robots/snake/program.hpp"

#include <memory>

#include "playful/robots/snake/head_motion.hpp"
#include "playful/robots/snake/modes.hpp"

namespace playful::sim {

// the hurling snake's head motion says whether it keeps hurling
std::unique_ptr<SnakeOnFloor> snake_setup() {
  auto s = std::make_unique<SnakeOnFloor>("snake");
  use_root_normalisation(s->brain);
  // DEP's settings chosen on the planar snake's tuning seeds 1-5
  // (scripts/results/tuning/dep_snake.toml): the most wave windows
  s->brain.dep.kappa = 2.0;
  s->brain.dep.urate = 0.05;
  s->experiment.noise.strength = 0.05;
  s->modes = std::make_unique<SnakeModes>();
  const auto* body = &s->body;
  s->metrics.push_back([body](const Assembly&) -> std::unique_ptr<Metric> {
    if (body->kind != physics::SnakeKind::hurling) return nullptr;
    return std::make_unique<HeadMotionMetrics>();
  });
  return s;
}

// the long snake: radius 0.1 m, 0.5 m joint to joint, 0.05 kg per capsule, 25 servos of 1 N m,
// under full gravity, QuickStep 30 as for the other servo snakes, a control step every physics
// step of 0.01 s, coloured sensor noise 0.15 (tau 0.05), which takes the 25-channel loop out of
// rest in under a minute, and the root normalisation. Its DEP settings are DEP's own (not tuned
// on this body)
std::unique_ptr<SnakeOnFloor> long_snake_setup() {
  auto s = std::make_unique<SnakeOnFloor>("snake");
  s->world.gravity = 9.81;
  s->world.timestep = 0.01;
  s->world.stepper = physics::Stepper::quick;
  s->world.quick_iterations = 30;
  // shorter, thinner and lighter than the reference segments, so that the 1 N m servos move the
  // long chain on the ground and a pitch servo can lift its neighbours
  s->body.kind = physics::SnakeKind::alternating;
  s->body.segments = 26;
  s->body.segment_radius = 0.1;
  s->body.segment_length = 0.5;
  s->body.segment_mass = 0.05;
  use_root_normalisation(s->brain);
  s->experiment.control_interval = 1;
  s->experiment.noise.kind = control::NoiseKind::coloured;
  s->experiment.noise.strength = 0.15;
  s->experiment.noise.tau = 0.05;
  s->modes = std::make_unique<SnakeModes>();
  return s;
}

}  // namespace playful::sim

namespace {
std::unique_ptr<playful::sim::ProgramSetup> snake() { return playful::sim::snake_setup(); }
std::unique_ptr<playful::sim::ProgramSetup> long_snake() {
  return playful::sim::long_snake_setup();
}
}  // namespace

PLAYFUL_PROGRAM(snake, "a snake (planar, servo3d, flatfoot or hurling) on a flat floor", "5m",
                snake);
PLAYFUL_PROGRAM(long_snake, "the long snake (25 servos, alternating axes) on a flat floor", "5m",
                long_snake);
