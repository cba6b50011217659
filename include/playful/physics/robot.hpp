// robot.hpp: the Robot interface that the experiment loop drives, and ServoRobot, the building
// kit for bodies made of shapes, joints and position servos (all library bodies use it, and so
// can a user's own).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "playful/physics/world.hpp"

namespace playful::physics {

/// A robot: named sensors and motors, sense and act, a main body for pose and cameras.
class Robot {
 public:
  virtual ~Robot() = default;
  /// a short name, e.g. "dog"
  virtual std::string name() const = 0;
  /// sensor names, fixed after construction (n entries)
  virtual const std::vector<std::string>& sensor_names() const = 0;
  /// motor names, fixed after construction (m entries)
  virtual const std::vector<std::string>& motor_names() const = 0;
  /// n
  std::size_t sensor_count() const { return sensor_names().size(); }
  /// m
  std::size_t motor_count() const { return motor_names().size(); }
  /// writes the n sensor values, each about [-1, 1]; throws std::invalid_argument on a wrong size
  virtual void sense(std::span<double> x) const = 0;
  /// takes the m motor values in [-1, 1]; throws std::invalid_argument on a wrong size
  virtual void act(std::span<const double> y) = 0;
  /// the body whose pose stands for the robot's (trunk, head, shell)
  virtual const Body& main_body() const = 0;
  /// the legs' last segments, which stand on the ground when it stands (for a four-legged body:
  /// front left, front right, hind left, hind right; for the hexapod front, middle and hind
  /// pairs, left before right); none for a body without legs
  virtual std::span<const Body* const> feet() const { return {}; }
  /// every body of the robot, the main body among them (a snake's from head to tail); none when
  /// the robot does not list them
  virtual std::span<const Body* const> parts() const { return {}; }
  /// holds the main body fixed to the world (true) or releases it (false)
  virtual void hold(bool held) = 0;
  /// true while held
  virtual bool held() const = 0;
  /// total mass, kg
  virtual double mass() const = 0;
  /// degrees of freedom of the joints (not counting the free body's 6)
  virtual int dof() const = 0;
  /// the robot's own state outside the world's bodies, joints and servos that its next sense()
  /// or act() depends on: a sensor's last reading, a filter, a counter, a phase, a random
  /// generator. A checkpoint saves these numbers exactly, so that a resumed run continues bit for
  /// bit. Empty (the default) for a robot whose sensors and motors read only the world.
  virtual std::vector<double> state() const { return {}; }
  /// sets the state that state() returned, on a robot built the same way, after its world was
  /// restored. An empty span (a checkpoint from before the robots' state) sets the state from the
  /// world as it is now, as the robot sets it when it is built, so that the run goes on. Throws
  /// InputError on any other size than state()'s and on a value the robot cannot take; the
  /// default takes only an empty span.
  virtual void restore_state(std::span<const double> state);
};

/// A robot built of bodies, joints and servos. Its sensors are its servos' positions (in the
/// order added) followed by any extra sensors; its motors are the servo targets followed by any
/// extra motors. Subclass it, or use it directly from a main.
class ServoRobot : public Robot {
 public:
  /// an empty robot in `world`; `group` tags its shapes in the scene (> 0)
  ServoRobot(World& world, std::string name, int group = 1);
  std::string name() const override { return name_; }
  const std::vector<std::string>& sensor_names() const override { return sensor_names_; }
  const std::vector<std::string>& motor_names() const override { return motor_names_; }
  void sense(std::span<double> x) const override;
  void act(std::span<const double> y) override;
  const Body& main_body() const override;
  void hold(bool held) override;
  bool held() const override { return hold_joint_ != nullptr; }
  double mass() const override;
  int dof() const override { return dof_; }

  // building
  /// adds a body (spec.group is set to the robot's); the first added is the main body unless set
  Body& add_body(BodySpec spec);
  /// adds a massless shape fixed to one of the robot's bodies (spec.offset relative to the body;
  /// spec.group is set to the robot's)
  void add_geom(Body& body, GeomSpec spec);
  /// chooses the main body
  void set_main_body(Body& body) { main_ = &body; }
  /// adds a leg's last segment to feet(), in the order of the legs
  void add_foot(const Body& body) { feet_.push_back(&body); }
  std::span<const Body* const> feet() const override { return feet_; }
  std::span<const Body* const> parts() const override { return parts_; }
  /// adds a hinge and counts its DOF
  Joint& add_hinge(Body& a, Body* b, const Vec3& anchor, const Vec3& axis);
  /// adds a universal joint and counts its DOF
  Joint& add_universal(Body& a, Body* b, const Vec3& anchor, const Vec3& axis1, const Vec3& axis2);
  /// adds a slider and counts its DOF
  Joint& add_slider(Body& a, Body* b, const Vec3& axis);
  /// adds a ball joint and counts its DOF
  Joint& add_ball(Body& a, Body* b, const Vec3& anchor);
  /// adds a fixed joint (no DOF)
  Joint& add_fixed(Body& a, Body* b);
  /// adds a servo, its sensor and its motor, both named `name`
  Servo& add_servo(const std::string& name, Joint& joint, int axis, const ServoConfig& config);
  /// adds a sensor computed by `read` (called in sense(); must not allocate)
  void add_sensor(const std::string& name, std::function<double()> read);
  /// adds a motor applied by `apply` (called in act() with the value in [-1, 1])
  void add_motor(const std::string& name, std::function<void(double)> apply);
  /// the servos, in order
  const std::vector<Servo*>& servos() const { return servos_; }
  /// the bodies, in order
  const std::vector<Body*>& bodies() const { return bodies_; }
  /// the world it lives in
  World& world() const { return *world_; }
  /// scales every servo's power and damping from its configured values
  void scale_servos(double power_factor, double damping_factor);

 private:
  World* world_;
  std::string name_;
  int group_;
  Body* main_ = nullptr;
  std::vector<const Body*> feet_;
  std::vector<const Body*> parts_;  // bodies_, read-only
  Joint* hold_joint_ = nullptr;
  int dof_ = 0;
  std::vector<Body*> bodies_;
  std::vector<Servo*> servos_;
  std::vector<ServoConfig> servo_configs_;
  std::vector<std::function<double()>> extra_sensors_;
  std::vector<std::function<void(double)>> extra_motors_;
  std::vector<std::string> sensor_names_;
  std::vector<std::string> motor_names_;
};

}  // namespace playful::physics
