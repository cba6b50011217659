#include "playful/sim/app/presets.hpp"

namespace playful::sim {

void dog_reference_setup(physics::WorldConfig& world, BrainConfig& brain,
                         ExperimentConfig& experiment) {
  world.gravity = 3.0;
  world.timestep = 0.01;
  // the dog's torque servos add no solver rows: 10 QuickStep sweeps match dWorldStep
  world.stepper = physics::Stepper::quick;
  world.quick_iterations = 10;
  auto& hk = brain.homeokinesis;
  hk.epsC = 0.1;
  hk.epsA = 0.1;
  hk.steps4Delay = 2;
  hk.steps4Averaging = 2;
  hk.ctrl_norm = control::ErrorNorm::root;
  hk.model_norm = control::ErrorNorm::root;
  experiment.control_interval = 2;
  experiment.hold_time = 1.0;
  experiment.noise.kind = control::NoiseKind::coloured;
  experiment.noise.strength = 0.1;
  experiment.noise.tau = 0.05;
}

void long_snake_setup(physics::WorldConfig& world, physics::SnakeConfig& snake, BrainConfig& brain,
                      ExperimentConfig& experiment) {
  // full gravity, QuickStep 30 as for the other servo snakes (velocity servos)
  world.gravity = 9.81;
  world.timestep = 0.01;
  world.stepper = physics::Stepper::quick;
  world.quick_iterations = 30;
  // 26 segments, 25 servos; shorter, thinner and lighter than the reference segments, so that
  // the 1 N m servos move the long chain on the ground and a pitch servo can lift its neighbours
  snake.kind = physics::SnakeKind::alternating;
  snake.segments = 26;
  snake.segment_radius = 0.1;
  snake.segment_length = 0.5;
  snake.segment_mass = 0.05;
  // the root normalisation of the snake program; coloured sensor noise 0.15, which takes the
  // 25-channel loop out of rest in under a minute
  auto& hk = brain.homeokinesis;
  hk.ctrl_norm = control::ErrorNorm::root;
  hk.model_norm = control::ErrorNorm::root;
  experiment.control_interval = 1;
  experiment.noise.kind = control::NoiseKind::coloured;
  experiment.noise.strength = 0.15;
  experiment.noise.tau = 0.05;
}

}  // namespace playful::sim
