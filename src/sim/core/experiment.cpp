#include "playful/sim/core/experiment.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "playful/control/homeokinesis.hpp"
#include "playful/errors.hpp"

namespace playful::sim {

void ExperimentConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void ExperimentConfig::bind(ParamTable& t, const std::string& p) {
  t.integer(p + ".control_interval", control_interval, {1, 100}, "physics steps",
            "physics steps per control step");
  t.real(p + ".hold_time", hold_time, {0, 1e6}, "s",
         "the robot's main body is held fixed this long at the start");
  t.flag(p + ".learning", learning, "false: the controller acts with its learned state frozen");
  noise.bind(t, "noise");
  reward.bind(t, "reward");
  guide.bind(t, "guide");
  memory.bind(t, "memory");
}

namespace {
// the controller must fit the robot
void check_controller_sizes(const control::Controller& c, const physics::Robot& robot) {
  if (c.sensor_count() != robot.sensor_count() || c.motor_count() != robot.motor_count())
    throw std::invalid_argument(
        "experiment: the controller has " + std::to_string(c.sensor_count()) + " sensors and " +
        std::to_string(c.motor_count()) + " motors, the robot " +
        std::to_string(robot.sensor_count()) + " and " + std::to_string(robot.motor_count()));
}
// the homeokinetic brain whose (C, h) the behaviour memory keeps; InputError for another brain
control::Homeokinesis& remembered_brain(control::Controller& c) {
  auto* h = dynamic_cast<control::Homeokinesis*>(&c);
  if (!h)
    throw InputError(
        "memory.enabled: the behaviour memory needs the homeokinetic brain "
        "(brain.kind=homeokinesis)");
  return *h;
}
}  // namespace

Experiment::Experiment(physics::World& world, physics::Robot& robot,
                       control::Controller& controller, const physics::Arena* arena,
                       const ExperimentConfig& config, std::uint64_t seed)
    : world_(world),
      robot_(robot),
      controller_(&controller),
      arena_(arena),
      cfg_(config),
      noise_(robot.sensor_count(), config.noise, seed ^ 0x9e3779b97f4a7c15ull),
      x_(robot.sensor_count(), 0.0),
      x_noisy_(robot.sensor_count(), 0.0),
      y_(robot.motor_count(), 0.0),
      inspect_(controller.inspectable_names().size(), 0.0),
      teach_(robot.motor_count(), 0.0) {
  cfg_.validate();
  check_controller_sizes(controller, robot);
  // hold the robot at the start if asked
  if (cfg_.hold_time > 0) {
    robot_.hold(true);
    holding_ = true;
  }
  reward_fn_ = make_reward(cfg_.reward);
  coupling_ = cfg_.guide.coupling_for(robot.motor_count());
  // the behaviour memory teaches alone: a coupling would fight it for the target
  if (cfg_.memory.enabled) {
    if (coupling_)
      throw InputError("memory.enabled: the behaviour memory cannot be used with guide.coupling");
    if (!reward_fn_)
      throw InputError("memory.enabled: the behaviour memory needs a reward (reward.kind)");
    brain_ = &remembered_brain(controller);
    memory_.emplace(robot.sensor_count(), robot.motor_count(), cfg_.memory,
                    seed ^ 0x6a09e667f3bcc909ull);
  }
}

void Experiment::set_teacher(TeacherFunction teacher) {
  teacher_fn_ = std::move(teacher);
  teach_gain_ = 0;
}

void Experiment::set_reward(RewardFunction reward) {
  if (memory_ && !reward)
    throw InputError("memory.enabled: the behaviour memory needs a reward; it cannot be removed");
  reward_fn_ = std::move(reward);
  reward_ = reward_mean_ = 0;
  factor_ = 1;
  controller_->set_learning_factor(1);
}

void Experiment::step() {
  // release the robot once the hold time is over
  if (holding_ && world_.time() >= cfg_.hold_time) {
    robot_.hold(false);
    holding_ = false;
  }
  // sense and add noise
  robot_.sense(x_);
  x_noisy_ = x_;
  noise_.add(x_noisy_);
  // the teaching target, from the state the last step reached
  teach_gain_ = 0;
  if (taught() && steps_ > 0) {
    if (teacher_fn_) {
      teach_gain_ = teacher_fn_(*this, teach_);
    } else if (coupling_) {
      coupling_->push(y_, teach_);
      teach_gain_ = cfg_.guide.gain;
    } else {
      teach_gain_ = memory_->teach(x_noisy_, teach_);
    }
    if (!std::isfinite(teach_gain_) || teach_gain_ < 0)
      throw NumericalError("teacher: gain " + format_real(teach_gain_) + " at t = " +
                           format_real(world_.time()) + " s is not a finite number >= 0");
    if (teach_gain_ > 0) controller_->set_motor_teaching(teach_, teach_gain_);
  }
  // control
  if (cfg_.learning)
    controller_->step(x_noisy_, y_);
  else
    controller_->step_no_learning(x_noisy_, y_);
  inspect_fresh_ = false;
  // act and step the physics
  robot_.act(y_);
  for (int i = 0; i < cfg_.control_interval; ++i) world_.step();
  ++steps_;
  // the reward of the state reached scales the next learning step
  if (reward_fn_) {
    reward_ = reward_fn_(*this);
    if (!std::isfinite(reward_))
      throw NumericalError("reward: not finite at t = " + std::to_string(world_.time()) + " s");
    reward_mean_ += cfg_.reward.average * (reward_ - reward_mean_);
    factor_ = sim::learning_factor(cfg_.reward, reward_mean_);
    controller_->set_learning_factor(factor_);
    // the memory judges the windows by their reward and keeps the brain that earned a high one
    if (memory_) memory_->add(reward_, brain_->C(), brain_->h(), world_.time());
  }
  // let the observers look
  for (auto* o : observers_) o->observe(*this);
}

void Experiment::set_controller(control::Controller& controller) {
  check_controller_sizes(controller, robot_);
  if (memory_) brain_ = &remembered_brain(controller);
  controller_ = &controller;
  inspect_.assign(controller.inspectable_names().size(), 0.0);
  inspect_fresh_ = false;
  // the new brain learns at the factor the reward has reached
  if (reward_fn_) controller_->set_learning_factor(factor_);
}

ExperimentState Experiment::state() const {
  return {steps_,
          holding_,
          noise_.rng_state(),
          noise_.means(),
          x_,
          x_noisy_,
          y_,
          reward_,
          reward_mean_,
          coupling_ ? coupling_->history() : std::vector<double>{},
          memory_ ? memory_->state() : control::MemoryState{}};
}

void Experiment::restore(const ExperimentState& s) {
  auto check = [](const std::vector<double>& v, std::size_t size, const std::string& what) {
    if (v.size() != size)
      throw InputError("experiment state: " + what + " has " + std::to_string(v.size()) +
                       " values, expected " + std::to_string(size));
    for (double d : v)
      if (!std::isfinite(d))
        throw InputError("experiment state: " + what + " has a value that is not finite");
  };
  check(s.x, x_.size(), "x");
  check(s.x_noisy, x_noisy_.size(), "x_noisy");
  check(s.y, y_.size(), "y");
  if (s.holding && !holding_)
    throw InputError("experiment state: the body is held, but this run holds it not");
  noise_.restore(s.noise_rng, s.noise_means);
  // release the hold as the saved run had
  if (holding_ && !s.holding) {
    robot_.hold(false);
    holding_ = false;
  }
  steps_ = s.control_steps;
  x_ = s.x;
  x_noisy_ = s.x_noisy;
  y_ = s.y;
  // the learning factor of the saved mean reward, for the first step after the restore
  reward_ = s.reward;
  reward_mean_ = s.reward_mean;
  if (reward_fn_) {
    factor_ = sim::learning_factor(cfg_.reward, reward_mean_);
    controller_->set_learning_factor(factor_);
  }
  // the coupling's remembered commands (none in a checkpoint from before the couplings)
  if (coupling_) {
    try {
      coupling_->restore_history(s.coupling_history);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("experiment state: ") + e.what());
    }
  }
  // the memory's windows and snapshots (none in a checkpoint from before the memory)
  if (memory_ && !s.memory.numbers.empty()) memory_->restore(s.memory);
  // the controller was restored before: read its inspectables again when asked
  inspect_fresh_ = false;
}

std::span<const double> Experiment::inspectables() const {
  if (!inspect_fresh_) {
    controller_->inspectables(inspect_);
    inspect_fresh_ = true;
  }
  return inspect_;
}

double Experiment::inspectable(std::size_t index) const {
  return inspect_fresh_ && index < inspect_.size() ? inspect_[index]
                                                   : controller_->inspectable(index);
}

}  // namespace playful::sim
