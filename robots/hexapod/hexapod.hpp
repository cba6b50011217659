// hexapod.hpp: the six-legged walker. A box trunk with three legs on each side, each leg a thigh
// on a hip servo about the vertical (swinging it forward and back) and a shank on a knee servo
// about the thigh's horizontal axis (lifting the foot): 12 position servos. The reference gives
// no sizes; the defaults are the documented design (docs/bodies.md, "Hexapod").
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes a hexapod. SI units; angles in rad. The trunk's long axis is x (the
/// front at +x), its width y, z up. A thigh sticks out sideways from its hip, level; the shank
/// hangs from the knee at the end of the thigh, its foot splayed outwards by `knee_angle`.
struct HexapodConfig {
  // trunk
  /// trunk box length along x, m
  double trunk_length = 0.6;
  /// trunk box width along y (the hips sit on its sides), m
  double trunk_width = 0.3;
  /// trunk box height, m
  double trunk_height = 0.1;
  /// trunk mass, kg
  double trunk_mass = 1.0;

  // legs
  /// distance along x between neighbouring hips on a side (front to middle, middle to hind), m
  double leg_spacing = 0.25;
  /// thigh and shank capsule radius, m
  double leg_radius = 0.025;
  /// thigh length, hip to knee (level, sideways), m
  double thigh_length = 0.12;
  /// shank length, knee to the foot's centre, m
  double shank_length = 0.22;
  /// thigh mass, kg
  double thigh_mass = 0.1;
  /// shank mass, kg
  double shank_mass = 0.1;
  /// the shank's initial angle from the vertical, its foot outwards, rad
  double knee_angle = 0.5;
  /// friction coefficient of every part, -
  double friction = 0.8;

  // servos: ranges about the initial pose, maximal torque, damping relative to the torque (the
  // viscous coefficient is power x damping, N m s/rad, so damping is a time constant in s)
  /// hip range +-, about the vertical (+ swings the leg forward), rad
  double hip_range = 0.5;
  /// hip torque, N m
  double hip_power = 2.0;
  /// hip damping (x power), s/rad: lighter than the knees', which lets the brain swing the legs
  /// into a walk (0.1 leaves it swaying in place; docs/bodies.md)
  double hip_damping = 0.03;
  /// knee range +-, about the thigh's horizontal axis (+ lifts the foot outwards and up), rad
  double knee_range = 0.6;
  /// knee torque, N m
  double knee_power = 2.0;
  /// knee damping (x power), s/rad
  double knee_damping = 0.1;
  /// torque PID (pid: no solver rows) or joint motor (velocity: one solver row each)
  ServoMode servo_mode = ServoMode::pid;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "hexapod") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "hexapod");
};

/// The hexapod: trunk and six two-segment legs, front left, front right, middle left, middle
/// right, hind left, hind right (suffixes fl, fr, ml, mr, hl, hr). Motors and sensors, in order:
/// hip_fl, hip_fr, hip_ml, hip_mr, hip_hl, hip_hr, knee_fl, knee_fr, knee_ml, knee_mr, knee_hl,
/// knee_hr. 12 DOF. Motors at 0 hold the initial pose. feet(): the six shanks in leg order. Main
/// body: the trunk.
class Hexapod : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = HexapodConfig;
  /// legged
  /// builds the hexapod standing on its six feet at (position.x, position.y), its feet
  /// position.z above the ground (0: standing); validates `config` first (throws InputError)
  Hexapod(World& world, const HexapodConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const HexapodConfig& config() const { return cfg_; }
  /// the trunk
  Body& trunk() const { return *trunk_; }
  /// the hip height above the ground when standing, m
  double hip_height() const { return hip_height_; }

 private:
  HexapodConfig cfg_;
  Body* trunk_ = nullptr;
  double hip_height_ = 0;
};

}  // namespace playful::physics
