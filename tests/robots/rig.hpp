// rig.hpp (tests): helpers the body tests share: stepping a robot with constant motor values,
// the fastest speed of its parts, and laying a robot over onto its side or back.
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

/// turns the whole robot by `angle` about the x axis through its main body (pi/2: onto its left
/// side, pi: onto its back) and puts the main body's centre `height` above the ground; velocities
/// zero
inline void lay_over(ServoRobot& robot, double angle, double height) {
  const Vec3 pivot = robot.main_body().position();
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const Mat3 turn = {1, 0, 0, 0, c, -s, 0, s, c};
  for (Body* b : robot.bodies()) {
    Pose p = b->pose();
    const Vec3 d = {p.position[0] - pivot[0], p.position[1] - pivot[1], p.position[2] - pivot[2]};
    p.position = {pivot[0] + d[0], pivot[1] + c * d[1] - s * d[2], height + s * d[1] + c * d[2]};
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) r[3 * i + j] += turn[3 * i + k] * p.rotation[3 * k + j];
    p.rotation = r;
    b->set_pose(p);
    b->set_velocity({0, 0, 0}, {0, 0, 0});
  }
}

}  // namespace playful::physics::test
