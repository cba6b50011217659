// stamper.hpp: the rocking stamper, a rigid block on two feet that rocks from foot to foot and,
// rocked hard enough, lifts a foot off and stamps it down again; its only actuator swings a mass
// on a pendulum hanging inside it. A re-creation: the published dimensions are not available
// (docs/bodies.md).
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes the stamper. SI units. The defaults are the documented design
/// (docs/bodies.md, "Rocking stamper"), not published figures.
struct StamperConfig {
  /// trunk length along x (the rocking axis), m
  double trunk_length = 0.20;
  /// trunk width along y, m
  double trunk_width = 0.30;
  /// trunk height, m
  double trunk_height = 0.40;
  /// trunk mass, kg
  double trunk_mass = 1.0;
  /// distance between the two feet's centre lines, m: sets how far it tips before it rocks back
  double foot_spacing = 0.24;
  /// foot width along y, m
  double foot_width = 0.06;
  /// foot height, m
  double foot_height = 0.04;
  /// each foot's mass, kg
  double foot_mass = 0.1;
  /// arm length from the hinge at the trunk's top face down to the bob's centre, m
  double arm_length = 0.30;
  /// arm radius (drawn, and its mass distribution), m
  double arm_radius = 0.015;
  /// arm mass, kg
  double arm_mass = 0.05;
  /// bob radius, m
  double bob_radius = 0.05;
  /// bob mass as a fraction of the trunk's, -
  double mass_ratio = 0.4;
  /// the arm swings +- this angle at the motor's full range, rad
  double swing = 1.0471975511965976;
  /// the arm servo's torque cap, N m
  double power = 3.0;
  /// the arm servo's damping relative to its torque, s/rad
  double damping = 0.05;
  /// friction coefficient of the feet, -
  double friction = 0.8;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "stamper") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "stamper");
};

/// The rocking stamper, rocking about the x axis (in the y-z plane). Motor: "arm" (the arm's
/// target angle, -swing .. swing). Sensors: "arm" (its angle, normalised), "roll" (the world z
/// component of the trunk's y axis: the sine of the roll angle) and "roll_rate" (the roll rate
/// about the trunk's x axis, / 5 rad/s). 1 DOF. Main body: the trunk; feet(): the left
/// (y > 0) and the right foot, each its own body fixed to the trunk, so that their ground
/// contact can be read.
class Stamper : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = StamperConfig;
  /// stamper
  /// builds the stamper standing on its feet at (position.x, position.y), position.z above the
  /// ground; validates `config` first (throws InputError)
  Stamper(World& world, const StamperConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const StamperConfig& config() const { return cfg_; }
  /// the trunk
  Body& trunk() const { return *trunk_; }
  /// the roll angle of the trunk about its x axis, rad (positive: the left foot, +y, lifted)
  double roll() const;

 private:
  StamperConfig cfg_;
  Body* trunk_ = nullptr;
};

}  // namespace playful::physics
