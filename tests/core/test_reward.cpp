// test_reward.cpp: behaviour-based reinforcement. Each built-in reward against a body moved on
// purpose (its value known), the learning factor 1 - gain tanh(mean) and its running mean, the
// homeokinetic brain's controller step scaled by exactly that factor, the reward's columns in
// the series, and a rewarded run saved and restored bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "playful/control/homeokinesis.hpp"
#include "playful/errors.hpp"
#include "playful/math.hpp"
#include "playful/params.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/mechanisms.hpp"
#include "playful/sim/core/reward.hpp"

namespace {

using namespace playful;

// a crawler off the centre in a world without gravity or floor, its brain a constant 0: moved by
// hand alone
struct Rig {
  explicit Rig(sim::RewardConfig reward, sim::BrainKind kind = sim::BrainKind::constant)
      : world(free_world(), 1), robot(world, physics::CrawlerConfig{}, {1.0, 0.5, 0}) {
    brain.kind = kind;
    controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    experiment = std::make_unique<sim::Experiment>(world, robot, *controller, nullptr,
                                                   sim::ExperimentConfig{}, 1);
    mechanisms.reward = reward;
    mechanisms.add_hooks(*experiment, 1);
  }
  // the reward hook (null without a reward)
  sim::RewardHook* hook() const { return experiment->find<sim::RewardHook>(); }
  // the brain's saved state
  std::string brain_state() const {
    return control::capability<const control::Savable>(*controller)->state_json();
  }
  static physics::WorldConfig free_world() {
    physics::WorldConfig w;
    w.gravity = 0;
    return w;
  }
  // sets the robot moving as one rigid body: the main body at v, turning at w about its centre
  void move(const Vec3& v, const Vec3& w) {
    const Vec3 centre = robot.main_body().pose().position;
    for (auto* b : world.bodies())
      b->set_velocity(add(v, cross(w, sub(b->pose().position, centre))), w);
  }
  physics::World world;
  physics::Crawler robot;
  sim::BrainConfig brain;
  sim::MechanismsConfig mechanisms;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

sim::RewardConfig reward_of(sim::RewardKind kind, double scale = 0.5) {
  sim::RewardConfig r;
  r.kind = kind;
  r.scale = scale;
  return r;
}

double reward_after_step(Rig& rig) {
  rig.experiment->step();
  return rig.hook()->reward();
}

}  // namespace

TEST(Reward, SpeedIsTheMainBodysSpeedOverTheScaleLessOne) {
  Rig rig(reward_of(sim::RewardKind::speed, 0.5));
  rig.move({0.3, 0.4, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), 0.5 / 0.5 - 1, 0.02);
  rig.move({1.2, -1.6, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), 2.0 / 0.5 - 1, 0.05);
}

TEST(Reward, HeadingCountsOnlyTheVelocityAlongItsDirection) {
  sim::RewardConfig r = reward_of(sim::RewardKind::heading, 1.0);
  r.direction_deg = 90;
  Rig rig(r);
  rig.move({1.0, 0, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), -1.0, 0.02);
  rig.move({0, 2.0, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), 1.0, 0.05);
  rig.move({0, -2.0, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), -3.0, 0.05);
}

TEST(Reward, SpinIsTheTurnAboutTheVertical) {
  Rig rig(reward_of(sim::RewardKind::spin, 1.0));
  rig.move({0, 0, 0}, {0, 0, 3.0});
  EXPECT_NEAR(reward_after_step(rig), 2.0, 0.1);
  rig.move({0, 0, 0}, {3.0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), -1.0, 0.1);
}

TEST(Reward, PirouetteIsTheTurnAboutTheVerticalLessTheRoll) {
  Rig rig(reward_of(sim::RewardKind::pirouette, 1.0));
  rig.move({0, 0, 0}, {0, 0, 3.0});
  EXPECT_NEAR(reward_after_step(rig), 2.0, 0.1);
  // a roll about a horizontal axis counts against it, whichever way it turns
  rig.move({0, 0, 0}, {-3.0, 4.0, 3.0});
  EXPECT_NEAR(reward_after_step(rig), (3.0 - 5.0) - 1, 0.15);
  rig.move({0, 0, 0}, {3.0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), -4.0, 0.1);
}

TEST(Reward, AxisRewardsRollingAboutTheChosenBodyAxisOnly) {
  // the crawler starts unrotated: its body axes are the world's
  sim::RewardConfig r = reward_of(sim::RewardKind::axis);
  r.axis = 1;
  Rig rig(r);
  rig.move({0, 0, 0}, {0, 2.0, 0});
  EXPECT_GT(reward_after_step(rig), 0.95);
  sim::RewardConfig rx = r;
  rx.axis = 0;
  Rig other(rx);
  other.move({0, 0, 0}, {0, 2.0, 0});
  EXPECT_LT(reward_after_step(other), -10.0);
}

TEST(Reward, OutwardIsTheSpeedAwayFromTheCentre) {
  Rig rig(reward_of(sim::RewardKind::outward, 1.0));
  const Vec3 p = rig.robot.main_body().pose().position;
  const double r = std::hypot(p[0], p[1]);
  ASSERT_GT(r, 0.0) << "the crawler must stand off the centre for this test";
  rig.move({2.0 * p[0] / r, 2.0 * p[1] / r, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), 1.0, 0.05);
  rig.move({-2.0 * p[0] / r, -2.0 * p[1] / r, 0}, {0, 0, 0});
  EXPECT_NEAR(reward_after_step(rig), -3.0, 0.05);
}

TEST(Reward, TheLearningFactorFollowsTheRunningMean) {
  sim::RewardConfig r;
  r.average = 0.1;
  Rig rig(r, sim::BrainKind::homeokinesis);
  ASSERT_EQ(rig.hook(), nullptr) << "reward.kind none adds no hook";
  auto& hook = static_cast<sim::RewardHook&>(rig.experiment->add_hook(
      std::make_unique<sim::RewardHook>(r, [](const sim::Experiment&) { return 2.0; })));
  const auto& brain = static_cast<const control::Homeokinesis&>(*rig.controller);
  for (int k = 1; k <= 20; ++k) {
    rig.experiment->step();
    const double mean = 2.0 * (1 - std::pow(0.9, k));
    EXPECT_NEAR(hook.factor(), 1 - 0.99 * std::tanh(mean), 1e-12) << k;
    EXPECT_EQ(brain.learning_factor(), hook.factor()) << "handed to the brain";
  }
  EXPECT_NEAR(sim::learning_factor(r, 100), 0.01, 1e-12);
  EXPECT_NEAR(sim::learning_factor(r, -100), 1.99, 1e-12);
  // no reward: the brain's factor goes back to 1
  EXPECT_TRUE(rig.experiment->remove_hook("reward"));
  rig.experiment->step();
  EXPECT_EQ(rig.hook(), nullptr);
  EXPECT_EQ(brain.learning_factor(), 1.0);
}

TEST(Reward, ABrainWhoseLearningCannotBeScaledKeepsTheFactorOne) {
  // the constant brain: the reward is recorded, the factor handed to no one stays 1
  Rig rig(reward_of(sim::RewardKind::speed, 0.1));
  rig.move({0.5, 0, 0}, {0, 0, 0});
  rig.experiment->step();
  EXPECT_NEAR(rig.hook()->reward(), 0.5 / 0.1 - 1, 0.2);
  EXPECT_EQ(rig.hook()->factor(), 1.0);
}

TEST(Reward, TheHomeokineticStepIsScaledByTheFactorExactly) {
  // two brains from one state and one input; epsC small enough that no update is clipped
  control::HomeokinesisConfig c;
  c.epsC = 0.001;
  c.c0 = 0.9;
  c.ctrl_norm = control::ErrorNorm::plain;
  c.cmax = c.hmax = 10;
  control::Homeokinesis plain(4, 2, c);
  double y[2];
  // warm up: the first steps fill the delay buffers and learn nothing
  for (int k = 0; k < 10; ++k) {
    const double x[4] = {0.1 * std::sin(k), -0.2 * std::cos(k), 0.3, 0.05 * k};
    plain.step(x, y);
  }
  for (int k = 0; k < 5; ++k) {
    const double x[4] = {0.2 * std::cos(k), 0.1 * std::sin(2 * k), -0.25, 0.1};
    // a twin from the same state, its step scaled by 0.25
    control::Homeokinesis twin(4, 2, c);
    twin.restore_state_json(plain.state_json());
    twin.set_learning_factor(0.25);
    const Eigen::MatrixXd before = plain.C();
    const Eigen::VectorXd h_before = plain.h();
    plain.step(x, y);
    twin.step(x, y);
    const Eigen::MatrixXd d_plain = plain.C() - before, d_slow = twin.C() - before;
    ASSERT_GT(d_plain.norm(), 1e-9) << "no learning at step " << k;
    EXPECT_LT((d_slow - 0.25 * d_plain).norm(), 1e-12 * (1 + d_plain.norm()));
    EXPECT_LT(((twin.h() - h_before) - 0.25 * (plain.h() - h_before)).norm(), 1e-12);
    EXPECT_EQ(twin.learning_factor(), 0.25);
  }
}

TEST(Reward, ARewardedRunHasItsTwoColumnsAndRestoresBitForBit) {
  // a homeokinetic crawler rewarded for speed: save after 50 steps, go on 50; a second rig
  // restored from the save must give the same brain state and learning factor
  Rig a(reward_of(sim::RewardKind::speed, 0.01), sim::BrainKind::homeokinesis);
  for (int k = 0; k < 50; ++k) a.experiment->step();
  const auto saved = a.experiment->state();
  const auto reward = a.hook()->state();
  const std::string brain = a.brain_state();
  const auto world = a.world.state();
  const double mean = reward.get_number("mean", "reward");
  EXPECT_NE(mean, 0.0);
  for (int k = 0; k < 50; ++k) a.experiment->step();

  Rig b(reward_of(sim::RewardKind::speed, 0.01), sim::BrainKind::homeokinesis);
  b.world.restore(world);
  control::capability<control::Savable>(*b.controller)->restore_state_json(brain);
  b.experiment->restore(saved);
  b.hook()->restore(reward);
  EXPECT_EQ(b.hook()->factor(), 1 - 0.99 * std::tanh(mean));
  for (int k = 0; k < 50; ++k) b.experiment->step();
  EXPECT_EQ(a.brain_state(), b.brain_state());
  EXPECT_EQ(a.hook()->factor(), b.hook()->factor());
}

TEST(Reward, BadSettingsAreRefusedByName) {
  ParamTable t;
  sim::RewardConfig r;
  r.bind(t);
  EXPECT_THROW(t.set("reward.kind", "fast"), InputError);
  EXPECT_THROW(t.set("reward.axis", "3"), InputError);
  EXPECT_THROW(t.set("reward.scale", "0"), InputError);
  t.set("reward.kind", "spin");
  EXPECT_EQ(r.kind, sim::RewardKind::spin);
  t.set("reward.kind", "pirouette");
  EXPECT_EQ(r.kind, sim::RewardKind::pirouette);
}
