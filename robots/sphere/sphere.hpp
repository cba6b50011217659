// sphere.hpp: the spherical robot: a shell rolled by three internal masses, each on a slider
// along one of the shell's body axes.
#pragma once

#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes the spherical robot. SI units. Defaults are the reference sphere.
struct SphereConfig {
  /// shell radius, m
  double shell_radius = 0.5;
  /// shell mass, kg
  double shell_mass = 0.3;
  /// internal mass radius (1/14, drawn only), m
  double mass_radius = 1.0 / 14;
  /// each internal mass, kg
  double mass_mass = 1.0;
  /// slider range +- this x the shell diameter, -
  double range_fraction = 0.2;
  /// slider servo force, N
  double power = 100;
  /// slider servo damping relative to its force (x power), s/m
  double damping = 0.1;
  /// torque damping spin about the vertical, N m s/rad
  double spin_friction = 0.05;
  /// shell friction coefficient, -
  double friction = 0.8;
  /// joint motor (velocity) or force PID (pid)
  ServoMode servo_mode = ServoMode::velocity;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "sphere") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "sphere");
};

/// The spherical robot. Motors: "slider_x", "slider_y", "slider_z" (mass positions along the
/// shell's body axes). Sensors: the same three slider positions (normalised), then "axis_x_z",
/// "axis_y_z", "axis_z_z" (the world z component of each body axis: the shell's tilt). 3 DOF.
/// Main body: the shell.
class Sphere : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = SphereConfig;
  /// sphere
  /// builds the sphere resting on the ground at (position.x, position.y), position.z above it;
  /// validates `config` first (throws InputError). The spin friction is applied on every physics
  /// step by a World step hook.
  Sphere(World& world, const SphereConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const SphereConfig& config() const { return cfg_; }
  /// the shell
  Body& shell() const { return *shell_; }

 private:
  SphereConfig cfg_;
  Body* shell_ = nullptr;
};

}  // namespace playful::physics
