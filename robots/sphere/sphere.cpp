// sphere.cpp: the spherical robot built from the playful physics API only.
#include "playful/robots/sphere/sphere.hpp"

#include <array>

namespace playful::physics {

void SphereConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void SphereConfig::bind(ParamTable& t, const std::string& prefix) {
  const std::string p = prefix + ".";
  t.real(p + "shell_radius", shell_radius, {0.05, 10}, "m", "shell radius");
  t.real(p + "shell_mass", shell_mass, {0.001, 100}, "kg", "shell mass");
  t.real(p + "mass_radius", mass_radius, {0.005, 5}, "m", "internal mass radius (drawn only)");
  t.real(p + "mass_mass", mass_mass, {0.001, 100}, "kg", "mass of each internal mass");
  t.real(p + "range_fraction", range_fraction, {0.01, 0.45}, "-",
         "slider range +- this fraction of the shell diameter");
  t.real(p + "power", power, Range::positive(1e4), "N", "slider servo force");
  t.real(p + "damping", damping, {0, 100}, "s/m", "slider servo damping, relative to its force");
  t.real(p + "spin_friction", spin_friction, {0, 100}, "N m s/rad",
         "torque damping spin about the vertical");
  t.real(p + "friction", friction, {0, 100}, "-", "shell friction coefficient");
  t.choice(p + "servo_mode", servo_mode,
           {{"velocity", ServoMode::velocity}, {"pid", ServoMode::pid}},
           "servo effort: joint motor (velocity) or force PID (pid)");
}

Sphere::Sphere(World& world, const SphereConfig& config, Vec3 position, int group)
    : ServoRobot(world, "sphere", group), cfg_(config) {
  cfg_.validate();
  const SphereConfig& c = cfg_;
  const Vec3 centre{position[0], position[1], position[2] + c.shell_radius + 0.001};

  // shell, drawn half transparent so that the masses show
  BodySpec shell;
  shell.name = "sphere.shell";
  shell.geom.shape = Shape::sphere(c.shell_radius);
  shell.mass = c.shell_mass;
  shell.pose.position = centre;
  shell.geom.material.friction = c.friction;
  shell.geom.colour = {0.55f, 0.70f, 0.90f, 0.45f};
  shell_ = &add_body(shell);

  // three masses at the centre, each on a slider along one body axis; no collision shapes
  static constexpr std::array<const char*, 3> kAxis = {"x", "y", "z"};
  static constexpr std::array<Colour, 3> kColour = {
      Colour{0.9f, 0.2f, 0.2f, 1}, Colour{0.2f, 0.8f, 0.2f, 1}, Colour{0.2f, 0.3f, 0.9f, 1}};
  ServoConfig sc;
  sc.max = c.range_fraction * 2 * c.shell_radius;
  sc.min = -sc.max;
  sc.power = c.power;
  sc.damping = c.power * c.damping;
  sc.mode = c.servo_mode;
  for (std::size_t i = 0; i < 3; ++i) {
    BodySpec m;
    m.name = std::string("sphere.mass_") + kAxis[i];
    m.geom.shape = Shape::sphere(c.mass_radius);
    m.mass = c.mass_mass;
    m.pose.position = centre;
    m.geom.collides = false;
    m.geom.colour = kColour[i];
    Body& mass = add_body(m);
    Vec3 axis{0, 0, 0};
    axis[i] = 1;
    add_servo(std::string("slider_") + kAxis[i], add_slider(mass, shell_, axis), 0, sc);
  }
  set_main_body(*shell_);

  // spin friction about the vertical, every physics step (the hook keeps only world-owned data)
  if (c.spin_friction > 0)
    this->world().add_step_hook([shell = shell_, k = c.spin_friction] {
      shell->add_torque({0, 0, -k * shell->angular_velocity()[2]});
    });

  // tilt sensors: world z component of each body axis (column j of the rotation)
  for (std::size_t j = 0; j < 3; ++j)
    add_sensor(std::string("axis_") + kAxis[j] + "_z",
               [this, j] { return column(shell_->pose().rotation, j)[2]; });
}

}  // namespace playful::physics
