// program.hpp: the snakes' two set-ups, snake and long_snake, as their programs build them, for
// the benchmarks and tests that take them apart.
#pragma once

#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/sim/app/setup.hpp"

namespace playful::sim {

/// A snake on a flat floor.
using SnakeOnFloor = BodySetup<physics::Snake, physics::FlatFloor>;

/// The reference snakes (docs/bodies.md) under full gravity, coloured sensor noise 0.05, the
/// root normalisation; the snake modes; the hurling snake's head motion.
std::unique_ptr<SnakeOnFloor> snake_setup();

/// The long snake (docs/bodies.md, "Long snake"): 26 capsules on 25 servos, alternating axes.
std::unique_ptr<SnakeOnFloor> long_snake_setup();

}  // namespace playful::sim
