// the experiment loop: its stages, the noise, the hold, determinism by seed, the inspectables
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "experiment_rig.hpp"
#include "playful/base/files.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"

using namespace playful;

namespace {

using playful::test::Rig;

std::uint64_t run_hash(std::uint64_t seed, int steps) {
  Rig rig(seed);
  for (int i = 0; i < steps; ++i) rig.experiment->step();
  return rig.world.state_hash();
}

}  // namespace

TEST(Experiment, StepsTheWorldControlIntervalTimes) {
  Rig rig(1);
  for (int i = 0; i < 10; ++i) rig.experiment->step();
  EXPECT_EQ(rig.experiment->control_steps(), 10u);
  EXPECT_EQ(rig.world.steps(), 20u);
  EXPECT_NEAR(rig.experiment->time(), 0.2, 1e-12);
  EXPECT_NEAR(rig.experiment->control_period(), 0.02, 1e-15);
}

TEST(Experiment, NoiseReachesTheControllerNotTheRecord) {
  Rig rig(3);
  rig.experiment->step();
  const auto x = rig.experiment->sensors();
  const auto xn = rig.experiment->noisy_sensors();
  double diff = 0;
  for (std::size_t i = 0; i < x.size(); ++i) diff += std::abs(x[i] - xn[i]);
  EXPECT_GT(diff, 0.0);
  EXPECT_LT(diff, 0.1 * static_cast<double>(x.size()));
}

TEST(Experiment, SameSeedSameStateOtherSeedOther) {
  const auto a = run_hash(42, 2000);
  const auto b = run_hash(42, 2000);
  const auto c = run_hash(43, 2000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Experiment, HoldKeepsTheBodyThenReleases) {
  Rig rig(5, sim::BrainKind::sine, 1.0);
  const auto start = rig.robot.main_body().position();
  for (int i = 0; i < 45; ++i) rig.experiment->step();
  const auto held = rig.robot.main_body().position();
  EXPECT_NEAR(held[0], start[0], 1e-3);
  EXPECT_NEAR(held[1], start[1], 1e-3);
  EXPECT_TRUE(rig.robot.held());
  for (int i = 0; i < 10; ++i) rig.experiment->step();
  EXPECT_FALSE(rig.robot.held());
}

TEST(Experiment, MismatchedControllerThrows) {
  physics::World world;
  physics::FlatFloor floor(world);
  physics::Crawler robot(world);
  control::ConstantController wrong(3, 2);
  EXPECT_THROW(sim::Experiment(world, robot, wrong, &floor, {}, 1), std::invalid_argument);
}

TEST(Experiment, InspectablesOneByOneOrAll) {
  Rig rig(4);
  const auto& names = rig.experiment->inspectable_names();
  ASSERT_GT(names.size(), 3u);
  for (int t = 0; t < 30; ++t) {
    rig.experiment->step();
    // one value before the whole set, then the set, then one value from it
    const double e = rig.experiment->inspectable(0);
    const auto all = rig.experiment->inspectables();
    ASSERT_EQ(all.size(), names.size());
    EXPECT_EQ(all[0], e);
    std::vector<double> direct(names.size());
    rig.experiment->inspectable()->inspectables(direct);
    for (std::size_t i = 0; i < names.size(); ++i) {
      EXPECT_EQ(all[i], direct[i]) << names[i];
      EXPECT_EQ(rig.experiment->inspectable(i), direct[i]) << names[i];
    }
  }
}
