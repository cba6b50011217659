// snake.hpp: chains of segments laid along x: the planar and 3D servo snakes, the flat-footed
// snake, the hurling snake (balls on ball joints, pushed at the head) and the long snake (hinges
// about alternating axes).
#pragma once

#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/physics/robot.hpp"

namespace playful::physics {

/// Which snake.
enum class SnakeKind {
  planar,   ///< capsules on hinges about the vertical: segments - 1 servos
  servo3d,  ///< capsules on universal joints (vertical, then lateral axis): 2 (segments - 1) servos
  flatfoot,    ///< the 3D snake whose two end segments are flat boxes
  hurling,     ///< balls on ball joints; two force motors push the head in the plane
  alternating  ///< capsules on hinges, about the vertical and the lateral axis in turn: segments -
               ///< 1 servos
};

/// Everything that describes a snake. SI units; angles in rad. Defaults are the reference snakes.
struct SnakeConfig {
  /// planar|servo3d|flatfoot|hurling|alternating
  SnakeKind kind = SnakeKind::planar;
  /// number of segments (or balls), -
  int segments = 10;
  /// friction coefficient of every capsule and foot (the hurling snake's balls: ball_friction), -
  double friction = 0.8;

  // capsule segments (planar, servo3d, flatfoot, alternating)
  /// capsule radius, m
  double segment_radius = 0.16;
  /// capsule length = distance between joints, m
  double segment_length = 0.8;
  /// capsule mass, kg
  double segment_mass = 0.1;
  /// servo range +- about straight (pi/4), rad
  double joint_range = std::numbers::pi / 4;
  /// servo torque, N m
  double power = 1.0;
  /// servo damping relative to its torque (x power), s/rad
  double joint_friction = 0.02;
  /// joint motor (velocity) or torque PID (pid)
  ServoMode servo_mode = ServoMode::velocity;

  // flat feet: the end segments of the flatfoot snake
  /// foot box length along the snake (x), m
  double foot_length = 1.44;
  /// foot box width across the snake (y), m
  double foot_width = 2.4;
  /// foot box height, m
  double foot_height = 0.24;
  /// foot mass, kg
  double foot_mass = 0.3;

  // hurling snake
  /// ball radius, m
  double ball_radius = 0.173;
  /// distance between neighbouring ball centres, m
  double ball_spacing = 0.38;
  /// ball mass, kg
  double ball_mass = 1.0;
  /// friction coefficient of the balls, -. With the floor's 1.0 (the geometric mean) a ball
  /// slides on the floor at 0.3 and on another ball at 0.09: the original's (lpzrobots'
  /// frictionGround 0.3, multiplied by the other surface's), under which a full push (3 N) can
  /// drag the head (1 kg, 2.9 N of friction at 9.81)
  double ball_friction = 0.09;
  /// force on the head per unit motor value, N
  double push_force = 3.0;
  /// sensor = head displacement per control step x this, 1/m
  double displacement_gain = 20;
  /// neighbouring balls touch each other, as in the original (lpzrobots' HurlingSnake joins them
  /// without ignoring their collision): a ball joint then bends at most about 49 degrees before
  /// the two balls meet. false lets joined balls pass through each other, so that the head can
  /// fold back over its neighbour and wedge itself against the next ball (docs/bodies.md), -
  bool neighbour_contacts = true;

  /// throws InputError naming the first bad member (its full key under `prefix`) and its value
  void validate(const std::string& prefix = "snake") const;
  /// declares every member in `table` under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "snake");
};

/// A snake lying straight along x, its head (segment 0) at the +x end, its middle at the given
/// position. Servo snakes: motors and sensors are the joint servos from head to tail, named
/// "yaw_<i>" (planar), "yaw_<i>", "pitch_<i>" (3D, interleaved) or, alternating, "yaw_<i>" for
/// even and "pitch_<i>" for odd joints i (the head's joint turns about the vertical); motors at 0
/// hold it straight.
/// Hurling snake: motors "push_x", "push_y" (force push_force y on the head, in the plane);
/// sensors "head_dx", "head_dy" (the head's planar displacement since the previous sense(), times
/// displacement_gain: sense() must be called once per control step); its state() is the head's
/// planar position at the previous sense(). Main body: the middle segment.
class Snake : public ServoRobot {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = SnakeConfig;
  /// snake
  /// builds the snake resting on the ground, centred at (position.x, position.y) and
  /// position.z above the ground; validates `config` first (throws InputError). The hurling
  /// snake's push is applied on every physics step by a World step hook.
  Snake(World& world, const SnakeConfig& config, Vec3 position = {0, 0, 0}, int group = 1);
  /// sets the push to zero: the step hook lives on in the World, as do the bodies
  ~Snake() override;
  Snake(const Snake&) = delete;
  Snake& operator=(const Snake&) = delete;
  /// the configuration it was built from
  const SnakeConfig& config() const { return cfg_; }
  /// the head segment (ball)
  Body& head() const { return *head_; }
  /// the hurling snake: the head's x and y at the previous sense(), m, which its displacement
  /// sensors subtract; the servo snakes: none
  std::vector<double> state() const override;
  /// the hurling snake takes the two numbers of state() (finite, within kMaxRestoredPosition), or
  /// none: then the head's position now, as at the start (the next displacement reads 0)
  void restore_state(std::span<const double> state) override;

 private:
  // the hurling push, shared with the world's step hook
  struct Push {
    Body* head = nullptr;
    double force = 0;
    double y[2] = {0, 0};
  };
  SnakeConfig cfg_;
  Body* head_ = nullptr;
  std::shared_ptr<Push> push_;
  Vec3 last_head_{0, 0, 0};
};

}  // namespace playful::physics
