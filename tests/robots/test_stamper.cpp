// test_stamper.cpp: the rocking stamper: sensors and motor, standing on both feet, the passive
// rocking mode after a push, a foot off the ground while it is tipped, and the arm driving it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "playful/robots/stamper/stamper.hpp"

namespace playful::physics {
namespace {

bool on_ground(const Body& foot) { return (foot.touching() & category::ground) != 0; }

// the exact stepper, as the program uses: under QuickStep the resting stamper jitters from foot to
// foot by about a degree
WorldConfig exact() {
  WorldConfig w;
  w.stepper = Stepper::step;
  return w;
}

// the stamper on the floor
struct Rig {
  World world{exact(), 1};
  bool ground = (world.add_ground(), true);  // the floor before the body
  Stamper stamper;
  explicit Rig(const StamperConfig& config = {}) : stamper(world, config) {}
  void run(double seconds, double y = 0) {
    stamper.act(std::vector<double>{y});
    const int n = static_cast<int>(std::lround(seconds / world.config().timestep));
    for (int i = 0; i < n; ++i) world.step();
  }
};

TEST(Stamper, HasOneMotorThreeSensorsAndTwoFeet) {
  World world;
  Stamper s(world, StamperConfig{});
  EXPECT_EQ(s.motor_names(), (std::vector<std::string>{"arm"}));
  EXPECT_EQ(s.sensor_names(), (std::vector<std::string>{"arm", "roll", "roll_rate"}));
  EXPECT_EQ(s.dof(), 1);
  ASSERT_EQ(s.feet().size(), 2u);
  EXPECT_EQ(s.feet()[0]->name(), "stamper.foot_left");
  EXPECT_NEAR(s.mass(), 1.0 + 0.2 + 0.05 + 0.4, 1e-9);
}

TEST(Stamper, StandsOnBothFeetWithTheArmAtRest) {
  Rig rig;
  rig.run(3);
  EXPECT_NEAR(rig.stamper.roll(), 0, 1e-3);
  for (const Body* foot : rig.stamper.feet()) EXPECT_TRUE(on_ground(*foot)) << foot->name();
  std::vector<double> x(3);
  rig.stamper.sense(x);
  for (double v : x) EXPECT_NEAR(v, 0, 1e-3);
}

TEST(Stamper, RocksBackAfterAPushWithAFootOffTheGround) {
  // the whole body turned about its right foot's outer edge (a rigid rotation about x) tips it
  // onto that foot, the left one lifted; it rocks over to the other side and settles upright
  Rig rig;
  rig.run(1);
  const StamperConfig& c = rig.stamper.config();
  const Vec3 pivot{0, -(c.foot_spacing + c.foot_width) / 2, 0};
  const Vec3 w{1.5, 0, 0};
  for (Body* b : rig.stamper.bodies()) {
    const Vec3 p = b->position();
    const Vec3 r{p[0] - pivot[0], p[1] - pivot[1], p[2] - pivot[2]};
    b->set_velocity(
        {w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]}, w);
  }
  double highest = 0;
  int sign_changes = 0, left_off = 0, previous = 0;
  const int n = static_cast<int>(std::lround(4.0 / rig.world.config().timestep));
  for (int i = 0; i < n; ++i) {
    rig.world.step();
    const double roll = rig.stamper.roll();
    highest = std::max(highest, roll);
    const int side = roll > 0.01 ? 1 : roll < -0.01 ? -1 : 0;
    if (side != 0 && previous != 0 && side != previous) ++sign_changes;
    if (side != 0) previous = side;
    if (!on_ground(*rig.stamper.feet()[0])) ++left_off;
  }
  EXPECT_GT(highest, 0.05) << "the push tips it";
  EXPECT_GT(left_off, 5) << "the left foot lifts while it stands on the right";
  EXPECT_GE(sign_changes, 1) << "it rocks over to the other side";
  rig.run(10);
  EXPECT_NEAR(rig.stamper.roll(), 0, 0.01) << "and settles upright";
}

TEST(Stamper, TheSwingingArmRocksIt) {
  // the arm swung to one side and back at 1 Hz rocks the trunk; held still it does not
  Rig rig;
  rig.run(1);
  double widest = 0;
  for (int cycle = 0; cycle < 5; ++cycle) {
    rig.run(0.5, 1);
    widest = std::max(widest, std::abs(rig.stamper.roll()));
    rig.run(0.5, -1);
    widest = std::max(widest, std::abs(rig.stamper.roll()));
  }
  EXPECT_GT(widest, 0.03);
  Rig still;
  still.run(6);
  EXPECT_LT(std::abs(still.stamper.roll()), 1e-3);
}

TEST(Stamper, ConfigNamesTheBadValue) {
  StamperConfig c;
  c.foot_spacing = 0.5;
  try {
    c.validate();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stamper.foot_spacing"), std::string::npos) << e.what();
  }
  c = StamperConfig{};
  c.arm_length = 0.5;
  EXPECT_THROW(c.validate(), InputError);
  c = StamperConfig{};
  c.mass_ratio = 0;
  EXPECT_THROW(c.validate(), InputError);
}

}  // namespace
}  // namespace playful::physics
