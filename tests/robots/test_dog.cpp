// test_dog.cpp: the dog and the hippodog: sensors and motors, rest, servo tracking, a drop, the
// support box against a push, the feet's friction, and the hippodog getting back onto its feet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "playful/robots/dog/dog.hpp"
#include "rig.hpp"

namespace playful::physics {
namespace {

// the reference settings of the dog experiments
WorldConfig reference_world(Stepper stepper = Stepper::quick) {
  WorldConfig w;
  w.gravity = 3;
  w.timestep = 0.01;
  w.stepper = stepper;
  return w;
}

using test::lay_over;
using test::max_speed;
using test::run;

// the z component of the main body's up axis: 1 upright, 0 on its side
double uprightness(const Robot& robot) { return robot.main_body().pose().rotation[8]; }

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(Dog, FeetAreTheLegsLastSegmentsInLegOrder) {
  World world(reference_world(Stepper::quick));
  Dog dog(world, DogConfig{});
  std::vector<std::string> names;
  for (const Body* foot : dog.feet()) names.push_back(foot->name());
  EXPECT_EQ(names,
            (std::vector<std::string>{"dog.lower_leg_front_left", "dog.lower_leg_front_right",
                                      "dog.foot_hind_left", "dog.foot_hind_right"}));
  World other(reference_world(Stepper::quick));
  Dog hippo(other, hippodog_config());
  EXPECT_EQ(hippo.feet().size(), 4u);
}

// the dog standing on its feet, every part launched sideways at `speed`: how far its trunk slides
// before it is still (m). Only the feet touch the ground, so the slide is v^2 / (2 mu g), mu the
// feet's friction combined with the ground's (geometric mean)
double slide(double friction, double foot_factor, double speed) {
  World world(reference_world());
  world.add_ground();
  DogConfig c;
  c.friction = friction;
  c.foot_friction_factor = foot_factor;
  Dog dog(world, c);
  const std::vector<double> zero(12, 0.0);
  run(world, dog, zero, 8.0);
  for (Body* b : dog.bodies()) b->set_velocity({0, speed, 0}, {0, 0, 0});
  const double start = dog.trunk().position()[1];
  run(world, dog, zero, 5.0);
  EXPECT_LT(max_speed(dog), 0.02);
  EXPECT_GT(uprightness(dog), 0.95);
  return dog.trunk().position()[1] - start;
}

TEST(Dog, TheFeetsFrictionSetsHowFarItSlides) {
  // the feet at 0.1 and at 3 x 0.1 against a ground of 1, both below the friction that tips it
  // (measured: 0.59 and 0.285 m against 0.53 and 0.30; the legs give a little as it stops)
  const double g = reference_world().gravity, v = 1.0;
  const double plain = slide(0.1, 1.0, v), gripping = slide(0.1, 3.0, v);
  EXPECT_NEAR(plain, v * v / (2 * std::sqrt(0.1) * g), 0.2 * plain);
  EXPECT_NEAR(gripping, v * v / (2 * std::sqrt(0.3) * g), 0.2 * gripping);
  // the feet's friction is the product: 0.3 x 1/3 slides as 0.1
  EXPECT_NEAR(slide(0.3, 1.0 / 3.0, v), plain, 0.05 * plain);
}

TEST(Dog, HasTwelveNamedServosInOrder) {
  World world(reference_world());
  world.add_ground();
  Dog dog(world, DogConfig{});
  const std::vector<std::string> names = {"neck",
                                          "tail",
                                          "hip_front_left",
                                          "hip_front_right",
                                          "hip_hind_left",
                                          "hip_hind_right",
                                          "knee_front_left",
                                          "knee_front_right",
                                          "knee_hind_left",
                                          "knee_hind_right",
                                          "ankle_hind_left",
                                          "ankle_hind_right"};
  EXPECT_EQ(dog.motor_names(), names);
  EXPECT_EQ(dog.sensor_names(), names);
  EXPECT_EQ(dog.dof(), 12);
  EXPECT_EQ(dog.name(), "dog");
  EXPECT_EQ(&dog.main_body(), &dog.trunk());
  EXPECT_NEAR(dog.mass(), 0.8 + 0.1 + 0.05 + 4 * 0.15 + 4 * 0.075 + 2 * 0.05, 1e-9);
  // the hind leg with its foot reaches 0.675 m below the hip, the front leg 0.63 m
  EXPECT_NEAR(dog.leg_length(), 0.6, 0.1);
}

TEST(Dog, ConfigValidatesAndBindsEveryMember) {
  DogConfig c;
  EXPECT_NO_THROW(c.validate());
  ParamTable table;
  c.bind(table);
  EXPECT_EQ(table.params().size(), 62u);
  EXPECT_TRUE(table.has("dog.support_box"));
  EXPECT_TRUE(table.has("dog.hip_abduction"));
  EXPECT_TRUE(table.has("dog.leg_splay"));
  EXPECT_TRUE(table.has("dog.foot_friction_factor"));
  EXPECT_TRUE(table.has("dog.spherical_trunk"));
  EXPECT_TRUE(table.has("dog.damping_factor"));
  table.set("dog.power_factor", "2");
  EXPECT_EQ(c.power_factor, 2);
  EXPECT_THROW(table.set("dog.hip_power", "-1"), InputError);
  EXPECT_THROW(table.set("dog.abduction_range", "2"), InputError);
  EXPECT_THROW(table.set("dog.leg_splay", "-0.1"), InputError);
  DogConfig bad;
  bad.knee_power = -3;
  try {
    bad.validate();
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("knee_power"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos) << e.what();
  }
  World world(reference_world());
  EXPECT_THROW(Dog(world, bad), InputError);
}

TEST(Dog, StandsStillWithMotorsAtZero) {
  // the torque servos hold the pose with a small sag under the load, the same with either stepper
  // (the compliant legs let the let-go body rock for some seconds before it is still)
  std::vector<std::vector<double>> pose;
  for (Stepper stepper : {Stepper::step, Stepper::quick}) {
    WorldConfig wc = reference_world(stepper);
    wc.quick_iterations = 10;
    World world(wc);
    world.add_ground();
    Dog dog(world, DogConfig{});
    const std::vector<double> zero(12, 0.0);
    run(world, dog, zero, 8.0);
    const Vec3 start = dog.trunk().position();
    double fastest = 0;
    for (int i = 0; i < 1000; ++i) {
      world.step();
      fastest = std::max(fastest, max_speed(dog));
    }
    const Vec3 end = dog.trunk().position();
    EXPECT_LT(fastest, 0.05);
    EXPECT_LT(distance(start, end), 0.01);
    EXPECT_GT(uprightness(dog), 0.98);
    EXPECT_GT(end[2], 0.6);
    std::vector<double> x(12);
    dog.sense(x);
    for (double v : x) EXPECT_NEAR(v, 0.0, 0.25);
    pose.push_back(x);
    // it stands on its four feet, on the ground, and on nothing else
    ASSERT_EQ(dog.feet().size(), 4u);
    for (const Body* foot : dog.feet())
      EXPECT_EQ(foot->touching(), category::ground) << foot->name();
    for (const Body* b : world.bodies()) {
      if (std::find(dog.feet().begin(), dog.feet().end(), b) == dog.feet().end()) {
        EXPECT_EQ(b->touching(), 0u) << b->name();
      }
    }
  }
  // QuickStep with 10 sweeps leaves every joint where the exact stepper does
  for (std::size_t i = 0; i < 12; ++i) EXPECT_NEAR(pose[0][i], pose[1][i], 0.05) << i;
}

TEST(Dog, LoadedVelocityServosCreepUnderQuickStep) {
  // why the dog's servos are torque servos: a joint motor at its torque limit (the hind ankles
  // carry about their full 0.1 N m standing) gives way under QuickStep, not under dWorldStep
  std::vector<double> ankle;
  for (Stepper stepper : {Stepper::step, Stepper::quick}) {
    WorldConfig wc = reference_world(stepper);
    wc.quick_iterations = 10;
    World world(wc);
    world.add_ground();
    DogConfig c;
    c.servo_mode = ServoMode::velocity;
    c.damping_factor = 1;
    Dog dog(world, c);
    run(world, dog, std::vector<double>(12, 0.0), 20.0);
    std::vector<double> x(12);
    dog.sense(x);
    ankle.push_back(std::abs(x[10]));
  }
  EXPECT_LT(ankle[0], 0.02);
  EXPECT_GT(ankle[1], 5 * ankle[0] + 0.05);
}

TEST(Dog, EachServoReachesItsTarget) {
  World world(reference_world());
  world.add_ground();
  Dog dog(world, DogConfig{}, {0, 0, 0.3});
  dog.hold(true);
  std::vector<double> y(12, 0.0);
  std::vector<double> x(12);
  for (std::size_t i = 0; i < 12; ++i) {
    for (double target : {0.7, -0.7}) {
      y.assign(12, 0.0);
      y[i] = target;
      run(world, dog, y, 2.0);
      dog.sense(x);
      EXPECT_NEAR(x[i], target, 0.1) << dog.motor_names()[i];
    }
  }
}

TEST(Dog, DroppedFromAHeightLandsCalmly) {
  for (const DogConfig& config : {DogConfig{}, hippodog_config()})
    for (Stepper stepper : {Stepper::quick, Stepper::step}) {
      World world(reference_world(stepper));
      world.add_ground();
      Dog dog(world, config, {0, 0, 0.3});
      const std::vector<double> zero(dog.motor_count(), 0.0);
      double fastest = 0;
      dog.act(zero);
      for (int i = 0; i < 800; ++i) {
        ASSERT_NO_THROW(world.step());
        fastest = std::max(fastest, max_speed(dog));
      }
      EXPECT_LT(fastest, 3.0) << dog.name();
      EXPECT_LT(max_speed(dog), 0.05) << dog.name();
      EXPECT_GT(uprightness(dog), 0.95) << dog.name();
    }
}

// pushes the trunk sideways for `seconds` with `force`, then lets it settle; returns the lowest
// uprightness seen and the final one
std::pair<double, double> push_sideways(bool support_box, double force, double seconds) {
  World world(reference_world());
  world.add_ground();
  DogConfig c;
  c.support_box = support_box;
  Dog dog(world, c);
  const std::vector<double> zero(12, 0.0);
  run(world, dog, zero, 1.0);
  double lowest = 1;
  const int push_steps = static_cast<int>(std::lround(seconds / world.config().timestep));
  for (int i = 0; i < 500; ++i) {
    if (i < push_steps) {
      // the force acts at the top of the trunk, as a shove would
      dog.trunk().add_force({0, force, 0});
      dog.trunk().add_torque({-force * 0.3, 0, 0});
    }
    world.step();
    lowest = std::min(lowest, uprightness(dog));
  }
  return {lowest, uprightness(dog)};
}

// a shove of 6 N for 0.3 s at the top of the trunk
constexpr double kShove = 6.0;
constexpr double kShoveTime = 0.3;

TEST(Dog, SupportBoxKeepsItUprightWhenPushed) {
  const auto [lowest, final_up] = push_sideways(true, kShove, kShoveTime);
  EXPECT_GT(lowest, 0.7);
  EXPECT_GT(final_up, 0.95);
}

TEST(Dog, WithoutSupportBoxTheSamePushTipsItOver) {
  const auto [lowest, final_up] = push_sideways(false, kShove, kShoveTime);
  EXPECT_LT(lowest, 0.5);
  EXPECT_LT(final_up, 0.5);
}

TEST(Dog, SupportBoxTouchesTheGroundOnly) {
  // a wall beside the dog inside the support box's reach (the box spans |y| < 0.835 and
  // z > 0.35): were the box to collide with obstacles, the wall would shove the dog away
  World world(reference_world());
  world.add_ground();
  GeomSpec wall;
  wall.shape = Shape::box(3, 0.2, 0.6);
  wall.offset.position = {0, 0.75, 0.3};
  wall.category = category::obstacle;
  world.add_static(wall);
  Dog dog(world, DogConfig{});
  run(world, dog, std::vector<double>(12, 0.0), 8.0);
  EXPECT_LT(max_speed(dog), 0.02);
  EXPECT_GT(uprightness(dog), 0.98);
  EXPECT_NEAR(dog.trunk().position()[1], 0.0, 0.005);
}

TEST(Hippodog, IsTheDogWithASphereTrunk) {
  World world(reference_world());
  world.add_ground();
  Dog dog(world, hippodog_config());
  EXPECT_EQ(dog.name(), "hippodog");
  EXPECT_EQ(dog.motor_count(), 16u);
  EXPECT_EQ(dog.motor_names()[12], "abduct_front_left");
  EXPECT_EQ(dog.motor_names()[15], "abduct_hind_right");
  EXPECT_FALSE(dog.config().support_box);
  run(world, dog, std::vector<double>(16, 0.0), 8.0);
  EXPECT_GT(uprightness(dog), 0.95);
  EXPECT_LT(max_speed(dog), 0.05);
}

// the motor pattern number `pattern` at time t: legs agitated with sines of frequency f
void agitate(int pattern, double f, double t, std::vector<double>& y) {
  const double w = 2 * std::numbers::pi * f * t;
  std::fill(y.begin(), y.end(), 0.0);
  for (std::size_t k = 2; k < y.size(); ++k) {
    const double phase = pattern == 0 ? 0.0 : (pattern == 1 ? 0.5 * std::numbers::pi * k : 0.9 * k);
    y[k] = std::sin(w + phase);
  }
}

// the hippodog on its side, legs agitated by one pattern: seconds until it stands (upright > 0.9
// and still upright 3 s after the legs stop), or a negative value when it does not within 30 s
double time_to_get_up(const DogConfig& config, int pattern, double f) {
  World world(reference_world());
  world.add_ground();
  Dog dog(world, config);
  lay_over(dog, std::numbers::pi / 2, dog.config().trunk_radius + 0.01);
  const std::vector<double> rest(dog.motor_count(), 0.0);
  run(world, dog, rest, 2.0);
  if (uprightness(dog) > 0.3) return -2;
  std::vector<double> y(dog.motor_count());
  for (int i = 0; i < 3000; ++i) {
    agitate(pattern, f, i * world.config().timestep, y);
    dog.act(y);
    world.step();
    if (uprightness(dog) > 0.9) {
      const double t = i * world.config().timestep;
      run(world, dog, rest, 3.0);
      if (uprightness(dog) > 0.9) return t;
    }
  }
  return -1;
}

}  // namespace

TEST(Hippodog, GetsBackOnItsFeetByAgitatingItsLegs) {
  // laid on its side with the motors at 0 it stays there; agitating the legs with sines (three
  // phase patterns, five frequencies, the abduction servos too) gets it back onto its feet in
  // about a third of the sequences (5 of 15; the earlier body, without abduction, 10 of 15)
  int stood_up = 0;
  for (int pattern = 0; pattern < 3; ++pattern)
    for (double f : {0.5, 1.0, 1.5, 2.0, 3.0}) {
      const double t = time_to_get_up(hippodog_config(), pattern, f);
      ASSERT_NE(t, -2) << "the hippodog did not stay on its side";
      if (t >= 0) ++stood_up;
    }
  EXPECT_GE(stood_up, 4);
  RecordProperty("sequences_that_stood_up", stood_up);
}

}  // namespace playful::physics
