// presets.hpp: published experiment setups, shared by the programs that use them.
#pragma once

#include "playful/physics/world.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"

namespace playful::sim {

/// The published setup of the dog experiments (docs/bodies.md): gravity 3 m/s^2, a control step
/// every 2 physics steps of 0.01 s, coloured sensor noise 0.1 (tau 0.05), the homeokinetic brain
/// with epsC = epsA = 0.1, steps4Delay 2, steps4Averaging 2 and the "root" normalisation on both
/// learning steps, and the body held for 1 s before it is released; QuickStep with 10 sweeps (the
/// dog's torque servos add no solver rows). Overwrites those members only.
void dog_reference_setup(physics::WorldConfig& world, BrainConfig& brain,
                         ExperimentConfig& experiment);

/// The long snake of the long_snake program (docs/bodies.md, "Long snake"): the alternating snake
/// of 26 capsules (radius 0.1 m, 0.5 m joint to joint, 0.05 kg; 25 servos of 1 N m) under full
/// gravity, QuickStep 30, a control step every physics step of 0.01 s, coloured sensor noise 0.15
/// (tau 0.05) and the homeokinetic brain with the "root" normalisation on both learning steps.
/// Overwrites those members only.
void long_snake_setup(physics::WorldConfig& world, physics::SnakeConfig& snake, BrainConfig& brain,
                      ExperimentConfig& experiment);

}  // namespace playful::sim
