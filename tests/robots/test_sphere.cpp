// test_sphere.cpp: the spherical robot: sensors and motors, rest, slider tracking, a drop,
// rolling by an off-centre mass, tilt sensors and spin friction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "playful/robots/sphere/sphere.hpp"

namespace playful::physics {
namespace {

WorldConfig world_config(Stepper stepper = Stepper::quick) {
  WorldConfig w;
  w.stepper = stepper;
  return w;
}

double planar_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

double max_speed(const ServoRobot& robot) {
  double v = 0;
  for (const Body* b : robot.bodies()) {
    const Vec3 u = b->linear_velocity();
    v = std::max(v, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
  }
  return v;
}

// steps `seconds` with constant motor values
void run(World& world, Sphere& sphere, const std::vector<double>& y, double seconds) {
  sphere.act(y);
  const int n = static_cast<int>(std::lround(seconds / world.config().timestep));
  for (int i = 0; i < n; ++i) world.step();
}

TEST(Sphere, HasThreeMotorsAndSixSensors) {
  World world(world_config());
  world.add_ground();
  Sphere sphere(world, SphereConfig{});
  EXPECT_EQ(sphere.motor_names(), (std::vector<std::string>{"slider_x", "slider_y", "slider_z"}));
  EXPECT_EQ(sphere.sensor_names(), (std::vector<std::string>{"slider_x", "slider_y", "slider_z",
                                                             "axis_x_z", "axis_y_z", "axis_z_z"}));
  EXPECT_EQ(sphere.dof(), 3);
  EXPECT_NEAR(sphere.mass(), 3.3, 1e-9);
  EXPECT_EQ(&sphere.main_body(), &sphere.shell());
  std::vector<double> x(6);
  sphere.sense(x);
  EXPECT_NEAR(x[3], 0, 1e-12);
  EXPECT_NEAR(x[4], 0, 1e-12);
  EXPECT_NEAR(x[5], 1, 1e-12);
}

TEST(Sphere, ConfigValidatesAndBinds) {
  SphereConfig c;
  ParamTable table;
  c.bind(table);
  EXPECT_EQ(table.params().size(), 10u);
  table.set("sphere.range_fraction", "0.35");
  EXPECT_EQ(c.range_fraction, 0.35);
  SphereConfig bad;
  bad.shell_mass = 0;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shell_mass"), std::string::npos) << e.what();
  }
}

TEST(Sphere, RestsStillWithMotorsAtZero) {
  World world(world_config());
  world.add_ground();
  Sphere sphere(world, SphereConfig{}, {1, 2, 0});
  const std::vector<double> zero(3, 0.0);
  run(world, sphere, zero, 2.0);
  const Vec3 start = sphere.shell().position();
  EXPECT_NEAR(start[2], 0.5, 0.01);
  double fastest = 0;
  sphere.act(zero);
  for (int i = 0; i < 1000; ++i) {
    world.step();
    fastest = std::max(fastest, max_speed(sphere));
  }
  EXPECT_LT(fastest, 0.01);
  EXPECT_LT(planar_distance(start, sphere.shell().position()), 0.01);
  std::vector<double> x(6);
  sphere.sense(x);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)], 0, 0.02);
  EXPECT_GT(x[5], 0.99);
}

TEST(Sphere, EachSliderReachesItsTarget) {
  World world(world_config());
  world.add_ground();
  Sphere sphere(world, SphereConfig{});
  sphere.hold(true);
  std::vector<double> y(3);
  std::vector<double> x(6);
  for (std::size_t i = 0; i < 3; ++i) {
    for (double target : {0.8, -0.8}) {
      y.assign(3, 0.0);
      y[i] = target;
      run(world, sphere, y, 2.0);
      sphere.sense(x);
      EXPECT_NEAR(x[i], target, 0.1) << sphere.motor_names()[i];
    }
  }
}

TEST(Sphere, RollsWhenAMassMovesOffCentre) {
  for (Stepper stepper : {Stepper::quick, Stepper::step}) {
    World world(world_config(stepper));
    world.add_ground();
    Sphere sphere(world, SphereConfig{});
    run(world, sphere, {0, 0, 0}, 0.5);
    const Vec3 start = sphere.shell().position();
    // the x mass to +x: the shell rolls the mass down through its lowest point (a quarter turn)
    // and on up the other side, rocking about that pose like a pendulum
    sphere.act(std::vector<double>{1, 0, 0});
    std::vector<double> x(6);
    double lowest_axis = 1;
    double farthest = 0;
    for (int i = 0; i < 300; ++i) {
      world.step();
      sphere.sense(x);
      lowest_axis = std::min(lowest_axis, x[3]);
      farthest = std::max(farthest, sphere.shell().position()[0] - start[0]);
    }
    const Vec3 end = sphere.shell().position();
    EXPECT_GT(farthest, 1.2);  // half a turn is 1.57 m
    EXPECT_GT(planar_distance(start, end), 0.2);
    EXPECT_LT(std::abs(end[1] - start[1]), 0.05);
    // the tilt sensors see the quarter turn: the body x axis points down at the lowest point
    EXPECT_LT(lowest_axis, -0.9);
    EXPECT_NEAR(x[0], 1.0, 0.1);
  }
}

TEST(Sphere, SpinFrictionDampsSpinAboutTheVertical) {
  auto spin_after = [](double friction) {
    World world(world_config());
    world.add_ground();
    SphereConfig c;
    c.spin_friction = friction;
    Sphere sphere(world, c);
    run(world, sphere, {0, 0, 0}, 0.5);
    sphere.shell().set_velocity({0, 0, 0}, {0, 0, 5});
    run(world, sphere, {0, 0, 0}, 2.0);
    return sphere.shell().angular_velocity()[2];
  };
  const double free_spin = spin_after(0);
  const double damped = spin_after(0.5);
  EXPECT_GT(free_spin, 0.0);
  EXPECT_LT(damped, 0.5 * free_spin);
}

TEST(Sphere, DroppedFromAHeightLandsCalmly) {
  for (Stepper stepper : {Stepper::quick, Stepper::step}) {
    World world(world_config(stepper));
    world.add_ground();
    Sphere sphere(world, SphereConfig{}, {0, 0, 0.3});
    double fastest = 0;
    sphere.act(std::vector<double>{0, 0, 0});
    for (int i = 0; i < 300; ++i) {
      ASSERT_NO_THROW(world.step());
      fastest = std::max(fastest, max_speed(sphere));
    }
    EXPECT_LT(fastest, 4.0);
    EXPECT_LT(max_speed(sphere), 0.05);
  }
}

}  // namespace
}  // namespace playful::physics
