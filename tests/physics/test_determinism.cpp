// test_determinism.cpp: the same seed repeats bit for bit, also when worlds are interleaved.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "playful/robots/crawler/crawler.hpp"

using namespace playful;
using namespace playful::physics;

namespace {

// a world with ground and a crawler driven by a fixed sine
struct Sim {
  Sim(std::uint64_t seed, Stepper stepper) : world(config(stepper), seed), robot(make(world)) {}
  static WorldConfig config(Stepper stepper) {
    WorldConfig c;
    c.stepper = stepper;
    return c;
  }
  static Crawler make(World& w) {
    w.add_ground();
    return Crawler(w);
  }
  void step() {
    const double t = world.time();
    const std::array<double, 2> y = {std::sin(2.0 * t), std::sin(2.0 * t + 1.5)};
    robot.act(y);
    world.step();
  }
  World world;
  Crawler robot;
};

constexpr int kSteps = 10000;

}  // namespace

class DeterminismTest : public ::testing::TestWithParam<Stepper> {};

TEST_P(DeterminismTest, SameSeedSameHash) {
  Sim a(42, GetParam()), b(42, GetParam());
  for (int i = 0; i < kSteps; ++i) a.step();
  for (int i = 0; i < kSteps; ++i) b.step();
  EXPECT_EQ(a.world.state_hash(), b.world.state_hash());
  // the robot actually moved, so the hash says something
  EXPECT_GT(
      std::abs(a.robot.main_body().position()[0]) + std::abs(a.robot.main_body().position()[1]),
      1e-3);
}

TEST_P(DeterminismTest, InterleavedEqualsSequential) {
  Sim seq(7, GetParam());
  for (int i = 0; i < kSteps; ++i) seq.step();
  Sim a(7, GetParam()), b(7, GetParam());
  for (int i = 0; i < kSteps; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.world.state_hash(), seq.world.state_hash());
  EXPECT_EQ(b.world.state_hash(), seq.world.state_hash());
}

INSTANTIATE_TEST_SUITE_P(Steppers, DeterminismTest,
                         ::testing::Values(Stepper::step, Stepper::quick));

TEST(Determinism, QuickStepDependsOnTheSeed) {
  // quick step shuffles its constraint rows with ode's random generator, so the seed matters
  Sim a(1, Stepper::quick), b(2, Stepper::quick);
  for (int i = 0; i < kSteps; ++i) {
    a.step();
    b.step();
  }
  EXPECT_NE(a.world.state_hash(), b.world.state_hash());
}

TEST(Determinism, HashChangesWithState) {
  Sim a(1, Stepper::quick);
  const std::uint64_t h0 = a.world.state_hash();
  a.step();
  EXPECT_NE(a.world.state_hash(), h0);
}
