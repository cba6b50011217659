// test_robots.hpp: small robots that prove the physics loop (sense, act, step) in tests.
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Description of a ThreeSegmentRobot. SI units.
struct ThreeSegmentConfig {
  double radius = 0.1;    ///< capsule radius, m, (0, 1]
  double length = 0.4;    ///< straight length of each capsule, m, (0, 5]
  double mass = 0.2;      ///< mass of each segment, kg, (0, 100]
  double range = 1.0;     ///< each hinge's servo range is [-range, range], rad, (0, 2.5]
  double power = 1.0;     ///< servo torque limit, N m, (0, 1e4]
  double damping = 0.05;  ///< servo viscous damping, N m s/rad, [0, 100]
  ServoMode mode = ServoMode::velocity;  ///< how the servos produce torque
  /// throws InputError naming the first bad member
  void validate() const;
  /// binds every member to `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "three");
};

/// Three capsules laid end to end along x on the ground, joined by two hinges about the vertical
/// axis (a tiny planar snake): 2 motors, 2 sensors (the hinge angles). The first segment is the
/// main body.
class ThreeSegmentRobot : public ServoRobot {
 public:
  /// builds the robot with its first segment's centre at (x, y) on the ground
  ThreeSegmentRobot(World& world, const ThreeSegmentConfig& config = {}, double x = 0, double y = 0,
                    int group = 1);
  /// the configuration
  const ThreeSegmentConfig& config() const { return cfg_; }

 private:
  ThreeSegmentConfig cfg_;
};

}  // namespace playful::physics
