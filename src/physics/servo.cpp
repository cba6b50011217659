// servo.cpp: position servos on joint axes (a velocity-controlled joint motor or a direct pid
// torque) and the mapping between motor values in [-1, 1] and joint positions.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "playful/physics/world.hpp"

namespace playful::physics {

double motor_to_position(double y, double min, double max) {
  // each half separately when the range straddles 0, so that y = 0 is position 0
  if (min < 0 && max > 0) return y >= 0 ? y * max : -y * min;
  return min + 0.5 * (y + 1.0) * (max - min);
}

double position_to_motor(double p, double min, double max) {
  if (min < 0 && max > 0) return p >= 0 ? p / max : -p / min;
  return 2.0 * (p - min) / (max - min) - 1.0;
}

void ServoConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void ServoConfig::bind(ParamTable& t, const std::string& p) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  t.real(p + ".min", min, Range::open(-inf, inf), "rad or m", "lower end of the range");
  t.real(p + ".max", max, Range::open(-inf, inf), "rad or m", "upper end of the range");
  t.real(p + ".power", power, Range::open(0, inf), "N m or N", "maximal torque or force");
  t.real(p + ".damping", damping, Range::closed_open(0, inf), "N m s/rad or N s/m",
         "viscous damping");
  t.real(p + ".max_velocity", max_velocity, Range::open(0, inf), "rad/s or m/s",
         "fastest commanded rate");
  t.real(p + ".gain", gain, Range::open(0, inf), "1/s",
         "velocity mode: rate per position error; pid: stiffness = gain power / range");
  t.choice(p + ".mode", mode, {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
           "effort: joint motor (velocity) or torque PID (pid)");
  t.real(p + ".stop_margin", stop_margin, {0, 1}, "-",
         "joint stops sit this fraction of the range beyond [min, max]");
  // the range must not be empty
  t.check([this, p] {
    if (!(min < max))
      throw InputError(p + ".min: " + format_real(min) + " is not below " + p + ".max " +
                       format_real(max));
  });
}

Servo::Servo(Joint& j, int axis, const ServoConfig& cfg, double timestep)
    : joint_(&j), axis_(axis), cfg_(cfg), timestep_(timestep), inertia_(j.axis_inertia(axis)) {
  set_power(cfg_.power, cfg_.damping);
  // joint stops a margin beyond the range (hinge stops must stay within [-pi, pi])
  const double margin = cfg_.stop_margin * (cfg_.max - cfg_.min);
  double lo = cfg_.min - margin;
  double hi = cfg_.max + margin;
  if (j.kind() != JointKind::slider) {
    lo = std::max(lo, -std::numbers::pi);
    hi = std::min(hi, std::numbers::pi);
  }
  j.set_limits(axis, lo, hi);
  // start at the motor value of the current position, so that a new servo holds still
  target_ = std::clamp(position_to_motor(position(), cfg_.min, cfg_.max), -1.0, 1.0);
  j.set_motor(axis, 0, cfg_.mode == ServoMode::velocity ? cfg_.power : 0.0);
}

void Servo::set_target(double y) { target_ = std::clamp(y, -1.0, 1.0); }

double Servo::position() const { return joint_->position(axis_); }

double Servo::sensor() const { return position_to_motor(position(), cfg_.min, cfg_.max); }

double Servo::to_position(double y) const { return motor_to_position(y, cfg_.min, cfg_.max); }

void Servo::set_power(double power, double damping) {
  cfg_.power = power;
  cfg_.damping = damping;
  // the pid damper's implicit factor, fixed until the damping changes
  implicit_ = 1.0 + cfg_.damping * timestep_ / inertia_;
}

void Servo::update() {
  const double error = to_position(target_) - position();
  const double rate = joint_->velocity(axis_);
  if (cfg_.mode == ServoMode::velocity) {
    // joint motor towards the target at a capped rate, plus viscous damping
    const double vel = std::clamp(cfg_.gain * error, -cfg_.max_velocity, cfg_.max_velocity);
    joint_->set_motor(axis_, vel, cfg_.power);
    joint_->add_effort(axis_, -cfg_.damping * rate);
  } else {
    // spring towards the target with damping, capped at the power (the joint motor was switched
    // off once in the constructor: no solver row). The damper acts on the rate the axis will have
    // at the end of the step (implicit Euler on the axis' own inertia I, other loads unknown), so
    // a strong damper on a light link slows it to rest instead of reversing it:
    // effort = (k e - c w) / (1 + c h / I)
    const double stiffness = cfg_.gain * cfg_.power / (cfg_.max - cfg_.min);
    const double effort =
        std::clamp((stiffness * error - cfg_.damping * rate) / implicit_, -cfg_.power, cfg_.power);
    joint_->add_effort(axis_, effort);
  }
}

}  // namespace playful::physics
