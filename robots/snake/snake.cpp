// snake.cpp: the snakes built from the playful physics API only.
#include "playful/robots/snake/snake.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace playful::physics {

void SnakeConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void SnakeConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.choice(p + "kind", kind,
           {{"planar", SnakeKind::planar},
            {"servo3d", SnakeKind::servo3d},
            {"flatfoot", SnakeKind::flatfoot},
            {"hurling", SnakeKind::hurling},
            {"alternating", SnakeKind::alternating}},
           "which snake");
  t.integer(p + "segments", segments, {2, 200}, "-", "number of segments (balls)");
  t.real(p + "friction", friction, {0, 100}, "-",
         "friction coefficient of every capsule and foot (not the balls)");
  t.real(p + "segment_radius", segment_radius, {0.01, 5}, "m", "capsule radius");
  t.real(p + "segment_length", segment_length, {0.02, 20}, "m", "capsule length, joint to joint");
  t.real(p + "segment_mass", segment_mass, {0.001, 100}, "kg", "capsule mass");
  t.real(p + "joint_range", joint_range, {0.01, 1.5}, "rad", "servo range +- about straight");
  t.real(p + "power", power, Range::positive(1000), "N m", "servo torque");
  t.real(p + "joint_friction", joint_friction, {0, 100}, "s/rad",
         "servo damping, relative to its torque");
  t.choice(p + "servo_mode", servo_mode,
           {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
           "servo effort: joint motor (velocity) or torque PID (pid)");
  t.real(p + "foot_length", foot_length, {0.01, 20}, "m", "flat foot length along the snake");
  t.real(p + "foot_width", foot_width, {0.01, 20}, "m", "flat foot width across the snake");
  t.real(p + "foot_height", foot_height, {0.01, 5}, "m", "flat foot height");
  t.real(p + "foot_mass", foot_mass, {0.001, 100}, "kg", "flat foot mass");
  t.real(p + "ball_radius", ball_radius, {0.01, 5}, "m", "hurling snake ball radius");
  t.real(p + "ball_spacing", ball_spacing, {0.02, 20}, "m", "distance between ball centres");
  t.real(p + "ball_mass", ball_mass, {0.001, 100}, "kg", "hurling snake ball mass");
  t.real(p + "ball_friction", ball_friction, {0, 100}, "-",
         "friction coefficient of the hurling snake's balls");
  t.real(p + "push_force", push_force, {0, 1000}, "N", "force on the head per unit motor value");
  t.real(p + "displacement_gain", displacement_gain, Range::positive(1e4), "1/m",
         "head displacement per control step to sensor value");
  t.flag(p + "neighbour_contacts", neighbour_contacts,
         "hurling snake: neighbouring balls touch each other (false: joined balls pass through "
         "each other)");
}

namespace {

const char* kind_name(SnakeKind k) {
  switch (k) {
    case SnakeKind::planar:
      return "snake";
    case SnakeKind::servo3d:
      return "snake3d";
    case SnakeKind::flatfoot:
      return "flatsnake";
    case SnakeKind::hurling:
      return "hurlingsnake";
    case SnakeKind::alternating:
      return "longsnake";
  }
  return "snake";
}

// colours along the body: a green gradient from head to tail
Colour segment_colour(int i, int n) {
  const float f = n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.0f;
  return {0.25f + 0.35f * f, 0.75f - 0.25f * f, 0.25f, 1};
}

}  // namespace

Snake::Snake(World& world, const SnakeConfig& config, Vec3 position, int group)
    : ServoRobot(world, kind_name(config.kind), group), cfg_(config) {
  cfg_.validate();
  const SnakeConfig& c = cfg_;
  const int n = c.segments;
  const std::string prefix = name() + ".";
  const bool balls = c.kind == SnakeKind::hurling;
  Material surface;
  surface.friction = balls ? c.ball_friction : c.friction;
  const double spacing = balls ? c.ball_spacing : c.segment_length;
  const double feet_height = c.kind == SnakeKind::flatfoot ? c.foot_height / 2 : 0;
  const double axis_z =
      position[2] + 0.001 + std::max(balls ? c.ball_radius : c.segment_radius, feet_height);

  // segment centres along x, head (index 0) at the +x end; flat feet reach out beyond the joints
  auto joint_x = [&](int i) { return position[0] + ((n - 1) / 2.0 - i - 0.5) * spacing; };
  std::vector<Body*> parts;
  for (int i = 0; i < n; ++i) {
    BodySpec s;
    s.name = prefix + "segment" + std::to_string(i);
    s.geom.material = surface;
    s.geom.colour = segment_colour(i, n);
    const double x = position[0] + ((n - 1) / 2.0 - i) * spacing;
    s.pose.position = {x, position[1], axis_z};
    const bool foot = c.kind == SnakeKind::flatfoot && (i == 0 || i == n - 1);
    if (balls) {
      s.geom.shape = Shape::sphere(c.ball_radius);
      s.mass = c.ball_mass;
    } else if (foot) {
      const double outward = i == 0 ? 1 : -1;
      s.geom.shape = Shape::box(c.foot_length, c.foot_width, c.foot_height);
      s.mass = c.foot_mass;
      s.pose.position = {joint_x(i == 0 ? 0 : n - 2) + outward * c.foot_length / 2, position[1],
                         position[2] + 0.001 + c.foot_height / 2};
      s.geom.colour = {0.55f, 0.45f, 0.25f, 1};
    } else {
      s.geom.shape = Shape::capsule(c.segment_radius, c.segment_length);
      s.mass = c.segment_mass;
      s.pose.rotation = z_onto({1, 0, 0});
    }
    if (i == 0) s.geom.colour = {0.85f, 0.30f, 0.20f, 1};
    parts.push_back(&add_body(s));
  }
  head_ = parts.front();
  set_main_body(*parts[static_cast<std::size_t>(n / 2)]);

  // joints between neighbours (jointed bodies never collide, but the hurling snake's balls may),
  // servos head to tail
  ServoConfig sc;
  sc.min = -c.joint_range;
  sc.max = c.joint_range;
  sc.power = c.power;
  sc.damping = c.power * c.joint_friction;
  sc.mode = c.servo_mode;
  for (int i = 0; i + 1 < n; ++i) {
    Body& a = *parts[static_cast<std::size_t>(i + 1)];
    Body* b = parts[static_cast<std::size_t>(i)];
    const Vec3 anchor{joint_x(i), position[1], axis_z};
    const std::string k = std::to_string(i);
    switch (c.kind) {
      case SnakeKind::planar:
        add_servo("yaw_" + k, add_hinge(a, b, anchor, {0, 0, 1}), 0, sc);
        break;
      case SnakeKind::servo3d:
      case SnakeKind::flatfoot: {
        Joint& j = add_universal(a, b, anchor, {0, 0, 1}, {0, 1, 0});
        add_servo("yaw_" + k, j, 0, sc);
        add_servo("pitch_" + k, j, 1, sc);
        break;
      }
      case SnakeKind::hurling:
        add_ball(a, b, anchor);
        if (c.neighbour_contacts) this->world().collide_joined(a, *b);
        break;
      case SnakeKind::alternating:
        // even joints turn about the vertical, odd ones about the lateral axis
        if (i % 2 == 0)
          add_servo("yaw_" + k, add_hinge(a, b, anchor, {0, 0, 1}), 0, sc);
        else
          add_servo("pitch_" + k, add_hinge(a, b, anchor, {0, 1, 0}), 0, sc);
        break;
    }
  }

  // the hurling snake's force motors (a step hook pushes every physics step) and its
  // displacement sensors
  if (balls) {
    push_ = std::make_shared<Push>();
    push_->head = head_;
    push_->force = c.push_force;
    this->world().add_step_hook([p = push_] {
      p->head->add_force({p->force * p->y[0], p->force * p->y[1], 0});
    });
    last_head_ = head_->position();
    add_motor("push_x", [p = push_.get()](double y) { p->y[0] = y; });
    add_motor("push_y", [p = push_.get()](double y) { p->y[1] = y; });
    add_sensor("head_dx", [this] {
      const double x = head_->position()[0];
      const double d = (x - last_head_[0]) * cfg_.displacement_gain;
      last_head_[0] = x;
      return d;
    });
    add_sensor("head_dy", [this] {
      const double y = head_->position()[1];
      const double d = (y - last_head_[1]) * cfg_.displacement_gain;
      last_head_[1] = y;
      return d;
    });
  }
}

Snake::~Snake() {
  if (push_) push_->y[0] = push_->y[1] = 0;
}

std::vector<double> Snake::state() const {
  if (cfg_.kind != SnakeKind::hurling) return {};
  return {last_head_[0], last_head_[1]};
}

void Snake::restore_state(std::span<const double> state) {
  if (cfg_.kind != SnakeKind::hurling) {
    Robot::restore_state(state);
    return;
  }
  // none saved: the head where it is now, as when the snake was built
  if (state.empty()) {
    last_head_ = head_->position();
    return;
  }
  if (state.size() != 2)
    throw InputError("robot state: " + std::to_string(state.size()) + " values, the robot '" +
                     name() + "' has 2 (the head's last x and y)");
  for (double v : state)
    if (!(std::abs(v) <= kMaxRestoredPosition))
      throw InputError("robot state: the head's last position " + format_real(v) +
                       " m is not finite or beyond " + format_real(kMaxRestoredPosition) + " m");
  last_head_[0] = state[0];
  last_head_[1] = state[1];
}

}  // namespace playful::physics
