// wheeled.cpp: the two-wheeled robot built from the playful physics API only.
#include "playful/robots/wheeled/wheeled.hpp"

#include <array>

namespace playful::physics {

void WheeledConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void WheeledConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "body_length", body_length, {0.05, 10}, "m", "chassis length along x");
  t.real(p + "body_width", body_width, {0.02, 10}, "m", "chassis width between the wheels");
  t.real(p + "body_height", body_height, {0.01, 10}, "m", "chassis height");
  t.real(p + "body_mass", body_mass, {0.001, 100}, "kg", "chassis mass");
  t.real(p + "wheel_radius", wheel_radius, {0.01, 5}, "m", "wheel radius");
  t.real(p + "wheel_width", wheel_width, {0.005, 5}, "m", "wheel width");
  t.real(p + "wheel_mass", wheel_mass, {0.001, 100}, "kg", "mass of each wheel");
  t.real(p + "axle_offset", axle_offset, {-5, 5}, "m", "axle position ahead of the chassis centre");
  t.real(p + "skid_radius", skid_radius, {0.005, 5}, "m", "rear skid ball radius");
  t.real(p + "max_speed", max_speed, Range::positive(1000), "rad/s", "wheel rate at motor value 1");
  t.real(p + "motor_torque", motor_torque, Range::positive(1000), "N m",
         "wheel motor torque limit");
  t.real(p + "friction", friction, {0, 100}, "-", "wheel friction coefficient");
  // the skid ball must not lift the wheels off the ground
  t.check([this, p] {
    if (skid_radius > wheel_radius)
      throw InputError(p + "skid_radius: " + format_real(skid_radius) + " is larger than " + p +
                       "wheel_radius " + format_real(wheel_radius));
  });
}

Wheeled::Wheeled(World& world, const WheeledConfig& config, Vec3 position, int group)
    : ServoRobot(world, "wheeled", group), cfg_(config) {
  cfg_.validate();
  const WheeledConfig& c = cfg_;
  const double axle_z = position[2] + c.wheel_radius + 0.001;

  // chassis centred at axle height
  BodySpec body;
  body.name = "wheeled.chassis";
  body.geom.shape = Shape::box(c.body_length, c.body_width, c.body_height);
  body.mass = c.body_mass;
  body.pose.position = {position[0], position[1], axle_z};
  body.geom.colour = {0.85f, 0.75f, 0.25f, 1};
  chassis_ = &add_body(body);

  // frictionless skid balls: the rear one touches the ground, the front one stops nose-dives
  Material skid;
  skid.friction = 0;
  for (int end : {-1, 1}) {
    GeomSpec g;
    const double r = end < 0 ? c.skid_radius : c.skid_radius * 0.8;
    g.shape = Shape::sphere(r);
    g.offset.position = {end * (c.body_length / 2 - r), 0,
                         -(c.wheel_radius - r) + (end > 0 ? 0.01 : 0)};
    g.material = skid;
    g.colour = {0.3f, 0.3f, 0.3f, 1};
    g.group = group;
    this->world().add_geom(*chassis_, g);
  }

  // wheels: cylinders about the lateral axis on hinges, left (+y) then right
  static constexpr std::array<const char*, 2> kName = {"left_wheel", "right_wheel"};
  for (std::size_t i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1 : -1;
    const Vec3 centre{position[0] + c.axle_offset,
                      position[1] + side * (c.body_width / 2 + c.wheel_width / 2 + 0.01), axle_z};
    BodySpec w;
    w.name = std::string("wheeled.") + kName[i];
    w.geom.shape = Shape::cylinder(c.wheel_radius, c.wheel_width);
    w.mass = c.wheel_mass;
    w.pose.position = centre;
    w.pose.rotation = z_onto({0, 1, 0});
    w.geom.material.friction = c.friction;
    w.geom.colour = i == 0 ? Colour{0.2f, 0.3f, 0.8f, 1} : Colour{0.8f, 0.3f, 0.2f, 1};
    Body& wheel = add_body(w);
    Joint& axle = add_hinge(wheel, chassis_, centre, {0, 1, 0});
    axle.set_motor(0, 0, c.motor_torque);
    Joint* j = &axle;
    add_motor(kName[i],
              [this, j](double y) { j->set_motor(0, y * cfg_.max_speed, cfg_.motor_torque); });
    add_sensor(kName[i], [this, j] { return j->velocity(0) / cfg_.max_speed; });
  }
  set_main_body(*chassis_);
}

}  // namespace playful::physics
