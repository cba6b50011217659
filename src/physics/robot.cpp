// robot.cpp: the Robot default of restore_state, and ServoRobot, the generic robot of bodies,
// joints and position servos.
#include "playful/physics/robot.hpp"

#include <algorithm>
#include <stdexcept>

#include "playful/errors.hpp"

namespace playful::physics {

void Robot::restore_state(std::span<const double> state) {
  if (!state.empty())
    throw InputError("robot state: " + std::to_string(state.size()) + " values, the robot '" +
                     name() + "' has none");
}

ServoRobot::ServoRobot(World& world, std::string name, int group)
    : world_(&world), name_(std::move(name)), group_(group) {}

void ServoRobot::sense(std::span<double> x) const {
  if (x.size() != sensor_names_.size())
    throw std::invalid_argument(name_ + ".sense: expected " + std::to_string(sensor_names_.size()) +
                                " sensor values, got " + std::to_string(x.size()));
  // servo positions, then extra sensors
  std::size_t i = 0;
  for (const Servo* s : servos_) x[i++] = s->sensor();
  for (const auto& read : extra_sensors_) x[i++] = read();
}

void ServoRobot::act(std::span<const double> y) {
  if (y.size() != motor_names_.size())
    throw std::invalid_argument(name_ + ".act: expected " + std::to_string(motor_names_.size()) +
                                " motor values, got " + std::to_string(y.size()));
  // servo targets, then extra motors
  std::size_t i = 0;
  for (Servo* s : servos_) s->set_target(y[i++]);
  for (const auto& apply : extra_motors_) apply(std::clamp(y[i++], -1.0, 1.0));
}

const Body& ServoRobot::main_body() const {
  if (!main_) throw std::logic_error(name_ + ": the robot has no body");
  return *main_;
}

void ServoRobot::hold(bool held) {
  if (held && !hold_joint_) {
    if (!main_) throw std::logic_error(name_ + ".hold: the robot has no body");
    hold_joint_ = &world_->add_fixed(*main_, nullptr);
  } else if (!held && hold_joint_) {
    world_->remove_joint(*hold_joint_);
    hold_joint_ = nullptr;
  }
}

double ServoRobot::mass() const {
  double m = 0;
  for (const Body* b : bodies_) m += b->mass();
  return m;
}

Body& ServoRobot::add_body(BodySpec spec) {
  spec.geom.group = group_;
  Body& b = world_->add_body(spec);
  bodies_.push_back(&b);
  parts_.push_back(&b);
  if (!main_) main_ = &b;
  return b;
}

void ServoRobot::add_geom(Body& body, GeomSpec spec) {
  spec.group = group_;
  world_->add_geom(body, spec);
}

Joint& ServoRobot::add_hinge(Body& a, Body* b, const Vec3& anchor, const Vec3& axis) {
  dof_ += 1;
  return world_->add_hinge(a, b, anchor, axis);
}

Joint& ServoRobot::add_universal(Body& a, Body* b, const Vec3& anchor, const Vec3& axis1,
                                 const Vec3& axis2) {
  dof_ += 2;
  return world_->add_universal(a, b, anchor, axis1, axis2);
}

Joint& ServoRobot::add_slider(Body& a, Body* b, const Vec3& axis) {
  dof_ += 1;
  return world_->add_slider(a, b, axis);
}

Joint& ServoRobot::add_ball(Body& a, Body* b, const Vec3& anchor) {
  dof_ += 3;
  return world_->add_ball(a, b, anchor);
}

Joint& ServoRobot::add_fixed(Body& a, Body* b) { return world_->add_fixed(a, b); }

Servo& ServoRobot::add_servo(const std::string& name, Joint& joint, int axis,
                             const ServoConfig& config) {
  // servo names go before any extra sensors and motors, matching sense() and act()
  Servo& s = world_->add_servo(joint, axis, config);
  const auto at = static_cast<std::ptrdiff_t>(servos_.size());
  servos_.push_back(&s);
  servo_configs_.push_back(config);
  sensor_names_.insert(sensor_names_.begin() + at, name);
  motor_names_.insert(motor_names_.begin() + at, name);
  return s;
}

void ServoRobot::add_sensor(const std::string& name, std::function<double()> read) {
  extra_sensors_.push_back(std::move(read));
  sensor_names_.push_back(name);
}

void ServoRobot::add_motor(const std::string& name, std::function<void(double)> apply) {
  extra_motors_.push_back(std::move(apply));
  motor_names_.push_back(name);
}

void ServoRobot::scale_servos(double power_factor, double damping_factor) {
  for (std::size_t i = 0; i < servos_.size(); ++i)
    servos_[i]->set_power(servo_configs_[i].power * power_factor,
                          servo_configs_[i].damping * damping_factor);
}

}  // namespace playful::physics
