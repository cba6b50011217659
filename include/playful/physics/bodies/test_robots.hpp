// test_robots.hpp: small robots that prove the physics loop (sense, act, step) in tests.
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Description of a ThreeSegmentRobot. SI units.
struct ThreeSegmentConfig {
  double radius = 0.1;                   ///< capsule radius, m
  double length = 0.4;                   ///< straight length of each capsule, m
  double mass = 0.2;                     ///< mass of each segment, kg
  double range = 1.0;                    ///< each hinge's servo range is [-range, range], rad
  double power = 1.0;                    ///< servo torque limit, N m
  double damping = 0.05;                 ///< servo viscous damping, N m s/rad
  ServoMode mode = ServoMode::velocity;  ///< how the servos produce torque
  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "three") const;
  /// declares every member in `table` under "<prefix>.<member>"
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
