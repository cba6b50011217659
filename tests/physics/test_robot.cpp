// test_robot.cpp: ServoRobot through the crawler, the smallest library body.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "playful/robots/crawler/crawler.hpp"

using namespace playful;
using namespace playful::physics;

// counts every allocation through operator new in this program (gcc takes the replaced pair for
// a mismatch: the warning is false here)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> allocations{0};

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

double max_speed(const ServoRobot& r) {
  double m = 0;
  for (const Body* b : r.bodies()) {
    const Vec3 v = b->linear_velocity();
    m = std::max(m, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  return m;
}

}  // namespace

TEST(Crawler, SensorsMotorsAndSizes) {
  World w;
  w.add_ground();
  Crawler r(w);
  EXPECT_EQ(r.name(), "crawler");
  ASSERT_EQ(r.sensor_count(), 2u);
  ASSERT_EQ(r.motor_count(), 2u);
  EXPECT_EQ(r.sensor_names(), (std::vector<std::string>{"crawler.hinge0", "crawler.hinge1"}));
  EXPECT_EQ(r.motor_names(), (std::vector<std::string>{"crawler.hinge0", "crawler.hinge1"}));
  EXPECT_EQ(r.dof(), 2);
  EXPECT_EQ(r.bodies().size(), 3u);
  EXPECT_EQ(r.servos().size(), 2u);
  EXPECT_NEAR(r.mass(), 0.6, 1e-12);
  EXPECT_EQ(&r.main_body(), r.bodies()[0]);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(r.bodies()[i]->name(), "crawler.segment" + std::to_string(i));
  // lying on the ground along +x, the first segment at the origin
  EXPECT_NEAR(r.main_body().position()[0], 0, 1e-12);
  EXPECT_NEAR(r.main_body().position()[2], r.config().radius, 1e-12);
  EXPECT_NEAR(r.bodies()[2]->position()[0], 2 * (r.config().length + 2 * r.config().radius), 1e-12);

  std::vector<double> x(2, 9.0);
  r.sense(x);
  EXPECT_NEAR(x[0], 0, 1e-9);
  EXPECT_NEAR(x[1], 0, 1e-9);
  std::vector<double> bad(3);
  EXPECT_THROW(r.sense(bad), std::invalid_argument);
  EXPECT_THROW(r.act(bad), std::invalid_argument);
  std::vector<double> one(1);
  EXPECT_THROW(r.act(one), std::invalid_argument);
}

TEST(Crawler, PlacedAtItsPositionAndDropped) {
  World w;
  w.add_ground();
  Crawler r(w, {}, {1, -2, 0.5});
  const double pitch = r.config().length + 2 * r.config().radius;
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 p = r.bodies()[i]->position();
    EXPECT_NEAR(p[0], 1 + static_cast<double>(i) * pitch, 1e-12) << i;
    EXPECT_NEAR(p[1], -2, 1e-12) << i;
    EXPECT_NEAR(p[2], 0.5 + r.config().radius, 1e-12) << i;
  }
  // dropped from 0.5 m it lands and lies on the ground
  for (int i = 0; i < 300; ++i) w.step();
  EXPECT_NEAR(r.main_body().position()[2], r.config().radius, 0.01);
}

TEST(Crawler, SensorsFollowMotors) {
  World w;
  w.add_ground();
  Crawler r(w);
  const std::array<double, 2> y = {0.5, -0.8};
  r.act(y);
  for (int i = 0; i < 200; ++i) w.step();
  std::array<double, 2> x{};
  r.sense(x);
  EXPECT_NEAR(x[0], 0.5, 0.05);
  EXPECT_NEAR(x[1], -0.8, 0.05);
}

TEST(Crawler, StaysStillWithZeroMotors) {
  World w;
  w.add_ground();
  Crawler r(w);
  const Vec3 p0 = r.main_body().position();
  const std::array<double, 2> y = {0, 0};
  for (int i = 0; i < 1000; ++i) {
    r.act(y);
    w.step();
  }
  EXPECT_LT(max_speed(r), 1e-3);
  const Vec3 p1 = r.main_body().position();
  EXPECT_NEAR(p1[0], p0[0], 1e-2);
  EXPECT_NEAR(p1[1], p0[1], 1e-2);
}

TEST(Crawler, HoldKeepsMainBodyInPlace) {
  World w;
  w.add_ground();
  Crawler r(w);
  // lift the robot: raise every body by 1 m, then hold it there
  for (Body* b : r.bodies()) {
    Pose p = b->pose();
    p.position[2] += 1.0;
    b->set_pose(p);
  }
  r.hold(true);
  EXPECT_TRUE(r.held());
  const Vec3 p0 = r.main_body().position();
  for (int i = 0; i < 300; ++i) {
    const double t = w.time();
    const std::array<double, 2> y = {std::sin(3 * t), std::cos(3 * t)};
    r.act(y);
    w.step();
  }
  const Vec3 p1 = r.main_body().position();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p1[i], p0[i], 5e-3) << i;
  // released, it falls back to the ground
  r.hold(false);
  EXPECT_FALSE(r.held());
  for (int i = 0; i < 300; ++i) w.step();
  EXPECT_LT(r.main_body().position()[2], 0.2);
}

TEST(ServoRobot, ExtraSensorsAndMotorsAfterServos) {
  World w;
  ServoRobot r(w, "custom", 3);
  double pushed = 0;
  r.add_sensor("custom.const", [] { return 0.25; });
  BodySpec s;
  s.name = "custom.a";
  s.geom.shape = Shape::box(0.2, 0.2, 0.2);
  Body& a = r.add_body(s);
  s.name = "custom.b";
  s.pose.position = {0.3, 0, 0};
  Body& b = r.add_body(s);
  Joint& j = r.add_universal(a, &b, {0.15, 0, 0}, {0, 0, 1}, {0, 1, 0});
  r.add_servo("custom.u1", j, 0, {});
  r.add_servo("custom.u2", j, 1, {});
  r.add_ball(a, nullptr, {0, 0, 0});
  r.add_motor("custom.push", [&](double v) { pushed = v; });
  EXPECT_EQ(r.dof(), 5);
  ASSERT_EQ(r.sensor_names().size(), 3u);
  EXPECT_EQ(r.sensor_names()[0], "custom.u1");
  EXPECT_EQ(r.sensor_names()[2], "custom.const");
  ASSERT_EQ(r.motor_names().size(), 3u);
  EXPECT_EQ(r.motor_names()[2], "custom.push");
  std::array<double, 3> y = {0.2, -0.3, 4.0};
  r.act(y);
  EXPECT_DOUBLE_EQ(r.servos()[1]->target(), -0.3);
  EXPECT_DOUBLE_EQ(pushed, 1.0);  // clamped
  std::array<double, 3> x{};
  r.sense(x);
  EXPECT_DOUBLE_EQ(x[2], 0.25);
  r.scale_servos(2.0, 0.5);
  EXPECT_DOUBLE_EQ(r.servos()[0]->config().power, 2.0);
  EXPECT_DOUBLE_EQ(r.servos()[0]->config().damping, 0.05);
  Scene scene;
  w.export_scene(scene);
  ASSERT_EQ(scene.shapes.size(), 2u);
  EXPECT_EQ(scene.shapes[0].group, 3);
}

TEST(CrawlerConfig, ValidateAndBind) {
  CrawlerConfig c;
  EXPECT_NO_THROW(c.validate());
  ParamTable t;
  c.bind(t);
  t.set("crawler.power", "2.5");
  EXPECT_DOUBLE_EQ(c.power, 2.5);
  t.set("crawler.mode", "pid");
  EXPECT_EQ(c.mode, ServoMode::pid);
  // below a gram ODE cannot integrate the segments under their servos
  c.mass = 1e-9;
  try {
    c.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "crawler.mass: 1e-09 is out of range [0.001, 100]");
  }
  World w;
  EXPECT_THROW(Crawler(w, c), InputError);
}

TEST(Crawler, LoopDoesNotAllocate) {
  World w;
  w.add_ground();
  Crawler r(w);
  std::array<double, 2> x{};
  Scene scene;
  w.export_scene(scene);
  // warm up: the first steps size ode's own arenas
  for (int i = 0; i < 10; ++i) w.step();
  const long before = allocations.load();
  for (int i = 0; i < 500; ++i) {
    r.sense(x);
    const std::array<double, 2> y = {std::sin(0.01 * i), -x[0]};
    r.act(y);
    w.step();
    scene.clear();
    w.export_scene(scene);
  }
  EXPECT_EQ(allocations.load() - before, 0);
}
