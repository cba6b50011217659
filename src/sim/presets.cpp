#include "playful/sim/presets.hpp"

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

}  // namespace playful::sim
