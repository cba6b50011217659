// presets.hpp: published experiment setups, shared by the programs that use them.
#pragma once

#include "playful/physics/world.hpp"
#include "playful/sim/brains.hpp"
#include "playful/sim/experiment.hpp"

namespace playful::sim {

/// The published setup of the dog experiments (docs/bodies.md): gravity 3 m/s^2, a control step
/// every 2 physics steps of 0.01 s, coloured sensor noise 0.1 (tau 0.05), the homeokinetic brain
/// with epsC = epsA = 0.1, steps4Delay 2, steps4Averaging 2 and the "root" normalisation on both
/// learning steps, and the body held for 1 s before it is released; QuickStep with 10 sweeps (the
/// dog's torque servos add no solver rows). Overwrites those members only.
void dog_reference_setup(physics::WorldConfig& world, BrainConfig& brain,
                         ExperimentConfig& experiment);

}  // namespace playful::sim
