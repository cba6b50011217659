// dog.hpp: the four-legged dog ("VierBeiner") and its round-bodied variant, the hippodog.
// 12 position servos: neck, tail, 4 hips, 4 knees, 2 hind ankles.
#pragma once

#include <numbers>
#include <string>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Everything that describes a dog. SI units; angles in rad. Defaults are the reference dog.
/// The trunk's long axis is x (the head at +x), its width y, z up. Leg angles are measured from
/// the vertical, positive swinging the segment's lower end forward (+x).
struct DogConfig {
  // trunk
  /// hippodog: a sphere trunk instead of the box, true|false
  bool spherical_trunk = false;
  /// box trunk length along x, m
  double trunk_length = 1.0;
  /// box trunk width along y (also sets the hip spread; with the sphere trunk only that), m
  double trunk_width = 0.667;
  /// box trunk height, m
  double trunk_height = 0.25;
  /// sphere trunk radius, m
  double trunk_radius = 0.5;
  /// trunk mass, kg
  double trunk_mass = 0.8;
  /// sphere trunk centre above the hips, fraction of leg length
  double sphere_lift = 0.1;

  // neck, head, tail
  /// neck capsule radius, m
  double neck_radius = 0.125;
  /// neck capsule length (straight part), m
  double neck_length = 0.167;
  /// neck mass, kg
  double neck_mass = 0.05;
  /// neck elevation above the forward horizontal, rad
  double neck_tilt = std::numbers::pi / 4;
  /// head capsule radius, m
  double head_radius = 0.125;
  /// head capsule length, m
  double head_length = 0.25;
  /// head mass (carried by the neck body), kg
  double head_mass = 0.05;
  /// tail capsule radius, m
  double tail_radius = 0.033;
  /// tail capsule length, m
  double tail_length = 0.333;
  /// tail mass, kg
  double tail_mass = 0.05;
  /// tail elevation above the backward horizontal, rad
  double tail_tilt = std::numbers::pi / 4;

  // legs
  /// distance between front and hind hips along x, m
  double leg_distance = 0.9;
  /// upper and lower leg capsule radius, m
  double leg_radius = 0.06;
  /// front upper (and lower) leg length, m
  double front_leg_length = 0.30;
  /// hind upper (and lower) leg length, m
  double hind_leg_length = 0.27;
  /// upper leg mass, kg
  double upper_leg_mass = 0.15;
  /// lower leg mass, kg
  double lower_leg_mass = 0.075;
  /// hind foot capsule radius, m
  double foot_radius = 0.05;
  /// hind foot capsule length, m
  double foot_length = 0.15;
  /// hind foot mass, kg
  double foot_mass = 0.05;
  /// initial front hip angle (pi/12), rad
  double front_hip_angle = std::numbers::pi / 12;
  /// initial hind hip angle, rad
  double hind_hip_angle = 0.0;
  /// initial knee bend (pi/5): front back, hind forward, rad
  double knee_angle = std::numbers::pi / 5;
  /// initial ankle angle (-pi/3), rad
  double ankle_angle = -std::numbers::pi / 3;
  /// initial outward splay of every leg from the vertical (its plane turned about x), rad
  double leg_splay = 0.0;
  /// friction coefficient of every part, -
  double friction = 0.8;
  /// the feet's friction (the front lower legs and the hind feet) as a multiple of friction, -
  double foot_friction_factor = 1.0;

  // servos: ranges about the initial pose, maximal torque, damping relative to the torque (the
  // viscous coefficient is power x damping, N m s/rad, so damping is a time constant in s)
  /// neck range +-, about the vertical, rad
  double neck_range = std::numbers::pi / 4;
  /// neck torque, N m
  double neck_power = 0.05;
  /// neck damping (x power), s/rad
  double neck_damping = 0.2;
  /// tail range +-, about the lateral axis, rad
  double tail_range = std::numbers::pi / 3;
  /// tail torque, N m
  double tail_power = 0.1;
  /// tail damping (x power), s/rad
  double tail_damping = 0.2;
  /// hip range +-, rad
  double hip_range = std::numbers::pi / 3;
  /// hip torque, N m
  double hip_power = 2.0;
  /// hip damping (x power), s/rad
  double hip_damping = 0.1;
  /// knee range +- (hind knees reversed), rad
  double knee_range = std::numbers::pi / 4;
  /// knee torque, N m
  double knee_power = 1.0;
  /// knee damping (x power), s/rad
  double knee_damping = 0.05;
  /// ankle range lower end (-pi/5), rad
  double ankle_min = -std::numbers::pi / 5;
  /// ankle range upper end (pi/3), rad
  double ankle_max = std::numbers::pi / 3;
  /// ankle torque, N m
  double ankle_power = 0.1;
  /// ankle damping (x power), s/rad
  double ankle_damping = 0.02;
  /// a second hip axis along the trunk's x (abduction, the leg swinging sideways), with a servo
  /// of its own after the ankles, true|false
  bool hip_abduction = false;
  /// abduction range +-, positive swinging the leg outward, rad
  double abduction_range = std::numbers::pi / 4;
  /// abduction torque, N m
  double abduction_power = 2.0;
  /// abduction damping (x power), s/rad
  double abduction_damping = 0.1;
  /// multiplies every servo's torque (and so its viscous damping), -
  double power_factor = 1.0;
  /// multiplies every servo's damping, -. With the torque servos (implicit damping) 3.5
  /// brings the dog's crossing times into the original's windows (docs/results.md)
  double damping_factor = 3.5;
  /// torque PID (pid: no solver rows, QuickStep 10 holds a standing dog like dWorldStep) or joint
  /// motor (velocity: one solver row each; QuickStep lets loaded joints creep)
  ServoMode servo_mode = ServoMode::pid;

  // support box: collision-only, massless, invisible, touches the ground only
  /// carry the support box on the back, true|false
  bool support_box = true;
  /// support box length along x, m
  double support_length = 1.6;
  /// support box width along y, m
  double support_width = 1.67;
  /// support box height along z, m
  double support_height = 2.0;
  /// its lower face above the trunk centre (0.35 m above the ground), m
  double support_bottom = -0.3;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "dog") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "dog");
};

/// The hippodog preset: the dog with a sphere trunk (radius 0.5, its centre level with the hips)
/// and no support box, so it can fall over; hips with abduction, 0.8 m apart across, so that it
/// gets back onto its feet by swinging its legs against the floor.
DogConfig hippodog_config();

/// The dog: trunk, neck with head, tail, two-segment legs, hind feet. Motors and sensors, in
/// order: neck, tail, hip_front_left, hip_front_right, hip_hind_left, hip_hind_right,
/// knee_front_left, knee_front_right, knee_hind_left, knee_hind_right, ankle_hind_left,
/// ankle_hind_right, and with hip_abduction abduct_front_left, abduct_front_right,
/// abduct_hind_left, abduct_hind_right. Motor 0 holds the initial pose. Main body: the trunk.
class Dog : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = DogConfig;
  /// legged
  /// builds the dog standing on the ground at (position.x, position.y), its lowest point
  /// position.z above the ground (0: standing); validates `config` first (throws InputError)
  Dog(World& world, const DogConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// the configuration it was built from
  const DogConfig& config() const { return cfg_; }
  /// the trunk
  Body& trunk() const { return *trunk_; }
  /// the hip height above the ground when standing, m (the leg length)
  double leg_length() const { return leg_length_; }

 private:
  DogConfig cfg_;
  Body* trunk_ = nullptr;
  double leg_length_ = 0;
};

}  // namespace playful::physics
