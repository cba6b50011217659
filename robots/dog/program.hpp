// program.hpp: the dog's two set-ups, dog_barriers and hippodog, as their programs build them,
// for the benchmarks and tests that take the published experiment apart.
#pragma once

#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/sim/app/setup.hpp"

namespace playful::sim {

/// The dog in the barrier arena.
using DogInBarriers = BodySetup<physics::Dog, physics::BarrierArena>;

/// The published dog set-up (docs/bodies.md): gravity 3 m/s^2, a control step every 2 physics
/// steps of 0.01 s, coloured sensor noise 0.1 (tau 0.05), the homeokinetic brain with
/// epsC = epsA = 0.1, steps4Delay 2, steps4Averaging 2 and the root normalisation, the body held
/// for 1 s, QuickStep with 10 sweeps; the barrier and fall metrics; the legged modes.
std::unique_ptr<DogInBarriers> dog_barriers_setup();

/// The same with the hippodog body, and the median recovery time of its falls.
std::unique_ptr<DogInBarriers> hippodog_setup();

}  // namespace playful::sim
