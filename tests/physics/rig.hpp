// rig.hpp (tests): helpers the body tests share: stepping a robot with constant motor values,
// and the fastest speed of its parts.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "playful/math.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"

namespace playful::physics::test {

/// steps `seconds` of simulated time with constant motor values `y`
inline void run(World& world, Robot& robot, const std::vector<double>& y, double seconds) {
  robot.act(y);
  const int n = static_cast<int>(std::lround(seconds / world.config().timestep));
  for (int i = 0; i < n; ++i) world.step();
}

/// the fastest linear speed of any of the robot's bodies, m/s
inline double max_speed(const ServoRobot& robot) {
  double v = 0;
  for (const Body* b : robot.bodies()) v = std::max(v, norm(b->linear_velocity()));
  return v;
}

}  // namespace playful::physics::test
