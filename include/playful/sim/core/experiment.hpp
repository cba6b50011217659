// experiment.hpp: the loop that wires a world, a robot and a controller. One control step:
// sense, add seeded noise, the hooks before control, the controller's step, act, the physics
// steps, the hooks after physics, then the observers (recorder, metrics, renderer). What a
// mechanism adds (a reward, a teacher, a memory) is a hook (hook.hpp), not a member of the loop.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "playful/control/capabilities.hpp"
#include "playful/control/controller.hpp"
#include "playful/control/noise.hpp"
#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"
#include "playful/sim/core/hook.hpp"
#include "playful/sim/core/observer.hpp"

namespace playful::sim {

/// Parameters of the loop.
struct ExperimentConfig {
  int control_interval = 1;    ///< physics steps per control step
  double hold_time = 0.0;      ///< the main body is held fixed this long at the start, s
  bool learning = true;        ///< false: the controller acts with its learned state frozen
  control::NoiseConfig noise;  ///< sensor noise added before the controller sees the sensors
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "experiment") const;
  /// declares every member under "<prefix>.<member>" and the noise under "noise."
  void bind(ParamTable& table, const std::string& prefix = "experiment");
};

/// The loop's own state, for checkpoints (the world, the controller and each hook save theirs).
struct ExperimentState {
  std::uint64_t control_steps = 0;  ///< control steps taken
  bool holding = false;             ///< the main body is still held
  std::string noise_rng;            ///< the noise generator's state (std::mt19937_64 text form)
  std::vector<double> noise_means;  ///< the coloured noise's means (n)
  std::vector<double> x;            ///< the last sensor values (n)
  std::vector<double> x_noisy;      ///< the last noisy sensor values (n)
  std::vector<double> y;            ///< the last motor values (m)
};

/// The loop. Holds references: world, robot, controller and arena must outlive it; owns its
/// hooks.
class Experiment {
 public:
  /// wires the parts; checks that the controller's sizes match the robot's
  Experiment(physics::World& world, physics::Robot& robot, control::Controller& controller,
             const physics::Arena* arena, const ExperimentConfig& config, std::uint64_t seed);
  ~Experiment();
  Experiment(const Experiment&) = delete;
  Experiment& operator=(const Experiment&) = delete;

  /// one control step: sense, noise, hooks, control, act, control_interval physics steps,
  /// hooks, observers. Throws physics::DivergenceError when the world blows up, NumericalError
  /// on a bad sensor or a hook's bad number.
  void step();

  /// adds an observer called after every control step (not owned)
  void add_observer(StepObserver& observer) { observers_.push_back(&observer); }
  /// forgets every observer
  void clear_observers() { observers_.clear(); }

  /// adds `hook`, run at its points of every step after the hooks added before it, and attaches
  /// it; throws InputError (and adds nothing) when it does not fit this experiment or a hook of
  /// its name is there already. Returns it.
  Hook& add_hook(std::unique_ptr<Hook> hook);
  /// detaches and removes the hook named `name`; false when there is none
  bool remove_hook(std::string_view name);
  /// the hooks, in the order they run
  const std::vector<std::unique_ptr<Hook>>& hooks() const { return hooks_; }
  /// the hook named `name`, or null
  Hook* hook(std::string_view name) const;
  /// the hook of type H (found by H::kName), or null
  template <class H>
  H* find() const {
    return static_cast<H*>(hook(H::kName));
  }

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
  /// the controller's Inspectable capability, or null when it has none
  const control::Inspectable* inspectable() const { return inspectable_; }
  /// the names of the controller's inspectables (none without the capability)
  const std::vector<std::string>& inspectable_names() const;
  /// the controller's inspectables after the last step, in the order of inspectable_names();
  /// read from the controller at the first call after a step and shared by every observer, so a
  /// step whose observers ask for none computes none (cached inside this const call: not for
  /// concurrent callers)
  std::span<const double> inspectables() const;
  /// one of inspectables() (an index into inspectable_names()); read alone unless the whole set
  /// was read in this step already
  double inspectable(std::size_t index) const;
  /// the controller's matrices to show (none without the Inspectable capability)
  control::BrainMatrices brain_matrices() const;
  /// the world
  physics::World& world() const { return world_; }
  /// the robot
  physics::Robot& robot() const { return robot_; }
  /// the controller
  control::Controller& controller() const { return *controller_; }
  /// drives the robot with `controller` from the next step on (not owned; it must outlive its
  /// use here) and tells every hook. Throws std::invalid_argument unless its sizes are the
  /// robot's, InputError when a hook cannot work with it. The inspectables are then its own;
  /// the noise, the hold and the step count go on.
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
  void find_capabilities();

  physics::World& world_;
  physics::Robot& robot_;
  control::Controller* controller_;  // never null
  const control::Inspectable* inspectable_ = nullptr;
  const physics::Arena* arena_;
  ExperimentConfig cfg_;
  control::Noise noise_;
  std::vector<double> x_, x_noisy_, y_;
  mutable std::vector<double> inspect_;
  mutable bool inspect_fresh_ = false;  // inspect_ holds this step's values
  std::vector<StepObserver*> observers_;
  std::vector<std::unique_ptr<Hook>> hooks_;
  std::uint64_t steps_ = 0;
  bool holding_ = false;
};

}  // namespace playful::sim
