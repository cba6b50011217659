// test_robot_modes.cpp: the mode rules of the snakes, the sphere, the wheeled robot and the
// stamper (robots/<name>/modes.cpp): a body put into each state on purpose gets its label, a
// resting body gets rest; and the observer's report over the stamper's windows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "../analysis/modes_rig.hpp"
#include "playful/control/controller.hpp"
#include "playful/math.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/snake/modes.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/robots/sphere/modes.hpp"
#include "playful/robots/sphere/sphere.hpp"
#include "playful/robots/stamper/modes.hpp"
#include "playful/robots/stamper/stamper.hpp"
#include "playful/robots/wheeled/modes.hpp"
#include "playful/robots/wheeled/wheeled.hpp"
#include "playful/sim/analysis/modes.hpp"
#include "playful/sim/core/experiment.hpp"

namespace {

using namespace playful;
using namespace playful::test;

// the snakes: the planar snake on the floor
struct SnakeRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Snake snake;
  explicit SnakeRig(const physics::SnakeConfig& c = {}) : snake(world, c) {}
  Labels run(control::Controller& brain, double seconds,
             const std::function<void(double)>& act = {}, Report* r = nullptr) {
    return run_modes(world, snake, brain, &floor, sim::SnakeModes{}, seconds, act, r);
  }
};

TEST(ModesSnake, AStillSnakeRests) {
  SnakeRig rig;
  control::ConstantController still(rig.snake.sensor_count(), rig.snake.motor_count());
  Report r;
  const Labels l = rig.run(still, 15.0, {}, &r);
  EXPECT_EQ(l, Labels({"rest", "rest", "rest"}));
  EXPECT_EQ(r.values.at("modes.hurls"), 0.0);
  EXPECT_EQ(r.values.at("modes.jumps"), 0.0);
  // only the first steps, dropping the 1 mm it is built above the floor
  EXPECT_LT(*r.values.at("modes.airborne_fraction"), 0.005);
}

TEST(ModesSnake, EveryJointBentOneWayCoils) {
  // on a slippery floor (friction 0.05): on the default one the middle joints cannot bend
  physics::SnakeConfig slippery;
  slippery.friction = 0.05;
  SnakeRig rig(slippery);
  Fixed bent(rig.snake.sensor_count(), std::vector<double>(rig.snake.motor_count(), 1.0));
  const Labels l = rig.run(bent, 15.0);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "coiled");
  EXPECT_EQ(l[2], "coiled");
}

// the snake driven by a sine at 1 Hz, each joint `shift` rad behind the one before
Labels sine_snake(double shift) {
  SnakeRig rig;
  control::SineConfig sc;
  sc.amplitude = 0.8;
  sc.period = 1.0 / rig.world.config().timestep;
  sc.phase_shift = shift;
  control::SineController brain(rig.snake.sensor_count(), rig.snake.motor_count(), sc);
  return rig.run(brain, 15.0);
}

TEST(ModesSnake, ATravellingSineIsAWaveAndAStandingOneIsNot) {
  const Labels travelling = sine_snake(1.0);
  ASSERT_EQ(travelling.size(), 3u);
  EXPECT_EQ(travelling[1], "wave");
  EXPECT_EQ(travelling[2], "wave");
  const Labels standing = sine_snake(0.0);
  ASSERT_EQ(standing.size(), 3u);
  EXPECT_EQ(count(standing, "wave"), 0);
}

TEST(ModesSnake, AThrownSnakeJumpsAndAFlungOneHurls) {
  SnakeRig rig;
  control::ConstantController still(rig.snake.sensor_count(), rig.snake.motor_count());
  Report r;
  Once up{6.0}, fling{16.0};
  const Labels l = rig.run(
      still, 20.0,
      [&](double t) {
        if (up(t)) throw_parts(rig.snake, {0, 0, 3});
        if (fling(t)) throw_parts(rig.snake, {2, 0, 0});
      },
      &r);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[1], "jump");
  EXPECT_EQ(l[3], "hurl");
  // the throw lands and bounces once; the fling is one hurl
  EXPECT_GE(*r.values.at("modes.jumps"), 1.0);
  EXPECT_EQ(r.values.at("modes.hurls"), 1.0);
  EXPECT_GT(*r.values.at("modes.airborne_fraction"), 0.02);
}

// the sphere: the spherical robot on the floor, its shell kept turning by the test
struct SphereRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Sphere sphere{world, physics::SphereConfig{}};
  control::ConstantController still{sphere.sensor_count(), sphere.motor_count()};
  // the shell turned so that body axis `axis` lies along world x, then rolled about it
  Labels roll(int axis, double sign, Report* r = nullptr) {
    const Mat3 turn = axis == 0   ? kIdentity3
                      : axis == 1 ? axis_angle({0, 0, 1}, -std::numbers::pi / 2)
                                  : axis_angle({0, 1, 0}, std::numbers::pi / 2);
    set_rotation(turn);
    const double w = 3.0 * sign, radius = physics::SphereConfig{}.shell_radius;
    return run_modes(
        world, sphere, still, &floor, sim::SphereModes{}, 15.0,
        [&](double) {
          sphere.shell().set_velocity({0, -w * radius, 0}, {w, 0, 0});
        },
        r);
  }
  void set_rotation(const Mat3& r) {
    const Vec3 c = sphere.main_body().position();
    for (const auto* b : sphere.parts()) {
      auto* body = const_cast<physics::Body*>(b);
      Pose p = body->pose();
      p.position = add(c, rotate(r, sub(p.position, c)));
      p.rotation = multiply(r, p.rotation);
      body->set_pose(p);
    }
  }
};

TEST(ModesSphere, AStillSphereRests) {
  SphereRig rig;
  Report r;
  const Labels l =
      run_modes(rig.world, rig.sphere, rig.still, &rig.floor, sim::SphereModes{}, 15.0, {}, &r);
  EXPECT_EQ(l, Labels({"rest", "rest", "rest"}));
  EXPECT_FALSE(r.values.at("modes.mean_purity"));
}

TEST(ModesSphere, RolledAboutEachBodyAxisRollsAboutIt) {
  const char* expected[3][2] = {
      {"roll_x+", "roll_x-"}, {"roll_y+", "roll_y-"}, {"roll_z+", "roll_z-"}};
  for (int axis = 0; axis < 3; ++axis)
    for (int s = 0; s < 2; ++s) {
      SphereRig rig;
      Report r;
      const Labels l = rig.roll(axis, s == 0 ? 1.0 : -1.0, &r);
      ASSERT_EQ(l.size(), 3u);
      for (const auto& label : l) EXPECT_EQ(label, expected[axis][s]) << axis << " " << s;
      EXPECT_GT(*r.values.at("modes.mean_purity"), 0.95);
    }
}

TEST(ModesSphere, SpunOnTheSpotPirouettesAndDrivenRoundACircleCurves) {
  SphereRig spin;
  const Labels p = run_modes(spin.world, spin.sphere, spin.still, &spin.floor, sim::SphereModes{},
                             10.0, [&](double) {
                               spin.sphere.shell().set_velocity({0, 0, 0}, {0, 0, 4});
                             });
  EXPECT_EQ(p, Labels({"pirouette", "pirouette"}));
  // spun at 3 rad/s while its centre wobbles round a circle of 8 cm at 12 rad/s (about 1 m/s,
  // as the masses' swing makes it): on the spot, so a pirouette; its path alone would be a curve
  SphereRig wobble;
  const double r0 = physics::SphereConfig{}.shell_radius;
  const Labels q = run_modes(wobble.world, wobble.sphere, wobble.still, &wobble.floor,
                             sim::SphereModes{}, 10.0, [&](double t) {
                               const Vec3 v{-0.96 * std::sin(12 * t), 0.96 * std::cos(12 * t), 0};
                               wobble.sphere.shell().set_velocity(v, {-v[1] / r0, v[0] / r0, 3});
                             });
  EXPECT_EQ(q, Labels({"pirouette", "pirouette"}));
  // the same spin while it travels at 0.3 m/s is no pirouette
  SphereRig travel;
  const Labels m = run_modes(travel.world, travel.sphere, travel.still, &travel.floor,
                             sim::SphereModes{}, 10.0, [&](double) {
                               travel.sphere.shell().set_velocity({0.3, 0, 0}, {0, 0.3 / r0, 3});
                             });
  for (const auto& label : m) EXPECT_NE(label, "pirouette");
  // round a circle of 1 m radius at 0.5 m/s, rolling on the floor: curvature 1 / m
  SphereRig round;
  const double radius = physics::SphereConfig{}.shell_radius;
  const Labels c =
      run_modes(round.world, round.sphere, round.still, &round.floor, sim::SphereModes{}, 15.0,
                [&](double t) {
                  const double a = 0.5 * t;
                  const Vec3 v{-0.5 * std::sin(a), 0.5 * std::cos(a), 0};
                  round.sphere.shell().set_velocity(v, {-v[1] / radius, v[0] / radius, 0});
                });
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1], "curve");
  EXPECT_EQ(c[2], "curve");
}

// the wheeled robot, in a walled square
struct WheeledRig {
  physics::World world{physics::WorldConfig{}, 1};
  physics::WalledSquare square;
  physics::Wheeled robot{world, physics::WheeledConfig{}};
  explicit WheeledRig(double half_size = 4.0)
      : square(world, [half_size] {
          physics::WalledSquareConfig c;
          c.half_size = half_size;
          return c;
        }()) {}
  Labels run(double left, double right, double seconds) {
    Fixed brain(robot.sensor_count(), {left, right});
    return run_modes(world, robot, brain, &square, sim::WheeledModes{}, seconds);
  }
};

TEST(ModesWheeled, EachWayOfDrivingHasItsLabel) {
  EXPECT_EQ(WheeledRig().run(0, 0, 10.0), Labels({"rest", "rest"}));
  EXPECT_EQ(WheeledRig().run(0.2, 0.2, 10.0), Labels({"straight", "straight"}));
  EXPECT_EQ(WheeledRig().run(0.5, -0.5, 10.0), Labels({"spin", "spin"}));
  EXPECT_EQ(WheeledRig().run(0.4, 0.2, 10.0), Labels({"curve", "curve"}));
  // straight at a wall 1.5 m ahead: pushing against it from the second window on
  const Labels w = WheeledRig(1.5).run(0.6, 0.6, 15.0);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[2], "wall");
}

// the stamper, on the floor
struct StamperRig {
  // the stamper program's world: the exact stepper, a softer constraint mixing
  static physics::WorldConfig world_config() {
    physics::WorldConfig c;
    c.stepper = physics::Stepper::step;
    c.cfm = 1e-4;
    return c;
  }
  physics::World world{world_config(), 1};
  physics::FlatFloor floor{world, physics::FloorConfig{}};
  physics::Stamper stamper{world, physics::StamperConfig{}};
};

// the stamper's arm swung by a sine of `period` s and `amplitude`, control every 2 steps as in
// the stamper program
Labels swung_stamper(double period, double amplitude, Report* r = nullptr) {
  StamperRig rig;
  control::SineConfig sc;
  sc.amplitude = amplitude;
  sc.period = period / (2 * rig.world.config().timestep);
  control::SineController brain(rig.stamper.sensor_count(), 1, sc);
  return run_modes(rig.world, rig.stamper, brain, &rig.floor, sim::StamperModes{}, 15.0, {}, r, 2);
}

// the stamper slid over the floor at `speed` from `from` s on, without tipping
Labels slid_stamper(double from, double speed, double seconds, Report* r = nullptr) {
  StamperRig rig;
  control::ConstantController none(rig.stamper.sensor_count(), 1);
  const double dx = speed * 2 * rig.world.config().timestep;
  return run_modes(
      rig.world, rig.stamper, none, &rig.floor, sim::StamperModes{}, seconds,
      [&](double t) {
        if (t < from - 1e-9) return;
        for (const auto* b : rig.stamper.parts()) {
          auto* body = const_cast<physics::Body*>(b);
          Pose p = body->pose();
          p.position[0] += dx;
          body->set_pose(p);
        }
      },
      r, 2);
}

TEST(ModesStamper, StillItRests) {
  EXPECT_EQ(slid_stamper(1e9, 0, 10.0), Labels({"rest", "rest"}));
}

TEST(ModesStamper, SwungAtItsRockingFrequencyItRocks) {
  // 2 Hz, half the arm's range: it rocks from foot to foot by about 7 degrees
  Report r;
  const Labels l = swung_stamper(0.5, 0.35, &r);
  EXPECT_EQ(l, Labels({"rock", "rock", "rock"}));
  EXPECT_GT(*r.values.at("modes.rocks"), 40.0);
}

TEST(ModesStamper, SwungFasterAndLessItStampsWithoutRocking) {
  // 2.3 Hz, a quarter of the range: the feet patter on the floor, the roll stays under a degree
  Report r;
  const Labels l = swung_stamper(0.44, 0.25, &r);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "stamp");
  EXPECT_EQ(l[2], "stamp");
  EXPECT_EQ(r.values.at("modes.rocks"), 0.0);
}

TEST(ModesStamper, SlidOverTheFloorItDrifts) {
  EXPECT_EQ(slid_stamper(0, 0.05, 10.0), Labels({"drift", "drift"}));
}

// ---------------------------------------------------------------- the report

TEST(ModesReport, FractionsDwellAndSwitches) {
  // a still stamper for 20 s, then slid at 5 cm/s for 20 s: rest x 4, drift x 4, one switch
  Report r;
  const Labels l = slid_stamper(20.0, 0.05, 40.0, &r);
  ASSERT_EQ(l.size(), 8u);
  EXPECT_EQ(count(l, "rest"), 4);
  EXPECT_EQ(count(l, "drift"), 4);
  EXPECT_NEAR(*r.values.at("modes.fractions.rest"), 0.5, 1e-12);
  EXPECT_NEAR(*r.values.at("modes.dwell_s.rest"), 20.0, 1e-6);
  EXPECT_NEAR(*r.values.at("modes.first_s.drift"), 20.0, 1e-6);
  EXPECT_NEAR(*r.values.at("modes.switches_per_min"), 1.0 / (40.0 / 60), 1e-9);
  EXPECT_FALSE(r.values.at("modes.dwell_s.stamp"));
  EXPECT_EQ(r.values.at("modes.windows"), 8.0);
}

}  // namespace
