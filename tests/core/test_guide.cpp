// test_guide.cpp: teaching by cross-motor coupling and by the behaviour memory, as hooks of the
// experiment loop. The target handed to the brain before each step is the coupling's map of the
// last motors, or the replayed snapshot's command; the taught brain learns otherwise than its
// untaught twin, a memory of gain 0 is the reward alone, a teacher hook replaces the coupling's
// teaching, a taught run is restored bit for bit, and bad settings are refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "playful/control/coupling.hpp"
#include "playful/errors.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/mechanisms.hpp"
#include "playful/sim/core/memory.hpp"

namespace {

using namespace playful;

// the mechanisms with a teaching
sim::MechanismsConfig with_guide(const sim::GuideConfig& guide) {
  sim::MechanismsConfig c;
  c.guide = guide;
  return c;
}

// the brain's saved state
std::string state_of(const control::Controller& c) {
  return control::capability<const control::Savable>(c)->state_json();
}

// a homeokinetic snake on the floor
struct Rig {
  explicit Rig(sim::GuideConfig guide) : Rig(with_guide(guide)) {}
  explicit Rig(const sim::MechanismsConfig& mechanisms)
      : world(physics::WorldConfig{}, 1), robot(world, {}) {
    brain.kind = sim::BrainKind::homeokinesis;
    brain.homeokinesis.c0 = 1.2;
    controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    experiment = std::make_unique<sim::Experiment>(world, robot, *controller, nullptr,
                                                   sim::ExperimentConfig{}, 3);
    mechanisms.add_hooks(*experiment, 3);
  }
  // the coupling hook
  const sim::CouplingHook& coupling() const { return *experiment->find<sim::CouplingHook>(); }
  physics::World world;
  physics::Snake robot;
  sim::BrainConfig brain;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

sim::GuideConfig shift_by(int k, double gain = 2.0, int delay = 1) {
  sim::GuideConfig g;
  g.coupling = sim::CouplingKind::shift;
  g.shift = k;
  g.gain = gain;
  g.delay = delay;
  return g;
}

}  // namespace

TEST(Guide, TheTargetIsTheCouplingOfTheLastMotors) {
  Rig rig(shift_by(2));
  ASSERT_NE(rig.experiment->find<sim::CouplingHook>(), nullptr);
  const std::size_t m = rig.robot.motor_count();
  const auto coupling = control::MotorCoupling::shift(m, 2, 0.4);
  std::vector<double> last(m), want(m);
  rig.experiment->step();
  EXPECT_EQ(rig.coupling().gain(), 0.0) << "nothing to copy before the first step";
  int pulled = 0;
  for (int k = 0; k < 200; ++k) {
    const auto y = rig.experiment->motors();
    last.assign(y.begin(), y.end());
    rig.experiment->step();
    coupling.targets(last, want);
    const auto t = rig.coupling().target();
    ASSERT_EQ(std::vector<double>(t.begin(), t.end()), want) << "step " << k;
    EXPECT_EQ(rig.coupling().gain(), 2.0);
    for (std::size_t i = 0; i < m; ++i) pulled += want[i] != std::clamp(last[i], -0.95, 0.95);
  }
  EXPECT_GT(pulled, 0) << "some motors were pulled towards their sources";
}

TEST(Guide, ATaughtBrainLearnsOtherwiseThanItsTwin) {
  Rig taught(shift_by(2)), plain(sim::GuideConfig{});
  EXPECT_TRUE(plain.experiment->hooks().empty());
  for (int k = 0; k < 300; ++k) {
    taught.experiment->step();
    plain.experiment->step();
  }
  EXPECT_NE(state_of(*taught.controller), state_of(*plain.controller));
  // gain 0 is no teaching at all: the same run bit for bit
  Rig zero(shift_by(2, 0.0));
  Rig none(sim::GuideConfig{});
  for (int k = 0; k < 300; ++k) {
    zero.experiment->step();
    none.experiment->step();
  }
  EXPECT_EQ(state_of(*zero.controller), state_of(*none.controller));
}

TEST(Guide, ATeacherHookReplacesTheCouplingsTeaching) {
  // a teacher of a fixed target, at gain 0.25 every other step and 0 in between
  auto teacher = [](int& calls) {
    return std::make_unique<sim::TeacherHook>(
        [&calls](const sim::Experiment&, std::span<double> t) {
          ++calls;
          for (double& v : t) v = 0.5;
          return calls % 2 ? 0.25 : 0.0;
        });
  };
  Rig rig(shift_by(2)), alone(sim::GuideConfig{}), coupled(shift_by(2));
  int calls = 0, alone_calls = 0;
  auto& hook = static_cast<sim::TeacherHook&>(rig.experiment->add_hook(teacher(calls)));
  alone.experiment->add_hook(teacher(alone_calls));
  EXPECT_EQ(rig.experiment->hooks().back()->name(), "teacher");
  for (int k = 0; k < 10; ++k) rig.experiment->step();
  EXPECT_EQ(calls, 9) << "called before every step but the first";
  EXPECT_EQ(hook.gain(), 0.25);
  EXPECT_EQ(hook.target()[0], 0.5);
  rig.experiment->step();
  EXPECT_EQ(hook.gain(), 0.0);
  EXPECT_EQ(rig.coupling().gain(), 2.0) << "the coupling computed its target all the same";
  // the brain learned as under the teacher alone, the steps of gain 0 included: the teacher's
  // target and gain replaced the coupling's
  for (int k = 0; k < 11; ++k) alone.experiment->step();
  for (int k = 0; k < 11; ++k) coupled.experiment->step();
  EXPECT_EQ(state_of(*rig.controller), state_of(*alone.controller));
  EXPECT_NE(state_of(*rig.controller), state_of(*coupled.controller));
  // a teacher's bad gain stops the run
  rig.experiment->remove_hook("teacher");
  rig.experiment->add_hook(std::make_unique<sim::TeacherHook>(
      [](const sim::Experiment&, std::span<double>) { return -1.0; }));
  EXPECT_THROW(rig.experiment->step(), NumericalError);
  // without the teacher the coupling teaches again; a second hook of one name is refused
  EXPECT_TRUE(rig.experiment->remove_hook("teacher"));
  EXPECT_FALSE(rig.experiment->remove_hook("teacher"));
  EXPECT_THROW(rig.experiment->add_hook(std::make_unique<sim::CouplingHook>(shift_by(1), 5)),
               InputError);
  Rig plain(sim::GuideConfig{});
  EXPECT_EQ(plain.experiment->find<sim::CouplingHook>(), nullptr);
}

TEST(Guide, ATaughtRunRestoresBitForBit) {
  // a delayed coupling: its remembered commands are part of the saved state
  Rig a(shift_by(-2, 2.0, 7));
  for (int k = 0; k < 80; ++k) a.experiment->step();
  const auto saved = a.experiment->state();
  const auto coupling = a.coupling().state();
  const std::string brain = state_of(*a.controller);
  const auto world = a.world.state();
  for (int k = 0; k < 80; ++k) a.experiment->step();

  EXPECT_EQ(coupling.get_numbers("history", "coupling").size(), 7 * a.robot.motor_count());
  auto restored = [&](const sim::HookState& hook) {
    auto r = std::make_unique<Rig>(shift_by(-2, 2.0, 7));
    r->world.restore(world);
    control::capability<control::Savable>(*r->controller)->restore_state_json(brain);
    r->experiment->restore(saved);
    r->experiment->hook("coupling")->restore(hook);
    for (int k = 0; k < 80; ++k) r->experiment->step();
    return r;
  };
  EXPECT_EQ(state_of(*a.controller), state_of(*restored(coupling)->controller));
  // without the history the run goes otherwise
  const sim::HookState forgetful{{{"history", {}}}, {}};
  EXPECT_NE(state_of(*a.controller), state_of(*restored(forgetful)->controller));
}

TEST(Guide, BadSettingsAreRefusedByName) {
  ParamTable t;
  sim::GuideConfig g;
  g.bind(t);
  EXPECT_THROW(t.set("guide.coupling", "wave"), InputError);
  EXPECT_THROW(t.set("guide.threshold", "1.5"), InputError);
  EXPECT_THROW(t.set("guide.shift", "100"), InputError);
  EXPECT_THROW(t.set("guide.delay", "0"), InputError);
  t.set("guide.coupling", "perm");
  t.set("guide.perm", "1,0,2");
  EXPECT_EQ(g.coupling, sim::CouplingKind::perm);
  // the permutation must fit the robot
  try {
    (void)g.coupling_for(4);
    FAIL() << "3 values for 4 motors";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guide.perm: 3 values for 4 motors"), std::string::npos);
  }
  t.set("guide.perm", "1,0,2.5");
  EXPECT_THROW((void)g.coupling_for(3), InputError);
  t.set("guide.perm", "1,0,3");
  EXPECT_THROW((void)g.coupling_for(3), InputError);
  t.set("guide.perm", "1,2,0");
  EXPECT_EQ(g.coupling_for(3)->permutation(), (std::vector<std::size_t>{1, 2, 0}));
  // the sign: 1 or -1, carried to the coupling; 0 and 2 refused by name
  EXPECT_EQ(g.coupling_for(3)->sign(), 1);
  t.set("guide.sign", "-1");
  EXPECT_EQ(g.coupling_for(3)->sign(), -1);
  EXPECT_THROW(t.set("guide.sign", "2"), InputError);
  t.set("guide.sign", "0");
  try {
    g.validate();
    FAIL() << "sign 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guide.sign: 0"), std::string::npos);
  }
}

namespace {

// a homeokinetic crawler in a walled square, on its floor
struct CrawlerRig {
  explicit CrawlerRig(const sim::MechanismsConfig& mechanisms)
      : world(physics::WorldConfig{}, 5),
        arena(world, physics::WalledSquareConfig{}),
        robot(world, physics::CrawlerConfig{}) {
    controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), sim::BrainConfig{});
    sim::ExperimentConfig cfg;
    cfg.control_interval = 2;
    experiment = std::make_unique<sim::Experiment>(world, robot, *controller, &arena, cfg, 5);
    mechanisms.add_hooks(*experiment, 5);
  }
  // the behaviour memory
  const control::BehaviourMemory& memory() const {
    return experiment->find<sim::MemoryHook>()->memory();
  }
  physics::World world;
  physics::WalledSquare arena;
  physics::Crawler robot;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

// the crawler rewarded for speed, with a behaviour memory of short windows
sim::MechanismsConfig remembering(double gain) {
  sim::MechanismsConfig c;
  c.reward.kind = sim::RewardKind::speed;
  c.reward.scale = 0.05;
  c.memory.enabled = true;
  c.memory.window = 10;
  c.memory.warmup = 3;
  c.memory.gain = gain;
  return c;
}

}  // namespace

TEST(Guide, TheMemoryTeachesTheReplayedSnapshotsCommand) {
  CrawlerRig rig(remembering(3.0));
  const auto* hook = rig.experiment->find<sim::MemoryHook>();
  ASSERT_NE(hook, nullptr);
  const auto* memory = &hook->memory();
  const auto n = static_cast<Eigen::Index>(rig.robot.sensor_count());
  int replayed = 0;
  for (int k = 0; k < 600; ++k) {
    // the snapshot the next step replays, copied before the step may replace it
    const int active = memory->active();
    Eigen::MatrixXd C;
    Eigen::VectorXd h;
    if (active >= 0) {
      C = memory->entries()[static_cast<std::size_t>(active)].C;
      h = memory->entries()[static_cast<std::size_t>(active)].h;
    }
    rig.experiment->step();
    if (active < 0 || k == 0) continue;
    ++replayed;
    ASSERT_GT(hook->gain(), 0.0);
    const Eigen::VectorXd x =
        Eigen::Map<const Eigen::VectorXd>(rig.experiment->noisy_sensors().data(), n);
    const Eigen::VectorXd want = (C * x + h).array().tanh();
    const auto t = hook->target();
    for (Eigen::Index i = 0; i < want.size(); ++i)
      ASSERT_NEAR(t[static_cast<std::size_t>(i)], want(i), 1e-14) << "step " << k;
  }
  EXPECT_GT(memory->kept(), 0);
  EXPECT_GT(replayed, 20) << "the memory replayed some windows";
}

TEST(Guide, AMemoryOfGainZeroIsTheRewardAlone) {
  // gain 0 keeps snapshots but never teaches: bit for bit the rewarded run without a memory
  auto alone = remembering(0.0);
  alone.memory.enabled = false;
  CrawlerRig zero(remembering(0.0)), reward(alone), taught(remembering(3.0));
  for (int k = 0; k < 600; ++k) {
    zero.experiment->step();
    reward.experiment->step();
    taught.experiment->step();
  }
  EXPECT_GT(zero.memory().kept(), 0);
  EXPECT_EQ(zero.memory().replay_windows(), 0);
  EXPECT_EQ(state_of(*zero.controller), state_of(*reward.controller));
  EXPECT_EQ(zero.world.state_hash(), reward.world.state_hash());
  // with a gain the replays change the run
  EXPECT_GT(taught.memory().replay_windows(), 0);
  EXPECT_TRUE(state_of(*taught.controller) != state_of(*reward.controller));
}

TEST(Guide, TheMemoryNeedsARewardAndTheHomeokineticBrainAndNoCoupling) {
  auto expect_refused = [](const sim::MechanismsConfig& mechanisms, sim::BrainKind kind,
                           const std::string& needle) {
    physics::World world(physics::WorldConfig{}, 1);
    physics::Snake robot(world, {});
    sim::BrainConfig brain;
    brain.kind = kind;
    auto controller = sim::make_brain(robot.sensor_count(), robot.motor_count(), brain);
    sim::Experiment e(world, robot, *controller, nullptr, {}, 3);
    try {
      mechanisms.add_hooks(e, 3);
      ADD_FAILURE() << "accepted, expected an error naming " << needle;
    } catch (const InputError& x) {
      EXPECT_NE(std::string(x.what()).find(needle), std::string::npos) << x.what();
    }
  };
  auto no_reward = remembering(1.0);
  no_reward.reward.kind = sim::RewardKind::none;
  expect_refused(no_reward, sim::BrainKind::homeokinesis, "needs a reward");
  expect_refused(remembering(1.0), sim::BrainKind::dep, "homeokinetic brain");
  auto coupled = remembering(1.0);
  coupled.guide = shift_by(1);
  expect_refused(coupled, sim::BrainKind::homeokinesis, "guide.coupling");
}
