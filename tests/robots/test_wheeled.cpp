// test_wheeled.cpp: the two-wheeled robot: sensors and motors, rest, wheel speed tracking,
// driving forward, turning on the spot and a drop; and the user-side ArmCrawler of docs/bodies.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "playful/physics/robot.hpp"
#include "playful/robots/wheeled/wheeled.hpp"
#include "rig.hpp"

// the user-side example of docs/bodies.md, verbatim (a test below checks that the page has it)
// [crawler]
/// A user's own body: a flat box that drags itself along with two arms swinging about the
/// lateral axis at its front corners. 2 motors, 2 sensors, main body the box.
class ArmCrawler : public playful::physics::ServoRobot {
 public:
  /// builds the crawler at (at.x, at.y), at.z above the ground (0: lying on it), facing +x
  ArmCrawler(playful::physics::World& world, playful::Vec3 at) : ServoRobot(world, "arm_crawler") {
    using namespace playful::physics;
    // the body: a box, mass 0.5 kg
    BodySpec body;
    body.name = "arm_crawler.body";
    body.geom.shape = Shape::box(0.6, 0.3, 0.1);
    body.mass = 0.5;
    body.pose.position = {at[0], at[1], at[2] + 0.17};
    body.geom.colour = {0.9f, 0.6f, 0.2f, 1};
    Body& box = add_body(body);

    // two arms hanging from the front corners, each on a servo hinge about the lateral axis
    ServoConfig servo;
    servo.min = -1.0;      // rad
    servo.max = 1.0;       // rad
    servo.power = 1.5;     // N m
    servo.damping = 0.05;  // N m s/rad
    for (double side : {1.0, -1.0}) {
      const playful::Vec3 shoulder{at[0] + 0.25, at[1] + side * 0.2, at[2] + 0.17};
      BodySpec arm;
      arm.name = side > 0 ? "arm_crawler.left_arm" : "arm_crawler.right_arm";
      arm.geom.shape = Shape::capsule(0.04, 0.12);  // capsules lie along their local z: hanging
      arm.mass = 0.1;
      arm.pose.position = {shoulder[0], shoulder[1], shoulder[2] - 0.06};
      arm.geom.colour = {0.3f, 0.4f, 0.9f, 1};
      Body& a = add_body(arm);
      Joint& hinge = add_hinge(a, &box, shoulder, {0, 1, 0});
      add_servo(side > 0 ? "left_arm" : "right_arm", hinge, 0, servo);
    }
  }
};
// [crawler end]

namespace playful::physics {
namespace {

WorldConfig world_config(Stepper stepper = Stepper::quick) {
  WorldConfig w;
  w.stepper = stepper;
  return w;
}

using test::max_speed;
using test::run;

// heading of the chassis' x axis in the plane, rad
double heading(const Body& b) {
  const Mat3 r = b.pose().rotation;
  return std::atan2(r[3], r[0]);
}

TEST(Wheeled, HasTwoMotorsAndTwoSensors) {
  World world(world_config());
  world.add_ground();
  Wheeled robot(world, WheeledConfig{});
  const std::vector<std::string> names = {"left_wheel", "right_wheel"};
  EXPECT_EQ(robot.motor_names(), names);
  EXPECT_EQ(robot.sensor_names(), names);
  EXPECT_EQ(robot.dof(), 2);
  EXPECT_NEAR(robot.mass(), 0.7, 1e-9);
  ParamTable table;
  WheeledConfig c;
  c.bind(table);
  EXPECT_EQ(table.params().size(), 12u);
  WheeledConfig bad;
  bad.max_speed = -1;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(Wheeled, RestsStillWithMotorsAtZero) {
  World world(world_config());
  world.add_ground();
  Wheeled robot(world, WheeledConfig{});
  run(world, robot, {0, 0}, 2.0);
  const Vec3 start = robot.chassis().position();
  double fastest = 0;
  for (int i = 0; i < 1000; ++i) {
    world.step();
    fastest = std::max(fastest, max_speed(robot));
  }
  const Vec3 end = robot.chassis().position();
  EXPECT_LT(fastest, 0.01);
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1]), 0.01);
  EXPECT_GT(robot.chassis().pose().rotation[8], 0.99);
}

TEST(Wheeled, WheelsReachTheirSpeedAndSensorsReadIt) {
  World world(world_config());
  world.add_ground();
  Wheeled robot(world, WheeledConfig{});
  robot.hold(true);
  std::vector<double> x(2);
  for (double target : {0.5, -0.8}) {
    run(world, robot, {target, -target}, 1.0);
    robot.sense(x);
    EXPECT_NEAR(x[0], target, 0.05);
    EXPECT_NEAR(x[1], -target, 0.05);
  }
}

TEST(Wheeled, DrivesForwardWithBothMotorsAtHalf) {
  for (Stepper stepper : {Stepper::quick, Stepper::step}) {
    World world(world_config(stepper));
    world.add_ground();
    Wheeled robot(world, WheeledConfig{});
    run(world, robot, {0, 0}, 0.5);
    const Vec3 start = robot.chassis().position();
    run(world, robot, {0.5, 0.5}, 2.0);
    const Vec3 end = robot.chassis().position();
    // half speed: 5 rad/s on 0.1 m wheels is 0.5 m/s
    EXPECT_GT(end[0] - start[0], 0.8);
    EXPECT_LT(std::abs(end[1] - start[1]), 0.05);
    EXPECT_NEAR(robot.chassis().linear_velocity()[0], 0.5, 0.05);
    EXPECT_GT(robot.chassis().pose().rotation[8], 0.98);
    std::vector<double> x(2);
    robot.sense(x);
    EXPECT_NEAR(x[0], 0.5, 0.05);
    EXPECT_NEAR(x[1], 0.5, 0.05);
  }
}

TEST(Wheeled, TurnsWithOppositeSigns) {
  World world(world_config());
  world.add_ground();
  Wheeled robot(world, WheeledConfig{});
  run(world, robot, {0, 0}, 0.5);
  const Vec3 start = robot.chassis().position();
  const double h0 = heading(robot.chassis());
  // right wheel forward, left back: the robot turns left (counter-clockwise) on the spot
  run(world, robot, {-0.5, 0.5}, 0.5);
  const double turned = heading(robot.chassis()) - h0;
  EXPECT_GT(turned, 0.5);
  const Vec3 end = robot.chassis().position();
  EXPECT_LT(std::hypot(end[0] - start[0], end[1] - start[1]), 0.15);
}

TEST(Wheeled, DroppedFromAHeightLandsCalmly) {
  for (Stepper stepper : {Stepper::quick, Stepper::step}) {
    World world(world_config(stepper));
    world.add_ground();
    Wheeled robot(world, WheeledConfig{}, {0, 0, 0.3});
    double fastest = 0;
    robot.act(std::vector<double>{0, 0});
    for (int i = 0; i < 300; ++i) {
      ASSERT_NO_THROW(world.step());
      fastest = std::max(fastest, max_speed(robot));
    }
    EXPECT_LT(fastest, 4.0);
    EXPECT_LT(max_speed(robot), 0.05);
    EXPECT_GT(robot.chassis().pose().rotation[8], 0.95);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ArmCrawler, TheUsersPageShowsThisCrawlerVerbatim) {
  const std::string self =
      read_text(std::string(PLAYFUL_SOURCE_DIR) + "/tests/robots/test_wheeled.cpp");
  const std::string page = read_text(std::string(PLAYFUL_SOURCE_DIR) + "/docs/bodies.md");
  const std::string begin = "// [crawler]\n";
  const auto a = self.find(begin);
  const auto b = self.find("// [crawler end]");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string code = self.substr(a + begin.size(), b - a - begin.size());
  EXPECT_NE(page.find(code), std::string::npos) << "docs/bodies.md lacks the crawler as tested";
}

TEST(ArmCrawler, AUserSideBodyWorksLikeALibraryOne) {
  World world(world_config());
  world.add_ground();
  ArmCrawler crawler(world, {0, 0, 0});
  EXPECT_EQ(crawler.motor_names(), (std::vector<std::string>{"left_arm", "right_arm"}));
  EXPECT_EQ(crawler.dof(), 2);
  EXPECT_NEAR(crawler.mass(), 0.7, 1e-9);
  // rests still
  run(world, crawler, {0, 0}, 2.0);
  const Vec3 start = crawler.main_body().position();
  run(world, crawler, {0, 0}, 2.0);
  EXPECT_LT(max_speed(crawler), 0.01);
  EXPECT_LT(std::hypot(crawler.main_body().position()[0] - start[0],
                       crawler.main_body().position()[1] - start[1]),
            0.01);
  // the arms follow their targets while it is held up in the air
  ArmCrawler lifted(world, {3, 0, 1});
  lifted.hold(true);
  std::vector<double> x(2);
  run(world, lifted, {0.6, -0.6}, 2.0);
  lifted.sense(x);
  EXPECT_NEAR(x[0], 0.6, 0.1);
  EXPECT_NEAR(x[1], -0.6, 0.1);
}

TEST(ArmCrawler, SwingingItsArmsDragsItAlong) {
  World world(world_config());
  world.add_ground();
  ArmCrawler crawler(world, {0, 0, 0});
  run(world, crawler, {0, 0}, 1.0);
  const Vec3 start = crawler.main_body().position();
  for (int i = 0; i < 500; ++i) {
    const double y = std::sin(2 * std::numbers::pi * 2.0 * i * world.config().timestep);
    crawler.act(std::vector<double>{y, y});
    world.step();
  }
  const Vec3 end = crawler.main_body().position();
  EXPECT_GT(std::abs(end[0] - start[0]), 0.3);
  EXPECT_LT(std::abs(end[1] - start[1]), 0.05);
}

}  // namespace
}  // namespace playful::physics
