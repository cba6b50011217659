// test_servo.cpp: servo tracking, range, power limit, motor mapping and divergence detection.
#include <gtest/gtest.h>

#include <cmath>

#include "playful/physics/world.hpp"

using namespace playful;
using namespace playful::physics;

namespace {

// a light arm on a hinge to the world; the hinge axis is y, the arm sticks out along x
struct Arm {
  explicit Arm(double gravity, double mass = 0.1, double length = 0.2) : world(config(gravity)) {
    BodySpec s;
    s.name = "arm";
    s.geom.shape = Shape::box(length, 0.05, 0.05);
    s.mass = mass;
    s.pose.position = {length / 2, 0, 1};
    body = &world.add_body(s);
    joint = &world.add_hinge(*body, nullptr, {0, 0, 1}, {0, 1, 0});
  }
  static WorldConfig config(double g) {
    WorldConfig c;
    c.gravity = g;
    return c;
  }
  World world;
  Body* body;
  Joint* joint;
};

}  // namespace

TEST(MotorMapping, SymmetricRoundTrip) {
  for (double y = -1; y <= 1; y += 0.125) {
    const double p = motor_to_position(y, -2, 2);
    EXPECT_NEAR(p, 2 * y, 1e-12);
    EXPECT_NEAR(position_to_motor(p, -2, 2), y, 1e-12);
  }
}

TEST(MotorMapping, AsymmetricHalves) {
  const double lo = -0.6, hi = 1.2;
  EXPECT_DOUBLE_EQ(motor_to_position(-1, lo, hi), lo);
  EXPECT_DOUBLE_EQ(motor_to_position(0, lo, hi), 0);
  EXPECT_DOUBLE_EQ(motor_to_position(1, lo, hi), hi);
  EXPECT_DOUBLE_EQ(motor_to_position(0.5, lo, hi), 0.6);
  EXPECT_DOUBLE_EQ(motor_to_position(-0.5, lo, hi), -0.3);
  for (double y = -1; y <= 1; y += 0.1)
    EXPECT_NEAR(position_to_motor(motor_to_position(y, lo, hi), lo, hi), y, 1e-12);
}

TEST(MotorMapping, OneSidedRangeIsLinear) {
  EXPECT_DOUBLE_EQ(motor_to_position(-1, 0.5, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(motor_to_position(0, 0.5, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(motor_to_position(1, 0.5, 1.5), 1.5);
  EXPECT_DOUBLE_EQ(position_to_motor(0.75, 0.5, 1.5), -0.5);
}

class ServoModeTest : public ::testing::TestWithParam<ServoMode> {};

TEST_P(ServoModeTest, TracksTargetsWithinOneSecondAndStaysInRange) {
  // a pid servo's explicit spring needs enough inertia for the step size (gain 20 at 0.01 s), and
  // near-critical damping; the velocity servo is a solver row and handles a light arm
  const bool pid = GetParam() == ServoMode::pid;
  Arm arm(0, pid ? 1.0 : 0.1);
  ServoConfig c;
  c.min = -1.0;
  c.max = 0.5;
  c.mode = GetParam();
  if (pid) c.damping = 1.5;
  Servo& s = arm.world.add_servo(*arm.joint, 0, c);
  const double range = c.max - c.min;
  const double lo = c.min - c.stop_margin * range, hi = c.max + c.stop_margin * range;
  for (double y : {1.0, -1.0, 0.3, -0.7, 0.0, 1.5}) {
    s.set_target(y);
    for (int i = 0; i < 100; ++i) {
      arm.world.step();
      ASSERT_GE(s.position(), lo - 1e-3) << "target " << y;
      ASSERT_LE(s.position(), hi + 1e-3) << "target " << y;
    }
    const double want = motor_to_position(std::clamp(y, -1.0, 1.0), c.min, c.max);
    EXPECT_NEAR(s.position(), want, 0.02 * range) << "target " << y;
    EXPECT_NEAR(s.sensor(), std::clamp(y, -1.0, 1.0), 0.04) << "target " << y;
  }
  EXPECT_DOUBLE_EQ(s.target(), 1.0);  // clamped
}

INSTANTIATE_TEST_SUITE_P(Modes, ServoModeTest,
                         ::testing::Values(ServoMode::velocity, ServoMode::pid));

TEST_P(ServoModeTest, LowPowerCannotLiftAHeavyLoad) {
  // 2 kg at 0.25 m needs about 4.9 N m against gravity; the servo has 1 N m
  Arm arm(9.81, 2.0, 0.5);
  ServoConfig c;
  c.min = -1.0;
  c.max = 1.0;
  c.power = 1.0;
  c.mode = GetParam();
  Servo& s = arm.world.add_servo(*arm.joint, 0, c);
  s.set_target(-1.0);  // about +y, negative angles lift the arm (x turns towards +z)
  for (int i = 0; i < 300; ++i) arm.world.step();
  // the arm hangs at the lower stop, far from the target
  EXPECT_GT(s.position(), 0.5);
  // with enough power it lifts
  s.set_power(20.0, 5.0);
  for (int i = 0; i < 300; ++i) arm.world.step();
  EXPECT_NEAR(s.position(), -1.0, 0.1);
}

TEST(Servo, SetPowerAndConfig) {
  Arm arm(0);
  ServoConfig c;
  Servo& s = arm.world.add_servo(*arm.joint, 0, c);
  s.set_power(3.0, 0.5);
  EXPECT_DOUBLE_EQ(s.config().power, 3.0);
  EXPECT_DOUBLE_EQ(s.config().damping, 0.5);
  EXPECT_EQ(s.axis(), 0);
  EXPECT_EQ(&s.joint(), arm.joint);
  EXPECT_THROW(arm.world.add_servo(*arm.joint, 1, c), std::invalid_argument);
  EXPECT_THROW(arm.world.remove_joint(*arm.joint), std::invalid_argument);
}

TEST(ServoConfig, ValidateRejectsBadValues) {
  ServoConfig c;
  EXPECT_NO_THROW(c.validate());
  c.min = 1;
  c.max = 1;
  EXPECT_THROW(c.validate(), InputError);
  ServoConfig d;
  d.power = 0;
  try {
    d.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("servo.power: 0"), std::string::npos) << e.what();
  }
}

TEST(Divergence, AbsurdServoPowerIsReportedWithBodyName) {
  // a pid servo with an absurd stiffness on a tiny body blows up the explicit torque
  WorldConfig w;
  w.gravity = 0;
  w.timestep = 0.1;
  World world(w);
  BodySpec s;
  s.name = "tiny.arm";
  s.geom.shape = Shape::box(0.02, 0.01, 0.01);
  s.mass = 0.001;
  s.pose.position = {0.01, 0, 1};
  Body& b = world.add_body(s);
  Joint& j = world.add_hinge(b, nullptr, {0, 0, 1}, {0, 1, 0});
  ServoConfig c;
  c.mode = ServoMode::pid;
  c.power = 1e6;
  c.gain = 1e3;
  c.stop_margin = 0;
  Servo& servo = world.add_servo(j, 0, c);
  servo.set_target(1);
  try {
    for (int i = 0; i < 1000; ++i) world.step();
    FAIL() << "no divergence detected";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.body(), "tiny.arm");
    EXPECT_GT(e.time(), 0);
    EXPECT_NE(std::string(e.what()).find("body 'tiny.arm' diverged at t = "), std::string::npos)
        << e.what();
  }
}

TEST(Divergence, NonFiniteStateIsReported) {
  World world;
  BodySpec s;
  s.name = "nan.ball";
  s.geom.shape = Shape::sphere(0.1);
  Body& b = world.add_body(s);
  world.step();
  b.set_velocity({std::nan(""), 0, 0}, {0, 0, 0});
  try {
    world.step();
    FAIL() << "no divergence detected";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.body(), "nan.ball");
    EXPECT_NEAR(e.time(), 0.02, 1e-12);
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

TEST(Divergence, SpeedBeyondBound) {
  WorldConfig w;
  w.max_speed = 5;
  World world(w);
  BodySpec s;
  s.name = "fast";
  s.geom.shape = Shape::sphere(0.1);
  s.pose.position = {0, 0, 100};
  world.add_body(s);
  // free fall passes 5 m/s after about 0.51 s
  try {
    for (int i = 0; i < 100; ++i) world.step();
    FAIL();
  } catch (const DivergenceError& e) {
    EXPECT_NEAR(e.time(), 0.51, 0.011);
    EXPECT_NE(std::string(e.what()).find("exceeds world.max_speed 5"), std::string::npos)
        << e.what();
  }
}

TEST(PidServo, AxisInertiaIsTheArmAboutItsHinge) {
  // a 0.1 kg box 0.2 x 0.05 x 0.05 hinged at one end about y: m (l^2 + h^2) / 12 + m (l / 2)^2
  Arm arm(0);
  const double expected = 0.1 * (0.2 * 0.2 + 0.05 * 0.05) / 12 + 0.1 * 0.1 * 0.1;
  EXPECT_NEAR(arm.joint->axis_inertia(0), expected, 1e-9);
}

TEST(PidServo, StrongDamperBringsALightArmToRestWithoutReversing) {
  // damping x step / inertia = 0.5 x 0.01 / 0.0014 = 3.6: applied explicitly, the damper would
  // reverse the swing within one step and grow it; taken implicitly the rate decays monotonically
  Arm arm(0);
  ServoConfig c;
  c.min = -3.0;
  c.max = 3.0;
  c.mode = ServoMode::pid;
  c.gain = 1e-9;
  c.damping = 0.5;
  c.power = 100;
  Servo& s = arm.world.add_servo(*arm.joint, 0, c);
  ASSERT_GT(c.damping * arm.world.config().timestep / arm.joint->axis_inertia(0), 2.0);
  s.set_target(s.sensor());
  arm.body->set_velocity({0, 0, -0.2}, {0, 2.0, 0});
  double last = arm.joint->velocity(0);
  ASSERT_GT(last, 1.0);
  for (int i = 0; i < 50; ++i) {
    arm.world.step();
    const double w = arm.joint->velocity(0);
    EXPECT_GE(w, -1e-4) << "step " << i;
    EXPECT_LE(w, last + 1e-4) << "step " << i;
    last = w;
  }
  EXPECT_LT(last, 0.01);
}
