// dog.cpp: the dog and the hippodog built from the playful physics API only.
#include "playful/robots/dog/dog.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace playful::physics {

namespace {

constexpr double kPi = std::numbers::pi;

// direction of a leg segment hanging at `angle` from the vertical, positive forward (+x)
Vec3 leg_direction(double angle) { return {std::sin(angle), 0, -std::cos(angle)}; }

// one leg's layout relative to its hip, in the trunk's frame
struct LegLayout {
  Vec3 knee;   // joint between upper and lower leg
  Vec3 ankle;  // lower end of the lower leg
  Vec3 toe;    // lower end of the foot (hind legs)
  double upper_angle;
  double lower_angle;
  double foot_angle;
  double reach;  // depth of the lowest surface point below the hip, m
};

LegLayout layout_leg(const DogConfig& c, bool front) {
  LegLayout l{};
  const double length = front ? c.front_leg_length : c.hind_leg_length;
  l.upper_angle = front ? c.front_hip_angle : c.hind_hip_angle;
  l.lower_angle = front ? l.upper_angle - c.knee_angle : l.upper_angle + c.knee_angle;
  l.foot_angle = l.lower_angle + c.ankle_angle;
  l.knee = scale(leg_direction(l.upper_angle), length);
  l.ankle = add(l.knee, scale(leg_direction(l.lower_angle), length));
  l.toe = add(l.ankle, scale(leg_direction(l.foot_angle), c.foot_length));
  // the splay outward turns the leg's plane about x, which shortens every depth by its cosine
  const double depth = std::cos(c.leg_splay);
  l.reach = -std::min({l.knee[2], l.ankle[2]}) * depth + c.leg_radius;
  if (!front) l.reach = std::max(l.reach, -std::min(l.ankle[2], l.toe[2]) * depth + c.foot_radius);
  return l;
}

// a vector of a leg's plane turned outward by `splay` about x (to +y for a left leg)
Vec3 splayed(const Vec3& v, double splay, bool left) {
  const double s = std::sin(left ? splay : -splay);
  const double c = std::cos(splay);
  return {v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]};
}

// part colours: left legs blue, right legs orange, hind ones darker
Colour leg_colour(bool front, bool left, double shade) {
  const float k = static_cast<float>(shade * (front ? 1.0 : 0.7));
  return left ? Colour{0.30f * k, 0.50f * k, 0.95f * k, 1}
              : Colour{0.95f * k, 0.50f * k, 0.20f * k, 1};
}

}  // namespace

void DogConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void DogConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.flag(p + "spherical_trunk", spherical_trunk, "hippodog: a sphere trunk instead of the box");
  t.real(p + "trunk_length", trunk_length, {0.1, 10}, "m", "box trunk length along x");
  t.real(p + "trunk_width", trunk_width, {0.1, 10}, "m",
         "box trunk width along y, sets the hip spread");
  t.real(p + "trunk_height", trunk_height, {0.02, 10}, "m", "box trunk height");
  t.real(p + "trunk_radius", trunk_radius, {0.05, 10}, "m", "sphere trunk radius");
  t.real(p + "trunk_mass", trunk_mass, {0.01, 100}, "kg", "trunk mass");
  t.real(p + "sphere_lift", sphere_lift, {0, 1}, "-",
         "sphere trunk centre above the hips, in leg lengths");
  t.real(p + "neck_radius", neck_radius, {0.005, 1}, "m", "neck capsule radius");
  t.real(p + "neck_length", neck_length, {0.01, 2}, "m", "neck capsule length");
  t.real(p + "neck_mass", neck_mass, {0.001, 10}, "kg", "neck mass");
  t.real(p + "neck_tilt", neck_tilt, {0, kPi / 2}, "rad",
         "neck elevation above the forward horizontal");
  t.real(p + "head_radius", head_radius, {0.005, 1}, "m", "head capsule radius");
  t.real(p + "head_length", head_length, {0.01, 2}, "m", "head capsule length");
  t.real(p + "head_mass", head_mass, {0.001, 10}, "kg", "head mass");
  t.real(p + "tail_radius", tail_radius, {0.005, 1}, "m", "tail capsule radius");
  t.real(p + "tail_length", tail_length, {0.01, 2}, "m", "tail capsule length");
  t.real(p + "tail_mass", tail_mass, {0.001, 10}, "kg", "tail mass");
  t.real(p + "tail_tilt", tail_tilt, {-kPi / 2, kPi / 2}, "rad",
         "tail elevation above the backward horizontal");
  t.real(p + "leg_distance", leg_distance, {0.1, 10}, "m", "front to hind hip distance along x");
  t.real(p + "leg_radius", leg_radius, {0.005, 1}, "m", "leg capsule radius");
  t.real(p + "front_leg_length", front_leg_length, {0.02, 5}, "m",
         "front upper and lower leg length");
  t.real(p + "hind_leg_length", hind_leg_length, {0.02, 5}, "m", "hind upper and lower leg length");
  t.real(p + "upper_leg_mass", upper_leg_mass, {0.001, 10}, "kg", "upper leg mass");
  t.real(p + "lower_leg_mass", lower_leg_mass, {0.001, 10}, "kg", "lower leg mass");
  t.real(p + "foot_radius", foot_radius, {0.005, 1}, "m", "hind foot capsule radius");
  t.real(p + "foot_length", foot_length, {0.01, 2}, "m", "hind foot capsule length");
  t.real(p + "foot_mass", foot_mass, {0.001, 10}, "kg", "hind foot mass");
  t.real(p + "front_hip_angle", front_hip_angle, {-kPi / 2, kPi / 2}, "rad",
         "initial front hip angle");
  t.real(p + "hind_hip_angle", hind_hip_angle, {-kPi / 2, kPi / 2}, "rad",
         "initial hind hip angle");
  t.real(p + "knee_angle", knee_angle, {0, kPi / 2}, "rad", "initial knee bend");
  t.real(p + "ankle_angle", ankle_angle, {-kPi / 2, kPi / 2}, "rad", "initial ankle angle");
  t.real(p + "leg_splay", leg_splay, {0, kPi / 4}, "rad",
         "initial outward splay of every leg from the vertical");
  t.real(p + "friction", friction, {0, 100}, "-", "friction coefficient of every part");
  t.real(p + "foot_friction_factor", foot_friction_factor, {0, 100}, "-",
         "the feet's friction (front lower legs, hind feet) as a multiple of friction");
  t.real(p + "neck_range", neck_range, {0.01, kPi}, "rad", "neck servo range +-");
  t.real(p + "neck_power", neck_power, Range::positive(1000), "N m", "neck servo torque");
  t.real(p + "neck_damping", neck_damping, {0, 1000}, "s/rad",
         "neck servo damping, relative to its torque");
  t.real(p + "tail_range", tail_range, {0.01, kPi}, "rad", "tail servo range +-");
  t.real(p + "tail_power", tail_power, Range::positive(1000), "N m", "tail servo torque");
  t.real(p + "tail_damping", tail_damping, {0, 1000}, "s/rad",
         "tail servo damping, relative to its torque");
  t.real(p + "hip_range", hip_range, {0.01, kPi}, "rad", "hip servo range +-");
  t.real(p + "hip_power", hip_power, Range::positive(1000), "N m", "hip servo torque");
  t.real(p + "hip_damping", hip_damping, {0, 1000}, "s/rad",
         "hip servo damping, relative to its torque");
  t.real(p + "knee_range", knee_range, {0.01, kPi}, "rad", "knee servo range +-");
  t.real(p + "knee_power", knee_power, Range::positive(1000), "N m", "knee servo torque");
  t.real(p + "knee_damping", knee_damping, {0, 1000}, "s/rad",
         "knee servo damping, relative to its torque");
  t.real(p + "ankle_min", ankle_min, {-kPi, -0.01}, "rad", "ankle servo range lower end");
  t.real(p + "ankle_max", ankle_max, {0.01, kPi}, "rad", "ankle servo range upper end");
  t.real(p + "ankle_power", ankle_power, Range::positive(1000), "N m", "ankle servo torque");
  t.real(p + "ankle_damping", ankle_damping, {0, 1000}, "s/rad",
         "ankle servo damping, relative to its torque");
  t.flag(p + "hip_abduction", hip_abduction,
         "a second hip axis (abduction, sideways) with its own servo");
  t.real(p + "abduction_range", abduction_range, {0.01, kPi / 2}, "rad",
         "abduction servo range +-, positive outward");
  t.real(p + "abduction_power", abduction_power, Range::positive(1000), "N m",
         "abduction servo torque");
  t.real(p + "abduction_damping", abduction_damping, {0, 1000}, "s/rad",
         "abduction servo damping, relative to its torque");
  t.real(p + "power_factor", power_factor, Range::positive(100), "-",
         "multiplies every servo's torque and so its viscous damping");
  t.real(p + "damping_factor", damping_factor, {0, 100}, "-", "multiplies every servo's damping");
  t.choice(p + "servo_mode", servo_mode,
           {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
           "servo effort: joint motor (velocity) or torque PID (pid)");
  t.flag(p + "support_box", support_box,
         "carry the invisible support box (touches the ground only)");
  t.real(p + "support_length", support_length, {0.01, 20}, "m", "support box length along x");
  t.real(p + "support_width", support_width, {0.01, 20}, "m", "support box width along y");
  t.real(p + "support_height", support_height, {0.01, 20}, "m", "support box height");
  t.real(p + "support_bottom", support_bottom, {-10, 10}, "m",
         "support box lower face above the trunk centre");
}

DogConfig hippodog_config() {
  // a sphere instead of the box and no support box; the hips with a second axis, so that a
  // hippodog on its side can swing its legs against the floor, spread wider (0.8 instead of
  // 0.667) and level with the sphere's centre (docs/bodies.md, "Hippodog")
  DogConfig c;
  c.spherical_trunk = true;
  c.support_box = false;
  c.hip_abduction = true;
  c.trunk_width = 0.8;
  c.sphere_lift = 0.0;
  return c;
}

Dog::Dog(World& world, const DogConfig& config, Vec3 position, int group)
    : ServoRobot(world, config.spherical_trunk ? "hippodog" : "dog", group), cfg_(config) {
  cfg_.validate();
  const DogConfig& c = cfg_;
  const std::string n = name() + ".";
  Material surface;
  surface.friction = c.friction;
  Material sole = surface;
  sole.friction = c.friction * c.foot_friction_factor;

  // legs laid out relative to the hips; the lowest surface point touches the ground
  const LegLayout front = layout_leg(c, true);
  const LegLayout hind = layout_leg(c, false);
  leg_length_ = std::max(front.reach, hind.reach);
  const double hip_z = leg_length_ + position[2] + 0.002;
  const double trunk_z = c.spherical_trunk ? hip_z + c.sphere_lift * leg_length_ : hip_z;
  const Vec3 centre{position[0], position[1], trunk_z};
  auto at = [&](const Vec3& local) { return add(centre, local); };

  // helper: a capsule body from world point a to world point b
  auto capsule = [&](const std::string& part, double radius, const Vec3& a, const Vec3& b,
                     double mass, Colour colour, const Material& material) -> Body& {
    BodySpec s;
    s.name = n + part;
    s.geom.shape = Shape::capsule(radius, norm(sub(b, a)));
    s.mass = mass;
    s.pose.position = scale(add(a, b), 0.5);
    s.pose.rotation = z_onto(sub(b, a));
    s.geom.material = material;
    s.geom.colour = colour;
    return add_body(s);
  };
  // damping figures are relative to the power: viscous coefficient = power x damping
  auto servo_config = [&](double lo, double hi, double power, double damping) {
    ServoConfig s;
    s.min = lo;
    s.max = hi;
    s.power = power;
    s.damping = power * damping;
    s.mode = c.servo_mode;
    return s;
  };

  // trunk
  BodySpec ts;
  ts.name = n + "trunk";
  ts.geom.shape = c.spherical_trunk ? Shape::sphere(c.trunk_radius)
                                    : Shape::box(c.trunk_length, c.trunk_width, c.trunk_height);
  ts.mass = c.trunk_mass;
  ts.pose.position = centre;
  ts.geom.material = surface;
  ts.geom.colour = {0.78f, 0.58f, 0.32f, 1};
  trunk_ = &add_body(ts);
  set_main_body(*trunk_);

  // support box: massless, invisible, touches the ground only (never barriers)
  if (c.support_box) {
    GeomSpec g;
    g.shape = Shape::box(c.support_length, c.support_width, c.support_height);
    g.offset.position = {0, 0, c.support_bottom + c.support_height / 2};
    g.material = surface;
    g.visible = false;
    g.category = category::support;
    g.mask = category::ground;
    g.group = group;
    this->world().add_geom(*trunk_, g);
  }

  // neck with the head on it, and the tail
  const Vec3 forward_up{std::cos(c.neck_tilt), 0, std::sin(c.neck_tilt)};
  const Vec3 backward_up{-std::cos(c.tail_tilt), 0, std::sin(c.tail_tilt)};
  const Vec3 neck_base = c.spherical_trunk ? at(scale(forward_up, c.trunk_radius))
                                           : at({c.trunk_length / 2, 0, c.trunk_height / 2});
  const Vec3 tail_base = c.spherical_trunk ? at(scale(backward_up, c.trunk_radius))
                                           : at({-c.trunk_length / 2, 0, c.trunk_height / 4});
  const Vec3 neck_tip = add(neck_base, scale(forward_up, c.neck_length));
  Body& neck = capsule("neck", c.neck_radius, neck_base, neck_tip, c.neck_mass + c.head_mass,
                       {0.85f, 0.68f, 0.42f, 1}, surface);
  {
    GeomSpec head;
    head.shape = Shape::capsule(c.head_radius, c.head_length);
    const Pose np = neck.pose();
    const Mat3 inv = transpose(np.rotation);
    const Vec3 head_centre = add(neck_tip, {c.head_length / 2, 0, 0});
    head.offset.position = rotate(inv, sub(head_centre, np.position));
    head.offset.rotation = multiply(inv, z_onto({1, 0, 0}));
    head.material = surface;
    head.colour = {0.90f, 0.75f, 0.50f, 1};
    head.group = group;
    this->world().add_geom(neck, head);
  }
  Body& tail =
      capsule("tail", c.tail_radius, tail_base, add(tail_base, scale(backward_up, c.tail_length)),
              c.tail_mass, {0.60f, 0.42f, 0.22f, 1}, surface);
  Joint& neck_joint = add_hinge(neck, trunk_, neck_base, {0, 0, 1});
  Joint& tail_joint = add_hinge(tail, trunk_, tail_base, {0, 1, 0});

  // legs: front left, front right, hind left, hind right
  std::array<Joint*, 4> hips{};
  std::array<Joint*, 4> knees{};
  std::array<Joint*, 2> ankles{};
  static constexpr std::array<const char*, 4> kLegNames = {"front_left", "front_right", "hind_left",
                                                           "hind_right"};
  const double hip_y = c.trunk_width / 2 + c.leg_radius;
  for (int i = 0; i < 4; ++i) {
    const bool is_front = i < 2;
    const bool left = i % 2 == 0;
    const LegLayout& l = is_front ? front : hind;
    const std::string leg = kLegNames[static_cast<std::size_t>(i)];
    const Vec3 hip{position[0] + (is_front ? 1 : -1) * c.leg_distance / 2,
                   position[1] + (left ? 1 : -1) * hip_y, hip_z};
    const Vec3 knee = add(hip, splayed(l.knee, c.leg_splay, left));
    const Vec3 ankle = add(hip, splayed(l.ankle, c.leg_splay, left));
    // the leg's hinge axes, turned with its plane
    const Vec3 lateral = splayed({0, 1, 0}, c.leg_splay, left);
    const Vec3 medial = scale(lateral, -1);
    Body& upper = capsule("upper_leg_" + leg, c.leg_radius, hip, knee, c.upper_leg_mass,
                          leg_colour(is_front, left, 1.0), surface);
    Body& lower = capsule("lower_leg_" + leg, c.leg_radius, knee, ankle, c.lower_leg_mass,
                          leg_colour(is_front, left, 0.85), is_front ? sole : surface);
    // the hip: a hinge about the lateral axis, or with abduction a universal joint, its first
    // axis on the trunk along x (positive: the leg outward), its second on the leg (the hinge's)
    hips[static_cast<std::size_t>(i)] =
        c.hip_abduction
            ? &add_universal(*trunk_, &upper, hip, left ? Vec3{-1, 0, 0} : Vec3{1, 0, 0}, lateral)
            : &add_hinge(upper, trunk_, hip, medial);
    knees[static_cast<std::size_t>(i)] =
        &add_hinge(lower, &upper, knee, is_front ? medial : lateral);
    this->world().ignore_collision(lower, *trunk_);
    // the front legs stand on their lower legs, the hind legs on their feet
    if (is_front) {
      add_foot(lower);
    } else {
      Body& foot =
          capsule("foot_" + leg, c.foot_radius, ankle, add(hip, splayed(l.toe, c.leg_splay, left)),
                  c.foot_mass, leg_colour(is_front, left, 0.6), sole);
      ankles[static_cast<std::size_t>(i - 2)] = &add_hinge(foot, &lower, ankle, medial);
      this->world().ignore_collision(foot, *trunk_);
      add_foot(foot);
    }
  }

  // servos in the documented order: neck, tail, hips, knees, ankles
  add_servo("neck", neck_joint, 0,
            servo_config(-c.neck_range, c.neck_range, c.neck_power, c.neck_damping));
  add_servo("tail", tail_joint, 0,
            servo_config(-c.tail_range, c.tail_range, c.tail_power, c.tail_damping));
  for (std::size_t i = 0; i < 4; ++i)
    add_servo(std::string("hip_") + kLegNames[i], *hips[i], c.hip_abduction ? 1 : 0,
              servo_config(-c.hip_range, c.hip_range, c.hip_power, c.hip_damping));
  for (std::size_t i = 0; i < 4; ++i)
    add_servo(std::string("knee_") + kLegNames[i], *knees[i], 0,
              servo_config(-c.knee_range, c.knee_range, c.knee_power, c.knee_damping));
  for (std::size_t i = 0; i < 2; ++i)
    add_servo(std::string("ankle_") + kLegNames[i + 2], *ankles[i], 0,
              servo_config(c.ankle_min, c.ankle_max, c.ankle_power, c.ankle_damping));
  if (c.hip_abduction)
    for (std::size_t i = 0; i < 4; ++i)
      add_servo(std::string("abduct_") + kLegNames[i], *hips[i], 0,
                servo_config(-c.abduction_range, c.abduction_range, c.abduction_power,
                             c.abduction_damping));
  scale_servos(c.power_factor, c.power_factor * c.damping_factor);
}

}  // namespace playful::physics
