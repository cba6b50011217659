// checkpoints: a restored run continues bit for bit with both steppers, with each hook and with a
// robot's own state; a version 1 checkpoint (before the hooks) and one from before the robots'
// state are read too; bad checkpoint text is rejected with InputError naming what is wrong
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "playful/physics/arena.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/mechanisms.hpp"
#include "playful/sim/core/memory.hpp"
#include "playful/sim/output/checkpoint.hpp"

using namespace playful;

namespace {

// a crawler in a walled square (walls give contacts with static geoms), all parameters bound
struct Rig {
  Rig(physics::Stepper stepper, sim::BrainKind kind, double hold = 0,
      const sim::MechanismsConfig& hooks = {}) {
    world_cfg.stepper = stepper;
    mechanisms = hooks;
    brain.kind = kind;
    exp_cfg.hold_time = hold;
    exp_cfg.control_interval = 2;
    world_cfg.bind(params);
    brain.bind(params);
    exp_cfg.bind(params);
    mechanisms.bind(params);
    world = std::make_unique<physics::World>(world_cfg, 5);
    arena = std::make_unique<physics::WalledSquare>(*world, physics::WalledSquareConfig{});
    robot = std::make_unique<physics::Crawler>(*world, physics::CrawlerConfig{});
    controller = sim::make_brain(robot->sensor_count(), robot->motor_count(), brain);
    experiment =
        std::make_unique<sim::Experiment>(*world, *robot, *controller, arena.get(), exp_cfg, 5);
    mechanisms.add_hooks(*experiment, 5);
  }
  std::string brain_state() const {
    const auto* s = control::capability<const control::Savable>(*controller);
    return s ? s->state_json() : "{}";
  }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) experiment->step();
  }
  std::string checkpoint() const {
    return sim::checkpoint_json(
        sim::capture_checkpoint(*experiment, "test", 5, params, 0.0, false));
  }
  physics::WorldConfig world_cfg;
  sim::BrainConfig brain;
  sim::ExperimentConfig exp_cfg;
  sim::MechanismsConfig mechanisms;
  ParamTable params;
  std::unique_ptr<physics::World> world;
  std::unique_ptr<physics::WalledSquare> arena;
  std::unique_ptr<physics::Crawler> robot;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

// runs `before` steps, checkpoints, runs `after` more; a second rig restored from the checkpoint
// runs `after` steps; both hashes and the controllers' states must agree exactly
void expect_bit_identical(physics::Stepper stepper, sim::BrainKind kind, double hold, int before,
                          int after, const sim::MechanismsConfig& loop = {}) {
  Rig a(stepper, kind, hold, loop);
  a.run(before);
  const std::string text = a.checkpoint();
  const double saved_time = a.world->time();
  a.run(after);

  Rig b(stepper, kind, hold, loop);
  sim::restore_checkpoint(sim::parse_checkpoint(text, "test"), *b.experiment, "test");
  EXPECT_EQ(b.world->time(), saved_time);
  b.run(after);
  EXPECT_EQ(a.world->state_hash(), b.world->state_hash());
  EXPECT_EQ(a.brain_state(), b.brain_state());
  EXPECT_EQ(a.world->time(), b.world->time());
  EXPECT_EQ(a.experiment->control_steps(), b.experiment->control_steps());

  // a rig that was not restored differs: the comparison can fail
  Rig c(stepper, kind, hold, loop);
  c.run(after);
  EXPECT_NE(a.world->state_hash(), c.world->state_hash());
}

}  // namespace

TEST(Checkpoint, QuickStepContinuesBitForBit) {
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, 300, 300);
}

TEST(Checkpoint, DenseStepContinuesBitForBit) {
  expect_bit_identical(physics::Stepper::step, sim::BrainKind::homeokinesis, 0, 300, 300);
}

TEST(Checkpoint, SineControllerContinuesBitForBit) {
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::sine, 0, 250, 250);
}

TEST(Checkpoint, HoldIsReleasedOrKeptAsSaved) {
  // saved while held (hold 4 s, saved at 2 s) and after the release (hold 1 s)
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::homeokinesis, 4.0, 100, 250);
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::homeokinesis, 1.0, 100, 250);
}

// a cross-motor coupling with a delay: its remembered commands are saved and read back
sim::MechanismsConfig delayed_coupling() {
  sim::MechanismsConfig e;
  e.guide.coupling = sim::CouplingKind::shift;
  e.guide.delay = 5;
  e.guide.gain = 3;
  e.guide.threshold = 0;
  return e;
}

// the behaviour memory with short windows, so that it keeps and replays within the run
sim::MechanismsConfig short_memory() {
  sim::MechanismsConfig e;
  e.reward.kind = sim::RewardKind::speed;
  e.reward.scale = 0.05;
  e.memory.enabled = true;
  e.memory.window = 10;
  e.memory.warmup = 3;
  e.memory.gain = 2;
  e.memory.explore = 0.5;
  return e;
}

TEST(Checkpoint, RunWithTheBehaviourMemoryContinuesBitForBit) {
  // saved in the middle of a window, with snapshots kept and replayed before and after
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, 305, 300,
                       short_memory());
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, short_memory());
  a.run(305);
  const auto* hook = a.experiment->find<sim::MemoryHook>();
  ASSERT_NE(hook, nullptr);
  EXPECT_GT(hook->memory().kept(), 0);
  EXPECT_GT(hook->memory().replay_windows(), 0);
  const std::string text = a.checkpoint();
  const auto hooks = nlohmann::json::parse(text)["hooks"];
  EXPECT_TRUE(hooks.contains("reward") && hooks.contains("memory")) << hooks.dump();
  EXPECT_TRUE(hooks["memory"]["rng"].is_string());
  EXPECT_EQ(sim::checkpoint_json(sim::parse_checkpoint(text, "t")), text);
}

TEST(Checkpoint, CoupledRunContinuesBitForBit) {
  expect_bit_identical(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, 300, 300,
                       delayed_coupling());
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, delayed_coupling());
  a.run(50);
  const std::string text = a.checkpoint();
  const auto history = nlohmann::json::parse(text)["hooks"]["coupling"]["history"];
  EXPECT_EQ(history.size(), 5 * a.robot->motor_count());
  EXPECT_EQ(sim::checkpoint_json(sim::parse_checkpoint(text, "t")), text);
}

TEST(Checkpoint, EachHookOfTheRunMustHaveItsSectionAndNoOther) {
  Rig coupled(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, delayed_coupling());
  Rig plain(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  coupled.run(20);
  plain.run(20);
  auto expect_refused = [](const std::string& text, sim::Experiment& e, const std::string& needle) {
    try {
      sim::restore_checkpoint(sim::parse_checkpoint(text, "f"), e, "f");
      ADD_FAILURE() << "accepted, expected an error naming " << needle;
    } catch (const InputError& x) {
      EXPECT_NE(std::string(x.what()).find(needle), std::string::npos) << x.what();
    }
  };
  expect_refused(plain.checkpoint(), *coupled.experiment, "lacks the state of the coupling hook");
  expect_refused(coupled.checkpoint(), *plain.experiment, "has the state of a coupling hook");
  // a section of the wrong shape is refused by the hook
  auto j = nlohmann::json::parse(coupled.checkpoint());
  j["hooks"]["coupling"]["history"] = {1.0, 2.0, 3.0};
  Rig other(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, delayed_coupling());
  expect_refused(j.dump(), *other.experiment, "coupling state");
}

TEST(Checkpoint, AHookWithoutStateHasNoSection) {
  // a teacher function keeps nothing: its run's checkpoint restores into a run without it
  Rig taught(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  taught.experiment->add_hook(
      std::make_unique<sim::TeacherHook>([](const sim::Experiment&, std::span<double> t) {
        for (double& v : t) v = 0.2;
        return 1.0;
      }));
  taught.run(30);
  const std::string text = taught.checkpoint();
  EXPECT_FALSE(nlohmann::json::parse(text)["hooks"].contains("teacher"));
  Rig plain(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  EXPECT_NO_THROW(
      sim::restore_checkpoint(sim::parse_checkpoint(text, "f"), *plain.experiment, "f"));
}

TEST(Checkpoint, AVersionOneCheckpointRestoresBitForBit) {
  // version 1 kept the reward, the coupling's history and the memory in "experiment"
  auto old_format = [](const std::string& text) {
    auto j = nlohmann::json::parse(text);
    j["version"] = 1;
    auto& ex = j["experiment"];
    const auto& hooks = j["hooks"];
    ex["reward"] = hooks.contains("reward") ? hooks["reward"]["reward"][0] : nlohmann::json(0.0);
    ex["reward_mean"] = hooks.contains("reward") ? hooks["reward"]["mean"][0] : nlohmann::json(0.0);
    if (hooks.contains("coupling")) ex["coupling_history"] = hooks["coupling"]["history"];
    if (hooks.contains("memory"))
      ex["memory"] = {{"numbers", hooks["memory"]["numbers"]}, {"rng", hooks["memory"]["rng"]}};
    j.erase("hooks");
    return j.dump(1);
  };
  for (const auto& hooks : {short_memory(), delayed_coupling(), sim::MechanismsConfig{}}) {
    Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, hooks);
    a.run(205);
    const std::string text = old_format(a.checkpoint());
    a.run(200);
    Rig b(physics::Stepper::quick, sim::BrainKind::homeokinesis, 0, hooks);
    const auto c = sim::parse_checkpoint(text, "old");
    EXPECT_EQ(c.version, 1);
    sim::restore_checkpoint(c, *b.experiment, "old");
    b.run(200);
    EXPECT_EQ(a.brain_state(), b.brain_state());
    EXPECT_EQ(a.world->state_hash(), b.world->state_hash());
  }
}

namespace {

// the hurling snake on a flat floor, whose displacement sensors keep the head's last position
struct SnakeRig {
  SnakeRig() {
    physics::SnakeConfig body;
    body.kind = physics::SnakeKind::hurling;
    world = std::make_unique<physics::World>(physics::WorldConfig{}, 5);
    arena = std::make_unique<physics::FlatFloor>(*world);
    robot = std::make_unique<physics::Snake>(*world, body);
    controller = sim::make_brain(robot->sensor_count(), robot->motor_count(), sim::BrainConfig{});
    experiment = std::make_unique<sim::Experiment>(*world, *robot, *controller, arena.get(),
                                                   sim::ExperimentConfig{}, 5);
  }
  void run(int steps) {
    for (int i = 0; i < steps; ++i) experiment->step();
  }
  std::vector<double> sensors() const {
    return {experiment->sensors().begin(), experiment->sensors().end()};
  }
  std::string checkpoint() const {
    return sim::checkpoint_json(
        sim::capture_checkpoint(*experiment, "test", 5, params, 0.0, false));
  }
  ParamTable params;
  std::unique_ptr<physics::World> world;
  std::unique_ptr<physics::FlatFloor> arena;
  std::unique_ptr<physics::Snake> robot;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<sim::Experiment> experiment;
};

}  // namespace

TEST(Checkpoint, TheRobotsOwnStateIsSavedAndTheRunContinuesBitForBit) {
  SnakeRig a;
  a.run(150);
  const std::string text = a.checkpoint();
  a.run(150);
  const auto state = nlohmann::json::parse(text)["robot"]["state"];
  ASSERT_EQ(state.size(), 2u) << state.dump();
  EXPECT_EQ(sim::checkpoint_json(sim::parse_checkpoint(text, "t")), text);

  SnakeRig b;
  sim::restore_checkpoint(sim::parse_checkpoint(text, "t"), *b.experiment, "t");
  b.run(150);
  EXPECT_EQ(a.sensors(), b.sensors());
  EXPECT_EQ(a.world->state_hash(), b.world->state_hash());
  EXPECT_EQ(a.robot->state(), b.robot->state());
}

TEST(Checkpoint, ACheckpointFromBeforeTheRobotsStateStillResumes) {
  // the robot takes its state from the restored world, and the run goes on
  SnakeRig a;
  a.run(150);
  auto j = nlohmann::json::parse(a.checkpoint());
  j["robot"].erase("state");
  SnakeRig b;
  const auto c = sim::parse_checkpoint(j.dump(1), "old");
  EXPECT_TRUE(c.robot_state.empty());
  sim::restore_checkpoint(c, *b.experiment, "old");
  const Vec3 head = b.robot->head().position();
  EXPECT_EQ(b.robot->state(), (std::vector<double>{head[0], head[1]}));
  EXPECT_NO_THROW(b.run(150));
}

TEST(Checkpoint, ARobotWithoutStateWritesNoneAndTakesNone) {
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  a.run(20);
  auto j = nlohmann::json::parse(a.checkpoint());
  EXPECT_FALSE(j["robot"].contains("state")) << j["robot"].dump();
  j["robot"]["state"] = {0.5};
  Rig b(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  try {
    sim::restore_checkpoint(sim::parse_checkpoint(j.dump(1), "f"), *b.experiment, "f");
    ADD_FAILURE() << "a state for a robot without one was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot state: 1 values, the robot 'crawler' has none"),
              std::string::npos)
        << e.what();
  }
  // a hurling snake's state of the wrong size is refused too
  SnakeRig snake;
  snake.run(10);
  auto k = nlohmann::json::parse(snake.checkpoint());
  k["robot"]["state"] = {0.5, 0.5, 0.5};
  SnakeRig other;
  EXPECT_THROW(
      sim::restore_checkpoint(sim::parse_checkpoint(k.dump(1), "f"), *other.experiment, "f"),
      InputError);
}

TEST(Checkpoint, TextRoundTrips) {
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  a.run(50);
  const std::string text = a.checkpoint();
  EXPECT_EQ(sim::checkpoint_json(sim::parse_checkpoint(text, "t")), text);
}

TEST(Checkpoint, RejectsGarbageTruncationAndWrongShapes) {
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  a.run(20);
  const std::string text = a.checkpoint();
  auto rejects = [](const std::string& t, const std::string& needle) {
    try {
      sim::parse_checkpoint(t, "f");
      ADD_FAILURE() << "accepted, expected an error naming " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects("", "not valid JSON");
  rejects("garbage", "not valid JSON");
  rejects(text.substr(0, text.size() / 2), "truncated");
  rejects("[1, 2]", "not an object");
  rejects("{}", "'format' is missing");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.rfind(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  rejects(replaced("\"quaternion\": [", "\"quaternion\": [1, "), "quaternion");
  rejects(replaced("\"seed\": 5", "\"seed\": -5"), "seed");
  rejects(replaced("\"version\": 2", "\"version\": 9"), "version");
  rejects(replaced("\"position\": [", "\"position\": [\"x\", "), "position");

  // restoring checks the sizes against the rig
  Rig b(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  auto c = sim::parse_checkpoint(text, "f");
  c.world.bodies.pop_back();
  EXPECT_THROW(sim::restore_checkpoint(c, *b.experiment, "f"), InputError);
  c = sim::parse_checkpoint(text, "f");
  c.sensors[0] = "other";
  EXPECT_THROW(sim::restore_checkpoint(c, *b.experiment, "f"), InputError);
  c = sim::parse_checkpoint(text, "f");
  c.world.geom_order[0] = c.world.geom_order[1];
  EXPECT_THROW(sim::restore_checkpoint(c, *b.experiment, "f"), InputError);
  c = sim::parse_checkpoint(text, "f");
  c.experiment.noise_rng = "1 2 3";
  EXPECT_THROW(sim::restore_checkpoint(c, *b.experiment, "f"), InputError);
  c = sim::parse_checkpoint(text, "f");
  c.controller = "{\"format\": \"playful.homeokinesis.state\"}";
  EXPECT_THROW(sim::restore_checkpoint(c, *b.experiment, "f"), InputError);
}

TEST(Checkpoint, ChecksProgramSeedAndParameters) {
  Rig a(physics::Stepper::quick, sim::BrainKind::homeokinesis);
  const auto c = sim::parse_checkpoint(a.checkpoint(), "f");
  EXPECT_NO_THROW(sim::check_checkpoint_run(c, "test", 5, a.params, "f"));
  EXPECT_THROW(sim::check_checkpoint_run(c, "other", 5, a.params, "f"), InputError);
  EXPECT_THROW(sim::check_checkpoint_run(c, "test", 6, a.params, "f"), InputError);
  a.params.set("world.gravity", "9");
  try {
    sim::check_checkpoint_run(c, "test", 5, a.params, "f");
    ADD_FAILURE() << "a changed parameter was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.gravity"), std::string::npos) << e.what();
  }
}
