// wheeled.hpp: a small two-wheeled robot: a box chassis on two driven wheels with passive,
// frictionless skid balls front and rear.
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes the two-wheeled robot. SI units. Forward is +x.
struct WheeledConfig {
  /// chassis length along x, m
  double body_length = 0.4;
  /// chassis width along y (between the wheels), m
  double body_width = 0.24;
  /// chassis height, m
  double body_height = 0.1;
  /// chassis mass, kg
  double body_mass = 0.5;
  /// wheel radius, m
  double wheel_radius = 0.1;
  /// wheel width, m
  double wheel_width = 0.04;
  /// each wheel's mass, kg
  double wheel_mass = 0.1;
  /// axle position ahead of the chassis centre, m
  double axle_offset = 0.08;
  /// rear skid ball radius (it touches the ground), m
  double skid_radius = 0.04;
  /// wheel rate at motor value 1, rad/s
  double max_speed = 10;
  /// wheel motor torque limit, N m
  double motor_torque = 0.5;
  /// wheel friction coefficient, -
  double friction = 0.8;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "wheeled") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "wheeled");
};

/// The two-wheeled robot. Motors "left_wheel", "right_wheel": wheel rate targets / max_speed
/// (velocity-controlled joint motors; motor 0 brakes). Sensors of the same names: the measured
/// wheel rates / max_speed (positive rolls forward). 2 DOF. Main body: the chassis.
class Wheeled : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = WheeledConfig;
  /// wheeled
  /// builds the robot on the ground at (position.x, position.y), position.z above it, facing
  /// +x; validates `config` first (throws InputError)
  Wheeled(World& world, const WheeledConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const WheeledConfig& config() const { return cfg_; }
  /// the chassis
  Body& chassis() const { return *chassis_; }

 private:
  WheeledConfig cfg_;
  Body* chassis_ = nullptr;
};

}  // namespace playful::physics
