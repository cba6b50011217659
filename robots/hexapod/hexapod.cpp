// hexapod.cpp: the hexapod built from the playful physics API only.
#include "playful/robots/hexapod/hexapod.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace playful::physics {

namespace {

constexpr double kPi = std::numbers::pi;

// the legs in order: suffix, position along the trunk (+1 front, 0 middle, -1 hind), side
struct LegSlot {
  const char* suffix;
  int along;
  bool left;
};
constexpr std::array<LegSlot, 6> kLegs = {{{"fl", 1, true},
                                           {"fr", 1, false},
                                           {"ml", 0, true},
                                           {"mr", 0, false},
                                           {"hl", -1, true},
                                           {"hr", -1, false}}};

// part colours: left legs blue, right legs orange, darker towards the hind legs, shanks darker
Colour leg_colour(int along, bool left, double shade) {
  const float k = static_cast<float>(shade * (1.0 - 0.15 * (1 - along)));
  return left ? Colour{0.30f * k, 0.50f * k, 0.95f * k, 1}
              : Colour{0.95f * k, 0.50f * k, 0.20f * k, 1};
}

}  // namespace

void HexapodConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void HexapodConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "trunk_length", trunk_length, {0.05, 10}, "m", "trunk box length along x");
  t.real(p + "trunk_width", trunk_width, {0.02, 10}, "m", "trunk box width along y");
  t.real(p + "trunk_height", trunk_height, {0.01, 10}, "m", "trunk box height");
  t.real(p + "trunk_mass", trunk_mass, {0.01, 100}, "kg", "trunk mass");
  t.real(p + "leg_spacing", leg_spacing, {0.01, 5}, "m",
         "distance along x between neighbouring hips on a side");
  t.real(p + "leg_radius", leg_radius, {0.002, 1}, "m", "thigh and shank capsule radius");
  t.real(p + "thigh_length", thigh_length, {0.01, 5}, "m", "thigh length, hip to knee");
  t.real(p + "shank_length", shank_length, {0.01, 5}, "m", "shank length, knee to foot centre");
  t.real(p + "thigh_mass", thigh_mass, {0.001, 10}, "kg", "thigh mass");
  t.real(p + "shank_mass", shank_mass, {0.001, 10}, "kg", "shank mass");
  t.real(p + "knee_angle", knee_angle, {0, 1.2}, "rad",
         "initial shank angle from the vertical, foot outwards");
  t.real(p + "friction", friction, {0, 100}, "-", "friction coefficient of every part");
  t.real(p + "hip_range", hip_range, {0.01, kPi / 2}, "rad",
         "hip servo range +-, about the vertical");
  t.real(p + "hip_power", hip_power, Range::positive(1000), "N m", "hip servo torque");
  t.real(p + "hip_damping", hip_damping, {0, 1000}, "s/rad",
         "hip servo damping, relative to its torque");
  t.real(p + "knee_range", knee_range, {0.01, kPi / 2}, "rad",
         "knee servo range +-, about the thigh's horizontal axis");
  t.real(p + "knee_power", knee_power, Range::positive(1000), "N m", "knee servo torque");
  t.real(p + "knee_damping", knee_damping, {0, 1000}, "s/rad",
         "knee servo damping, relative to its torque");
  t.choice(p + "servo_mode", servo_mode,
           {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
           "servo effort: joint motor (velocity) or torque PID (pid)");
  // the front and hind hips lie on the trunk
  t.check([this, p] {
    if (leg_spacing > trunk_length / 2)
      throw InputError(p + "leg_spacing: " + format_real(leg_spacing) +
                       " puts the front and hind hips beyond the trunk (" + p + "trunk_length " +
                       format_real(trunk_length) + ")");
  });
  // the standing trunk clears the ground
  t.check([this, p] {
    if (shank_length * std::cos(knee_angle) + leg_radius <= trunk_height / 2)
      throw InputError(p + "shank_length: " + format_real(shank_length) +
                       " is too short to hold the trunk off the ground (" + p + "trunk_height " +
                       format_real(trunk_height) + ", " + p + "knee_angle " +
                       format_real(knee_angle) + ")");
  });
}

Hexapod::Hexapod(World& world, const HexapodConfig& config, Vec3 position, int group)
    : ServoRobot(world, "hexapod", group), cfg_(config) {
  cfg_.validate();
  const HexapodConfig& c = cfg_;
  const std::string n = name() + ".";
  Material surface;
  surface.friction = c.friction;

  // the hips at the trunk's centre height, the feet's lowest points on the ground
  const double drop = c.shank_length * std::cos(c.knee_angle);
  const double reach = c.shank_length * std::sin(c.knee_angle);
  hip_height_ = drop + c.leg_radius;
  const double hip_z = position[2] + hip_height_ + 0.002;

  // helper: a capsule body from world point a to world point b
  auto capsule = [&](const std::string& part, const Vec3& a, const Vec3& b, double mass,
                     Colour colour) -> Body& {
    BodySpec s;
    s.name = n + part;
    s.geom.shape = Shape::capsule(c.leg_radius, norm(sub(b, a)));
    s.mass = mass;
    s.pose.position = scale(add(a, b), 0.5);
    s.pose.rotation = z_onto(sub(b, a));
    s.geom.material = surface;
    s.geom.colour = colour;
    return add_body(s);
  };
  // damping figures are relative to the power: viscous coefficient = power x damping
  auto servo_config = [&](double range, double power, double damping) {
    ServoConfig s;
    s.min = -range;
    s.max = range;
    s.power = power;
    s.damping = power * damping;
    s.mode = c.servo_mode;
    return s;
  };

  // trunk
  BodySpec ts;
  ts.name = n + "trunk";
  ts.geom.shape = Shape::box(c.trunk_length, c.trunk_width, c.trunk_height);
  ts.mass = c.trunk_mass;
  ts.pose.position = {position[0], position[1], hip_z};
  ts.geom.material = surface;
  ts.geom.colour = {0.78f, 0.58f, 0.32f, 1};
  trunk_ = &add_body(ts);
  set_main_body(*trunk_);

  // legs: a level thigh out of the trunk's side, the shank hanging from its outer end
  std::array<Joint*, 6> hips{};
  std::array<Joint*, 6> knees{};
  for (std::size_t i = 0; i < kLegs.size(); ++i) {
    const LegSlot& leg = kLegs[i];
    const double side = leg.left ? 1.0 : -1.0;
    const Vec3 hip{position[0] + leg.along * c.leg_spacing, position[1] + side * c.trunk_width / 2,
                   hip_z};
    const Vec3 knee = add(hip, {0, side * c.thigh_length, 0});
    const Vec3 foot = add(knee, {0, side * reach, -drop});
    Body& thigh = capsule(std::string("thigh_") + leg.suffix, hip, knee, c.thigh_mass,
                          leg_colour(leg.along, leg.left, 1.0));
    Body& shank = capsule(std::string("shank_") + leg.suffix, knee, foot, c.shank_mass,
                          leg_colour(leg.along, leg.left, 0.75));
    // + swings the leg forward (+x) on both sides, + lifts the foot outwards on both sides
    hips[i] = &add_hinge(thigh, trunk_, hip, {0, 0, -side});
    knees[i] = &add_hinge(shank, &thigh, knee, {side, 0, 0});
    this->world().ignore_collision(shank, *trunk_);
    add_foot(shank);
  }

  // servos in the documented order: hips, then knees
  for (std::size_t i = 0; i < kLegs.size(); ++i)
    add_servo(std::string("hip_") + kLegs[i].suffix, *hips[i], 0,
              servo_config(c.hip_range, c.hip_power, c.hip_damping));
  for (std::size_t i = 0; i < kLegs.size(); ++i)
    add_servo(std::string("knee_") + kLegs[i].suffix, *knees[i], 0,
              servo_config(c.knee_range, c.knee_power, c.knee_damping));
}

}  // namespace playful::physics
