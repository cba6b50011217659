// test_hexapod.cpp: the hexapod: sensors, motors and feet in order, the config's keys, standing on
// its six feet, landing from a drop, servo tracking, the signs of the hips and knees, and a lifted
// leg while the other five hold the trunk up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "playful/robots/hexapod/hexapod.hpp"
#include "rig.hpp"

namespace playful::physics {
namespace {

// the program's world: full gravity, the exact stepper (under QuickStep the splayed feet creep
// outwards and the standing trunk sinks by about 0.3 mm a second)
WorldConfig program_world() {
  WorldConfig w;
  w.stepper = Stepper::step;
  return w;
}

using test::max_speed;
using test::run;

// the z component of the main body's up axis: 1 upright, 0 on its side
double uprightness(const Robot& robot) { return robot.main_body().pose().rotation[8]; }

bool on_ground(const Body& foot) { return (foot.touching() & category::ground) != 0; }

// the centre of a shank's lower cap, in the world (the shank's local z points from knee to foot)
Vec3 toe(const Body& shank, const HexapodConfig& c = {}) {
  return shank.to_world({0, 0, c.shank_length / 2});
}

// the hexapod standing on the floor
struct Rig {
  World world{program_world(), 1};
  bool ground = (world.add_ground(), true);  // the floor before the body
  Hexapod hexapod;
  explicit Rig(const HexapodConfig& config = {}, Vec3 position = {0, 0, 0})
      : hexapod(world, config, position) {}
};

const std::vector<std::string> kLegs = {"fl", "fr", "ml", "mr", "hl", "hr"};

TEST(Hexapod, HasTwelveServosAndSixFeetInLegOrder) {
  World world(program_world());
  Hexapod h(world, HexapodConfig{});
  std::vector<std::string> names;
  for (const auto& leg : kLegs) names.push_back("hip_" + leg);
  for (const auto& leg : kLegs) names.push_back("knee_" + leg);
  EXPECT_EQ(h.motor_names(), names);
  EXPECT_EQ(h.sensor_names(), names);
  EXPECT_EQ(h.servos().size(), 12u);
  EXPECT_EQ(h.dof(), 12);
  EXPECT_EQ(h.name(), "hexapod");
  EXPECT_EQ(&h.main_body(), &h.trunk());
  EXPECT_NEAR(h.mass(), 1.0 + 6 * (0.1 + 0.1), 1e-9);
  std::vector<std::string> feet;
  for (const Body* foot : h.feet()) feet.push_back(foot->name());
  std::vector<std::string> shanks;
  for (const auto& leg : kLegs) shanks.push_back("hexapod.shank_" + leg);
  EXPECT_EQ(feet, shanks);
  // the front legs at +x, the left legs at +y
  ASSERT_EQ(h.feet().size(), 6u);
  EXPECT_GT(h.feet()[0]->position()[0], 0.2);
  EXPECT_GT(h.feet()[0]->position()[1], 0.2);
  EXPECT_LT(h.feet()[1]->position()[1], -0.2);
  EXPECT_NEAR(h.feet()[2]->position()[0], 0.0, 1e-9);
  EXPECT_LT(h.feet()[5]->position()[0], -0.2);
}

TEST(Hexapod, ConfigValidatesAndBindsEveryMemberAndErrorsNameTheKey) {
  HexapodConfig c;
  EXPECT_NO_THROW(c.validate());
  ParamTable table;
  c.bind(table);
  EXPECT_EQ(table.params().size(), 19u);
  EXPECT_TRUE(table.has("hexapod.knee_power"));
  EXPECT_TRUE(table.has("hexapod.servo_mode"));
  table.set("hexapod.hip_power", "3");
  EXPECT_EQ(c.hip_power, 3);
  EXPECT_THROW(table.set("hexapod.knee_power", "-1"), InputError);
  // a bad member, and the checks across members, each name their full key and value
  const auto message = [](const HexapodConfig& bad) -> std::string {
    try {
      bad.validate("robot");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no throw";
  };
  HexapodConfig bad;
  bad.knee_power = -3;
  EXPECT_NE(message(bad).find("robot.knee_power"), std::string::npos) << message(bad);
  EXPECT_NE(message(bad).find("-3"), std::string::npos) << message(bad);
  HexapodConfig wide;
  wide.leg_spacing = 0.4;
  EXPECT_NE(message(wide).find("robot.leg_spacing"), std::string::npos) << message(wide);
  HexapodConfig low;
  low.shank_length = 0.02;
  EXPECT_NE(message(low).find("robot.shank_length"), std::string::npos) << message(low);
  World world(program_world());
  EXPECT_THROW(Hexapod(world, bad), InputError);
}

TEST(Hexapod, StandsStillOnItsSixFeetWithMotorsAtZero) {
  Rig rig;
  Hexapod& h = rig.hexapod;
  run(rig.world, h, std::vector<double>(12, 0.0), 3.0);
  const Vec3 start = h.trunk().position();
  double fastest = 0;
  for (int i = 0; i < 200; ++i) {
    rig.world.step();
    fastest = std::max(fastest, max_speed(h));
  }
  EXPECT_LT(fastest, 0.01);
  EXPECT_LT(norm(sub(h.trunk().position(), start)), 0.002);
  EXPECT_GT(uprightness(h), 0.999);
  // the trunk sags by no more than 1 cm on the legs
  EXPECT_GT(h.trunk().position()[2], h.hip_height() - 0.01);
  std::vector<double> x(12);
  h.sense(x);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_NEAR(x[i], 0.0, 0.05) << h.sensor_names()[i];
  // on its six feet, on the ground, and on nothing else
  for (const Body* foot : h.feet()) EXPECT_TRUE(on_ground(*foot)) << foot->name();
  for (const Body* b : rig.world.bodies())
    if (std::find(h.feet().begin(), h.feet().end(), b) == h.feet().end()) {
      EXPECT_EQ(b->touching(), 0u) << b->name();
    }
}

TEST(Hexapod, DroppedFromAHeightLandsOnItsFeet) {
  Rig rig(HexapodConfig{}, {0, 0, 0.2});
  run(rig.world, rig.hexapod, std::vector<double>(12, 0.0), 3.0);
  EXPECT_LT(max_speed(rig.hexapod), 0.01);
  EXPECT_GT(uprightness(rig.hexapod), 0.999);
  for (const Body* foot : rig.hexapod.feet()) EXPECT_TRUE(on_ground(*foot)) << foot->name();
}

TEST(Hexapod, EachServoReachesItsTarget) {
  Rig rig(HexapodConfig{}, {0, 0, 0.3});
  Hexapod& h = rig.hexapod;
  h.hold(true);
  std::vector<double> y(12, 0.0);
  std::vector<double> x(12);
  for (std::size_t i = 0; i < 12; ++i) {
    for (double target : {0.8, -0.8}) {
      y.assign(12, 0.0);
      y[i] = target;
      run(rig.world, h, y, 1.0);
      h.sense(x);
      EXPECT_NEAR(x[i], target, 0.05) << h.motor_names()[i];
      for (std::size_t j = 0; j < 12; ++j)
        if (j != i) {
          EXPECT_NEAR(x[j], 0.0, 0.05) << h.motor_names()[i] << " moved " << j;
        }
    }
  }
}

TEST(Hexapod, PositiveHipsSwingTheFeetForwardAndPositiveKneesLiftThem) {
  Rig rig(HexapodConfig{}, {0, 0, 0.3});
  Hexapod& h = rig.hexapod;
  h.hold(true);
  std::vector<Vec3> rest;
  for (const Body* foot : h.feet()) rest.push_back(toe(*foot));
  run(rig.world, h, std::vector<double>(12, 0.0), 0.5);
  std::vector<double> y(12, 0.0);
  for (std::size_t i = 0; i < 6; ++i) y[i] = 1;
  run(rig.world, h, y, 1.0);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_GT(toe(*h.feet()[i])[0], rest[i][0] + 0.05) << kLegs[i];
  y.assign(12, 0.0);
  for (std::size_t i = 6; i < 12; ++i) y[i] = 1;
  run(rig.world, h, y, 1.0);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_GT(toe(*h.feet()[i])[2], rest[i][2] + 0.05) << kLegs[i];
    // outwards: away from the trunk's centre line
    EXPECT_GT(std::abs(toe(*h.feet()[i])[1]), std::abs(rest[i][1]) + 0.02) << kLegs[i];
  }
}

TEST(Hexapod, ALegLiftedByItsKneeLeavesTheGroundWhileTheOtherFiveHoldTheTrunk) {
  for (std::size_t leg = 0; leg < 6; ++leg) {
    Rig rig;
    Hexapod& h = rig.hexapod;
    run(rig.world, h, std::vector<double>(12, 0.0), 1.0);
    const double standing = h.trunk().position()[2];
    std::vector<double> y(12, 0.0);
    y[6 + leg] = 1;
    run(rig.world, h, y, 2.0);
    for (std::size_t f = 0; f < 6; ++f)
      EXPECT_EQ(on_ground(*h.feet()[f]), f != leg) << "lifting " << kLegs[leg] << ": " << kLegs[f];
    // the lifted foot's lowest point is clear of the floor by several centimetres, the others
    // stand on it
    const double radius = h.config().leg_radius;
    EXPECT_GT(toe(*h.feet()[leg])[2] - radius, 0.05) << kLegs[leg];
    for (std::size_t f = 0; f < 6; ++f)
      if (f != leg) {
        EXPECT_NEAR(toe(*h.feet()[f])[2] - radius, 0.0, 0.005) << kLegs[f];
      }
    EXPECT_GT(h.trunk().position()[2], standing - 0.01) << kLegs[leg];
    EXPECT_GT(uprightness(h), 0.99) << kLegs[leg];
    EXPECT_LT(max_speed(h), 0.01) << kLegs[leg];
    EXPECT_EQ(h.trunk().touching(), 0u) << kLegs[leg];
  }
}

}  // namespace
}  // namespace playful::physics
