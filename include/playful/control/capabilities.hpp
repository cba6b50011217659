// capabilities.hpp: what a controller can do beyond step(), as small interfaces it opts into by
// inheriting them: its internals can be recorded (Inspectable), it can be taught (Teachable),
// its learning can be scaled (LearningModulated), its state saved (Savable), its acting layer
// read (TanhPolicy). The experiment and its hooks look each one up once, when they are set up,
// with capability(); the step loop never asks.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace playful::control {

class Controller;

/// The matrices a brain shows (the brain panel, the replay): up to two, the controller matrix
/// first. The pointers stay valid while the brain lives.
struct BrainMatrices {
  std::array<const Eigen::MatrixXd*, 2> m{nullptr, nullptr};  ///< the matrices, null past count
  std::array<const char*, 2> names{"", ""};                   ///< their names, e.g. "C", "A"
};

/// A controller whose internals can be recorded (series.csv) and shown.
class Inspectable {
 public:
  virtual ~Inspectable() = default;
  /// names of the values worth recording (e.g. "E", "C[0][0]"); fixed after construction
  virtual const std::vector<std::string>& inspectable_names() const = 0;
  /// writes the current values, in the order of inspectable_names() (out has that many entries)
  virtual void inspectables(std::span<double> out) const = 0;
  /// the current value of one (an index into inspectable_names()); throws std::out_of_range past
  /// the end. A costly value is computed only when it is asked for.
  virtual double inspectable(std::size_t index) const = 0;
  /// the matrices worth drawing: the controller matrix first
  virtual BrainMatrices matrices() const = 0;
  /// the number of eigenvalues of the sensorimotor loop's matrix with modulus above 1 (the
  /// directions the loop amplifies), or none when it cannot be computed
  virtual std::optional<int> unstable_modes() const = 0;
};

/// A controller that can be taught (guided self-organisation, docs/guided.md): a target for its
/// coming learning step, added to its own learning.
class Teachable {
 public:
  virtual ~Teachable() = default;
  /// pulls the motor output of the last step towards `target` (m values, each clipped to
  /// [-0.95, 0.95]) with strength `gain` (0: none), for the coming learning step only; throws
  /// std::invalid_argument on a wrong size
  virtual void set_motor_teaching(std::span<const double> target, double gain) = 0;
  /// distal teaching for the coming learning step: a sensor target (n values) that the
  /// controller turns into a motor target through its self-model, then as set_motor_teaching;
  /// throws std::invalid_argument on a wrong size
  virtual void set_sensor_teaching(std::span<const double> target, double gain) = 0;
};

/// A controller whose learning steps can be scaled, as the behaviour-based reinforcement asks
/// (sim::RewardHook).
class LearningModulated {
 public:
  virtual ~LearningModulated() = default;
  /// scales the coming learning steps by `factor` (1: plain learning) until it is set again
  virtual void set_learning_factor(double factor) = 0;
};

/// A controller with state to save in checkpoints.
class Savable {
 public:
  virtual ~Savable() = default;
  /// everything it has learned or counted, as JSON text (doubles round-trip exactly)
  virtual std::string state_json() const = 0;
  /// continues from text written by state_json() of a controller of the same kind and sizes;
  /// throws InputError on malformed text or wrong shapes
  virtual void restore_state_json(const std::string& text) = 0;
};

/// A controller that acts as y = tanh(C x + h), whose C and h can be read (the behaviour memory
/// keeps snapshots of them).
class TanhPolicy {
 public:
  virtual ~TanhPolicy() = default;
  /// the controller matrix (m x n)
  virtual const Eigen::MatrixXd& C() const = 0;
  /// the controller bias (m)
  virtual const Eigen::VectorXd& h() const = 0;
};

/// `controller` seen through the capability interface `Capability`, or null when it lacks it.
/// A dynamic_cast: look it up once, when setting up, not every step.
template <class Capability>
Capability* capability(Controller& controller) {
  return dynamic_cast<Capability*>(&controller);
}

/// The same for a const controller.
template <class Capability>
const Capability* capability(const Controller& controller) {
  return dynamic_cast<const Capability*>(&controller);
}

}  // namespace playful::control
