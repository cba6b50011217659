// stamper.cpp: the rocking stamper built from the playful physics API only.
#include "playful/robots/stamper/stamper.hpp"

namespace playful::physics {

void StamperConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void StamperConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "trunk_length", trunk_length, {0.02, 5}, "m", "trunk length along the rocking axis");
  t.real(p + "trunk_width", trunk_width, {0.02, 5}, "m", "trunk width across the rocking axis");
  t.real(p + "trunk_height", trunk_height, {0.02, 5}, "m", "trunk height");
  t.real(p + "trunk_mass", trunk_mass, {0.01, 100}, "kg", "trunk mass");
  t.real(p + "foot_spacing", foot_spacing, {0.01, 5}, "m",
         "distance between the feet's centre lines");
  t.real(p + "foot_width", foot_width, {0.005, 1}, "m", "foot width across the rocking axis");
  t.real(p + "foot_height", foot_height, {0.005, 1}, "m", "foot height");
  t.real(p + "foot_mass", foot_mass, {0.001, 10}, "kg", "mass of each foot");
  t.real(p + "arm_length", arm_length, {0.02, 5}, "m", "from the arm's hinge to the bob's centre");
  // the bob hangs above the floor
  t.check([this, p] {
    if (arm_length + bob_radius >= trunk_height + foot_height)
      throw InputError(p + "arm_length: " + format_real(arm_length) +
                       " lets the bob reach the floor (" + p + "trunk_height + " + p +
                       "foot_height is " + format_real(trunk_height + foot_height) + ")");
  });
  t.real(p + "arm_radius", arm_radius, {0.002, 0.5}, "m", "arm radius");
  t.real(p + "arm_mass", arm_mass, {0.001, 10}, "kg", "arm mass");
  t.real(p + "bob_radius", bob_radius, {0.005, 1}, "m", "bob radius");
  t.real(p + "mass_ratio", mass_ratio, {0.01, 10}, "-", "bob mass / trunk mass");
  t.real(p + "swing", swing, Range::open_closed(0, 1.5), "rad",
         "the arm's angle at the motor's full range");
  t.real(p + "power", power, Range::positive(1000), "N m", "arm servo torque cap");
  t.real(p + "damping", damping, {0, 10}, "s/rad", "arm servo damping, relative to its torque");
  t.real(p + "friction", friction, {0, 100}, "-", "friction coefficient of the feet");
  // the feet lie under the trunk
  t.check([this, p] {
    if (foot_spacing + foot_width > trunk_width)
      throw InputError(p + "foot_spacing: " + format_real(foot_spacing) + " and " + p +
                       "foot_width " + format_real(foot_width) + " reach beyond " + p +
                       "trunk_width " + format_real(trunk_width));
  });
}

Stamper::Stamper(World& world, const StamperConfig& config, Vec3 position, int group)
    : ServoRobot(world, "stamper", group), cfg_(config) {
  cfg_.validate();
  const StamperConfig& c = cfg_;
  const double base = position[2] + 0.001;
  Material surface;
  surface.friction = c.friction;

  // trunk on top of the feet
  BodySpec trunk;
  trunk.name = "stamper.trunk";
  trunk.geom.shape = Shape::box(c.trunk_length, c.trunk_width, c.trunk_height);
  trunk.mass = c.trunk_mass;
  trunk.pose.position = {position[0], position[1], base + c.foot_height + c.trunk_height / 2};
  trunk.geom.material = surface;
  trunk.geom.colour = {0.70f, 0.52f, 0.30f, 0.5f};  // half transparent: the pendulum shows
  trunk_ = &add_body(trunk);

  // the two feet along x under the trunk's long edges, fixed to it: the rocking edges
  for (const double side : {1.0, -1.0}) {
    BodySpec foot;
    foot.name = side > 0 ? "stamper.foot_left" : "stamper.foot_right";
    foot.geom.shape = Shape::box(c.trunk_length, c.foot_width, c.foot_height);
    foot.mass = c.foot_mass;
    foot.pose.position = {position[0], position[1] + side * c.foot_spacing / 2,
                          base + c.foot_height / 2};
    foot.geom.material = surface;
    foot.geom.colour = {0.35f, 0.30f, 0.25f, 1};
    Body& f = add_body(foot);
    add_fixed(f, trunk_);
    add_foot(f);
  }

  // the arm hangs from a hinge about x at the trunk's top face, the bob at its lower end, a
  // pendulum inside the trunk (they do not collide with it)
  const double top = base + c.foot_height + c.trunk_height;
  BodySpec arm;
  arm.name = "stamper.arm";
  arm.geom.shape = Shape::capsule(c.arm_radius, c.arm_length);
  arm.mass = c.arm_mass;
  arm.pose.position = {position[0], position[1], top - c.arm_length / 2};
  arm.geom.colour = {0.55f, 0.55f, 0.60f, 1};
  Body& a = add_body(arm);
  BodySpec bob;
  bob.name = "stamper.bob";
  bob.geom.shape = Shape::sphere(c.bob_radius);
  bob.mass = c.mass_ratio * c.trunk_mass;
  bob.pose.position = {position[0], position[1], top - c.arm_length};
  bob.geom.colour = {0.85f, 0.25f, 0.20f, 1};
  Body& b = add_body(bob);
  add_fixed(b, &a);
  this->world().ignore_collision(a, *trunk_);
  this->world().ignore_collision(b, *trunk_);
  ServoConfig sc;
  sc.min = -c.swing;
  sc.max = c.swing;
  sc.power = c.power;
  sc.damping = c.power * c.damping;
  sc.mode = ServoMode::pid;
  add_servo("arm", add_hinge(a, trunk_, {position[0], position[1], top}, {1, 0, 0}), 0, sc);
  set_main_body(*trunk_);

  // the trunk's roll and roll rate
  add_sensor("roll", [this] { return column(trunk_->pose().rotation, 1)[2]; });
  add_sensor("roll_rate", [this] {
    const Vec3 w = trunk_->angular_velocity();
    const Vec3 x = column(trunk_->pose().rotation, 0);
    return (w[0] * x[0] + w[1] * x[1] + w[2] * x[2]) / 5.0;
  });
}

double Stamper::roll() const { return roll_about_x(trunk_->pose().rotation); }

}  // namespace playful::physics
