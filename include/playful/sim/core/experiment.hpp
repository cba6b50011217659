// experiment.hpp: the loop that wires a world, a robot and a controller. One control step:
// sense, add seeded noise, controller step, act, physics steps, then tell the observers
// (recorder, metrics, renderer).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "playful/control/controller.hpp"
#include "playful/control/memory.hpp"
#include "playful/control/noise.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"
#include "playful/sim/core/guide.hpp"
#include "playful/sim/core/reward.hpp"

namespace playful::control {
class Homeokinesis;
}

namespace playful::sim {

/// Parameters of the loop.
struct ExperimentConfig {
  int control_interval = 1;      ///< physics steps per control step
  double hold_time = 0.0;        ///< the main body is held fixed this long at the start, s
  bool learning = true;          ///< false: the controller acts with its learned state frozen
  control::NoiseConfig noise;    ///< sensor noise added before the controller sees the sensors
  RewardConfig reward;           ///< the reward that scales the brain's learning (docs/guided.md)
  GuideConfig guide;             ///< the teaching by cross-motor coupling (docs/guided.md)
  control::MemoryConfig memory;  ///< the behaviour memory: replays paying windows (docs/guided.md)
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "experiment") const;
  /// declares every member under "<prefix>.<member>", the noise under "noise.", the reward
  /// under "reward.", the teaching under "guide." and the behaviour memory under "memory."
  void bind(ParamTable& table, const std::string& prefix = "experiment");
};

class Experiment;

/// The loop's own state, for checkpoints (the world and the controller save theirs).
struct ExperimentState {
  std::uint64_t control_steps = 0;  ///< control steps taken
  bool holding = false;             ///< the main body is still held
  std::string noise_rng;            ///< the noise generator's state (std::mt19937_64 text form)
  std::vector<double> noise_means;  ///< the coloured noise's means (n)
  std::vector<double> x;            ///< the last sensor values (n)
  std::vector<double> x_noisy;      ///< the last noisy sensor values (n)
  std::vector<double> y;            ///< the last motor values (m)
  double reward = 0;                ///< the last step's reward (0 without a reward)
  double reward_mean = 0;           ///< the reward's running mean (0 without a reward)
  /// the cross-motor coupling's remembered motor commands, oldest first (empty without one)
  std::vector<double> coupling_history;
  /// the behaviour memory's state (empty numbers without one)
  control::MemoryState memory;
};

/// Something that looks at the experiment after every control step (recorder, metric, renderer).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// called once after each control step; must not allocate in steady state
  virtual void observe(const Experiment& experiment) = 0;
};

/// The loop. Holds references: world, robot, controller and arena must outlive it.
class Experiment {
 public:
  /// wires the parts; checks that the controller's sizes match the robot's. The behaviour memory
  /// (config().memory) needs a built-in reward and the homeokinetic brain (else InputError).
  Experiment(physics::World& world, physics::Robot& robot, control::Controller& controller,
             const physics::Arena* arena, const ExperimentConfig& config, std::uint64_t seed);

  /// one control step: sense, noise, control, act, control_interval physics steps, observers.
  /// Throws physics::DivergenceError when the world blows up, NumericalError on a bad sensor.
  void step();

  /// adds an observer called after every control step (not owned)
  void add_observer(StepObserver& observer) { observers_.push_back(&observer); }
  /// forgets every observer
  void clear_observers() { observers_.clear(); }

  /// simulated time, s
  double time() const { return world_.time(); }
  /// duration of one control step, s
  double control_period() const { return world_.config().timestep * cfg_.control_interval; }
  /// control steps taken
  std::uint64_t control_steps() const { return steps_; }
  /// the sensor values of the last step, as the robot gave them (before noise)
  std::span<const double> sensors() const { return x_; }
  /// the sensor values of the last step with noise (what the controller saw)
  std::span<const double> noisy_sensors() const { return x_noisy_; }
  /// the motor values of the last step
  std::span<const double> motors() const { return y_; }
  /// the controller's inspectables after the last step, in the order of its inspectable_names();
  /// read from the controller at the first call after a step and shared by every observer, so a
  /// step whose observers ask for none computes none (cached inside this const call: not for
  /// concurrent callers)
  std::span<const double> inspectables() const;
  /// one of inspectables() (index into the controller's inspectable_names()); read alone unless
  /// the whole set was read in this step already
  double inspectable(std::size_t index) const;
  /// replaces the reward (config().reward's built-in one, if any) by `reward`, called after
  /// every control step; an empty function turns the reward off (the learning factor goes
  /// back to 1), except with the behaviour memory (InputError). The averaging and the gain stay
  /// config().reward's.
  void set_reward(RewardFunction reward);
  /// true when a reward scales the learning
  bool rewarded() const { return static_cast<bool>(reward_fn_); }
  /// the reward of the last step (0 without one)
  double reward() const { return reward_; }
  /// the learning factor the brain's next step uses: 1 - gain tanh(mean reward); 1 without one
  double learning_factor() const { return factor_; }
  /// teaches the brain with `teacher` instead of config().guide's coupling: called before every
  /// control step but the first to fill the motor target; the gain it returns (0: none) scales
  /// the brain's step towards it. An empty function gives the teaching back to the coupling
  /// (none without one) or to the behaviour memory.
  void set_teacher(TeacherFunction teacher);
  /// true when a coupling, the behaviour memory or a teacher teaches the brain
  bool taught() const {
    return static_cast<bool>(teacher_fn_) || coupling_.has_value() || memory_.has_value();
  }
  /// the cross-motor coupling of config().guide, or null
  const control::MotorCoupling* coupling() const { return coupling_ ? &*coupling_ : nullptr; }
  /// the motor target given before the last step (valid when taught() and teaching_gain() > 0)
  std::span<const double> teaching_target() const { return teach_; }
  /// the teaching gain given before the last step (0: none)
  double teaching_gain() const { return teach_gain_; }
  /// the behaviour memory of config().memory, or null
  const control::BehaviourMemory* memory() const { return memory_ ? &*memory_ : nullptr; }
  /// the parts
  physics::World& world() const { return world_; }
  /// the robot
  physics::Robot& robot() const { return robot_; }
  /// the controller
  control::Controller& controller() const { return *controller_; }
  /// drives the robot with `controller` from the next step on (not owned; it must outlive its
  /// use here). Throws std::invalid_argument unless its sizes are the robot's. The
  /// inspectables are then its own; the noise, the hold and the step count go on.
  void set_controller(control::Controller& controller);
  /// the arena, or null
  const physics::Arena* arena() const { return arena_; }
  /// the configuration
  const ExperimentConfig& config() const { return cfg_; }
  /// the loop's own state (see ExperimentState)
  ExperimentState state() const;
  /// continues from a saved state(): releases the hold if it was over; throws InputError on
  /// wrong sizes, non-finite values or a hold that the saved run no longer had
  void restore(const ExperimentState& state);

 private:
  physics::World& world_;
  physics::Robot& robot_;
  control::Controller* controller_;  // never null
  const physics::Arena* arena_;
  ExperimentConfig cfg_;
  control::Noise noise_;
  std::vector<double> x_, x_noisy_, y_;
  mutable std::vector<double> inspect_;
  mutable bool inspect_fresh_ = false;  // inspect_ holds this step's values
  std::vector<StepObserver*> observers_;
  std::uint64_t steps_ = 0;
  bool holding_ = false;
  RewardFunction reward_fn_;
  double reward_ = 0, reward_mean_ = 0, factor_ = 1;
  TeacherFunction teacher_fn_;
  std::optional<control::MotorCoupling> coupling_;
  std::optional<control::BehaviourMemory> memory_;
  const control::Homeokinesis* brain_ = nullptr;  // the brain the memory keeps, with memory_
  std::vector<double> teach_;                     // the motor target, m values
  double teach_gain_ = 0;
};

}  // namespace playful::sim
